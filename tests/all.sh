#!/usr/bin/env bash
# Every test of ftarm: formatting, lints, the Rust test suite (core, CLI, app UI via
# egui_kittest) and, when web/test.sh exists, the web build in headless Chromium and the
# native app under Xvfb. Installs what it needs (idempotent), so it works on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all --check

step "cargo clippy --all-targets -- -D warnings"
cargo clippy --all-targets -- -D warnings

step "cargo test"
cargo test --all-targets

if [[ -f web/test.sh ]]; then
  step "web build, browser tests and native Xvfb test (web/test.sh)"
  # The native Xvfb check reuses the debug ftarm-app that `cargo test --all-targets` built.
  FTARM_APP_BIN="${FTARM_APP_BIN:-$PWD/target/debug/ftarm-app}" bash web/test.sh
fi

step "all tests passed"
