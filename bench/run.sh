#!/usr/bin/env bash
# Side-by-side benchmark of K on the Table III arm: numpy, Robotics Toolbox, Pinocchio, ftarm
# (the CLI's `ftarm bench`) and ftarm-py (the Python package, timed from Python).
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

# ftarm-py: the Python package's abi3 wheel (maturin, its own target folder), into the same venv.
if [ ! -x "$venv/bin/maturin" ]; then
    "$venv/bin/pip" install --quiet "maturin>=1.16,<2"
fi
rm -rf target/py/bench-wheels
VIRTUAL_ENV="$PWD/$venv" PATH="$PWD/$venv/bin:$PATH" \
    maturin build --release --quiet -m crates/ftarm-py/Cargo.toml \
    --target-dir target/py/build -o target/py/bench-wheels
"$venv/bin/pip" install --quiet --force-reinstall --no-deps target/py/bench-wheels/ftarm-*.whl

exec "$venv/bin/python" bench/compare.py --ftarm "$target/release/ftarm" "$@"
