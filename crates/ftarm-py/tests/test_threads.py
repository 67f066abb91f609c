"""The GIL is released during batches: a Python thread keeps running while a batch runs, and
two Python threads running K batches at once finish faster than the same two batches one
after the other (on 2 or more cores that are not already busy)."""

import os
import threading
import time

import numpy as np
import pytest

import ftarm

ROBOT = ftarm.Robot.preset("optimized")
Q = np.random.default_rng(2).uniform(-np.pi, np.pi, (60_000, 7))


def test_python_runs_while_a_batch_runs():
    # A pure-Python counter in another thread: with the GIL held for the whole batch it would
    # not advance at all; released, it keeps (on 2 cores) most of its idle rate.
    stop = threading.Event()
    count = [0]

    def spin():
        while not stop.is_set():
            count[0] += 1

    th = threading.Thread(target=spin)
    th.start()
    try:
        time.sleep(0.05)
        c0, t0 = count[0], time.perf_counter()
        time.sleep(0.2)
        idle = (count[0] - c0) / (time.perf_counter() - t0)
        c0, t0 = count[0], time.perf_counter()
        for _ in range(3):
            ROBOT.k(Q, threads=1)
            ROBOT.measure_batch(Q[:5000], threads=1)
        busy = (count[0] - c0) / (time.perf_counter() - t0)
    finally:
        stop.set()
        th.join()
    assert busy > 0.2 * idle, f"the Python thread ran at {busy:.0f}/s during batches, {idle:.0f}/s idle"


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs 2 cores")
def test_two_threads_run_batches_concurrently():
    load = os.getloadavg()[0]
    if load > (os.cpu_count() or 1) - 0.5:
        pytest.skip(f"load average {load:.1f}: other work holds the cores, wall times say nothing")
    ROBOT.k(Q[:1000], threads=1)  # warm up

    def serial():
        t = time.perf_counter()
        ROBOT.k(Q, threads=1)
        ROBOT.k(Q, threads=1)
        return time.perf_counter() - t

    def concurrent():
        threads = [threading.Thread(target=ROBOT.k, args=(Q,), kwargs={"threads": 1}) for _ in range(2)]
        t = time.perf_counter()
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        return time.perf_counter() - t

    # Best of five rounds each, alternated: the machine is shared. With the GIL held the
    # ratio would be ≈ 1.0; released, ≈ 0.5 on two idle cores.
    s, c = [], []
    for _ in range(5):
        s.append(serial())
        c.append(concurrent())
    assert min(c) < 0.8 * min(s), f"concurrent {min(c):.3f} s vs serial {min(s):.3f} s"


def test_results_from_threads_equal_the_serial_ones():
    want = ROBOT.k(Q[:5000])
    got = [None] * 4

    def work(i):
        got[i] = ROBOT.k(Q[:5000], threads=1 + i % 2)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert all(np.array_equal(g, want) for g in got)
