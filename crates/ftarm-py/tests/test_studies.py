"""The studies return dicts of numpy arrays equal to the CLI's for the same seed and
parameters, whatever the thread count; progress is reported; Ctrl-C (KeyboardInterrupt) and
an exception in the progress callback cancel the run cleanly."""

import _thread
import contextlib
import faulthandler
import signal
import subprocess
import sys
import textwrap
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


@contextlib.contextmanager
def default_sigint_handler():
    """Python's own SIGINT handler (KeyboardInterrupt) for the block, restored after. A process
    started with SIGINT ignored (any background job of a non-interactive shell, and so possibly
    CI) has none, and there `_thread.interrupt_main()` does nothing at all."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def hard_deadline(seconds):
    """The last resort if cancellation is broken and even the watchdog below cannot stop the
    study: faulthandler's own C thread prints every thread's stack and exits the process."""
    faulthandler.dump_traceback_later(seconds, exit=True, file=sys.__stderr__)
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()


# A study that runs for minutes on two threads (100,000 positions × 8 orientations): one that
# finished within seconds by itself would not show that Ctrl-C cancelled it.
LONG = dict(positions=100_000, orientations=8, threads=2)
WATCHDOG_S = 30


def test_keyboard_interrupt_cancels_a_study(robot):
    # Ctrl-C is simulated from another thread once the study reports progress (so it is
    # running), as a real one arrives. Should the study not stop, the progress callback is a
    # watchdog: past WATCHDOG_S it raises, which cancels the study, so the test fails in about
    # 30 s instead of running for minutes.
    started, timers = [], []
    t0 = time.perf_counter()

    def progress(done, total):
        if not started:
            started.append(time.perf_counter())
            timers.append(threading.Timer(0.2, _thread.interrupt_main))
            timers[0].start()
        elif time.perf_counter() - t0 > WATCHDOG_S:
            raise TimeoutError(f"Ctrl-C did not cancel the study within {WATCHDOG_S} s ({done}/{total} done)")

    with hard_deadline(2 * WATCHDOG_S), default_sigint_handler():
        try:
            with pytest.raises(KeyboardInterrupt):
                ftarm.workspace(robot, progress=progress, **LONG)
            stopped = time.perf_counter()
        finally:
            for timer in timers:
                timer.cancel()
                timer.join()
    assert started, "the study never reported progress"
    assert stopped - started[0] < 10
    # The module still works afterwards.
    assert ftarm.optimize(robot, starts=2, refine=1, max_steps=50)["starts"]["index"].shape == (2,)


def test_keyboard_interrupt_cancels_a_study_in_a_process_that_ignores_sigint(tmp_path):
    # The situation of a background job: SIGINT ignored from the start. The test above installs
    # Python's handler itself; this checks that it works there, whatever shell runs pytest.
    script = tmp_path / "interrupt.py"
    script.write_text(textwrap.dedent(f"""
        import _thread, signal, threading, time
        import ftarm
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
        _thread.interrupt_main()  # ignored: nothing happens
        signal.signal(signal.SIGINT, signal.default_int_handler)
        robot = ftarm.Robot.preset("optimized")
        started = []
        def progress(done, total):
            if not started:
                started.append(time.perf_counter())
                threading.Timer(0.2, _thread.interrupt_main).start()
            elif time.perf_counter() - started[0] > {WATCHDOG_S}:
                raise TimeoutError("not cancelled")
        try:
            ftarm.workspace(robot, progress=progress, **{LONG!r})
        except KeyboardInterrupt:
            print(f"cancelled after {{time.perf_counter() - started[0]:.2f}} s")
    """))
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=2 * WATCHDOG_S,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("cancelled after ")
    assert float(out.stdout.split()[2]) < 10


def test_an_exception_in_the_callback_cancels(robot):
    def stop(done, total):
        raise RuntimeError(f"stop at {done}/{total}")

    t = time.perf_counter()
    with hard_deadline(2 * WATCHDOG_S), pytest.raises(RuntimeError, match="stop at"):
        ftarm.workspace(robot, progress=stop, **LONG)
    assert time.perf_counter() - t < 10
