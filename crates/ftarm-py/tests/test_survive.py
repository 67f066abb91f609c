"""ftarm.survive: task survival under one locked joint as numpy arrays, equal to the CLI's
for the same parameters; P the weighed per-joint shares of the map; the optimal plan no worse
than the others; a recorded joint path as the plan "recorded"; bad input refused naming the
keyword."""

import math

import numpy as np
import pytest

import ftarm

START_DEG = [0.0, 45.0, 90.0]


@pytest.fixture(scope="module")
def planar():
    return ftarm.Robot.preset("planar3r")


@pytest.fixture(scope="module")
def line_result(planar):
    return ftarm.survive(planar, theta=np.radians(START_DEG), line=(0.6, 0.6, 0.0), samples=41)


def test_the_maps_and_p_equal_the_cli(cli, line_result):
    ref = cli("survive", "--robot", "planar3r", "--theta-deg", "0,45,90", "--line", "0.6,0.6,0",
              "--samples", "41")
    assert [p["plan"] for p in line_result["plans"]] == [p["plan"] for p in ref["plans"]]
    assert list(line_result["failure_times"]) == ref["failure_times"]
    for mine, theirs in zip(line_result["plans"], ref["plans"]):
        assert mine["p_completion"] == theirs["p_completion"], mine["plan"]
        assert list(mine["per_joint"]) == theirs["per_joint"]
        completed = np.array([[e["completed"] for e in row] for row in theirs["map"]])
        assert (mine["completed"] == completed).all()
        failed_at = np.array([[np.nan if e["failed_at"] is None else e["failed_at"] for e in row]
                              for row in theirs["map"]])
        assert np.array_equal(mine["failed_at"], failed_at, equal_nan=True)
        assert np.array_equal(np.degrees(mine["theta"]), np.array(theirs["theta_deg"]))


def test_p_is_the_weighed_shares_and_the_optimum_is_no_worse(line_result):
    w = line_result["failure_weights"]
    assert np.allclose(w, 1 / 3)
    p = {}
    for plan in line_result["plans"]:
        shares = plan["completed"].mean(axis=1)
        assert np.array_equal(shares, plan["per_joint"])
        assert math.isclose(plan["p_completion"], float(w @ shares), rel_tol=1e-15)
        assert np.isnan(plan["failed_at"][plan["completed"]]).all()
        assert (plan["failed_at"][~plan["completed"]] >= 0).all()
        assert plan["theta"].shape == (41, 3) and plan["k"].shape == (41,)
        p[plan["plan"]] = plan["p_completion"]
    assert p["optimal"] >= max(p["pinv"], p["gradient"])


def test_failure_probabilities_weigh_the_joints(planar, line_result):
    r = ftarm.survive(planar, theta=np.radians(START_DEG), line=(0.6, 0.6, 0.0), samples=41,
                      plan="pinv", failure_prob=[1, 0, 3])
    shares = line_result["plans"][0]["per_joint"]
    assert np.allclose(r["failure_weights"], [0.25, 0, 0.75])
    assert math.isclose(r["plans"][0]["p_completion"], 0.25 * shares[0] + 0.75 * shares[2],
                        rel_tol=1e-15)


def test_a_joint_path_is_the_recorded_plan(planar, line_result):
    pinv = line_result["plans"][0]
    t = np.linspace(0.0, 1.0, 41)
    r = ftarm.survive(planar, joint_path=pinv["theta"], t=t, plan="recorded,pinv")
    rec, again = r["plans"]
    assert rec["plan"] == "recorded"
    assert np.array_equal(rec["theta"], pinv["theta"])
    # The recorded path is the line to Newton's 1e-10 m: the same map but for an entry at most.
    assert math.isclose(rec["p_completion"], pinv["p_completion"], abs_tol=1 / (41 * 3) + 1e-12)
    assert np.allclose(again["theta"], pinv["theta"], atol=1e-6)


def test_bad_input_names_the_keyword(planar):
    with pytest.raises(ValueError, match="failure_prob"):
        ftarm.survive(planar, line=(0.1, 0.1, 0), failure_prob=[1, 1])
    with pytest.raises(ValueError, match="plan"):
        ftarm.survive(planar, line=(0.1, 0.1, 0), plan="fastest")
    with pytest.raises(ValueError, match="plan"):
        ftarm.survive(planar, line=(0.1, 0.1, 0), plan="recorded")
    with pytest.raises(ValueError, match="give one task"):
        ftarm.survive(planar, line=(0.1, 0.1, 0), arc=(0, 0, 0, 90))
    with pytest.raises(ValueError, match="out of reach"):
        ftarm.survive(planar, theta=np.radians(START_DEG), line=(0.9, 1.2, 0.0), samples=11)
    with pytest.raises(ValueError, match="needs t="):
        ftarm.survive(planar, path=[[[0, 0, 0]]] * 3)
