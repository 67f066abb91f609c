#!/usr/bin/env bash
# Mutation testing of the core's decision code with cargo-mutants (not in CI: too long for
# 2 cores). Each mutant (an operator flipped, a return value replaced, a branch removed) is
# built and the tests that guard that code are run against it; a mutant that no test catches
# is a survivor and is listed in <group>/mutants.out/missed.txt.
#
# Three groups, each with the tests that guard it (every test binary costs build time per
# mutant, and the kernel tests alone take ~25 s):
#   stepper  — Stepper::accept, try_step, directions, kink_reach, Finish::is_converged
#              (crates/ftarm/src/stepper/mod.rs); the stepper tests and the core's unit tests.
#   measures — the reference K, F and tie rule (reference/measures.rs: analyze,
#              worst_failure) and the gradients (reference/gradients.rs); the gradient,
#              measure, paper-value and stepper tests.
#   kernel   — the fast kernel's failure values and pruning test (kernel/failure.rs:
#              failure_values_from_gram, proves, Pruner::proves_above) and the ascent
#              analysis's worst failure and runner-up (kernel/ascent.rs: Failures::smallest,
#              runner_up, margin); the kernel, gradient and stepper tests and the unit tests.
# About 170 mutants; on 2 shared cores about 20–50 s each: stepper ~30 min, measures ~20 min,
# kernel ~30 min.
#
#   bash tests/mutants.sh                    # all three groups
#   bash tests/mutants.sh stepper            # one group
#   bash tests/mutants.sh kernel --iterate   # only what was not caught last time
#   MUTANTS_DIR=/some/dir bash tests/mutants.sh   # where the copy and its target/ live
#   MUTANTS_TIMEOUT=60 bash tests/mutants.sh      # seconds before a mutant's tests count as
#                                                 # a timeout (a caught mutant; default 300)
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo-mutants >/dev/null; then
    cargo install --locked cargo-mutants@27.1.0
fi

groups=(stepper measures kernel)
if [ $# -gt 0 ] && [[ "$1" != -* ]]; then
    groups=("$1")
    shift
fi

# cargo-mutants mutates a copy of the tree in place (restoring each file afterwards), so that
# copy's target/ keeps the dependencies built between runs and --iterate can reuse the last
# run's results.
dir="${MUTANTS_DIR:-/tmp/ftarm-mutants}"
mkdir -p "$dir"
find "$dir" -mindepth 1 -maxdepth 1 ! -name target ! -name 'out-*' -exec rm -rf {} +
tar -c --exclude=./target --exclude='./target-*' --exclude=./dist --exclude=node_modules \
    --exclude=./mutants.out --exclude=./mutants.out.old --exclude=./.git --exclude=./bench/.venv . |
    tar -x -C "$dir"
cd "$dir"
# tar keeps the files' times, which can be older than the copy's last (mutated) build: make
# every source newer so that cargo rebuilds from what was just copied.
find crates src tests -name '*.rs' -exec touch {} +

for group in "${groups[@]}"; do
    case "$group" in
        stepper)
            files=(crates/ftarm/src/stepper/mod.rs)
            functions=('in Stepper::accept' 'in Stepper::try_step' 'in Stepper::directions'
                'in kink_reach' 'in Finish::is_converged')
            tests=(--lib --test=stepper)
            ;;
        measures)
            files=(crates/ftarm/src/reference/measures.rs crates/ftarm/src/reference/gradients.rs)
            functions=('measures.rs.* in (analyze|worst_failure)$' 'reference/gradients.rs')
            tests=(--test=gradients --test=measures --test=paper_reference --test=stepper)
            ;;
        kernel)
            files=(crates/ftarm/src/kernel/failure.rs crates/ftarm/src/kernel/ascent.rs)
            functions=('in failure_values_from_gram' 'in (proves|Pruner::proves_above)$'
                "in Failures<'a>::(smallest|runner_up|margin)")
            # The ascent analysis's runner-up and probes steer the stepper's steps: its tests
            # guard them too.
            tests=(--lib --test=kernel --test=gradients --test=stepper)
            ;;
        *)
            echo "unknown group $group (stepper, measures, kernel)" >&2
            exit 2
            ;;
    esac
    args=(-p ftarm --in-place --output "out-$group")
    for f in "${files[@]}"; do args+=(--file "$f"); done
    for r in "${functions[@]}"; do args+=(--re "$r"); done
    # Build and run only the group's test targets (otherwise every test binary is rebuilt).
    for t in "${tests[@]}"; do args+=(--cargo-arg="$t"); done
    echo "== $group"
    cargo mutants "${args[@]}" --timeout "${MUTANTS_TIMEOUT:-300}" --build-timeout 600 "$@" || true
    echo "== $group: $(wc -l <"out-$group/mutants.out/missed.txt") missed of $(jq length "out-$group/mutants.out/mutants.json" 2>/dev/null || echo '?') (lists in $dir/out-$group/mutants.out/)"
done
