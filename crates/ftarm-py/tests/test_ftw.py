"""ftarm.ftw: the failure-tolerant workspace as numpy columns, equal to the CLI's for the same
parameters, the planar 3R's FTW the hand-derived annulus (crates/ftarm/tests/ftw.rs), bad
input refused naming the keyword, and the optimiser no worse than its start."""

import math

import numpy as np
import pytest

import ftarm


@pytest.fixture(scope="module")
def planar():
    return ftarm.Robot.preset("planar3r")


def test_planar3r_ftw_is_the_annulus_and_equals_the_cli(cli, planar):
    r = ftarm.ftw(planar, limits_deg=[(-180, 180), (90, 150), (90, 150)], resolution=64,
                  lock_samples=9)
    inner = abs(2 * math.cos(math.radians(75)) - 1)
    expected = math.pi * (1 - inner ** 2)
    tol = math.sqrt(2) * 2 * math.pi * (1 + inner) * r["cell_size_m"]
    assert abs(r["ftw_measure"] - expected) < tol
    cells = r["cells"]
    assert cells["x"].shape == (64 * 64,)
    assert cells["lost"].shape == (64 * 64, 3)
    assert (cells["ftw"] <= cells["reach"]).all()
    h = r["cell_size_m"]
    assert math.isclose(cells["ftw"].sum() * h * h, r["ftw_measure"], rel_tol=1e-12)
    ref = cli("ftw", "--robot", "planar3r", "--limits-deg", "-180:180,90:150,90:150",
              "--resolution", "64", "--lock-samples", "9")
    for key in ("prefailure_measure", "ftw_measure", "ftw_share"):
        assert r[key] == ref[key], key
    assert list(r["per_joint_lost"]) == ref["per_joint_lost"]


def test_bad_input_names_the_keyword(planar):
    with pytest.raises(ValueError, match="limits_deg"):
        ftarm.ftw(planar, limits_deg=[(-10, 10), (30, 10), (0, 1)])
    with pytest.raises(ValueError, match="task"):
        ftarm.ftw(planar, task="orbit")
    with pytest.raises(ValueError, match="task"):
        ftarm.ftw(ftarm.Robot.preset("optimized"), task="planar")
    with pytest.raises(ValueError, match="lock_samples"):
        ftarm.ftw(planar, lock_samples=-1)


def test_optimize_is_no_worse_than_the_start(planar):
    r = ftarm.ftw(planar, limits_deg=[(-20, 20), (60, 100), (60, 100)], resolution=24,
                  lock_samples=5, optimize=True, step_deg=16, min_step_deg=4,
                  max_evaluations=30)
    assert r["optimized_ftw_measure"] >= r["ftw_measure"]
    assert np.asarray(r["optimized_limits_deg"]).shape == (3, 2)
