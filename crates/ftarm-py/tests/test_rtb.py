"""Robot.from_rtb reads a Robotics Toolbox DHRobot by duck typing: hand-built objects with the
attributes RTB's DHRobot and RevoluteDH have (a, d, alpha, offset, qlim, mdh, tool.t)."""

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
    with pytest.raises(ValueError, match="expected a DHRobot with .links"):
        ftarm.Robot.from_rtb(object())
    with pytest.raises(ValueError, match=r"links\[0\].a: expected a number"):
        ftarm.Robot.from_rtb(DHRobotLike([Link("x", 0, 0), Link(1, 0, 0)]))


def test_real_rtb_models_when_installed():
    rtb = pytest.importorskip("roboticstoolbox")
    for model in [rtb.models.DH.Panda(), rtb.models.DH.Puma560()]:
        robot = ftarm.Robot.from_rtb(model)
        q = np.asarray(model.qr if hasattr(model, "qr") else np.zeros(model.n), dtype=float)
        assert np.allclose(robot.jacobian(q), model.jacob0(q), atol=1e-9)
