#!/usr/bin/env python3
"""The ftarm Python package's batches against numpy, on one thread, in one run: J (eq. 1),
the end-effector pose and the measures (every fσm, K, F, σ₁…σ₆, I, σave: eqs. 2–7) of N
random configurations of the Table III arm, and K and the measures of the same Jacobians
brought as an (N, 6, 7) array.

numpy's batch is the vectorised DH chain of bench/compare.py and numpy's stacked LAPACK SVD
(of J and of the seven J without column f); `measure_batch` (the reference path of
`Robot.measure`, with gradients) is shown for scale. BLAS/OpenMP threads are pinned to 1
before numpy is imported; ftarm runs with threads=1 (and threads=None for every core).

numpy and ftarm run alternately and the ratio is the median of the pairs' ratios, so that a
busy machine slows both alike.

Usage: python bench/py_batches.py [--configurations N] [--repeat R] [--json FILE]
"""

import argparse
import json
import os
import sys
import time

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[var] = "1"

import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare import HOME_DEG, numpy_jacobians  # noqa: E402

import ftarm  # noqa: E402


def numpy_measures(j):
    """σ₁…σ₆, every fσm, K, F, I and σave of a stack of 6×7 Jacobians by numpy."""
    sigma = np.linalg.svd(j, compute_uv=False)
    sub = np.stack([np.delete(j, f, axis=2) for f in range(7)], axis=1)
    fs = np.linalg.svd(sub, compute_uv=False)[:, :, 5]
    return {
        "k": fs.min(axis=1),
        "worst": fs.argmin(axis=1),
        "isotropy": sigma[:, 5] / sigma[:, 0],
        "sigma_ave": sigma.mean(axis=1),
        "sigma": sigma,
        "fsigma": fs,
    }


def numpy_poses(thetas):
    """The end-effector poses by the same vectorised DH chain (rotation and position)."""
    from compare import ALPHA_DEG, A, D

    m = thetas.shape[0]
    t = np.broadcast_to(np.eye(4), (m, 4, 4)).copy()
    for k in range(7):
        ct, st = np.cos(thetas[:, k]), np.sin(thetas[:, k])
        ca, sa = np.cos(np.radians(ALPHA_DEG[k])), np.sin(np.radians(ALPHA_DEG[k]))
        step = np.zeros((m, 4, 4))
        step[:, 0, 0], step[:, 0, 1], step[:, 0, 2], step[:, 0, 3] = ct, -st * ca, st * sa, A[k] * ct
        step[:, 1, 0], step[:, 1, 1], step[:, 1, 2], step[:, 1, 3] = st, ct * ca, -ct * sa, A[k] * st
        step[:, 2, 1], step[:, 2, 2], step[:, 2, 3], step[:, 3, 3] = sa, ca, D[k], 1
        t = t @ step
    return t


def best_of(repeat, f):
    """The fastest of `repeat` runs of f() (seconds) and its result."""
    best, out = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - start)
    return best, out


def paired(repeat, f_numpy, f_ftarm):
    """numpy and ftarm run alternately `repeat` times (so that a busy machine slows both
    alike): their fastest times, the median of the per-pair ratios, and the results."""
    ratios, t_np, t_ft = [], float("inf"), float("inf")
    for _ in range(repeat):
        a, out_np = best_of(1, f_numpy)
        b, out_ft = best_of(1, f_ftarm)
        t_np, t_ft = min(t_np, a), min(t_ft, b)
        ratios.append(a / b)
    return t_np, t_ft, float(np.median(ratios)), out_np, out_ft


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--configurations", type=int, default=100_000)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--json", help="also write the timings here")
    a = p.parse_args()
    robot = ftarm.Robot.preset("optimized")
    q = np.random.default_rng(1).uniform(-np.pi, np.pi, (a.configurations, 7))
    q[0] = np.radians(HOME_DEG)
    r = a.repeat
    rows = []

    def row(what, f_numpy, f_ftarm, f_all):
        t_np, t_one, ratio, out_np, out_ft = paired(r, f_numpy, f_ftarm)
        t_all, _ = best_of(r, f_all)
        rows.append({"what": what, "numpy_s": t_np, "ftarm_1_thread_s": t_one,
                     "median_ratio": ratio, "ftarm_all_s": t_all})
        return out_np, out_ft

    j_np, j = row("jacobian(Q) (N, 6, 7)", lambda: numpy_jacobians(q),
                  lambda: robot.jacobian(q, threads=1), lambda: robot.jacobian(q))
    assert np.abs(j - j_np).max() < 1e-12
    t_np_out, t = row("fkine(Q) (N, 4, 4)", lambda: numpy_poses(q),
                      lambda: robot.fkine(q, threads=1), lambda: robot.fkine(q))
    assert np.abs(t - t_np_out).max() < 1e-12
    m_np, m = row("measures(Q): fσm, K, F, σ₁…σ₆, I, σave",
                  lambda: numpy_measures(numpy_jacobians(q)),
                  lambda: robot.measures(q, threads=1), lambda: robot.measures(q))
    assert (np.abs(m["fsigma"] - m_np["fsigma"]) < 1e-10 * m_np["fsigma"] + 1e-12).all()
    _, k = row("k_of_jacobian(J) (J given)", lambda: numpy_measures(j_np)["k"],
               lambda: ftarm.k_of_jacobian(j, threads=1), lambda: ftarm.k_of_jacobian(j))
    assert np.array_equal(k, robot.k(q))
    _, mj = row("measures_of_jacobian(J) (J given)", lambda: numpy_measures(j_np),
                lambda: ftarm.measures_of_jacobian(j, threads=1),
                lambda: ftarm.measures_of_jacobian(j))
    assert all(np.array_equal(mj[key], m[key]) for key in m)

    t_k, _ = best_of(r, lambda: robot.k(q, threads=1))
    small = q[: max(1, a.configurations // 20)]
    t_ref, _ = best_of(1, lambda: robot.measure_batch(small, threads=1))
    t_ref *= len(q) / len(small)

    print(f"ftarm {ftarm.__version__}, numpy {np.__version__}, {a.configurations} configurations "
          f"of the Table III arm, best of {r}, {os.cpu_count()} CPUs")
    print(f"{'':44} {'numpy':>9} {'ftarm 1 thr':>12} {'ratio':>7} {'all thr':>9}")
    for x in rows:
        print(f"{x['what']:44} {x['numpy_s']:8.3f}s {x['ftarm_1_thread_s']:11.4f}s "
              f"{x['median_ratio']:6.1f}× {x['ftarm_all_s']:8.4f}s")
    print("ratio: the median over the repeats of numpy's time / ftarm's one-thread time, the two "
          "run alternately")
    print(f"for scale: k(Q) 1 thread {t_k:.4f} s; measure_batch (reference SVDs + gradients), "
          f"1 thread, extrapolated from {len(small)}: {t_ref:.2f} s")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"configurations": a.configurations, "rows": rows, "k_s": t_k,
                       "measure_batch_s": t_ref}, f, indent=1)


if __name__ == "__main__":
    main()
