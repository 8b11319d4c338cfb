"""Typed interface of the native module ``semiactive._native`` (checked by mypy.stubtest)."""

from typing import Any, Callable, List, Mapping, Optional, Tuple, Union, final, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

_Band = Optional[Tuple[float, Optional[float]]]
_FloatOrArray = Union[float, NDArray[np.float64]]

__all__ = [
    "BandError",
    "BoundsError",
    "DampingError",
    "FrequencyError",
    "GRAVITY",
    "OUTPUTS",
    "PAPER_BANDS",
    "ParameterError",
    "QuarterCar",
    "Road",
    "SemiactiveError",
    "SettingsError",
    "ShapeError",
    "SolverError",
    "UnknownNameError",
    "__version__",
    "check_band",
    "frequency_response",
    "output_unit",
    "sqp_minimize",
    "variance",
    "variance_grad",
    "variances",
]

OUTPUTS: Tuple[str, ...]
PAPER_BANDS: Tuple[Tuple[float, Optional[float]], ...]
GRAVITY: float
__version__: str

class SemiactiveError(ValueError): ...
class ParameterError(SemiactiveError): ...
class DampingError(SemiactiveError): ...
class BandError(SemiactiveError): ...
class FrequencyError(SemiactiveError): ...
class UnknownNameError(SemiactiveError): ...
class ShapeError(SemiactiveError): ...
class BoundsError(SemiactiveError): ...
class SettingsError(SemiactiveError): ...
class SolverError(RuntimeError): ...

@final
class QuarterCar:
    def __new__(
        cls,
        ms: float = 412.5,
        mu: float = 51.0,
        k: float = 43300.0,
        kt: float = 210000.0,
        rattle_space: float = 0.091,
    ) -> QuarterCar: ...
    @staticmethod
    def paper() -> QuarterCar: ...
    @classmethod
    def from_dict(cls, fields: Mapping[str, float]) -> QuarterCar: ...
    def replace(
        self,
        *,
        ms: Optional[float] = None,
        mu: Optional[float] = None,
        k: Optional[float] = None,
        kt: Optional[float] = None,
        rattle_space: Optional[float] = None,
    ) -> QuarterCar: ...
    @property
    def ms(self) -> float: ...
    @property
    def mu(self) -> float: ...
    @property
    def k(self) -> float: ...
    @property
    def kt(self) -> float: ...
    @property
    def rattle_space(self) -> float: ...
    @property
    def static_tyre_deflection(self) -> float: ...
    @property
    def static_load(self) -> float: ...
    @property
    def body_frequency_hz(self) -> float: ...
    @property
    def wheel_hop_frequency_hz(self) -> float: ...
    def to_dict(self) -> dict[str, float]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...
    def __reduce__(self) -> Tuple[type, Tuple[float, float, float, float, float]]: ...

@final
class Road:
    def __new__(cls, a: float, sigma: float) -> Road: ...
    @staticmethod
    def asphalt() -> Road: ...
    @staticmethod
    def concrete() -> Road: ...
    @staticmethod
    def rough() -> Road: ...
    @staticmethod
    def iso8608(road_class: str, cutoff: Optional[float] = None) -> Road: ...
    @staticmethod
    def preset(name: str) -> Road: ...
    @staticmethod
    def paper_roads() -> list[Tuple[str, Road]]: ...
    @property
    def a(self) -> float: ...
    @property
    def sigma(self) -> float: ...
    @property
    def iso_gd_n0(self) -> float: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...
    def __reduce__(self) -> Tuple[type, Tuple[float, float]]: ...

@overload
def variance(
    car: QuarterCar,
    road: Road,
    speed: float,
    c1: float,
    c2: float,
    output: str = "sprung_accel",
    band: _Band = None,
) -> float: ...
@overload
def variance(
    car: QuarterCar,
    road: Road,
    speed: ArrayLike,
    c1: ArrayLike,
    c2: ArrayLike,
    output: str = "sprung_accel",
    band: _Band = None,
) -> _FloatOrArray: ...
@overload
def variances(
    car: QuarterCar,
    road: Road,
    speed: float,
    c1: float,
    c2: float,
    band: _Band = None,
) -> dict[str, float]: ...
@overload
def variances(
    car: QuarterCar,
    road: Road,
    speed: ArrayLike,
    c1: ArrayLike,
    c2: ArrayLike,
    band: _Band = None,
) -> dict[str, _FloatOrArray]: ...
@overload
def variance_grad(
    car: QuarterCar,
    road: Road,
    speed: float,
    c1: float,
    c2: float,
    output: str = "sprung_accel",
    band: _Band = None,
) -> Tuple[float, float, float]: ...
@overload
def variance_grad(
    car: QuarterCar,
    road: Road,
    speed: ArrayLike,
    c1: ArrayLike,
    c2: ArrayLike,
    output: str = "sprung_accel",
    band: _Band = None,
) -> Tuple[_FloatOrArray, _FloatOrArray, _FloatOrArray]: ...
def frequency_response(
    car: QuarterCar, c1: float, c2: float, output: str, freqs_hz: ArrayLike
) -> NDArray[np.complex128]: ...
def output_unit(output: str) -> str: ...
def check_band(band: _Band = None) -> Tuple[float, Optional[float]]: ...
def sqp_minimize(
    fun: Callable[[NDArray[np.float64]], Any],
    x0: ArrayLike,
    jac: Any,
    lower: List[float],
    upper: List[float],
    ineq: List[Tuple[Callable[[NDArray[np.float64]], Any], Optional[Callable[[NDArray[np.float64]], Any]]]],
    eq: List[Tuple[Callable[[NDArray[np.float64]], Any], Optional[Callable[[NDArray[np.float64]], Any]]]],
    tol: float,
    maxiter: int,
) -> dict[str, Any]: ...
