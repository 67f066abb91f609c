#!/usr/bin/env bash
# Side-by-side benchmark of K on the Table III arm: numpy, Robotics Toolbox, Pinocchio, ftarm.
# Usage: bench/run.sh [--configurations N] [--seed S] [--threads T] [--markdown FILE] ...
# (arguments go to bench/compare.py). Makes a virtual environment in bench/.venv on first use.
set -euo pipefail
cd "$(dirname "$0")/.."

venv=bench/.venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import numpy, roboticstoolbox, pinocchio" 2>/dev/null; then
    "$venv/bin/pip" install --quiet numpy roboticstoolbox-python pin
fi

# The CLI crate alone (no egui); its own target folder keeps these builds apart from the app's.
target="${FTARM_BENCH_TARGET:-target/bench}"
CARGO_TARGET_DIR="$target" cargo build --release --quiet -p ftarm-cli --bin ftarm

exec "$venv/bin/python" bench/compare.py --ftarm "$target/release/ftarm" "$@"
