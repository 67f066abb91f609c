"""Robot.from_pinocchio against pinocchio itself: the Jacobian (computeFrameJacobian,
LOCAL_WORLD_ALIGNED: linear rows on top, at the frame's origin, world axes) and the frame pose
(framesForwardKinematics) on many configurations, to 1e-12; a branched model (Baxter's two
arms) with a base frame; unbounded and unaligned joints; refusals. Skipped, saying so, where
the `pin` package is not installed (crates/ftarm-py/test.sh installs it from PyPI)."""

import os

import numpy as np
import pytest

import ftarm

pin = pytest.importorskip("pinocchio", reason="the pin package (Pinocchio) is not installed")

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "ftarm", "tests", "data", "urdf")


def pin_q(model, joints, theta):
    """pinocchio's q for chain angles theta (other joints at neutral; (cos, sin) for RUB)."""
    q = pin.neutral(model)
    for j, t in zip(joints, theta):
        iq = model.joints[j].idx_q
        if model.joints[j].nq == 2:
            q[iq], q[iq + 1] = np.cos(t), np.sin(t)
        else:
            q[iq] = t
    return q


def chain_joints(model, tip):
    j, out = model.frames[model.getFrameId(tip)].parentJoint, []
    while j != 0:
        out.append(j)
        j = model.parents[j]
    return out[::-1]


def compare(model, robot, tip, base=None, count=300, seed=1):
    """Largest |J − J_pin| and |T − T_pin| over `count` random configurations."""
    data = model.createData()
    fid = model.getFrameId(tip)
    joints = chain_joints(model, tip)
    if base is not None:
        below = set(chain_joints(model, base)) | {model.frames[model.getFrameId(base)].parentJoint}
        joints = [j for j in joints if j not in below]
    cols = [model.joints[j].idx_v for j in joints]
    lo, hi = robot.limits[:, 0], robot.limits[:, 1]
    rng = np.random.default_rng(seed)
    worst_j = worst_t = 0.0
    for _ in range(count):
        theta = np.where(np.isfinite(lo), rng.uniform(np.where(np.isfinite(lo), lo, 0), np.where(np.isfinite(hi), hi, 1)), rng.uniform(-np.pi, np.pi, robot.dof))
        q = pin_q(model, joints, theta)
        j = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)[:, cols]
        pin.framesForwardKinematics(model, data, q)
        t = data.oMf[fid].homogeneous
        if base is not None:
            b = data.oMf[model.getFrameId(base)].homogeneous
            r = b[:3, :3].T
            j = np.vstack([r @ j[:3], r @ j[3:]])  # world axes → the base frame's
            t = np.linalg.inv(b) @ t
        worst_j = max(worst_j, np.abs(j - robot.jacobian(theta)).max())
        worst_t = max(worst_t, np.abs(t - robot.fkine(theta)).max())
    return worst_j, worst_t


def test_panda_equals_pinocchio_to_1e_12():
    model = pin.buildModelFromUrdf(os.path.join(DATA, "panda.urdf"))
    robot = ftarm.Robot.from_pinocchio(model, "panda_flange")
    assert robot.dof == 7 and robot.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
    assert np.allclose(robot.limits, np.c_[model.lowerPositionLimit, model.upperPositionLimit])
    ej, et = compare(model, robot, "panda_flange")
    assert ej < 1e-12 and et < 1e-12
    # K of pinocchio's own Jacobian equals K of ftarm's robot (the J agree to ~1e-15).
    data = model.createData()
    q = pin.randomConfiguration(model)
    jp = pin.computeFrameJacobian(model, data, q, model.getFrameId("panda_flange"), pin.LOCAL_WORLD_ALIGNED)
    assert abs(ftarm.k_of_jacobian(jp) - robot.k(q)) < 1e-12
    # The same arm as the shipped preset: same K everywhere.
    preset = ftarm.Robot.preset("panda")
    Q = np.random.default_rng(2).uniform(-1.5, 1.5, (500, 7))
    assert np.abs(robot.k(Q) - preset.k(Q)).max() < 1e-10


def test_a_branched_model_with_a_base_frame():
    model = pin.buildModelFromUrdf(os.path.join(DATA, "baxter.urdf"))
    left = ftarm.Robot.from_pinocchio(model, "left_flange")
    assert left.joint_names == [f"left_joint{i}" for i in range(1, 8)]
    ej, et = compare(model, left, "left_flange")
    assert ej < 1e-12 and et < 1e-12
    mounted = ftarm.Robot.from_pinocchio(model, "left_flange", base_frame="left_link0")
    ej, et = compare(model, mounted, "left_flange", base="left_link0")
    assert ej < 1e-12 and et < 1e-12
    # K and I do not change under a rigid base transform.
    Q = np.random.default_rng(3).uniform(-1, 1, (200, 7))
    assert np.abs(left.k(Q) - mounted.k(Q)).max() < 1e-12
    with pytest.raises(ValueError, match="base_frame 'right_link3' is not on the path"):
        ftarm.Robot.from_pinocchio(model, "left_flange", base_frame="right_link3")


URDF = """<robot name="odd">
  <link name="l0"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tool"/>
  <joint name="a" type="continuous"><parent link="l0"/><child link="l1"/>
    <origin xyz="0.1 0 0.3" rpy="0.2 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.2 0.1" rpy="0 0.4 0.1"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="c" type="{kind}"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.3 0 0" rpy="0 0 0.3"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="t" type="fixed"><parent link="l3"/><child link="tool"/>
    <origin xyz="0.05 0.02 0.1" rpy="0.1 0.2 0.3"/></joint>
</robot>"""


def test_unbounded_and_unaligned_joints():
    model = pin.buildModelFromXML(URDF.format(kind="revolute"))
    kinds = [model.joints[j].shortname() for j in range(1, 4)]
    assert kinds == ["JointModelRUBZ", "JointModelRevoluteUnaligned", "JointModelRX"]
    robot = ftarm.Robot.from_pinocchio(model, "tool")
    assert robot.dof == 3 and robot.joint_names == ["a", "b", "c"]
    assert np.isinf(robot.limits[0]).all() and np.array_equal(robot.limits[1], [-2, 2])
    ej, et = compare(model, robot, "tool")
    assert ej < 1e-12 and et < 1e-12


def test_what_it_cannot_read_is_refused():
    model = pin.buildModelFromXML(URDF.format(kind="prismatic"))
    with pytest.raises(ValueError, match="joint 'c': a prismatic joint"):
        ftarm.Robot.from_pinocchio(model, "tool")
    model = pin.buildModelFromUrdf(os.path.join(DATA, "panda.urdf"))
    with pytest.raises(ValueError, match="tip_frame: the model has no frame 'hand'"):
        ftarm.Robot.from_pinocchio(model, "hand")
    with pytest.raises(TypeError, match="tip_frame: expected a frame name"):
        ftarm.Robot.from_pinocchio(model, 3)
