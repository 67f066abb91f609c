"""Reads a serial chain of a ``pinocchio.Model`` for ``Robot.from_pinocchio`` (pinocchio is
never imported here: the model is read through its attributes).

The chain runs from ``base_frame`` (default: the world, pinocchio's "universe") to
``tip_frame``: the joints on the path from the tip frame's parent joint up to the base frame's
parent joint, each a revolute joint about x, y or z (``JointModelRX``/``RY``/``RZ``), about a
unit axis (``JointModelRevoluteUnaligned``) or unbounded about x, y or z (``JointModelRUBX``
…, whose configuration pinocchio stores as (cos θ, sin θ)). Their placements (``model.
jointPlacements``), the base frame's and the tip frame's placements are written as URDF origins
(exactly, as for the Robotics Toolbox's ETS robots) for the core's URDF importer, which gives
exact standard DH rows with base and tool frames. The result is checked against pinocchio's
own forward kinematics (``data.oMf`` after ``framesForwardKinematics``, given as ``fk``) at
three configurations; a mismatch is refused. Prismatic, spherical, planar, free-flyer and
composite joints on the chain, and a base frame that is not on the tip's path to the world,
are refused with a ``ValueError`` saying what to do instead.
"""

import math
from xml.sax.saxutils import quoteattr

import numpy as np

from ._rtb import _INSTEAD, _origins

_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}

#: Bounds past which pinocchio's position limits mean "unlimited" (its URDF parser writes
#: ±1.79e308 or ±inf for continuous joints).
_NO_LIMIT = 1e6


def _homogeneous(se3, what):
    """A pinocchio SE3 (``.homogeneous``) as a finite 4×4 array."""
    m = getattr(se3, "homogeneous", se3)
    if callable(m):
        m = m()
    m = np.asarray(m, dtype=float)
    if m.shape != (4, 4) or not np.isfinite(m).all():
        raise ValueError(f"{what}: expected a finite SE3, got {se3!r}")
    return m


def _frame_id(model, name, what):
    if not isinstance(name, str):
        raise TypeError(f"{what}: expected a frame name (str), got {type(name).__name__}")
    names = [f.name for f in model.frames]
    if name not in names:
        shown = ", ".join(names[:12]) + (" …" if len(names) > 12 else "")
        raise ValueError(f"{what}: the model has no frame '{name}'; its frames are {shown}")
    return names.index(name)


def _parent_joint(frame):
    j = getattr(frame, "parentJoint", None)
    if j is None:
        j = getattr(frame, "parent")
    return int(j)


def _axis(joint, what):
    """A revolute joint's (axis, unbounded); a ValueError for any other kind."""
    short = joint.shortname()
    if short in ("JointModelRX", "JointModelRY", "JointModelRZ"):
        return _AXES[short[-1]], False
    if short in ("JointModelRUBX", "JointModelRUBY", "JointModelRUBZ"):
        return _AXES[short[-1]], True
    if short == "JointModelRevoluteUnaligned":
        concrete = joint.extract() if hasattr(joint, "extract") else joint
        axis = np.asarray(concrete.axis, dtype=float).reshape(3)
        return tuple(float(x) for x in axis / np.linalg.norm(axis)), False
    if short.startswith("JointModelP"):
        raise ValueError(f"{what}: a prismatic joint ({short}); ftarm models revolute joints "
                         f"only")
    raise ValueError(f"{what}: a {short}, not a revolute joint about one axis; {_INSTEAD}")


def chain(model, tip_frame, base_frame=None):
    """The joints (indices into ``model.joints``, base first) of the chain, and its frames."""
    tip = _frame_id(model, tip_frame, "tip_frame")
    base = None if base_frame is None else _frame_id(model, base_frame, "base_frame")
    stop = 0 if base is None else _parent_joint(model.frames[base])
    joints = []
    j = _parent_joint(model.frames[tip])
    while j != stop:
        if j == 0:
            raise ValueError(f"base_frame '{base_frame}' is not on the path from tip_frame "
                             f"'{tip_frame}' to the world (pick a frame nearer the root)")
        joints.append(j)
        j = int(model.parents[j])
    return joints[::-1], tip, base


def urdf_arguments(model, tip_frame, base_frame=None):
    """A dict with the URDF text of the chain ("urdf", "base", "tip" link names), "home" (rad),
    "name" and "joints" (the pinocchio joint indices, base first)."""
    joints, tip, base = chain(model, tip_frame, base_frame)
    if not joints:
        raise ValueError(f"there is no joint between base_frame and tip_frame '{tip_frame}'")
    frames = []  # ("fixed", (xyz, rpy)) or ("joint", axis, limits, name)
    if base is not None:
        inv = np.linalg.inv(_homogeneous(model.frames[base].placement, "base_frame placement"))
        frames += [("fixed", o) for o in _origins(inv, "base_frame placement")]
    homes = []
    for j in joints:
        what = f"joint '{model.names[j]}'"
        axis, unbounded = _axis(model.joints[j], what)
        frames += [("fixed", o) for o in _origins(
            _homogeneous(model.jointPlacements[j], f"{what} placement"), f"{what} placement")]
        limits = None
        if not unbounded:
            iq = int(model.joints[j].idx_q)
            lo, hi = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])
            if math.isfinite(lo) and math.isfinite(hi) and max(abs(lo), abs(hi)) < _NO_LIMIT:
                limits = (lo, hi)
        frames.append(("joint", axis, limits, str(model.names[j])))
        homes.append(0.0 if limits is None or limits[0] <= 0.0 <= limits[1]
                     else 0.5 * (limits[0] + limits[1]))
    frames += [("fixed", o) for o in _origins(
        _homogeneous(model.frames[tip].placement, "tip_frame placement"), "tip_frame placement")]

    def text(xs):
        return " ".join(repr(float(x)) for x in xs)

    name = str(getattr(model, "name", "") or "pinocchio model")
    lines = [f"<robot name={quoteattr(name)}>", '  <link name="f0"/>']
    for i, frame in enumerate(frames, start=1):
        lines.append(f'  <link name="f{i}"/>')
        if frame[0] == "fixed":
            xyz, rpy = frame[1]
            lines.append(f'  <joint name="fixed{i}" type="fixed"><parent link="f{i - 1}"/>'
                         f'<child link="f{i}"/><origin xyz="{text(xyz)}" rpy="{text(rpy)}"/>'
                         f'</joint>')
        else:
            _, axis, limits, jname = frame
            kind = "continuous" if limits is None else "revolute"
            limit = "" if limits is None else (
                f'<limit lower="{text([limits[0]])}" upper="{text([limits[1]])}" '
                f'effort="0" velocity="0"/>')
            lines.append(f'  <joint name={quoteattr(jname)} type="{kind}">'
                         f'<parent link="f{i - 1}"/><child link="f{i}"/>'
                         f'<origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="{text(axis)}"/>'
                         f'{limit}</joint>')
    lines.append("</robot>")
    return dict(urdf="\n".join(lines) + "\n", base="f0", tip=f"f{len(frames)}",
                home=homes, name=name, joints=joints)


def configuration(model, joints, theta, neutral):
    """pinocchio's q (nq,) for chain angles ``theta``: the other joints at ``neutral``."""
    q = np.array(neutral, dtype=float, copy=True)
    for j, t in zip(joints, theta):
        iq, nq = int(model.joints[j].idx_q), int(model.joints[j].nq)
        if nq == 2:
            q[iq], q[iq + 1] = math.cos(t), math.sin(t)
        else:
            q[iq] = t
    return q


def check_against_fk(model, built, joints, tip_frame, base_frame, fk, neutral):
    """Compares the built robot's pose with pinocchio's (``fk(q, frame) → 4×4``, the frame in
    the world) at the home and two random configurations; a ValueError past 1e-9."""
    tip = _frame_id(model, tip_frame, "tip_frame")
    base = None if base_frame is None else _frame_id(model, base_frame, "base_frame")
    rng = np.random.default_rng(0)
    lo, hi = built.limits[:, 0], built.limits[:, 1]
    limited = np.isfinite(lo) & np.isfinite(hi)
    lo, hi = np.where(limited, lo, -np.pi), np.where(limited, hi, np.pi)
    draws = [lo + (hi - lo) * rng.uniform(size=built.dof) for _ in range(2)]
    for theta in [np.asarray(built.home)] + draws:
        q = configuration(model, joints, theta, neutral)
        theirs = fk(q, tip)
        if base is not None:
            theirs = np.linalg.inv(fk(q, base)) @ theirs
        ours = built.fkine(theta)
        scale = max(1.0, float(np.max(np.abs(theirs[:3, 3]))))
        err = float(np.max(np.abs(theirs - ours)))
        if err > 1e-9 * scale:
            raise ValueError(
                f"the chain read from the pinocchio model does not match its forward "
                f"kinematics at θ = {np.round(theta, 6).tolist()} (largest difference "
                f"{err:.3g}); ftarm refuses it rather than build a wrong robot: {_INSTEAD}")


def build(robot_cls, model, tip_frame, base_frame=None):
    """``Robot.from_pinocchio``: the chain as a ``robot_cls`` (via its URDF), checked against
    pinocchio's forward kinematics (pinocchio is imported here, since the model is its)."""
    import pinocchio as pin  # type: ignore  # (no stubs; not installed everywhere)

    args = urdf_arguments(model, tip_frame, base_frame)
    built = robot_cls.from_urdf(args["urdf"], base=args["base"], tip=args["tip"])
    data = model.createData()

    def fk(q, frame):
        pin.framesForwardKinematics(model, data, q)
        return np.array(data.oMf[frame].homogeneous, dtype=float)

    check_against_fk(model, built, args["joints"], tip_frame, base_frame, fk, pin.neutral(model))
    return built
