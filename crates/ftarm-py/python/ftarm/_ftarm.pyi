"""Type stubs of the extension module ftarm._ftarm (re-exported by ftarm). Angles in radians.

Inputs (every function and method below):

- Angles and other number arrays (`q`, `design`, `j`, DH columns, `tool`, `home`, `a_values`): an
  ndarray of an integer or floating dtype, or a (nested) list of ints and floats. Any other
  dtype (bool, complex, str/bytes even when numeric, object, datetime64, timedelta64,
  structured), a bool inside a list, or a masked array with masked entries is a TypeError
  naming the argument and the dtype ("q: expected real numbers (int or float) as joint angles
  (rad), got dtype <U1"); a masked array with nothing masked is used as its data. NaN or inf
  and wrong shapes are a ValueError naming the entry or the expected shape.
- Counts (`threads`, `starts`, `max_steps`, `refine`, `positions`, `orientations`,
  `position_starts`, `confirmations`, `ik_starts`, `configs`, `resolution`, `max_points`,
  `max_components`), `seed` and the
  entries of `locked`: ints (or numpy integers). A negative or too large value is a ValueError
  naming the keyword ("positions: must be ≥ 0, got -1"; "threads: must be between 1 and 1024
  (or None for every core), got -1"); a bool or a non-integer is a TypeError ("threads:
  expected an integer, got bool (True)").
- `path_or_text`: a str that is neither the document's text nor the path of a file that exists
  is a ValueError saying so; a missing os.PathLike is a FileNotFoundError.
"""

from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

__all__ = [
    "Robot",
    "Measures",
    "optimize",
    "workspace",
    "design_search",
    "trajectory",
    "workspace_slice",
    "k_of_jacobian",
    "measures_of_jacobian",
    "volume",
    "compare",
    "ftw",
    "read_bag",
    "survive",
    "_panic_for_tests",
    "PRESETS",
    "PanicException",
    "__version__",
]

__version__: str
PRESETS: List[str]

_ArrayLike = npt.ArrayLike
_Progress = Optional[Callable[[int, int], object]]
_Result = Dict[str, Any]

class PanicException(BaseException):
    """A Rust panic inside ftarm (a bug): raised instead of aborting the interpreter."""

@final
class Measures:
    """The reference measures of one configuration (bit-equal to `ftarm measure --json`)."""
    @property
    def k(self) -> float: ...
    @property
    def worst_joint(self) -> int: ...
    @property
    def worst(self) -> int: ...
    @property
    def isotropy(self) -> float: ...
    @property
    def sigma_ave(self) -> float: ...
    @property
    def bound(self) -> float: ...
    @property
    def sigma_fail(self) -> npt.NDArray[np.float64]: ...
    @property
    def singular_values(self) -> npt.NDArray[np.float64]: ...
    @property
    def jacobian(self) -> npt.NDArray[np.float64]: ...
    @property
    def grad_k(self) -> npt.NDArray[np.float64]: ...
    @property
    def grad_i(self) -> npt.NDArray[np.float64]: ...
    @property
    def pose(self) -> npt.NDArray[np.float64]: ...
    @property
    def position(self) -> npt.NDArray[np.float64]: ...
    @property
    def rotation(self) -> npt.NDArray[np.float64]: ...
    def to_dict(self) -> Dict[str, Any]: ...

@final
class Robot:
    """A serial arm of 2–32 revolute joints (DH rows; metres, radians)."""
    @staticmethod
    def preset(name: str) -> "Robot": ...
    @staticmethod
    def from_json(path_or_text: Union[str, "PathLike[str]"]) -> "Robot": ...
    @staticmethod
    def from_dh(
        alpha: _ArrayLike,
        a: _ArrayLike,
        d: _ArrayLike,
        offset: Optional[_ArrayLike] = None,
        convention: str = "standard",
        limits: Optional[Sequence[Optional[Tuple[float, float]]]] = None,
        tool: Optional[_ArrayLike] = None,
        home: Optional[_ArrayLike] = None,
        name: str = "DH robot",
    ) -> "Robot": ...
    @staticmethod
    def from_urdf(
        path_or_text: Union[str, "PathLike[str]"],
        base: Optional[str] = None,
        tip: Optional[str] = None,
    ) -> "Robot": ...
    @staticmethod
    def from_rtb(dhrobot: Any, start: Any = None, end: Any = None) -> "Robot":
        """A Robotics Toolbox DHRobot (its DH rows) or ETS-based Robot (its ETS from start to
        end, checked against its fkine); anything it cannot read exactly is a ValueError."""
    @staticmethod
    def from_pinocchio(model: Any, tip_frame: str, base_frame: Optional[str] = None) -> "Robot":
        """The chain of a pinocchio.Model from base_frame (default: the world) to tip_frame,
        checked against pinocchio's forward kinematics; what it cannot read is a ValueError."""
    def to_json(self) -> str: ...
    def to_urdf(self, path: Optional[Union[str, "PathLike[str]"]] = None) -> str: ...
    def with_length_scale(self, length_scale: Union[float, str]) -> "Robot": ...
    @property
    def length_scale(self) -> float: ...
    @property
    def joint_names(self) -> List[str]: ...
    @property
    def base(self) -> npt.NDArray[np.float64]: ...
    @property
    def tool(self) -> npt.NDArray[np.float64]: ...
    def __reduce__(self) -> Tuple[Callable[[str], "Robot"], Tuple[str]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def convention(self) -> str: ...
    @property
    def home(self) -> npt.NDArray[np.float64]: ...
    @property
    def limits(self) -> npt.NDArray[np.float64]: ...
    def measure(self, q: Optional[_ArrayLike] = None) -> Measures: ...
    def gradients(
        self, q: Optional[_ArrayLike] = None
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def jacobian(
        self, q: Optional[_ArrayLike] = None, threads: Optional[int] = None
    ) -> npt.NDArray[np.float64]:
        """(6, n) for one configuration (reference), (N, 6, n) for an (N, n) array (fast)."""
    def fkine(
        self, q: Optional[_ArrayLike] = None, threads: Optional[int] = None
    ) -> npt.NDArray[np.float64]:
        """(4, 4) for one configuration (reference), (N, 4, 4) for an (N, n) array (fast)."""
    def measures(self, q: _ArrayLike, threads: Optional[int] = None) -> Dict[str, Any]:
        """Fast "k", "worst" (0-based), "isotropy", "sigma_ave", "sigma" (6), "fsigma" (n)."""
    def k(self, q: _ArrayLike, threads: Optional[int] = None) -> Union[float, npt.NDArray[np.float64]]: ...
    def k_above(
        self, q: _ArrayLike, gamma: float, threads: Optional[int] = None
    ) -> Union[bool, npt.NDArray[np.bool_]]: ...
    def measure_batch(
        self, q: _ArrayLike, threads: Optional[int] = None, jacobian: bool = False
    ) -> Dict[str, npt.NDArray[Any]]: ...
    def selfmotion(
        self,
        q: Optional[_ArrayLike] = None,
        rho: float = 1.0,
        max_steps: int = 100_000,
        locked: Sequence[int] = (),
        allow_outside_limits: bool = False,
    ) -> _Result: ...
    def manifold(
        self,
        q: Optional[_ArrayLike] = None,
        *,
        task: str = "pose",
        rho: float = 1.0,
        step: float = 0.05,
        starts: int = 0,
        max_points: int = 20_000,
        max_components: int = 8,
        locked: Sequence[int] = (),
        seed: int = 1,
        threads: Optional[int] = None,
        progress: _Progress = None,
    ) -> _Result: ...

def k_of_jacobian(j: _ArrayLike, threads: Optional[int] = None) -> Union[float, npt.NDArray[np.float64]]:
    """K of your own (6, n) or (N, 6, n) Jacobians, linear rows on top (the fast kernel)."""
def measures_of_jacobian(j: _ArrayLike, threads: Optional[int] = None) -> Dict[str, Any]:
    """`Robot.measures`' dict for your own (6, n) or (N, 6, n) Jacobians."""
def compare(
    robots: Sequence[Union[Robot, str]],
    *,
    configs: int = 2000,
    gamma: float = 0.2,
    starts: int = 16,
    seed: int = 1,
    length_scale: Optional[Union[float, str]] = None,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...
def volume(
    robot: Robot,
    *,
    design: Optional[_ArrayLike] = None,
    resolution: int = 12,
    orientations: int = 8,
    ik_starts: int = 6,
    threshold: float = 0.2,
    radius: Optional[float] = None,
    mode: str = "both",
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...

def optimize(
    robot: Robot,
    *,
    starts: int = 64,
    rho: float = 1.0,
    max_steps: int = 3000,
    refine: int = 4,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...
def workspace(
    robot: Robot,
    *,
    design: Optional[_ArrayLike] = None,
    threshold: float = 0.2,
    mode: str = "both",
    positions: int = 200,
    orientations: int = 8,
    position_starts: int = 32,
    confirmations: int = 8,
    ik_starts: int = 6,
    radius: Optional[float] = None,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...
def design_search(
    *,
    part: str = "both",
    configs: int = 100_000,
    a_values: Optional[_ArrayLike] = None,
    a: float = 2.0,
    d7_max: float = 2.0,
    d7_step: float = 0.1,
    starts: int = 32,
    refine: int = 64,
    rho: float = 1.0,
    max_steps: int = 3000,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...
def trajectory(
    robot: Robot,
    *,
    design: Optional[_ArrayLike] = None,
    axis: str = "x",
    mode: str = "global",
    from_: float = -6.0,
    to: float = 3.0,
    step: float = 0.1,
    starts: int = 24,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...
def workspace_slice(
    robot: Robot,
    *,
    design: Optional[_ArrayLike] = None,
    plane: str = "xz",
    offset: float = 0.0,
    resolution: int = 24,
    orientations: int = 8,
    ik_starts: int = 6,
    threshold: float = 0.2,
    mode: str = "both",
    radius: Optional[float] = None,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...
def _panic_for_tests(where_: str = "gil") -> None:
    """Panics on purpose (tests of ftarm.PanicException)."""

def ftw(
    robot: Robot,
    *,
    task: Optional[str] = None,
    limits_deg: Optional[Sequence[Tuple[float, float]]] = None,
    resolution: Optional[int] = None,
    lock_samples: int = 32,
    orientations: int = 8,
    ik_starts: int = 8,
    refine: bool = True,
    optimize: bool = False,
    step_deg: float = 8.0,
    min_step_deg: float = 0.5,
    max_evaluations: int = 200,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> _Result: ...

def read_bag(
    path: str,
    topic: str,
    robot: Optional[Robot] = None,
    *,
    joint_names: Optional[Sequence[str]] = None,
    allow_outside_limits: bool = False,
) -> Dict[str, Any]:
    """The joint states on a topic of a ROS 2 bag (MCAP) as numpy arrays."""

def survive(
    robot: Robot,
    *,
    path: Optional[Any] = None,
    t: Optional[Any] = None,
    joint_path: Optional[Any] = None,
    line: Optional[Tuple[float, float, float]] = None,
    arc: Optional[Tuple[float, float, float, float]] = None,
    arc_axis: Optional[Tuple[float, float, float]] = None,
    duration: float = 1.0,
    samples: int = 101,
    theta: Optional[Any] = None,
    task: Optional[str] = None,
    plan: str = "all",
    failure_prob: Optional[Sequence[float]] = None,
    times: Optional[int] = None,
    speed_limits_deg: Optional[Sequence[float]] = None,
    rho: float = 1.0,
    gradient_step_deg: float = 1.0,
    manifold_points: int = 64,
    max_plan_step_deg: float = 10.0,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: _Progress = None,
) -> Dict[str, Any]:
    """Would a task survive one locked-joint failure? Survival maps and P per plan."""
