"""The GIL is released during batches: two Python threads running K batches at once finish
faster than the same two batches one after the other (on 2 or more cores)."""

import os
import threading
import time

import numpy as np
import pytest

import ftarm


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs 2 cores")
def test_two_threads_run_batches_concurrently():
    robot = ftarm.Robot.preset("optimized")
    Q = np.random.default_rng(2).uniform(-np.pi, np.pi, (60_000, 7))
    robot.k(Q[:1000], threads=1)  # warm up (the pool, the caches)

    def serial():
        t = time.perf_counter()
        robot.k(Q, threads=1)
        robot.k(Q, threads=1)
        return time.perf_counter() - t

    def concurrent():
        threads = [threading.Thread(target=robot.k, args=(Q,), kwargs={"threads": 1}) for _ in range(2)]
        t = time.perf_counter()
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        return time.perf_counter() - t

    # Best of three rounds each, alternated: the machine is shared. With the GIL held the
    # ratio would be ≈ 1.0; released, ≈ 0.5 on two idle cores.
    s = min(serial() for _ in range(3))
    c = min(concurrent() for _ in range(3))
    assert c < 0.8 * s, f"concurrent {c:.3f} s vs serial {s:.3f} s"


def test_results_from_threads_equal_the_serial_ones():
    robot = ftarm.Robot.preset("optimized")
    Q = np.random.default_rng(4).uniform(-np.pi, np.pi, (5000, 7))
    want = robot.k(Q)
    got = [None] * 4

    def work(i):
        got[i] = robot.k(Q, threads=1 + i % 2)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert all(np.array_equal(g, want) for g in got)
