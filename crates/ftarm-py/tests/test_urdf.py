"""Robot.from_urdf: the same arm as its preset, chain choice, and errors naming the file."""

import os
import pathlib

import numpy as np
import pytest

import ftarm

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "ftarm", "tests", "data", "urdf")


def test_a_urdf_arm_equals_its_preset():
    rng = np.random.default_rng(13)
    q = rng.uniform(-3, 3, size=(200, 7))
    for file, key, tip in [("panda.urdf", "panda", None), ("baxter.urdf", "baxter_left", "left_flange")]:
        robot = ftarm.Robot.from_urdf(os.path.join(DATA, file), tip=tip)
        assert robot.dof == 7
        np.testing.assert_allclose(robot.k(q), ftarm.Robot.preset(key).k(q), rtol=0, atol=1e-12)


def test_urdf_text_and_chain_errors():
    with open(os.path.join(DATA, "quirks.urdf")) as f:
        text = f.read()
    assert ftarm.Robot.from_urdf(text).dof == 4
    with pytest.raises(ValueError, match=r"'left_flange', 'right_flange'"):
        ftarm.Robot.from_urdf(os.path.join(DATA, "baxter.urdf"))
    with pytest.raises(ValueError, match=r"prismatic_in_chain.urdf: joint 'slide' \(line 5\)"):
        ftarm.Robot.from_urdf(os.path.join(DATA, "bad", "prismatic_in_chain.urdf"))
    # A str is the URDF text or the path of a file that exists; an os.PathLike is a path for sure.
    with pytest.raises(ValueError, match=r"""^path_or_text: "/no/such/arm.urdf" is neither URDF text \(which starts with '<'\) nor the path of a file that exists"""):
        ftarm.Robot.from_urdf("/no/such/arm.urdf")
    with pytest.raises(FileNotFoundError) as e:
        ftarm.Robot.from_urdf(pathlib.Path("/no/such/arm.urdf"))
    assert e.value.filename == "/no/such/arm.urdf"
