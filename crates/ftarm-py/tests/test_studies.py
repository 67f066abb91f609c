"""The studies return dicts of numpy arrays equal to the CLI's for the same seed and
parameters, whatever the thread count; progress is reported; Ctrl-C (KeyboardInterrupt) and
an exception in the progress callback cancel the run cleanly."""

import _thread
import threading
import time

import numpy as np
import pytest

import ftarm


@pytest.fixture(scope="module")
def robot():
    return ftarm.Robot.preset("optimized")


def test_optimize_equals_the_cli(cli, robot):
    calls = []
    r = ftarm.optimize(robot, starts=6, refine=2, max_steps=300, seed=3,
                       progress=lambda done, total: calls.append((done, total)))
    ref = cli("optimize", "--robot", "optimized", "--starts", "6", "--refine", "2",
              "--max-steps", "300", "--seed", "3")
    for key in ["stepper_best_k", "stepper_best_objective", "refined_best_k"]:
        assert r[key]["k"] == ref[key]["k"]
        assert np.array_equal(r[key]["theta_deg"], ref[key]["theta_deg"])
        assert r[key]["worst_joint"] == ref[key]["worst_joint"]
    assert r["starts"]["end"]["theta_deg"].shape == (6, 7)
    assert r["starts"]["index"].tolist() == list(range(6))
    assert int(r["starts"]["converged"].sum()) == ref["converged_starts"]
    assert r["refined_best_k"]["k"] >= r["stepper_best_k"]["k"]
    # Two phases (the stepper starts, then the refinement), each counting up to its total.
    assert calls and calls[-1] == (2, 2)
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]) if a[1] == b[1])
    assert {t for _, t in calls} <= {6, 2}
    again = ftarm.optimize(robot, starts=6, refine=2, max_steps=300, seed=3, threads=1)
    assert np.array_equal(again["starts"]["end"]["k"], r["starts"]["end"]["k"])


def test_trajectory_equals_the_cli(cli, robot):
    r = ftarm.trajectory(robot, from_=-0.2, to=0.2, step=0.1, starts=4, threads=2)
    ref = cli("trajectory", "--robot", "optimized", "--from", "-0.2", "--to", "0.2",
              "--step", "0.1", "--starts", "4")
    assert r["axis"] == "x" and r["mode"] == "global"
    assert r["design_k"] == ref["design_k"]
    assert np.array_equal(r["points"]["k"], [p["k"] for p in ref["points"]])
    assert np.array_equal(r["points"]["offset"], [p["offset"] for p in ref["points"]])
    assert r["points"]["position"].shape == (5, 3) and r["points"]["reachable"].dtype == np.bool_
    assert abs(r["design_k"] - 0.36675) < 1e-5


def test_design_search_sigma_table(cli):
    r = ftarm.design_search(part="sigma", configs=2000, a_values=[1.0, 2.0])
    assert r["k"] is None
    t = r["sigma"]
    ref = cli("design-search", "--part", "sigma", "--configs", "2000", "--a-values", "1,2")
    assert abs(t["eq5"] - 1.52702) < 1e-5
    assert np.array_equal(t["rows"]["mean"], [row["mean"] for row in ref["sigma_ave"]["rows"]])
    assert t["rows"]["a"].shape == (22,)


def test_workspace_and_slice_run(robot):
    w = ftarm.workspace(robot, positions=4, orientations=2, position_starts=4, ik_starts=2, mode="local")
    assert w["samples"]["position"].shape == (4, 3)
    assert w["summary"]["ft6_global"] is None and 0 <= w["summary"]["reach3"]["percent"] <= 100
    s = ftarm.workspace_slice(robot, resolution=2, orientations=1, ik_starts=1, mode="global")
    assert s["cells"]["evaluated"].shape == (4,)


def test_keyboard_interrupt_cancels_a_study(robot):
    # Far more work than the test waits for: cancelled within a fraction of a second.
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        ftarm.workspace(robot, positions=100_000, orientations=8)
    assert time.perf_counter() - t < 10
    timer.cancel()
    # The module still works afterwards.
    assert ftarm.optimize(robot, starts=2, refine=1, max_steps=50)["starts"]["index"].shape == (2,)


def test_an_exception_in_the_callback_cancels(robot):
    def stop(done, total):
        raise RuntimeError(f"stop at {done}/{total}")

    t = time.perf_counter()
    with pytest.raises(RuntimeError, match="stop at"):
        ftarm.workspace(robot, positions=100_000, orientations=8, progress=stop)
    assert time.perf_counter() - t < 10
