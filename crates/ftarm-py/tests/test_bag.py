"""ftarm.read_bag: a bag written here and now by a real ROS 2 bag writer (rosbags) reads back
bit for bit; the robot's joints are taken in its order; bad names and corrupt bags raise
ValueError naming what is wrong."""

import sys
from pathlib import Path

import numpy as np
import pytest

import ftarm

rosbags = pytest.importorskip("rosbags")
# The fixture bags' own writer (tests/bags/make_bags.py): one way to write a bag.
sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "tests" / "bags"))
import make_bags  # noqa: E402

ARM = make_bags.ARM


def write_bag(path: Path, positions: np.ndarray, names, t0_ns=1_000_000_000, period_ns=2_000_000):
    messages = []
    for k, row in enumerate(positions):
        t = t0_ns + k * period_ns
        messages.append(("/joint_states", t, make_bags.message(t, list(names), row)))
    return make_bags.write(path.parent, path.name, messages)


def random_panda_run(n=30, seed=3):
    rng = np.random.default_rng(seed)
    robot = ftarm.Robot.preset("panda")
    lims = np.clip(robot.limits, -np.pi, np.pi)
    return lims[:, 0] + (lims[:, 1] - lims[:, 0]) * rng.random((n, 7))


def test_a_fresh_bag_reads_back_bit_for_bit(tmp_path):
    q = random_panda_run()
    fingers = np.full((len(q), 2), 0.04)
    write_bag(tmp_path / "run", np.hstack([q, fingers]), ARM + ["f1", "f2"])
    raw = ftarm.read_bag(str(tmp_path / "run"), "/joint_states")
    assert raw["names"] == ARM + ["f1", "f2"]
    assert raw["start_ns"] == 1_000_000_000
    assert not raw["log_times"]
    assert raw["position"].shape == (30, 9)
    assert np.array_equal(raw["position"][:, :7].view(np.uint64), q.view(np.uint64))
    assert np.array_equal(raw["t"], np.arange(30) * 2_000_000 * 1e-9)

    robot = ftarm.Robot.preset("panda")
    names = list(reversed(ARM))
    # Reversed, the angles fall outside the Panda's limits: allowed here, kept as recorded.
    got = ftarm.read_bag(
        str(tmp_path / "run"), "/joint_states", robot, joint_names=names, allow_outside_limits=True
    )
    assert got["theta"].shape == (30, 7)
    assert np.array_equal(got["theta"].view(np.uint64), q[:, ::-1].copy().view(np.uint64))
    # In the robot's own order the run is inside the limits, and K along it is the kernel's.
    inside = ftarm.read_bag(str(tmp_path / "run"), "/joint_states", robot, joint_names=ARM)
    assert np.array_equal(inside["theta"].view(np.uint64), q.view(np.uint64))
    assert robot.k(inside["theta"]).shape == (30,)


def test_names_and_corruption_raise_value_error(tmp_path):
    q = random_panda_run(5)
    write_bag(tmp_path / "run", q, ARM)
    robot = ftarm.Robot.preset("panda")
    with pytest.raises(ValueError, match=r"joint 1 \(theta1\).*joint_names"):
        ftarm.read_bag(str(tmp_path / "run"), "/joint_states", robot)
    with pytest.raises(ValueError, match="no message on topic '/js'"):
        ftarm.read_bag(str(tmp_path / "run"), "/js")
    mcap = next((tmp_path / "run").glob("*.mcap"))
    data = mcap.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 2])
    with pytest.raises(ValueError, match="is not a readable MCAP bag"):
        ftarm.read_bag(str(cut), "/joint_states")
    with pytest.raises(FileNotFoundError):
        ftarm.read_bag(str(tmp_path / "nothing.mcap"), "/joint_states")
