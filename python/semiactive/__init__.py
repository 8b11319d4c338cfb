"""semiactive: road-adaptive semi-active suspension control after Turnip & Hong.

The quarter car with a modified skyhook damper ``u = c1 (zs' - zu') + c2 zs'`` driven by a
first-order random road, in closed form:

>>> import semiactive as sa
>>> car = sa.QuarterCar()                  # paper Table 1
>>> road = sa.Road.asphalt()               # paper Table 2
>>> v = sa.variance(car, road, 20.0, 1000.0, 4000.0, output="sprung_accel", band=(4.0, 8.0))

Units are SI throughout; frequencies are in Hz at every function; variances, not RMS, unless a
name says ``rms``. Damping coefficients are in Ns/m. ``speed``, ``c1`` and ``c2`` may be numpy
arrays, broadcast together and evaluated in one call with the GIL released.

Bad input raises a subclass of :class:`SemiactiveError` (a ``ValueError``) whose message names
the bad field.
"""

from semiactive._native import (
    GRAVITY,
    OUTPUTS,
    PAPER_BANDS,
    BandError,
    BoundsError,
    Damper,
    DamperTableError,
    DampingError,
    FrequencyError,
    FullCar,
    HalfCar,
    IndexOutOfRangeError,
    NumericalRangeError,
    ParameterError,
    QuarterCar,
    Road,
    SemiactiveError,
    SettingsError,
    ShapeError,
    SolverError,
    UnknownNameError,
    __version__,
    comfort_class,
    frequency_response,
    full_car_frequency_response,
    full_car_variances,
    full_car_variances_grad,
    full_car_weighted_seat_variance,
    half_car_frequency_response,
    half_car_variances,
    half_car_variances_grad,
    half_car_weighted_seat_variance,
    optimize_half_car_axles,
    output_unit,
    state_space,
    variance,
    variance_grad,
    variances,
    weighted_accel_variance,
    weighted_accel_variance_grad,
)
from semiactive.full_car import FullCarSchedule, full_car_schedule, load_vehicle
from semiactive.closed_loop import (
    FullCarLoopResult,
    LossChainResult,
    LossChainRun,
    full_car_closed_loop,
    loss_chain,
)
from semiactive.damping import (
    DampingResult,
    DampingSchedule,
    DampingSettings,
    Schedule,
    baselines,
    optimize_band,
    pareto_front,
    schedule,
)
from semiactive.optimize import OptimizeResult, minimize, sqp
from semiactive.simulation import SimulationResult, simulate
from semiactive.sweep import SweepResult, sweep, sweep_bands, variance_grid

# --- FMU export ---
from semiactive.fmu import export_fmu

__all__ = [
    "GRAVITY",
    "OUTPUTS",
    "PAPER_BANDS",
    "BandError",
    "BoundsError",
    "Damper",
    "DamperTableError",
    "DampingError",
    "DampingResult",
    "DampingSchedule",
    "DampingSettings",
    "FrequencyError",
    "FullCar",
    "FullCarLoopResult",
    "HalfCar",
    "IndexOutOfRangeError",
    "LossChainResult",
    "LossChainRun",
    "NumericalRangeError",
    "ParameterError",
    "QuarterCar",
    "Road",
    "OptimizeResult",
    "Schedule",
    "SemiactiveError",
    "SettingsError",
    "SimulationResult",
    "SweepResult",
    "ShapeError",
    "SolverError",
    "UnknownNameError",
    "__version__",
    "baselines",
    "comfort_class",
    "frequency_response",
    "full_car_closed_loop",
    "full_car_schedule",
    "FullCarSchedule",
    "load_vehicle",
    "full_car_frequency_response",
    "full_car_variances",
    "full_car_variances_grad",
    "full_car_weighted_seat_variance",
    "half_car_frequency_response",
    "half_car_variances",
    "half_car_variances_grad",
    "half_car_weighted_seat_variance",
    "loss_chain",
    "state_space",
    "minimize",
    "optimize_band",
    "optimize_half_car_axles",
    "output_unit",
    "pareto_front",
    "schedule",
    "simulate",
    "sqp",
    "sweep",
    "sweep_bands",
    "variance",
    "variance_grad",
    "variance_grid",
    "variances",
    "weighted_accel_variance",
    "weighted_accel_variance_grad",
    # FMU export
    "export_fmu",
]
