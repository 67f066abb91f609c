"""Batches on the fast kernel: Robot.jacobian(Q), fkine(Q), measures(Q) and the caller's own
Jacobians (k_of_jacobian, measures_of_jacobian).

References, each independent of the code under test: an FK and Jacobian written here in numpy
from the DH rows (standard and modified); central differences of fkine for the linear rows;
numpy's LAPACK SVD of J and of every J without column f for σ₁…σ₆ and every fσm; the
reference path (measure / measure_batch, full SVDs in Rust). The bit-for-bit claims: a row of
a batch equals the same row alone and on any thread count; k_of_jacobian(jacobian(Q)) is
k(Q) and measures_of_jacobian(jacobian(Q)) is measures(Q)."""

import json
from pathlib import Path

import numpy as np
import pytest

import ftarm

ASSETS = Path(__file__).resolve().parents[3] / "assets" / "robots"

# eq. 5 of the paper: a 6×7 Jacobian printed to two decimals; K = 0.51803, σ₁ = 1.58810 and
# σ₆ = 1.46930 from an independent LAPACK SVD of this rounded matrix (docs/testing.md).
EQ5 = np.array(
    [
        [1, 0.43, 0.75, -0.54, 0.14, 0.33, -0.38],
        [0, -0.60, 0.65, 0.46, -0.79, -0.19, -0.81],
        [0, -0.67, -0.14, -0.70, 0.60, -0.93, -0.46],
        [0, 0.77, 0.15, 0.84, 0.58, -0.69, -0.43],
        [1, -0.15, -0.36, 0.33, -0.42, -0.72, 0.59],
        [0, 0.62, -0.92, -0.43, -0.69, -0.10, -0.68],
    ]
)


def dh_fk(alpha, a, d, offset, convention, tool, q):
    """4×4 poses and the 6×n Jacobians (linear rows on top) of every row of q, in numpy."""
    m, n = q.shape
    t = np.broadcast_to(np.eye(4), (m, 4, 4)).copy()
    axes = np.empty((m, n, 3))
    points = np.empty((m, n, 3))

    def rz(th, dz):
        r = np.zeros((m, 4, 4))
        c, s = np.cos(th), np.sin(th)
        r[:, 0, 0], r[:, 0, 1], r[:, 1, 0], r[:, 1, 1] = c, -s, s, c
        r[:, 2, 2] = r[:, 3, 3] = 1
        r[:, 2, 3] = dz
        return r

    def rx(al, ax):
        r = np.eye(4)
        c, s = np.cos(al), np.sin(al)
        r[1, 1], r[1, 2], r[2, 1], r[2, 2] = c, -s, s, c
        r[0, 3] = ax
        return r

    for k in range(n):
        th = q[:, k] + offset[k]
        if convention == "standard":
            axes[:, k], points[:, k] = t[:, :3, 2], t[:, :3, 3]
            t = t @ rz(th, d[k]) @ rx(alpha[k], a[k])
        else:
            t = t @ rx(alpha[k], a[k]) @ rz(th, d[k])
            axes[:, k], points[:, k] = t[:, :3, 2], t[:, :3, 3]
    end = t[:, :3, 3] + np.einsum("mij,j->mi", t[:, :3, :3], tool)
    t[:, :3, 3] = end
    j = np.empty((m, 6, n))
    j[:, :3] = np.cross(axes, end[:, None, :] - points).transpose(0, 2, 1)
    j[:, 3:] = axes.transpose(0, 2, 1)
    return t, j


def numpy_measures(j):
    """σ₁…σ₆ and every fσm of a stack of 6×n Jacobians by numpy's SVD."""
    n = j.shape[2]
    sigma = np.linalg.svd(j, compute_uv=False)
    fs = np.stack([np.linalg.svd(np.delete(j, f, axis=2), compute_uv=False)[:, 5] for f in range(n)], 1)
    return sigma, fs


@pytest.fixture(scope="module", params=["standard", "modified"])
def arm(request):
    """A random 8-joint arm with joint offsets and a tool point, and its DH columns."""
    rng = np.random.default_rng(11 if request.param == "standard" else 12)
    n = 8
    cols = dict(
        alpha=rng.uniform(-np.pi, np.pi, n),
        a=rng.uniform(-1, 1, n),
        d=rng.uniform(-1, 1, n),
        offset=rng.uniform(-1, 1, n),
    )
    tool = rng.uniform(-0.5, 0.5, 3)
    robot = ftarm.Robot.from_dh(convention=request.param, tool=tool, **cols)
    return robot, cols, request.param, tool


def test_fkine_and_jacobian_batches_equal_an_independent_numpy_dh(arm):
    robot, cols, convention, tool = arm
    q = np.random.default_rng(5).uniform(-np.pi, np.pi, (500, robot.dof))
    t_ref, j_ref = dh_fk(cols["alpha"], cols["a"], cols["d"], cols["offset"], convention, tool, q)
    t = robot.fkine(q)
    j = robot.jacobian(q)
    assert t.shape == (500, 4, 4) and j.shape == (500, 6, robot.dof)
    # Lengths up to ~5 m; each is a sum of ≲ 40 products, so a few ulps of 5 m.
    assert np.abs(t - t_ref).max() < 1e-13
    assert np.abs(j - j_ref).max() < 1e-13
    assert np.array_equal(t[:, 3], np.broadcast_to([0, 0, 0, 1.0], (500, 4)))


def test_batches_agree_with_the_per_configuration_reference(arm):
    robot = arm[0]
    q = np.random.default_rng(6).uniform(-np.pi, np.pi, (200, robot.dof))
    t, j = robot.fkine(q), robot.jacobian(q)
    for i in range(0, 200, 7):
        assert np.abs(t[i] - robot.fkine(q[i])).max() < 1e-14
        assert np.abs(j[i] - robot.jacobian(q[i])).max() < 1e-14
        assert np.array_equal(robot.fkine(q[i]), robot.measure(q[i]).pose)
    assert robot.fkine().shape == (4, 4) and robot.jacobian().shape == (6, robot.dof)


def test_linear_rows_are_central_differences_of_fkine():
    robot = ftarm.Robot.preset("panda")
    q = np.random.default_rng(7).uniform(-2, 2, (50, 7))
    j = robot.jacobian(q)
    h = 1e-6
    for k in range(7):
        e = np.zeros(7)
        e[k] = h
        dp = (robot.fkine(q + e)[:, :3, 3] - robot.fkine(q - e)[:, :3, 3]) / (2 * h)
        # Central differences: truncation ≈ h²/6·|p'''| ≲ 1e-12, round-off ≈ ε/h ≈ 1e-10.
        assert np.abs(dp - j[:, :3, k]).max() < 1e-8


def test_measures_equal_numpy_svds_and_the_reference(arm):
    robot = arm[0]
    q = np.random.default_rng(8).uniform(-np.pi, np.pi, (400, robot.dof))
    m = robot.measures(q)
    assert set(m) == {"k", "worst", "isotropy", "sigma_ave", "sigma", "fsigma"}
    assert m["sigma"].shape == (400, 6) and m["fsigma"].shape == (400, robot.dof)
    assert m["worst"].dtype == np.int64
    sigma, fs = numpy_measures(robot.jacobian(q))
    scale = np.linalg.norm(robot.jacobian(q), axis=(1, 2))[:, None]  # ‖J‖_F = √tr G
    # The kernel's promise: 1e-10 relative / 1e-12 absolute for fσm, K, σ₆ (LAPACK's own
    # error is ≈ 1e-15·‖J‖); σ₁…σ₅ from eigenvalues of G: ≈ ε·tr G/σ_i absolute.
    assert (np.abs(m["fsigma"] - fs) <= 1e-10 * fs + 1e-12).all()
    assert (np.abs(m["sigma"][:, 5] - sigma[:, 5]) <= 1e-10 * sigma[:, 5] + 1e-12).all()
    assert (np.abs(m["sigma"][:, :5] - sigma[:, :5]) <= 64 * 2.2e-16 * scale**2 / sigma[:, :5]).all()
    assert np.array_equal(m["k"], m["fsigma"].min(axis=1))
    assert np.array_equal(m["k"], m["fsigma"][np.arange(400), m["worst"]])
    assert np.allclose(m["isotropy"], sigma[:, 5] / sigma[:, 0], rtol=1e-10, atol=1e-12)
    assert np.allclose(m["sigma_ave"], sigma.mean(axis=1), rtol=1e-12, atol=0)
    ref = robot.measure_batch(q)
    assert (np.abs(m["k"] - ref["k"]) <= 1e-10 * ref["k"] + 1e-12).all()
    # F agrees wherever the two smallest fσm are apart by more than the kernel's error.
    two = np.sort(fs, axis=1)[:, :2]
    clear = two[:, 1] - two[:, 0] > 1e-9 * two[:, 1] + 1e-11
    assert clear.sum() > 390
    assert np.array_equal(m["worst"][clear], ref["worst_joint"][clear] - 1)
    k = robot.k(q)
    assert (np.abs(m["k"] - k) <= 1e-10 * k + 1e-12).all()


def test_one_configuration_gives_scalars_and_every_thread_count_the_same_bits():
    robot = ftarm.Robot.preset("optimized")
    q = np.random.default_rng(9).uniform(-np.pi, np.pi, (1000, 7))
    q[0] = robot.home
    m = robot.measures(q)
    one = robot.measures(q[0])
    assert isinstance(one["k"], float) and isinstance(one["worst"], int)
    assert abs(one["k"] - 0.366752) < 1e-6  # Table III at eq. 18
    for key in m:
        assert np.array_equal(np.asarray(one[key]), m[key][0]), key
    for threads in [1, 2, 3]:
        other = robot.measures(q, threads=threads)
        for key in m:
            assert np.array_equal(other[key], m[key]), (key, threads)
        assert np.array_equal(robot.jacobian(q, threads=threads), robot.jacobian(q))
        assert np.array_equal(robot.fkine(q, threads=threads), robot.fkine(q))
    # Each row alone is the row of the batch.
    for i in [1, 17, 999]:
        alone = robot.measures(q[i : i + 1])
        for key in m:
            assert np.array_equal(alone[key][0], m[key][i]), key


def test_own_jacobians_give_the_robot_path_bit_for_bit():
    for name in ["optimized", "panda", "pa10", "modified"]:
        robot = ftarm.Robot.preset(name)
        q = np.random.default_rng(10).uniform(-np.pi, np.pi, (700, robot.dof))
        j = robot.jacobian(q)
        assert np.array_equal(ftarm.k_of_jacobian(j), robot.k(q)), name
        mine, theirs = ftarm.measures_of_jacobian(j), robot.measures(q)
        for key in theirs:
            assert np.array_equal(mine[key], theirs[key]), (name, key)
        assert isinstance(ftarm.k_of_jacobian(j[3]), float)
        assert ftarm.k_of_jacobian(j[3]) == robot.k(q[3])
    # PA-10 (Table I): K is structurally zero.
    assert np.abs(ftarm.k_of_jacobian(ftarm.Robot.preset("pa10").jacobian(q))).max() < 1e-12


def test_the_papers_eq5_matrix():
    assert abs(ftarm.k_of_jacobian(EQ5) - 0.51803) < 1e-5
    m = ftarm.measures_of_jacobian(EQ5)
    assert abs(m["sigma"][0] - 1.58810) < 1e-5 and abs(m["sigma"][5] - 1.46930) < 1e-5
    assert abs(m["k"] - 0.51803) < 1e-5
    # Float32, integer and list inputs are converted; a stack of one is a stack.
    assert ftarm.k_of_jacobian(EQ5.tolist()) == ftarm.k_of_jacobian(EQ5)
    assert ftarm.k_of_jacobian(EQ5[None]).shape == (1,)
    assert ftarm.k_of_jacobian(np.asfortranarray(EQ5)) == ftarm.k_of_jacobian(EQ5)


def test_fewer_than_seven_columns_give_k_zero():
    j = np.random.default_rng(4).normal(size=(20, 6, 6))
    m = ftarm.measures_of_jacobian(j)
    assert np.array_equal(m["k"], np.zeros(20)) and np.array_equal(m["fsigma"], np.zeros((20, 6)))
    sigma = np.linalg.svd(j, compute_uv=False)
    assert (np.abs(m["sigma"] - sigma) <= 1e-10 * sigma[:, :1] + 1e-12).all()
    three = ftarm.measures_of_jacobian(j[:, :, :3])
    assert np.abs(three["sigma"][:, 3:]).max() < 1e-7  # rank 3: √(ε·tr G)-level at most
    assert np.abs(three["sigma"][:, 5]).max() < 1e-12  # σ₆ certified (or the SVD's)


@pytest.mark.parametrize(
    "j, message",
    [
        (np.zeros((5, 7)), r"j: must have shape \(6, n\) or \(N, 6, n\).*got shape \(5, 7\)"),
        (np.zeros((2, 3, 6, 7)), r"j: must have shape"),
        (np.zeros((6, 33)), r"j: must have 1 to 32 columns"),
        (np.zeros((6, 0)), r"j: must have 1 to 32 columns"),
    ],
)
def test_bad_jacobians_are_refused_by_name(j, message):
    with pytest.raises(ValueError, match=message):
        ftarm.k_of_jacobian(j)
    with pytest.raises(ValueError, match=message):
        ftarm.measures_of_jacobian(j)


def test_non_finite_entries_and_bad_dtypes_are_named():
    j = np.ones((3, 6, 7))
    j[2, 4, 1] = np.nan
    with pytest.raises(ValueError, match=r"j\[2, 4, 1\]: NaN is not finite"):
        ftarm.k_of_jacobian(j)
    with pytest.raises(TypeError, match="j"):
        ftarm.k_of_jacobian(np.ones((6, 7), dtype=complex))
    robot = ftarm.Robot.preset("panda")
    with pytest.raises(ValueError, match=r"q: must have shape \(N, 7\) or \(7,\)"):
        robot.measures(np.zeros((3, 6)))
    with pytest.raises(ValueError, match=r"q\[1, 2\]"):
        robot.fkine(np.array([[0.0] * 7, [0, 0, np.inf, 0, 0, 0, 0]]))
    with pytest.raises(ValueError, match="threads"):
        robot.jacobian(np.zeros((2, 7)), threads=0)


def test_the_length_scale_divides_the_linear_rows():
    spec = json.loads((ASSETS / "optimized.json").read_text())
    spec["length_scale"] = 2.0
    scaled = ftarm.Robot.from_json(json.dumps(spec))
    plain = ftarm.Robot.preset("optimized")
    q = np.random.default_rng(2).uniform(-np.pi, np.pi, (50, 7))
    js, jp = scaled.jacobian(q), plain.jacobian(q)
    # x·(1/2) is exact in binary, so the rows are halved bit for bit up to the lever's rounding.
    assert np.abs(js[:, :3] - jp[:, :3] / 2).max() < 1e-15
    assert np.array_equal(js[:, 3:], jp[:, 3:])
    assert np.array_equal(ftarm.k_of_jacobian(js), scaled.k(q))
    assert np.array_equal(scaled.fkine(q), plain.fkine(q))  # poses stay in metres
