#!/usr/bin/env bash
# Writes the test bags anew with a real ROS 2 bag writer (rosbags, from PyPI, in its own
# virtual environment under target/) and runs the bag tests on them: the committed bags are
# what rosbags writes today, and ftarm reads what it writes bit for bit.
set -euo pipefail
cd "$(dirname "$0")/../.."
venv=target/bags-venv
if ! "$venv/bin/python" -c 'import rosbags, numpy' 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q 'rosbags>=0.11,<0.12' numpy
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$venv/bin/python" tests/bags/make_bags.py "$out"
# The same messages as the committed bags (the bags' bytes may differ by the writer's version).
for b in panda_run panda_run_zstd split_rates zero_stamps; do
  cmp "$out/$b/expected.json" "tests/bags/$b/expected.json"
done
FTARM_BAGS_DIR=$out cargo test --workspace --test joint_trajectory
