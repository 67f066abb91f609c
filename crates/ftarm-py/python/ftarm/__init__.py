"""ftarm: the kinematic fault tolerance of redundant robot arms, after K. M. Ben-Gharbia,
A. A. Maciejewski and R. G. Roberts, "Modifying the Kinematic Structure of an Anthropomorphic
Arm to Improve Fault Tolerance", ICRA 2015.

For the 6×n Jacobian J (eq. 1), drop column f to get ᶠJ (eq. 2) and take its smallest singular
value ᶠσm; K = min_f ᶠσm (eq. 3) is the arm's tolerance to one locked joint and I = σ6/σ1
(eq. 7) its isotropy. Every angle is in radians; lengths are metres.

>>> import numpy as np, ftarm
>>> robot = ftarm.Robot.preset("optimized")            # Table III, home = eq. 18
>>> round(robot.measure().k, 6)
0.366752
>>> Q = np.random.default_rng(1).uniform(-np.pi, np.pi, (1000, robot.dof))
>>> robot.k(Q).shape                                    # the fast kernel, GIL released
(1000,)
>>> robot.measures(Q)["fsigma"].shape                   # every fσm, fast, GIL released
(1000, 7)
>>> J = robot.jacobian(Q)                               # (1000, 6, 7), or your own J
>>> bool((ftarm.k_of_jacobian(J) == robot.k(Q)).all())
True
"""

from ._ftarm import (
    PRESETS,
    Measures,
    PanicException,
    Robot,
    __version__,
    compare,
    design_search,
    ftw,
    k_of_jacobian,
    measures_of_jacobian,
    optimize,
    read_bag,
    survive,
    trajectory,
    volume,
    workspace,
    workspace_slice,
)

__all__ = [
    "PRESETS",
    "Measures",
    "PanicException",
    "Robot",
    "__version__",
    "compare",
    "design_search",
    "ftw",
    "k_of_jacobian",
    "measures_of_jacobian",
    "optimize",
    "read_bag",
    "survive",
    "trajectory",
    "volume",
    "workspace",
    "workspace_slice",
]
