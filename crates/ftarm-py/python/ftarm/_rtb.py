"""Reads a Robotics Toolbox for Python ``DHRobot`` by duck typing (roboticstoolbox is never
imported): the DH columns of its links, their limits, standard or modified DH, and the tool
point, as keyword arguments of ``Robot.from_dh``.

Only what K and I depend on is read. The base transform is ignored (J's singular values, so K
and I, do not change under a rigid base transform; poses are then in the robot's base frame)
and so is the tool's rotation (J depends on the tool point only).
"""

import math


def _number(link, name, i):
    value = getattr(link, name, 0.0)
    if value is None:
        return 0.0
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"links[{i}].{name}: expected a number, got {value!r}") from None


def _limits(link, i):
    qlim = getattr(link, "qlim", None)
    if qlim is None:
        return None
    try:
        lo, hi = (float(x) for x in qlim)
    except (TypeError, ValueError):
        raise ValueError(f"links[{i}].qlim: expected a (min, max) pair, got {qlim!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return None
    return (lo, hi)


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


def dh_arguments(dhrobot):
    """The keyword arguments of ``Robot.from_dh`` for an RTB ``DHRobot`` (or anything with
    ``links`` that have ``a``, ``d``, ``alpha``, ``offset`` and ``qlim``, and ``mdh``)."""
    links = getattr(dhrobot, "links", None)
    if links is None:
        raise ValueError(f"dhrobot: expected a DHRobot with .links, got {type(dhrobot).__name__}")
    links = list(links)
    for i, link in enumerate(links):
        if getattr(link, "isprismatic", False) or getattr(link, "sigma", 0) == 1:
            raise ValueError(f"links[{i}]: a prismatic joint; ftarm models revolute joints only")
    limits = [_limits(link, i) for i, link in enumerate(links)]
    home = [0.0 if lim is None or lim[0] <= 0.0 <= lim[1] else 0.5 * (lim[0] + lim[1])
            for lim in limits]
    return dict(
        alpha=[_number(link, "alpha", i) for i, link in enumerate(links)],
        a=[_number(link, "a", i) for i, link in enumerate(links)],
        d=[_number(link, "d", i) for i, link in enumerate(links)],
        offset=[_number(link, "offset", i) for i, link in enumerate(links)],
        convention="modified" if bool(getattr(dhrobot, "mdh", False)) else "standard",
        limits=limits,
        tool=_tool(dhrobot),
        home=home,
        name=str(getattr(dhrobot, "name", None) or "RTB robot"),
    )
