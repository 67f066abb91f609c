"""∇K (eq. 11) and ∇I (eq. 17) against central differences of K and I, away from ties
between failures (where K is not differentiable)."""

import numpy as np

import ftarm


def central(f, q, h=1e-6):
    out = np.empty(len(q))
    for i in range(len(q)):
        e = np.zeros(len(q))
        e[i] = h
        out[i] = (f(q + e) - f(q - e)) / (2 * h)
    return out


def test_gradients_match_central_differences():
    rng = np.random.default_rng(8)
    checked = 0
    for name in ["optimized", "modified"]:
        robot = ftarm.Robot.preset(name)
        while checked < 12:
            q = rng.uniform(-np.pi, np.pi, 7)
            m = robot.measure(q)
            fail = np.sort(m.sigma_fail)
            if fail[1] - fail[0] < 1e-3 or m.k < 1e-3:
                continue  # a tie or a singularity: K has no derivative there
            gk, gi = robot.gradients(q)
            dk = central(lambda x: robot.measure(x).k, q)
            di = central(lambda x: robot.measure(x).isotropy, q)
            assert np.max(np.abs(gk - dk)) < 1e-6 * max(1.0, np.max(np.abs(dk))), (q, gk, dk)
            assert np.max(np.abs(gi - di)) < 1e-6 * max(1.0, np.max(np.abs(di))), (q, gi, di)
            checked += 1
        checked = 0


def test_gradient_is_not_zero_where_k_moves():
    robot = ftarm.Robot.preset("optimized")
    gk, gi = robot.gradients(np.radians([0, -140, 150, -60, -170, 40, -100]))
    assert np.linalg.norm(gk) > 1e-3 and np.linalg.norm(gi) > 1e-3
