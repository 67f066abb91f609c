"""Batches: K from the fast kernel equals per-configuration calls and the reference to 1e-10;
K > γ matches K; measure_batch row i is exactly measure(Q[i]); every thread count gives the
same bits; float32, integer, non-contiguous and list inputs are converted."""

import numpy as np
import pytest

import ftarm


@pytest.fixture(scope="module")
def robot():
    return ftarm.Robot.preset("optimized")


@pytest.fixture(scope="module")
def Q():
    q = np.random.default_rng(3).uniform(-np.pi, np.pi, (3000, 7))
    q[0] = ftarm.Robot.preset("optimized").home
    return q


def test_k_batch_equals_single_calls_and_the_reference(robot, Q):
    k = robot.k(Q)
    assert k.shape == (3000,) and k.dtype == np.float64
    single = np.array([robot.k(q) for q in Q[:300]])
    assert isinstance(robot.k(Q[0]), float)
    assert np.array_equal(k[:300], single)
    ref = np.array([robot.measure(q).k for q in Q[:300]])
    assert np.max(np.abs(k[:300] - ref) / np.maximum(ref, 1e-3)) < 1e-10
    assert abs(k[0] - 0.366752) < 1e-6


def test_thread_counts_give_the_same_bits(robot, Q):
    k = robot.k(Q)
    for t in [1, 2, 3]:
        assert np.array_equal(robot.k(Q, threads=t), k)
    assert np.array_equal(robot.k_above(Q, 0.2, threads=1), robot.k_above(Q, 0.2))


def test_k_above_matches_k(robot, Q):
    k = robot.k(Q)
    for gamma in [0.05, 0.2, 0.3]:
        above = robot.k_above(Q, gamma)
        assert above.dtype == np.bool_ and above.shape == (3000,)
        clear = np.abs(k - gamma) > 1e-9  # the threshold test may differ only at |K − γ| ≈ ε
        assert np.array_equal(above[clear], (k > gamma)[clear])
        assert above.sum() > 0 or gamma > 0.29
    assert robot.k_above(Q[0], 0.3) is True and robot.k_above(Q[0], 0.4) is False


def test_measure_batch_rows_are_measure(robot, Q):
    q = Q[:200]
    b = robot.measure_batch(q, jacobian=True)
    assert b["sigma_fail"].shape == (200, 7) and b["rotation"].shape == (200, 3, 3)
    assert b["jacobian"].shape == (200, 6, 7)
    for i in [0, 1, 57, 199]:
        m = robot.measure(q[i])
        for key in ["k", "isotropy", "sigma_ave", "bound", "worst_joint"]:
            assert b[key][i] == getattr(m, key), key
        for key in ["sigma_fail", "grad_k", "grad_i", "singular_values", "position", "rotation", "jacobian"]:
            assert np.array_equal(b[key][i], getattr(m, key)), key
    one = robot.measure_batch(q, threads=1)
    assert "jacobian" not in one
    assert all(np.array_equal(one[key], b[key]) for key in one)


def test_inputs_are_converted(robot, Q):
    k = robot.k(Q)
    wide = np.zeros((3000, 14))
    wide[:, ::2] = Q
    assert np.array_equal(robot.k(wide[:, ::2]), k)  # non-contiguous view
    assert np.array_equal(robot.k(np.asfortranarray(Q)), k)
    assert np.array_equal(robot.k(Q[::-1]), k[::-1])
    assert np.array_equal(robot.k(Q.astype(np.float32)), robot.k(Q.astype(np.float32).astype(np.float64)))
    ints = np.arange(70).reshape(10, 7) % 4 - 2
    assert np.array_equal(robot.k(ints), robot.k(ints.astype(np.float64)))
    assert robot.k(Q[:3].tolist()).tolist() == k[:3].tolist()
    ro = Q.copy()
    ro.flags.writeable = False
    assert np.array_equal(robot.k(ro), k)
    assert robot.k(np.empty((0, 7))).shape == (0,)


def test_jacobian_and_gradients_match_measure(robot, Q):
    m = robot.measure(Q[5])
    assert np.array_equal(robot.jacobian(Q[5]), m.jacobian)
    gk, gi = robot.gradients(Q[5])
    assert np.array_equal(gk, m.grad_k) and np.array_equal(gi, m.grad_i)
