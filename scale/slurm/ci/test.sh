#!/usr/bin/env bash
# CI test of scale/slurm against a real single-node Slurm (munged + slurmctld + slurmd from
# Debian's packages, brought up by slurm-up.sh and torn down by slurm-down.sh even when the
# test fails):
#   1. a small workspace study as a 4-task array plus the merge job equals the single-process
#      run byte for byte;
#   2. a task given a bad argument fails: the merge job does not run (afterok, cancelled as
#      never satisfiable), status.sh names the failed shard, and rerunning that shard alone
#      (submit.sh --rerun) completes the study, again byte for byte.
# Needs root (apt, the daemons). FTARM: the ftarm binary (default target/debug/ftarm).
set -euo pipefail
cd "$(dirname "$0")/../../.."
ROOT=$PWD
CI=$ROOT/scale/slurm/ci
FTARM=$(realpath "${FTARM:-target/debug/ftarm}")
[ -x "$FTARM" ] || { echo "no ftarm binary at $FTARM (cargo build -p ftarm-cli)" >&2; exit 1; }
export SLURM_CI_DIR=${SLURM_CI_DIR:-/tmp/ftarm-slurm-ci}
WORK=$(mktemp -d /tmp/ftarm-slurm-test.XXXXXX)
DEADLINE=$((SECONDS + ${SLURM_TEST_TIMEOUT:-240}))

cleanup() {
  local rc=$?
  [ $rc = 0 ] || { echo "--- slurmctld log (tail)"; tail -20 "$SLURM_CI_DIR/log/slurmctld.log" 2>/dev/null || true; }
  bash "$CI/slurm-down.sh" || true
  if [ $rc = 0 ]; then rm -rf "$WORK"; else echo "kept $WORK for inspection"; tail -3 "$WORK"/*/logs/* 2>/dev/null || true; fi
  exit $rc
}
trap cleanup EXIT
bash "$CI/slurm-up.sh"

# wait_job ID: until job ID (all of its tasks) has left the queue's active states.
wait_job() {
  while [ -n "$(squeue -h -r -j "$1" -t PENDING,RUNNING,CONFIGURING,COMPLETING,SUSPENDED -o %i 2>/dev/null)" ]; do
    if [ $SECONDS -gt $DEADLINE ]; then
      echo "timeout waiting for job $1" >&2
      scancel "$1" || true
      exit 1
    fi
    sleep 0.5
  done
}
# last_ids DIR: the shard and merge job ids of the last submission in DIR.
last_ids() { tail -1 "$1/jobs"; }

ARGS=(workspace --positions 12 --orientations 2 --position-starts 4 --ik-starts 2)
"$FTARM" "${ARGS[@]}" --threads 1 --no-timings --json >"$WORK/single.json"

echo "== 1. a 4-task array plus the merge job = the single run"
FTARM=$FTARM SHARDS=4 FTARM_MERGE_ARGS=--no-timings FTARM_RUN_DIR=$WORK/ok \
  bash scale/slurm/submit.sh "${ARGS[@]}" | tee "$WORK/submit.txt"
read -r shards _ merge < <(last_ids "$WORK/ok")
wait_job "$shards"
wait_job "$merge"
cmp "$WORK/single.json" "$WORK/ok/result.json"
FTARM=$FTARM bash scale/slurm/status.sh "$WORK/ok"
echo "merged result identical to the single run"

echo "== 2. a failing task: the merge does not run, status names it, a rerun completes"
# A wrapper that gives shard 2 a bad argument on its first run only.
cat >"$WORK/ftarm-flaky" <<WRAP
#!/bin/bash
if [ "\$SLURM_ARRAY_TASK_ID" = 2 ] && [ -e "$WORK/fail-once" ]; then
  rm -f "$WORK/fail-once"
  exec "$FTARM" "\$@" --threshold nan
fi
exec "$FTARM" "\$@"
WRAP
chmod +x "$WORK/ftarm-flaky"
touch "$WORK/fail-once"
FTARM=$WORK/ftarm-flaky SHARDS=4 FTARM_MERGE_ARGS=--no-timings FTARM_RUN_DIR=$WORK/flaky \
  bash scale/slurm/submit.sh "${ARGS[@]}" >/dev/null
read -r shards _ merge < <(last_ids "$WORK/flaky")
wait_job "$shards"
wait_job "$merge"
rc=0
FTARM=$FTARM bash scale/slurm/status.sh "$WORK/flaky" >"$WORK/status.txt" || rc=$?
cat "$WORK/status.txt"
[ "$rc" = 1 ] || { echo "status.sh should exit 1 for a failed shard, got $rc" >&2; exit 1; }
grep -q '^shard 2: FAILED (exit 2:0)' "$WORK/status.txt"
grep -q "^failed shards: 2; rerun" "$WORK/status.txt"
grep -q -- "--threshold: 'nan' is not a number\|--threshold" "$WORK/flaky/logs/shard-2.out"
[ ! -e "$WORK/flaky/result.json" ] || { echo "the merge ran despite the failed shard" >&2; exit 1; }
# The merge job itself refuses the parts present, naming the missing shard.
if "$FTARM" merge --json "$WORK"/flaky/parts/*.json >/dev/null 2>"$WORK/merge.err"; then
  echo "merge of 3 of 4 shards should refuse" >&2; exit 1
fi
grep -q '1 of 4 shards missing: 2' "$WORK/merge.err"
FTARM=$WORK/ftarm-flaky bash scale/slurm/submit.sh --rerun "$WORK/flaky" 2
read -r shards _ merge < <(last_ids "$WORK/flaky")
wait_job "$shards"
wait_job "$merge"
cmp "$WORK/single.json" "$WORK/flaky/result.json"
FTARM=$FTARM bash scale/slurm/status.sh "$WORK/flaky"
echo "rerun of shard 2 alone completed the study, identical to the single run"
