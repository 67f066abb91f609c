#!/usr/bin/env bash
# The Python package's CI step: a clean virtual environment (target/py/venv, made anew each
# run), maturin, numpy, pytest and mypy from PyPI, the abi3 wheel built with maturin, pip-installed,
# its pytest suite (crates/ftarm-py/tests/) and stubtest of the stubs. The bit-equality tests compare with the CLI
# binary: $FTARM_CLI, or the debug `ftarm` built here (cargo test --workspace builds it first).
# FTARM_PY_WITH_RTB=1 adds roboticstoolbox-python to the venv (its from_rtb tests run then).
# Idempotent; `target/py` keeps the Rust build between runs.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$SECONDS

if ! python3 -c "import ensurepip, venv" 2>/dev/null || ! dpkg -s python3-dev >/dev/null 2>&1; then
    apt-get update -qq && apt-get install -y -qq python3-venv python3-dev
fi

venv=target/py/venv
rm -rf "$venv"
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --upgrade pip
"$venv/bin/pip" install --quiet "maturin>=1.16,<2" numpy pytest mypy "rosbags>=0.11,<0.12"
# FTARM_PY_WITH_RTB=1: also the Robotics Toolbox (about a minute more), for the tests of
# Robot.from_rtb against its real models (skipped without it; they use only models it ships).
# Pinocchio (the pin wheel, about 100 MB with its cmeel libraries) for the tests of
# Robot.from_pinocchio against its own Jacobian; they skip, saying so, where it cannot install.
"$venv/bin/pip" install --quiet pin || echo "ftarm-py: pin could not be installed; the from_pinocchio tests will skip"
if [ "${FTARM_PY_WITH_RTB:-0}" = 1 ]; then
    "$venv/bin/pip" install --quiet roboticstoolbox-python
fi

# Its own target folder: pyo3's build script reruns when PYO3_* or VIRTUAL_ENV change, so
# sharing target/ with cargo test would rebuild pyo3 at every switch (python-wheel.md).
rm -rf target/py/wheels
VIRTUAL_ENV="$PWD/$venv" PATH="$PWD/$venv/bin:$PATH" \
    maturin build --release --quiet -m crates/ftarm-py/Cargo.toml \
    --target-dir target/py/build -o target/py/wheels
"$venv/bin/pip" install --quiet target/py/wheels/ftarm-*.whl

if [ -z "${FTARM_CLI:-}" ]; then
    cargo build --quiet -p ftarm-cli --bin ftarm
    FTARM_CLI="$PWD/target/debug/ftarm"
fi
export FTARM_CLI

# Run from the tests folder so that `import ftarm` is the installed wheel, not the source.
python="$PWD/$venv/bin/python"
(cd crates/ftarm-py/tests && "$python" -m pytest -q -p no:cacheprovider .)
# The stubs (python/ftarm/_ftarm.pyi) against the installed module: every name, signature
# and default.
(cd crates/ftarm-py/tests && "$python" -m mypy.stubtest ftarm)
# The example notebook, run headlessly by nbclient (any error in a cell fails).
"$venv/bin/pip" install --quiet nbclient nbformat ipykernel matplotlib
"$python" docs/notebooks/run.py --check
echo "ftarm-py: wheel built, installed and tested in $((SECONDS - start)) s"
