"""Robot.selfmotion (eq. 8): K rises from the app's start on the Table III arm while the pose
holds still; locked joints never move; the history is K and I after each accepted step."""

import numpy as np

import ftarm

START = np.radians([0, -140, 150, -60, -170, 40, -100])


def test_k_rises_and_the_pose_holds():
    robot = ftarm.Robot.preset("optimized")
    r = robot.selfmotion(START)
    assert r["converged"] and r["finish"].startswith("converged")
    assert r["k"].shape == (r["steps"] + 1,) and r["isotropy"].shape == r["k"].shape
    assert abs(r["k"][0] - robot.measure(START).k) < 1e-10
    assert r["k"][-1] > r["k"][0] + 0.2  # 0.056 → 0.300 (README)
    assert np.all(np.diff(r["k"] + r["isotropy"]) >= -1e-12)  # ρK + I never falls (ρ = 1)
    assert abs(r["k"][-1] - robot.measure(r["q"]).k) < 1e-10
    assert np.allclose(robot.measure(r["q"]).pose, robot.measure(START).pose, atol=1e-8)
    assert r["max_pose_error"][0] < 1e-9


def test_locked_joints_and_step_limit():
    robot = ftarm.Robot.preset("optimized")
    r = robot.selfmotion(START, locked=[3], max_steps=5)
    assert r["steps"] <= 5 and r["q"][3] == START[3]
    assert r["finish"] == "stopped after the step limit of 5" or not r["converged"]
    r = robot.selfmotion(START, locked=[0])  # six free joints: no self-motion
    assert not r["converged"] and "no nullspace" in r["finish"]
