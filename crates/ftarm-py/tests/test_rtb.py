"""Robot.from_rtb reads a Robotics Toolbox robot by duck typing: hand-built objects with the
attributes RTB's DHRobot and RevoluteDH have (a, d, alpha, offset, qlim, mdh, tool.t), and
with those of its ETS-based Robot (ets() of ETs with kind, param, isjoint, jindex, isflip,
offset, qlim, A(); base, tool, n, fkine); the real package too when it is installed."""

import math

import numpy as np
import pytest

import ftarm

# Table III (the "optimized" preset), standard DH, radians.
ALPHA = np.radians([-90, 90, -90, 90, -90, 90, 0])
A = [0, 2, 0, 2, 0, 0, 0]
D = [0, 0, 0, 0, 0, 0, 1.1]


class Link:
    def __init__(self, a, d, alpha, offset=0.0, qlim=None, sigma=0):
        self.a, self.d, self.alpha, self.offset, self.qlim, self.sigma = a, d, alpha, offset, qlim, sigma

    @property
    def isprismatic(self):
        return self.sigma == 1


class SE3Like:
    def __init__(self, t):
        self.t = np.asarray(t, dtype=float)


class DHRobotLike:
    def __init__(self, links, mdh=False, tool=None, name="duck"):
        self.links, self.mdh, self.name = links, mdh, name
        self.tool = SE3Like(tool if tool is not None else [0, 0, 0])


def test_a_duck_typed_table_iii_is_the_preset():
    duck = DHRobotLike([Link(A[i], D[i], ALPHA[i]) for i in range(7)], name="table3")
    robot = ftarm.Robot.from_rtb(duck)
    assert robot.name == "table3" and robot.convention == "standard" and robot.dof == 7
    preset = ftarm.Robot.preset("optimized")
    Q = np.random.default_rng(7).uniform(-np.pi, np.pi, (500, 7))
    Q[0] = preset.home
    # α goes radians → degrees → radians, so equal to rounding, not to the bit.
    assert np.max(np.abs(robot.k(Q) - preset.k(Q))) < 1e-12
    assert abs(robot.measure(preset.home).k - 0.366752) < 1e-6


def test_mdh_offsets_limits_and_tool_are_read():
    rng = np.random.default_rng(3)
    alpha, a, d, off = (rng.uniform(-1, 1, 7) for _ in range(4))
    lims = [(-2.0, 2.0), None, (-3.0, -0.5), (float("-inf"), float("inf")), None, None, (0.1, 1.0)]
    tool = [0.1, -0.2, 0.3]
    duck = DHRobotLike(
        [Link(a[i], d[i], alpha[i], off[i], None if lims[i] is None else np.array(lims[i])) for i in range(7)],
        mdh=True, tool=tool)
    robot = ftarm.Robot.from_rtb(duck)
    assert robot.convention == "modified"
    direct = ftarm.Robot.from_dh(alpha, a, d, offset=off, convention="modified",
                                 limits=[lims[0], None, lims[2], None, None, None, lims[6]],
                                 tool=tool, home=robot.home)
    q = rng.uniform(-np.pi, np.pi, 7)
    assert robot.measure(q).k == direct.measure(q).k
    assert np.array_equal(robot.measure(q).position, direct.measure(q).position)
    # Joints whose zero lies outside their limits start mid-range; infinite limits are none.
    assert robot.home[2] == pytest.approx(-1.75) and robot.home[6] == pytest.approx(0.55)
    assert robot.home[0] == 0.0
    assert np.isinf(robot.limits[3]).all() and robot.limits[0] == pytest.approx([-2.0, 2.0])
    # The modified convention differs from reading the same rows as standard DH.
    duck.mdh = False
    assert ftarm.Robot.from_rtb(duck).measure(q).k != robot.measure(q).k


def test_prismatic_and_non_robots_are_refused():
    duck = DHRobotLike([Link(0, 0, 0), Link(1, 0, 0, sigma=1), Link(1, 0, 0)])
    with pytest.raises(ValueError, match=r"links\[1\]: a prismatic joint"):
        ftarm.Robot.from_rtb(duck)
    with pytest.raises(ValueError, match=r"^dhrobot: expected a Robotics Toolbox robot \(a DHRobot with .links, or a Robot with .ets\(\)\), got object; load its URDF with Robot.from_urdf\(path\)"):
        ftarm.Robot.from_rtb(object())
    with pytest.raises(ValueError, match=r"links\[0\].a: expected a number"):
        ftarm.Robot.from_rtb(DHRobotLike([Link("x", 0, 0), Link(1, 0, 0)]))


class ETLike:
    """An elementary transform as RTB 1.4+ has it: kind "tx" … "Rz" or "SE3", a constant
    param (None for a joint) or T, and for joints jindex, isflip, offset and qlim."""

    def __init__(self, kind, param=None, jindex=None, flip=False, offset=0.0, qlim=None, T=None):
        self.kind, self.param, self.jindex, self.isflip = kind, param, jindex, flip
        self.offset, self.qlim, self._T = offset, qlim, T

    @property
    def isjoint(self):
        return self.kind != "SE3" and self.param is None

    def A(self, q=None):
        if self.kind == "SE3":
            return np.array(self._T, dtype=float)
        v = self.param if q is None else (-q if self.isflip else q) + self.offset
        m = np.eye(4)
        if self.kind[0] == "t":
            m["xyz".index(self.kind[1]), 3] = v
        else:
            c, s = math.cos(v), math.sin(v)
            i, j = [(1, 2), (2, 0), (0, 1)]["xyz".index(self.kind[1])]
            m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
        return m


class ERobotLike:
    """An ETS-based robot: links that are not DH links (the case that once gave a robot of
    zeros), ets(), base, tool, n and its own fkine (the product of the ETs' matrices)."""

    def __init__(self, ets, base=None, tool=None, name="ets duck", n=None):
        self._ets, self.name = ets, name
        self.base = np.eye(4) if base is None else np.asarray(base, dtype=float)
        self.tool = np.eye(4) if tool is None else np.asarray(tool, dtype=float)
        self.n = sum(et.isjoint for et in ets) if n is None else n
        self.links = [object() for _ in range(self.n + 2)]

    def ets(self, start=None, end=None):
        return list(self._ets)

    def fkine(self, q, start=None, end=None):
        m, j = self.base.copy(), 0
        for et in self._ets:
            if et.isjoint:
                m, j = m @ et.A(q[j]), j + 1
            else:
                m = m @ et.A()
        return m @ self.tool


def dh_ets(alpha, a, d):
    """Standard DH rows as an ETS: Rz(q) tz(d) tx(a) Rx(α) per joint."""
    out = []
    for i in range(len(a)):
        out += [ETLike("Rz", jindex=i), ETLike("tz", d[i]), ETLike("tx", a[i]), ETLike("Rx", alpha[i])]
    return out


def numeric_jacobian(fk, q, h=1e-6):
    """The geometric Jacobian (linear rows on top) of fk by central differences."""
    cols = []
    for i in range(len(q)):
        dq = np.zeros(len(q))
        dq[i] = h
        tp, tm = fk(q + dq), fk(q - dq)
        w = (tp[:3, :3] - tm[:3, :3]) / (2 * h) @ fk(q)[:3, :3].T
        cols.append(np.concatenate([(tp[:3, 3] - tm[:3, 3]) / (2 * h), [w[2, 1], w[0, 2], w[1, 0]]]))
    return np.array(cols).T


def test_an_ets_of_table_iii_is_the_preset():
    duck = ERobotLike(dh_ets(ALPHA, A, D), name="table3 ets")
    robot = ftarm.Robot.from_rtb(duck)
    assert robot.name == "table3 ets" and robot.dof == 7 and robot.convention == "standard"
    preset = ftarm.Robot.preset("optimized")
    Q = np.random.default_rng(8).uniform(-np.pi, np.pi, (300, 7))
    assert np.max(np.abs(robot.k(Q) - preset.k(Q))) < 1e-12
    assert np.max(np.abs(robot.measure_batch(Q)["position"] - preset.measure_batch(Q)["position"])) < 1e-12
    assert np.isinf(robot.limits).all() and np.array_equal(robot.home, np.zeros(7))


def test_an_ets_with_flips_offsets_se3_limits_base_and_tool():
    rng = np.random.default_rng(11)

    def se3(rpy_axis, angle, t):
        m = ETLike(rpy_axis, angle).A()
        m[:3, 3] = t
        return m

    # A constant SE3 at gimbal lock for roll–pitch–yaw (a quarter turn about y) and a generic one.
    lock = se3("Ry", math.pi / 2, [0.1, 0.0, 0.3]) @ ETLike("Rx", 0.4).A()
    generic = se3("Rz", 0.7, [0.0, 0.2, 0.5]) @ ETLike("Rx", -1.1).A() @ ETLike("Ry", 0.3).A()
    ets = [ETLike("tz", 0.4), ETLike("Rz", jindex=0, qlim=np.array([-2.0, 2.0])),
           ETLike("SE3", T=lock), ETLike("Ry", jindex=1, flip=True, qlim=np.array([0.5, 1.5])),
           ETLike("tx", 0.8), ETLike("Rx", jindex=2, offset=0.3),
           ETLike("SE3", T=generic), ETLike("Rz", jindex=3, flip=True, offset=-0.2),
           ETLike("ty", -0.25), ETLike("Ry", 0.9), ETLike("Rx", jindex=4),
           ETLike("tz", 0.6), ETLike("Rz", jindex=5), ETLike("tx", 0.3), ETLike("Ry", jindex=6)]
    base = se3("Rx", 0.5, [1.0, -2.0, 0.5])
    tool = se3("Ry", -0.6, [0.05, 0.0, 0.2])
    duck = ERobotLike(ets, base=base, tool=tool)
    robot = ftarm.Robot.from_rtb(duck)
    assert robot.dof == 7
    # Limits are those of q (a flipped joint's too); joint 2's zero is outside, so it starts mid-range.
    assert robot.limits[1] == pytest.approx([0.5, 1.5]) and robot.home[1] == pytest.approx(1.0)
    assert robot.limits[0] == pytest.approx([-2.0, 2.0]) and np.isinf(robot.limits[2]).all()
    for q in rng.uniform(-1.5, 1.5, (5, 7)):
        assert np.max(np.abs(robot.measure(q).pose - duck.fkine(q))) < 1e-12
        assert np.max(np.abs(robot.jacobian(q) - numeric_jacobian(duck.fkine, q))) < 1e-7


def test_ets_robots_that_cannot_be_read_exactly_are_refused():
    prismatic = ERobotLike([ETLike("Rz", jindex=0), ETLike("tx", 1.0), ETLike("tz", jindex=1),
                            ETLike("Rz", jindex=2)])
    with pytest.raises(ValueError, match=r"^robot.ets\(\)\[2\] \(tz\): a prismatic joint; ftarm models revolute joints only"):
        ftarm.Robot.from_rtb(prismatic)
    swapped = ERobotLike([ETLike("Rz", jindex=1), ETLike("tx", 1.0), ETLike("Rz", jindex=0)])
    with pytest.raises(ValueError, match=r"^robot.ets\(\)\[0\] \(Rz\): joint q\[1\] comes in chain position 0"):
        ftarm.Robot.from_rtb(swapped)
    short = ERobotLike(dh_ets(ALPHA, A, D), n=9)
    with pytest.raises(ValueError, match=r"^robot.ets\(\) has 7 joints but the robot has n = 9: pick the chain"):
        ftarm.Robot.from_rtb(short)

    class Branched(ERobotLike):
        def ets(self, start=None, end=None):
            if end is None:
                raise ValueError("ambiguous, there are more than one end-effector")
            return super().ets()

    branched = Branched(dh_ets(ALPHA, A, D))
    with pytest.raises(ValueError, match=r"^robot.ets\(\) failed: ambiguous.*; pick one chain with Robot.from_rtb\(robot, end=LINK_NAME\)"):
        ftarm.Robot.from_rtb(branched)
    assert ftarm.Robot.from_rtb(branched, end="tip").dof == 7

    class Lying(ERobotLike):  # its fkine disagrees with its ETS: refused, never built wrong
        def fkine(self, q, start=None, end=None):
            return super().fkine(q) @ ETLike("tx", 1e-6).A()

    with pytest.raises(ValueError, match=r"^the robot read from robot.ets\(\) does not match robot.fkine\(q\)"):
        ftarm.Robot.from_rtb(Lying(dh_ets(ALPHA, A, D)))

    class Unchecked(ERobotLike):  # its fkine cannot be called for the chain: refused too
        def fkine(self, q, start=None, end=None):
            raise IndexError("q has the wrong length")

    with pytest.raises(ValueError, match=r"^cannot check the robot read from robot.ets\(\) against robot.fkine\(q\): q has the wrong length"):
        ftarm.Robot.from_rtb(Unchecked(dh_ets(ALPHA, A, D)))

    # A sub-chain (start=…) whose joints are q[2], q[3], … of the whole robot: refused.
    tail = dh_ets(ALPHA, A, D)
    for k, et in enumerate(et for et in tail if et.isjoint):
        et.jindex = k + 2
    with pytest.raises(ValueError, match=r"^robot.ets\(\)\[0\] \(Rz\): joint q\[2\] comes in chain position 0; .* must be q\[0\], q\[1\], … in chain order"):
        ftarm.Robot.from_rtb(ERobotLike(tail, n=9), start="link2")


def test_links_without_dh_parameters_and_no_ets_are_refused():
    # What rtb.models.Panda() looks like without its ets(): 9 links that are not DH links.
    class LinksOnly:
        mdh = False
        links = [object() for _ in range(9)]

    with pytest.raises(ValueError, match=r"^links\[0\] has no DH parameter 'alpha': not a DHRobot link; load its URDF with Robot.from_urdf\(path\)"):
        ftarm.Robot.from_rtb(LinksOnly())


def test_a_dh_robot_with_a_flipped_joint_goes_through_its_ets():
    links = [Link(A[i], D[i], ALPHA[i]) for i in range(7)]
    links[3].flip = True
    duck = DHRobotLike(links)
    with pytest.raises(ValueError, match=r"^links\[3\]: flip=True \(the joint turns the other way\) has no DH row in ftarm"):
        ftarm.Robot.from_rtb(duck)
    ets = dh_ets(ALPHA, A, D)
    ets[12].isflip = True
    duck.ets = lambda start=None, end=None: ets
    duck.tool = np.eye(4)
    robot = ftarm.Robot.from_rtb(duck)
    preset = ftarm.Robot.preset("optimized")
    q = np.random.default_rng(2).uniform(-np.pi, np.pi, 7)
    flipped = q.copy()
    flipped[3] = -q[3]
    assert abs(robot.measure(q).k - preset.measure(flipped).k) < 1e-12
    assert np.max(np.abs(robot.measure(q).position - preset.measure(flipped).position)) < 1e-12


def test_real_rtb_models_when_installed():
    rtb = pytest.importorskip("roboticstoolbox")
    for model in [rtb.models.DH.Panda(), rtb.models.DH.Puma560()]:
        robot = ftarm.Robot.from_rtb(model)
        q = np.asarray(model.qr if hasattr(model, "qr") else np.zeros(model.n), dtype=float)
        assert np.allclose(robot.jacobian(q), model.jacob0(q), atol=1e-9)


def test_real_ets_based_rtb_models_when_installed():
    rtb = pytest.importorskip("roboticstoolbox")
    from spatialmath import SE3

    moved = rtb.models.Panda()
    moved.base = SE3.Rx(0.3) * SE3(0.1, 0.2, 0.3)
    moved.tool = SE3.Ry(np.pi / 2) * SE3(0, 0, 0.1)
    for model in [rtb.models.Panda(), rtb.models.ETS.Panda(), rtb.models.ETS.GenericSeven(), moved]:
        robot = ftarm.Robot.from_rtb(model)
        assert robot.dof == model.n == 7
        rng = np.random.default_rng(5)
        for q in [model.qr] + list(rng.uniform(-2, 2, (3, 7))):
            q = np.asarray(q, dtype=float)
            # ftarm keeps the base transform (its poses are RTB's fkine, base included); RTB's
            # jacob0 is expressed in the robot's base frame: rotated into the world, they agree.
            r = model.base.A[:3, :3]
            world = np.block([[r, np.zeros((3, 3))], [np.zeros((3, 3)), r]]) @ model.jacob0(q)
            assert np.allclose(robot.jacobian(q), world, atol=1e-9)
            assert np.allclose(robot.measure(q).pose, model.fkine(q).A, atol=1e-12)
            # K (eq. 3) from RTB's own Jacobian: the old adapter's robot of zeros had K = 0 everywhere.
            j = world
            k = min(np.linalg.svd(np.delete(j, f, axis=1), compute_uv=False)[-1] for f in range(7))
            assert abs(robot.measure(q).k - k) < 1e-9
        # The joints' own qlim (RTB's robot.qlim shows ±π for a joint that has none: unlimited).
        limits = [et.qlim for et in model.ets() if et.isjoint]
        expected = [[-np.inf, np.inf] if lim is None else lim for lim in limits]
        assert np.allclose(robot.limits, np.array(expected, dtype=float), rtol=1e-14, atol=0)  # via degrees
    with pytest.raises(ValueError, match=r"a prismatic joint; ftarm models revolute joints only"):
        ftarm.Robot.from_rtb(rtb.models.ETS.XYPanda())
