"""Type stubs of the extension module ftarm._ftarm (re-exported by ftarm). Angles in radians.

Inputs (every function and method below):

- Angles and other number arrays (`q`, `design`, DH columns, `tool`, `home`, `a_values`): an
  ndarray of an integer or floating dtype, or a (nested) list of ints and floats. Any other
  dtype (bool, complex, str/bytes even when numeric, object, datetime64, timedelta64,
  structured), a bool inside a list, or a masked array with masked entries is a TypeError
  naming the argument and the dtype ("q: expected real numbers (int or float) as joint angles
  (rad), got dtype <U1"); a masked array with nothing masked is used as its data. NaN or inf
  and wrong shapes are a ValueError naming the entry or the expected shape.
- Counts (`threads`, `starts`, `max_steps`, `refine`, `positions`, `orientations`,
  `position_starts`, `confirmations`, `ik_starts`, `configs`, `resolution`), `seed` and the
  entries of `locked`: ints (or numpy integers). A negative or too large value is a ValueError
  naming the keyword ("positions: must be ≥ 0, got -1"; "threads: must be between 1 and 1024
  (or None for every core), got -1"); a bool or a non-integer is a TypeError ("threads:
  expected an integer, got bool (True)").
- `path_or_text`: a str that is neither the document's text nor the path of a file that exists
  is a ValueError saying so; a missing os.PathLike is a FileNotFoundError.
"""

from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
PRESETS: List[str]

ArrayLike = npt.ArrayLike
Progress = Optional[Callable[[int, int], object]]
Result = Dict[str, Any]

class PanicException(BaseException):
    """A Rust panic inside ftarm (a bug): raised instead of aborting the interpreter."""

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

class Robot:
    """A serial arm of 2–32 revolute joints (DH rows; metres, radians)."""
    @staticmethod
    def preset(name: str) -> "Robot": ...
    @staticmethod
    def from_json(path_or_text: Union[str, "PathLike[str]"]) -> "Robot": ...
    @staticmethod
    def from_dh(
        alpha: ArrayLike,
        a: ArrayLike,
        d: ArrayLike,
        offset: Optional[ArrayLike] = None,
        convention: str = "standard",
        limits: Optional[Sequence[Optional[Tuple[float, float]]]] = None,
        tool: Optional[ArrayLike] = None,
        home: Optional[ArrayLike] = None,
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
    def to_json(self) -> str: ...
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
    def measure(self, q: Optional[ArrayLike] = None) -> Measures: ...
    def gradients(
        self, q: Optional[ArrayLike] = None
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def jacobian(self, q: Optional[ArrayLike] = None) -> npt.NDArray[np.float64]: ...
    def k(self, q: ArrayLike, threads: Optional[int] = None) -> Union[float, npt.NDArray[np.float64]]: ...
    def k_above(
        self, q: ArrayLike, gamma: float, threads: Optional[int] = None
    ) -> Union[bool, npt.NDArray[np.bool_]]: ...
    def measure_batch(
        self, q: ArrayLike, threads: Optional[int] = None, jacobian: bool = False
    ) -> Dict[str, npt.NDArray[Any]]: ...
    def selfmotion(
        self,
        q: Optional[ArrayLike] = None,
        rho: float = 1.0,
        max_steps: int = 100_000,
        locked: Sequence[int] = (),
        allow_outside_limits: bool = False,
    ) -> Result: ...

def optimize(
    robot: Robot,
    *,
    starts: int = 64,
    rho: float = 1.0,
    max_steps: int = 3000,
    refine: int = 4,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: Progress = None,
) -> Result: ...
def workspace(
    robot: Robot,
    *,
    design: Optional[ArrayLike] = None,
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
    progress: Progress = None,
) -> Result: ...
def design_search(
    *,
    part: str = "both",
    configs: int = 100_000,
    a_values: Optional[ArrayLike] = None,
    a: float = 2.0,
    d7_max: float = 2.0,
    d7_step: float = 0.1,
    starts: int = 32,
    refine: int = 64,
    rho: float = 1.0,
    max_steps: int = 3000,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: Progress = None,
) -> Result: ...
def trajectory(
    robot: Robot,
    *,
    design: Optional[ArrayLike] = None,
    axis: str = "x",
    mode: str = "global",
    from_: float = -6.0,
    to: float = 3.0,
    step: float = 0.1,
    starts: int = 24,
    seed: int = 1,
    threads: Optional[int] = None,
    progress: Progress = None,
) -> Result: ...
def workspace_slice(
    robot: Robot,
    *,
    design: Optional[ArrayLike] = None,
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
    progress: Progress = None,
) -> Result: ...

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
    progress: Progress = None,
) -> Result: ...
