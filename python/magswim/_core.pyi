"""Type stubs of the extension module magswim._core (built from python/src/lib.rs).

The public API is the package magswim; these are its building blocks.
"""

from os import PathLike
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

_Progress = Optional[Callable[[int, int, str], Any]]
_F64 = npt.NDArray[np.float64]

__version__: str
STIFF_A_MAX: float

class Swimmer:
    """A validated swimmer: its drag or mobility matrix and its magnetic moment."""

    @staticmethod
    def load(name: str) -> Swimmer: ...
    @staticmethod
    def shipped() -> list[str]: ...
    @staticmethod
    def from_file(path: Union[str, PathLike[str]]) -> Swimmer: ...
    @staticmethod
    def from_mobility(mobility: npt.ArrayLike, moment: npt.ArrayLike, *, name: str = "swimmer", description: str = "") -> Swimmer: ...
    @staticmethod
    def from_drag(drag: npt.ArrayLike, moment: npt.ArrayLike, *, name: str = "swimmer", description: str = "") -> Swimmer: ...
    @staticmethod
    def from_helix(
        radius: float,
        pitch: float,
        length: float,
        rod_radius: float,
        *,
        moment: npt.ArrayLike,
        points: Optional[int] = None,
        depth: Optional[float] = None,
        name: Optional[str] = None,
    ) -> Swimmer: ...
    @staticmethod
    def from_ellipsoid(
        semi_axes: Sequence[float],
        *,
        moment: npt.ArrayLike,
        points: Optional[int] = None,
        depth: Optional[float] = None,
        name: Optional[str] = None,
    ) -> Swimmer: ...
    @staticmethod
    def random(seed: int, index: int = 0) -> Swimmer: ...
    def to_toml(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def sigma1(self) -> float: ...
    @property
    def sigma2(self) -> float: ...
    @property
    def iota(self) -> float: ...
    @property
    def zeta(self) -> float: ...
    @property
    def P(self) -> _F64: ...
    @property
    def m22(self) -> _F64: ...
    @property
    def mobility(self) -> Optional[_F64]: ...
    @property
    def moment(self) -> _F64: ...
    @property
    def beta(self) -> _F64: ...
    @property
    def eta(self) -> _F64: ...
    @property
    def A(self) -> _F64: ...
    def __eq__(self, other: object) -> bool: ...

def period(
    swimmer: Swimmer,
    a: str,
    psi: str,
    *,
    precision: Optional[int] = None,
    transient: Optional[float] = None,
    max_time: Optional[float] = None,
    timeout: Optional[float] = 600.0,
    max_steps: Optional[int] = None,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def simulate(
    swimmer: Swimmer,
    a: str,
    psi: str,
    t_end: str,
    *,
    t_eval: Optional[Sequence[str]] = None,
    method: str = "taylor",
    tol: float = 1e-12,
    precision: Optional[int] = None,
    q0: Optional[str] = None,
    timeout: Optional[float] = 600.0,
    max_steps: Optional[int] = None,
    progress: _Progress = None,
    interruptible: bool = True,
) -> dict[str, Any]: ...
def claims_json() -> str: ...
def check(
    claim: str,
    swimmer: Swimmer,
    a: float,
    psi: float,
    *,
    eps: Optional[float] = None,
    precision: Optional[int] = None,
    timeout: Optional[float] = 600.0,
    max_steps: Optional[int] = None,
    progress: _Progress = None,
) -> str: ...
def verify(
    swimmer: Swimmer,
    *,
    quick: bool = False,
    only: Optional[str] = None,
    certify: bool = False,
    rerun_power: bool = False,
    timeout: Optional[float] = 3600.0,
    max_steps: Optional[int] = None,
    progress: _Progress = None,
) -> str: ...
def prove(claim: Optional[str] = None, *, progress: _Progress = None) -> str: ...
def prove_orbit(
    swimmer: Swimmer,
    a: str,
    psi: str,
    *,
    precision: int = 53,
    box_radius: Optional[float] = None,
    largest_box: bool = False,
    tight_multipliers: bool = False,
    max_steps: Optional[int] = None,
    progress: _Progress = None,
) -> str: ...
def equilibria(swimmer: Swimmer, a: float, psi: float) -> str: ...
def read_survey_json(paths: Sequence[Union[str, PathLike[str]]]) -> str: ...
def survey(
    swimmers: int,
    out: Union[str, PathLike[str]],
    *,
    seed: int = 2019,
    only: Optional[str] = None,
    quick: bool = True,
    shard: str = "0/1",
    timeout: Optional[float] = None,
    progress: _Progress = None,
) -> int: ...
def period_formula(swimmer: Swimmer, a: float, psi: float) -> float: ...
def small_psi_circle(swimmer: Swimmer, a: float, psi: float, *, corrected: bool = True) -> tuple[float, float, float]: ...
