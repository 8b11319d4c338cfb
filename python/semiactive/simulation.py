"""``simulate``: a time-domain run of the quarter car on a road that changes class.

The damper is driven either by the scheduled controller (the project's no_std controller: road
class and excitation band estimated from the measured relative displacement and the speed,
``(c1, c2)`` looked up in the schedule, the semi-active force law of eq. 6, the MR damper's
current from its map) or by a linear law ``u = c1 (zs' - zu') + c2 zs'`` (a passive damper when
``c2 = 0``). Integration is RK4 at ``dt``; the road comes from the shaping filter of docs/model.md §4.2
(section 3), seeded and reproducible. The Rust core runs with the GIL released.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import NDArray

from semiactive import _limits
from semiactive._native import (
    Damper,
    DampingSchedule,
    QuarterCar,
    Road,
    SettingsError,
    simulate_policy_run,
    simulate_run,
)

SegmentSpec = Union[Tuple[Any, float, float], Mapping[str, Any]]

#: The default drive: asphalt, concrete, rough, 20 s each at 20, 20 and 15 m/s.
DEFAULT_SEGMENTS: Tuple[Tuple[str, float, float], ...] = (
    ("asphalt", 20.0, 20.0),
    ("concrete", 20.0, 20.0),
    ("rough", 15.0, 20.0),
)


@dataclass
class SimulationResult:
    """Traces (numpy arrays, one entry per recorded step) and statistics of a run.

    Attributes:
        t: time [s].
        outputs: the six outputs by name (sprung_accel [m/s^2], rel_velocity and
            sprung_velocity [m/s], rattle_space and tyre_deflection [m], dynamic_load [-]).
        road: road displacement [m]; force: damper force applied [N]; speed [m/s];
            segment: index of the road segment.
        rms: RMS of each output over every step after the warm-up; rms_relative_error: its
            relative standard error from batch means (NaN with fewer than two batches).
        samples: number of steps in the statistics.
        law: the law that ran (see :func:`simulate`).
        controller: for the controller law, its reports by name: road_class, band (indices
            into the schedule), current [A], duty [-], force_command [N], c1, c2 [Ns/m],
            rel_velocity_estimate, body_velocity_estimate [m/s], flags (status bits); for the
            other semi-active laws, command (the damper's current [A] or coefficient [Ns/m])
            and body_velocity_estimate [m/s].
        segments: the road segments as run: (road name, Road, speed [m/s], duration [s]).
        body_velocity_error: RMS error of the body-velocity estimate over the RMS body
            velocity after the warm-up, for runs given a damper or sensors (else None).
    """

    t: NDArray[np.float64]
    outputs: Dict[str, NDArray[np.float64]]
    road: NDArray[np.float64]
    force: NDArray[np.float64]
    speed: NDArray[np.float64]
    segment: NDArray[np.int64]
    rms: Dict[str, float]
    rms_relative_error: Dict[str, float]
    samples: int
    law: str
    controller: Dict[str, NDArray[Any]] = field(default_factory=dict)
    segments: List[Tuple[str, Road, float, float]] = field(default_factory=list)
    body_velocity_error: Optional[float] = None

    def segment_starts(self) -> List[float]:
        """Start time [s] of every segment (the times at which the road changes)."""
        starts, t0 = [], 0.0
        for _, _, _, duration in self.segments:
            starts.append(t0)
            t0 += duration
        return starts


def _segments(segments: Optional[Sequence[SegmentSpec]]) -> List[Tuple[str, Road, float, float, Optional[float], Optional[float]]]:
    items = DEFAULT_SEGMENTS if segments is None else segments
    out = []
    for i, seg in enumerate(items):
        if isinstance(seg, Mapping):
            unknown = sorted(set(seg) - {"road", "speed", "duration", "harmonic_amplitude", "harmonic_wavelength"})
            if unknown:
                raise ValueError(f"segments[{i}]: unknown key {unknown[0]!r}")
            road, speed, duration = seg.get("road"), seg.get("speed"), seg.get("duration")
            amp, wl = seg.get("harmonic_amplitude"), seg.get("harmonic_wavelength")
        else:
            try:
                road, speed, duration = seg
            except (TypeError, ValueError):
                raise ValueError(f"segments[{i}] must be (road, speed, duration) or a dict") from None
            amp = wl = None
        if isinstance(road, str):
            name, r = road, Road.preset(road)
        elif isinstance(road, Road):
            name, r = repr(road), road
        else:
            raise TypeError(f"segments[{i}]: road must be a name or a Road, got {road!r}")
        out.append((name, r, float(speed), float(duration), amp, wl))  # type: ignore[arg-type]
    return out


_LAWS = ("controller", "linear", "semi_active", "skyhook_on_off", "groundhook", "hybrid", "sh_add", "lqr")


def simulate(
    segments: Optional[Sequence[SegmentSpec]] = None,
    schedule: Optional[DampingSchedule] = None,
    car: Optional[QuarterCar] = None,
    law: str = "controller",
    c1: float = 1500.0,
    c2: float = 0.0,
    dt: float = 5e-4,
    sample_rate_hz: float = 1000.0,
    record_every: int = 10,
    warm_up: float = 5.0,
    batch_duration: float = 10.0,
    seed: int = 1,
    noise_std: float = 1e-4,
    rms_prediction: str = "semi_active",
    damper: Optional[Damper] = None,
    sensors: Optional[Union[str, Mapping[str, Any]]] = None,
) -> SimulationResult:
    """Simulates the car on a sequence of road segments.

    Args:
        segments: ``(road, speed [m/s], duration [s])`` tuples or dicts with those keys and
            optionally ``harmonic_amplitude`` [m] and ``harmonic_wavelength`` [m] (a periodic
            feature); road is a preset name or a Road. Default :data:`DEFAULT_SEGMENTS`.
        schedule: the controller's schedule (3 roads x 4 bands tiling [0, inf)); None optimises
            the paper's (``semiactive.schedule(car)``; with ``damper`` or ``sensors`` or a
            semi-active law, ``semiactive.schedule(car, damper=damper)``, bounded by the damper's
            hardest slope). Used by the controller and the scheduled laws.
        car: the vehicle (paper Table 1 if None).
        law: ``"controller"`` (the scheduled controller and MR damper), ``"linear"``
            (``u = c1 (zs' - zu') + c2 zs'``, an ideal actuator), or a semi-active law run
            through ``damper`` with the estimators on ``sensors``: ``"semi_active"`` (the linear
            law clipped to the damper), ``"skyhook_on_off"``, ``"groundhook"``, ``"hybrid"``,
            ``"sh_add"`` or ``"lqr"`` (clipped LQR tuned to the best passive damper's road
            holding), as the loss chain's baselines.
        c1, c2: coefficients of the linear law [Ns/m].
        dt: integration step [s]; sample_rate_hz: controller rate [Hz] (1/rate a whole
            multiple of dt); record_every: steps between recorded samples (0: none);
            warm_up: initial time excluded from the statistics [s]; batch_duration: batch
            length of the error estimate [s]; seed: road (and sensor-noise) seed;
            noise_std: white noise on the measured relative displacement [m];
            rms_prediction: how the controller's road-class table is designed,
            ``"semi_active"`` (the default: simulated with the clipped law, about 0.3 s) or
            ``"linear"`` (the linear law's stationary covariance, instant).
        damper: the semi-active damper (a :class:`semiactive.Damper`; default
            ``Damper.mr_default()``); given with the controller law, the controller runs on it
            (its map, lag and the sensors below).
        sensors: ``None`` (the relative displacement with ``noise_std``), ``"default"``
            (plus a body accelerometer), ``"paper"``, or a dict as for
            :func:`semiactive.loss_chain`.

    Returns:
        A :class:`SimulationResult`.

    Raises:
        ParameterError, SettingsError, ShapeError, UnknownNameError (ValueErrors) for bad
        input; SolverError (a RuntimeError) if the force law breaks down.
    """
    car = QuarterCar() if car is None else car
    record_every = _limits.count(record_every, "record_every", 0, _limits.MAX_RECORD_EVERY)
    seed = _limits.count(seed, "seed", *_limits.SEED_RANGE)
    segs = _segments(segments)
    policy = law not in ("controller", "linear") or (law == "controller" and (damper is not None or sensors is not None))
    if law not in _LAWS:
        raise SettingsError(f"law must be one of {', '.join(_LAWS)}, got {law!r}")
    if (law in ("controller",) or policy) and schedule is None:
        from semiactive.damping import schedule as optimise

        # the closed loop with the user's damper: the schedule bounded by its hardest slope
        schedule = optimise(car, damper=(Damper.mr_default() if damper is None else damper) if policy else None)
    if policy:
        from semiactive.closed_loop import _sensors

        assert schedule is not None  # optimised above

        noise, accel = _sensors(sensors) if sensors is not None else (float(noise_std), None)
        if any(a is not None or w is not None for *_, a, w in segs):
            raise ValueError(f"segments: law {law!r} takes no harmonic road features")
        raw = simulate_policy_run(
            car, [(r, v, d) for _, r, v, d, _, _ in segs], law, schedule, float(c1), float(c2),
            Damper.mr_default() if damper is None else damper, noise, accel, float(dt),
            float(sample_rate_hz), int(record_every), float(warm_up), float(batch_duration), int(seed),
        )
        keys = ["road_class", "band", "current", "duty", "force_command", "c1", "c2", "command",
                "rel_velocity_estimate", "body_velocity_estimate", "flags"]
        return SimulationResult(
            t=raw["t"], outputs=raw["outputs"], road=raw["road"], force=raw["force"],
            speed=raw["speed"], segment=raw["segment"], rms=raw["rms"],
            rms_relative_error=raw["rms_relative_error"], samples=raw["samples"], law=raw["law"],
            controller={k: raw[k] for k in keys if k in raw},
            segments=[(n, r, v, d) for n, r, v, d, _, _ in segs],
            body_velocity_error=raw["body_velocity_error"],
        )
    if damper is not None or sensors is not None:
        raise SettingsError("damper and sensors are not used by the linear law (an ideal actuator)")
    raw = simulate_run(
        car,
        [(r, v, d, a, w) for _, r, v, d, a, w in segs],
        law,
        schedule,
        float(c1),
        float(c2),
        float(dt),
        float(sample_rate_hz),
        int(record_every),
        float(warm_up),
        float(batch_duration),
        int(seed),
        float(noise_std),
        rms_prediction,
    )
    keys = ["road_class", "band", "current", "duty", "force_command", "c1", "c2",
            "rel_velocity_estimate", "body_velocity_estimate", "flags"]
    return SimulationResult(
        t=raw["t"],
        outputs=raw["outputs"],
        road=raw["road"],
        force=raw["force"],
        speed=raw["speed"],
        segment=raw["segment"],
        rms=raw["rms"],
        rms_relative_error=raw["rms_relative_error"],
        samples=raw["samples"],
        law=raw["law"],
        controller={k: raw[k] for k in keys if k in raw},
        segments=[(n, r, v, d) for n, r, v, d, _, _ in segs],
    )
