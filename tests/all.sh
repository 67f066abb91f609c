#!/usr/bin/env bash
# Every test of ftarm: formatting, lints, the workspace's Rust tests (the core crate's math
# tests, the CLI's, the app's egui_kittest tests), doc tests and rustdoc with warnings denied,
# the core's dependency contract, the Python package's pytest suite and, when web/test.sh exists, the web build in headless
# Chromium, the native app under Xvfb and the core crate built for wasm32. Installs what it
# needs (idempotent), so it works on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each step's time, printed at the end (also when a step fails: the EXIT trap), so that a
# user can see where a cold run spends its time.
T_ALL=$SECONDS
STEP_NAMES=()
STEP_SECS=()
CUR_STEP=""
CUR_T0=$SECONDS
end_step() {
  if [[ -n "$CUR_STEP" ]]; then
    STEP_NAMES+=("$CUR_STEP")
    STEP_SECS+=($((SECONDS - CUR_T0)))
    CUR_STEP=""
  fi
}
step() { end_step; CUR_STEP="$*"; CUR_T0=$SECONDS; printf '\n== %s\n' "$*"; }
mmss() { printf '%d:%02d' $(($1 / 60)) $(($1 % 60)); }
summary() {
  local rc=$? failed="" i
  [[ $rc != 0 && -n "$CUR_STEP" ]] && failed="$CUR_STEP"
  end_step
  printf '\n== time per step (min:s)\n'
  for i in "${!STEP_NAMES[@]}"; do
    if [[ -n "$failed" && "${STEP_NAMES[$i]}" == "$failed" ]]; then
      printf '%8s  %s  <- FAILED (exit status %d)\n' "$(mmss "${STEP_SECS[$i]}")" "${STEP_NAMES[$i]}" "$rc"
    else
      printf '%8s  %s\n' "$(mmss "${STEP_SECS[$i]}")" "${STEP_NAMES[$i]}"
    fi
  done
  printf '%8s  total%s\n' "$(mmss $((SECONDS - T_ALL)))" "$([[ $rc != 0 ]] && echo " (failed)")"
}
trap summary EXIT

step "cargo fmt --check"
cargo fmt --all --check

step "Markdown links: every internal link and anchor resolves (tests/doc_links.sh)"
bash tests/doc_links.sh

# crates/ftarm-py: pyo3 links libpython into `cargo test`'s test binaries, and its test.sh
# makes a virtual environment.
if ! dpkg -s python3-dev python3-venv >/dev/null 2>&1; then
  step "apt-get install python3-dev python3-venv"
  apt-get update -qq && apt-get install -y -qq python3-dev python3-venv
fi

step "cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings

step "the core's dependency contract (tests/core_deps.sh: the listed crates, nothing of a UI)"
bash tests/core_deps.sh

step "cargo test --workspace --all-targets"
cargo test --workspace --all-targets

step "cargo test --workspace --doc"
cargo test --workspace --doc

step "ROS 2 bags written anew by rosbags and read back bit for bit (tests/bags/fresh.sh; ~20 s + pip install)"
bash tests/bags/fresh.sh

step "sharded studies on a real single-node Slurm (scale/slurm/ci/test.sh; ~20 s + apt install)"
cargo build -p ftarm-cli --quiet
time bash scale/slurm/ci/test.sh

step "Kubernetes manifests validated offline (scale/k8s/validate.sh; ~15 s + pip install)"
time bash scale/k8s/validate.sh

step "cargo doc --workspace --no-deps (warnings denied)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet

step "the Python package: abi3 wheel in a clean venv, pytest (crates/ftarm-py/test.sh)"
# The bit-equality tests compare with the debug CLI that `cargo test --all-targets` built.
FTARM_CLI="${FTARM_CLI:-$PWD/target/debug/ftarm}" bash crates/ftarm-py/test.sh

if [[ -f web/test.sh ]]; then
  step "web build, browser tests and native Xvfb test (web/test.sh)"
  # The native Xvfb check reuses the debug ftarm-app that `cargo test --all-targets` built.
  FTARM_APP_BIN="${FTARM_APP_BIN:-$PWD/target/debug/ftarm-app}" bash web/test.sh

  step "the core crate for wasm32 (web/build.sh --core)"
  bash web/build.sh --core
fi

end_step
printf '\n== all tests passed\n'
