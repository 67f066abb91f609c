"""Reads a Robotics Toolbox for Python robot by duck typing (roboticstoolbox is never
imported), for ``Robot.from_rtb``. Two kinds are understood, and anything else is refused:

- a ``DHRobot`` (``rtb.models.DH.Panda()``, …): an ``mdh`` flag and ``links`` that each carry
  ``a``, ``d``, ``alpha``, ``offset`` and ``qlim``. Its DH columns, limits, convention and
  tool point become the keyword arguments of ``Robot.from_dh``. The base transform is ignored
  (J's singular values, so K and I, do not change under a rigid base transform; poses are
  then in the robot's base frame) and so is the tool's rotation (J depends on the tool point
  only). A link whose joint turns the other way (``flip``) has no DH row in ftarm's
  convention: such a robot is read through its ETS instead, like the next kind.
- an ETS-based ``Robot`` (formerly ``ERobot``: ``rtb.models.Panda()``, the URDF models, and
  robots built from an ``ETS``): its elementary transform sequence from ``start`` to ``end``
  (``robot.ets(start, end)``: constant ``tx``/``ty``/``tz``/``Rx``/``Ry``/``Rz``/``SE3``
  transforms and revolute joints ``Rx``/``Ry``/``Rz`` with ``flip``, ``offset`` and
  ``qlim``), with the robot's base and tool transforms, is written as an equivalent URDF
  chain (one fixed joint per constant transform, exactly) for the core's URDF importer, which
  turns it into exact standard DH rows with base and tool frames. The result is then checked
  against the robot's own ``fkine`` where it has one; a mismatch is refused.

Prismatic joints, joints out of chain order and robots without either description are
refused with a ``ValueError`` saying what to do instead (``Robot.from_urdf`` for a URDF file).
"""

import math
from xml.sax.saxutils import quoteattr

import numpy as np

#: What to do when a robot cannot be read; appended to the refusals.
_INSTEAD = ("load its URDF with Robot.from_urdf(path) (expanded xacro), or describe it with "
            "Robot.from_dh")


def _number(link, name, i):
    if not hasattr(link, name):
        raise ValueError(
            f"links[{i}] has no DH parameter '{name}': not a DHRobot link; {_INSTEAD}")
    value = getattr(link, name)
    if value is None:
        return 0.0
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"links[{i}].{name}: expected a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"links[{i}].{name}: expected a number, got {value!r}") from None


def _pair(qlim, what):
    """A (min, max) pair of finite limits, or None (no limits, or infinite/NaN ones)."""
    if qlim is None:
        return None
    try:
        lo, hi = (float(x) for x in np.asarray(qlim, dtype=float).reshape(-1))
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected a (min, max) pair, got {qlim!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return None
    return (lo, hi)


def _limits(link, i):
    return _pair(getattr(link, "qlim", None), f"links[{i}].qlim")


def _home(limits):
    """0 for each joint whose limits allow it, else the middle of its range."""
    return [0.0 if lim is None or lim[0] <= 0.0 <= lim[1] else 0.5 * (lim[0] + lim[1])
            for lim in limits]


def _tool(dhrobot):
    tool = getattr(dhrobot, "tool", None)
    if tool is None:
        return None
    t = getattr(tool, "t", None)
    if t is None:
        try:
            t = [row[3] for row in list(tool)[:3]]  # a 4×4 homogeneous matrix
        except (TypeError, IndexError):
            raise ValueError(f"tool: expected an SE3 or a 4×4 matrix, got {tool!r}") from None
    return [float(x) for x in t]


def _flipped(link):
    return bool(getattr(link, "flip", False) or getattr(link, "isflip", False))


def _is_dh_robot(robot):
    links = getattr(robot, "links", None)
    if links is None or not hasattr(robot, "mdh"):
        return False
    links = list(links)
    return bool(links) and all(hasattr(link, "alpha") for link in links)


def dh_arguments(dhrobot):
    """The keyword arguments of ``Robot.from_dh`` for an RTB ``DHRobot`` (or anything with
    ``links`` that have ``a``, ``d``, ``alpha``, ``offset`` and ``qlim``, and ``mdh``)."""
    links = getattr(dhrobot, "links", None)
    if links is None:
        raise ValueError(
            f"dhrobot: expected a Robotics Toolbox robot (a DHRobot with .links, or a Robot "
            f"with .ets()), got {type(dhrobot).__name__}; {_INSTEAD}")
    links = list(links)
    for i, link in enumerate(links):
        if getattr(link, "isprismatic", False) or getattr(link, "sigma", 0) == 1:
            raise ValueError(f"links[{i}]: a prismatic joint; ftarm models revolute joints only")
    limits = [_limits(link, i) for i, link in enumerate(links)]
    return dict(
        alpha=[_number(link, "alpha", i) for i, link in enumerate(links)],
        a=[_number(link, "a", i) for i, link in enumerate(links)],
        d=[_number(link, "d", i) for i, link in enumerate(links)],
        offset=[_number(link, "offset", i) for i, link in enumerate(links)],
        convention="modified" if bool(getattr(dhrobot, "mdh", False)) else "standard",
        limits=limits,
        tool=_tool(dhrobot),
        home=_home(limits),
        name=_name(dhrobot),
    )


def _name(robot):
    return str(getattr(robot, "name", None) or "RTB robot")


# --- ETS-based robots ------------------------------------------------------------------------

_AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}


def _matrix(obj, what):
    """A 4×4 homogeneous matrix from an SE3 (``.A``), an array or None (the identity)."""
    if obj is None:
        return np.eye(4)
    m = getattr(obj, "A", obj)
    if callable(m):
        m = m()
    try:
        m = np.asarray(m, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected an SE3 or a 4×4 matrix, got {obj!r}") from None
    if m.shape != (4, 4) or not np.isfinite(m).all():
        raise ValueError(f"{what}: expected a finite 4×4 homogeneous matrix, got shape {m.shape}")
    return m


def _rpy(r):
    """URDF roll, pitch, yaw of a rotation matrix: R = Rz(yaw)·Ry(pitch)·Rx(roll)."""
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    return (math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0]))


def _rot(rpy):
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p),
                              math.cos(y), math.sin(y))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _origins(m, what):
    """A rigid transform as URDF origins (xyz, rpy), applied in turn. Near the roll–pitch–yaw
    singularity (pitch ±90°, where roll and yaw lose digits) a quarter turn about y is split
    off first. Refused unless the origins give back the matrix to 1e-12."""
    if np.array_equal(m, np.eye(4)):
        return []
    r = m[:3, :3]
    if not np.allclose(r @ r.T, np.eye(3), atol=1e-9) or np.linalg.det(r) < 0:
        raise ValueError(f"{what}: its rotation is not a rotation matrix")
    t = tuple(float(x) for x in m[:3, 3])
    out = []
    if math.hypot(r[0, 0], r[1, 0]) < 1e-3:
        quarter = (0.0, math.pi / 2, 0.0)
        out.append((t, quarter))
        t, r = (0.0, 0.0, 0.0), _rot(quarter).T @ r
    out.append((t, _rpy(r)))
    back = np.eye(4)
    for xyz, rpy in out:
        step = np.eye(4)
        step[:3, :3], step[:3, 3] = _rot(rpy), xyz
        back = back @ step
    if np.max(np.abs(back - m)) > 1e-12 * max(1.0, np.max(np.abs(m[:3, 3]))):
        raise ValueError(f"{what}: cannot be written exactly as URDF origins")
    return out


def _kind(et):
    kind = getattr(et, "kind", None)
    if kind is None:
        kind = getattr(et, "axis", None)  # roboticstoolbox < 1.4
    return str(kind)


def _param(et):
    value = getattr(et, "param", None)
    if value is None and hasattr(et, "eta"):
        value = et.eta
    if value is None:
        raise ValueError("a constant transform without a value")
    return float(value)


def _ets_of(robot, start, end):
    ets_method = getattr(robot, "ets", None)
    if not callable(ets_method):
        return None
    kwargs = {k: v for k, v in (("start", start), ("end", end)) if v is not None}
    try:
        return list(ets_method(**kwargs))
    except Exception as e:  # noqa: BLE001 (RTB raises several types: re-raised with advice)
        ends = [getattr(link, "name", "?") for link in getattr(robot, "ee_links", None) or []]
        hint = f" (its end-effector links: {', '.join(ends)})" if len(ends) > 1 else ""
        raise ValueError(
            f"robot.ets({', '.join(f'{k}={v!r}' for k, v in kwargs.items())}) failed: {e}; "
            f"pick one chain with Robot.from_rtb(robot, end=LINK_NAME){hint}") from e


def _joint_names(robot, n):
    names = {}
    for link in getattr(robot, "links", None) or []:
        j = getattr(link, "jindex", None)
        if getattr(link, "isjoint", False) and j is not None and getattr(link, "name", None):
            names[int(j)] = str(link.name)
    out, seen = [], set()
    for i in range(n):
        name = names.get(i, f"q{i}")
        if name in seen:
            name = f"{name}_{i}"
        seen.add(name)
        out.append(name)
    return out


def urdf_arguments(robot, start=None, end=None):
    """For an ETS-based RTB robot: a dict with the URDF text of its chain ("urdf", "base",
    "tip" link names), "home" (rad) and "name"; None when the robot has no ``ets()``."""
    ets = _ets_of(robot, start, end)
    if ets is None:
        return None
    frames = []  # ("fixed", (xyz, rpy)) or ("joint", axis, limits)
    frames += [("fixed", o) for o in _origins(_matrix(getattr(robot, "base", None), "base"),
                                               "base")]
    joints = []
    for k, et in enumerate(ets):
        kind, what = _kind(et), f"robot.ets()[{k}] ({_kind(et)})"
        if kind not in ("tx", "ty", "tz", "Rx", "Ry", "Rz", "SE3"):
            raise ValueError(f"{what}: an unknown kind of elementary transform; {_INSTEAD}")
        if getattr(et, "isjoint", False):
            if kind[0] == "t":
                raise ValueError(f"{what}: a prismatic joint; ftarm models revolute joints "
                                 f"only")
            if kind == "SE3":
                raise ValueError(f"{what}: a joint that is not a rotation about x, y or z")
            jindex = getattr(et, "jindex", None)
            if jindex is not None and int(jindex) != len(joints):
                raise ValueError(
                    f"{what}: joint q[{jindex}] comes in chain position {len(joints)}; ftarm's "
                    f"configurations follow the chain, so its joints must be q[0], q[1], … "
                    f"in chain order")
            offset = float(getattr(et, "offset", 0.0) or 0.0)
            axis = _AXES[kind[1]]
            if offset != 0.0:  # ±q + offset: a constant turn about the same axis first
                frames.append(("fixed", ((0.0, 0.0, 0.0),
                                         tuple(offset * a for a in axis))))
            sign = -1 if bool(getattr(et, "isflip", False)) else 1
            limits = _pair(getattr(et, "qlim", None), f"{what}.qlim")
            frames.append(("joint", tuple(sign * a for a in axis), limits))
            joints.append(limits)
        elif kind == "SE3":
            frames += [("fixed", o) for o in _origins(_matrix(et.A(), what), what)]
        elif kind[0] == "t":
            v = _param(et)
            frames.append(("fixed", (tuple(v * a for a in _AXES[kind[1]]), (0.0, 0.0, 0.0))))
        else:
            v = _param(et)
            frames.append(("fixed", ((0.0, 0.0, 0.0), tuple(v * a for a in _AXES[kind[1]]))))
    frames += [("fixed", o) for o in _origins(_matrix(getattr(robot, "tool", None), "tool"),
                                               "tool")]
    n = getattr(robot, "n", None)
    if start is None and end is None and n is not None and int(n) != len(joints):
        raise ValueError(
            f"robot.ets() has {len(joints)} joints but the robot has n = {n}: pick the chain "
            f"with Robot.from_rtb(robot, start=…, end=…)")
    names = _joint_names(robot, len(joints))
    name = _name(robot)
    lines = [f"<robot name={quoteattr(name)}>", '  <link name="f0"/>']
    turning = 0

    def text(xs):
        return " ".join(repr(float(x)) for x in xs)

    for i, frame in enumerate(frames, start=1):
        lines.append(f'  <link name="f{i}"/>')
        if frame[0] == "fixed":
            xyz, rpy = frame[1]
            lines.append(f'  <joint name="fixed{i}" type="fixed"><parent link="f{i - 1}"/>'
                         f'<child link="f{i}"/><origin xyz="{text(xyz)}" rpy="{text(rpy)}"/>'
                         f'</joint>')
        else:
            _, axis, limits = frame
            kind = "continuous" if limits is None else "revolute"
            limit = "" if limits is None else (
                f'<limit lower="{text([limits[0]])}" upper="{text([limits[1]])}" '
                f'effort="0" velocity="0"/>')
            lines.append(f'  <joint name={quoteattr(names[turning])} type="{kind}">'
                         f'<parent link="f{i - 1}"/><child link="f{i}"/>'
                         f'<origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="{text(axis)}"/>'
                         f'{limit}</joint>')
            turning += 1
    lines.append("</robot>")
    return dict(urdf="\n".join(lines) + "\n", base="f0", tip=f"f{len(frames)}",
                home=_home(joints), name=name)


def check_against_fkine(robot, built, start=None, end=None):
    """Compares the built ftarm robot's end-effector pose with the RTB robot's ``fkine`` at
    the home and two random configurations (when the robot has ``fkine``); a ValueError if
    they differ by more than 1e-9 (relative to the arm's size)."""
    fkine = getattr(robot, "fkine", None)
    if not callable(fkine):
        return
    kwargs = {k: v for k, v in (("start", start), ("end", end)) if v is not None}
    rng = np.random.default_rng(0)
    qs = [np.asarray(built.home)] + [rng.uniform(-np.pi, np.pi, built.dof) for _ in range(2)]
    for q in qs:
        try:
            theirs = fkine(q, **kwargs)
        except Exception as e:  # noqa: BLE001 (whatever RTB raises: refused, with its message)
            raise ValueError(
                f"cannot check the robot read from robot.ets() against robot.fkine(q): {e}; "
                f"{_INSTEAD}") from e
        theirs = _matrix(theirs, "robot.fkine(q)")
        ours = built.measure(q).pose
        scale = max(1.0, float(np.max(np.abs(theirs[:3, 3]))))
        err = float(np.max(np.abs(theirs - ours)))
        if err > 1e-9 * scale:
            raise ValueError(
                f"the robot read from robot.ets() does not match robot.fkine(q) at q = "
                f"{np.round(q, 6).tolist()} (largest difference {err:.3g}); ftarm refuses it "
                f"rather than build a wrong robot: {_INSTEAD}")


def arguments(robot, start=None, end=None):
    """("dh", from_dh keyword arguments) for a DHRobot without flipped joints, else
    ("urdf", urdf_arguments) for an ETS-based robot; a ValueError for anything else."""
    if _is_dh_robot(robot) and (start is None and end is None):
        links = list(robot.links)
        if not any(_flipped(link) for link in links) or not callable(getattr(robot, "ets", None)):
            for i, link in enumerate(links):
                if _flipped(link):
                    raise ValueError(f"links[{i}]: flip=True (the joint turns the other way) "
                                     f"has no DH row in ftarm; {_INSTEAD}")
            return "dh", dh_arguments(robot)
    urdf = urdf_arguments(robot, start, end)
    if urdf is not None:
        return "urdf", urdf
    return "dh", dh_arguments(robot)
