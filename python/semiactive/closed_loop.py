"""``loss_chain``: what the closed loop keeps of the design's promise, rung by rung.

The same car, drive and seed run through (a) the H2-optimal active suspension (LQR tuned to the
product's road holding: the limit of any force actuator), (b) the scheduled linear law (what the
analytic design predicts), (c) that law clipped to the damper's dissipative range at the true
velocities, (d) + the damper's map, current range and response time, (e) + the estimators from
the configured sensors, (f) + road-class and band detection, dwell and rate limits: the product.
Baselines in the loop of rung (e): the passive damper of best road holding, on-off skyhook,
groundhook, hybrid, SH-ADD and clipped LQR (and the product with a detector weighted towards the
top band, ``f_product_weighted``).

Every run is judged by its comfort gain ``1 - rms(zs'') / rms_passive(zs'')`` against the most
comfortable passive damper (``c2 = 0``, analytic, over the drive) whose RMS dynamic load is at
most the run's. The Rust core (``semiactive_design::closed_loop``) runs with the GIL released;
Ctrl-C stops it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

from semiactive import _limits
from semiactive._native import (
    Damper,
    DampingSchedule,
    FullCar,
    HalfCar,
    QuarterCar,
    Road,
    full_car_closed_loop_run,
    loss_chain_run,
)
from semiactive.simulation import SegmentSpec, _segments

#: The loss chain's default drive: the paper's three roads, 100 s each (20, 20, 15 m/s).
LOSS_CHAIN_SEGMENTS: Tuple[Tuple[str, float, float], ...] = (
    ("asphalt", 20.0, 100.0),
    ("concrete", 20.0, 100.0),
    ("rough", 15.0, 100.0),
)

#: What each run is, by name (rungs first, then baselines).
RUN_LABELS: Dict[str, str] = {
    "a_active_lqr": "(a) H2-optimal active (LQR)",
    "b_linear": "(b) scheduled linear law",
    "c_ideal_semi_active": "(c) ideal semi-active",
    "d_damper": "(d) + damper map and lag",
    "e_estimators": "(e) + estimators",
    "f_product": "(f) + detection: the product",
    "f_product_weighted": "(f') product, detector weighted [1, 1, 1, 4]",
    "passive_best": "passive, best road holding",
    "skyhook_on_off": "on-off skyhook",
    "groundhook": "on-off groundhook",
    "hybrid": "hybrid skyhook-groundhook",
    "sh_add": "SH-ADD",
    "lqr_clipped": "clipped LQR",
}

SensorSpec = Union[str, Mapping[str, Any]]


@dataclass(frozen=True)
class LossChainRun:
    """One run of the chain.

    Attributes:
        name: e.g. ``"c_ideal_semi_active"`` (see :data:`RUN_LABELS`).
        accel_rms [m/s^2], load_rms [-], rattle_rms [m]: RMS sprung acceleration, dynamic load
            and rattle space after the warm-up.
        rel_error: relative standard errors of those three (batch means).
        passive_c [Ns/m], passive_accel_rms, passive_load_rms: the passive damper of equal road
            holding; passive_beyond: no passive damper holds the road as well (the one of best
            road holding is used).
        comfort_gain: ``1 - accel_rms / passive_accel_rms``.
        body_velocity_error: RMS error of the body-velocity estimate over the RMS body velocity
            (runs with estimators), else None.
    """

    name: str
    accel_rms: float
    load_rms: float
    rattle_rms: float
    rel_error: Tuple[float, float, float]
    passive_c: float
    passive_accel_rms: float
    passive_load_rms: float
    passive_beyond: bool
    comfort_gain: float
    body_velocity_error: Optional[float]

    @property
    def label(self) -> str:
        """What the run is, in words."""
        return RUN_LABELS.get(self.name, self.name)


@dataclass(frozen=True)
class LossChainResult:
    """The loss chain of one drive.

    Attributes:
        runs: rungs (a)-(f), then the baselines.
        oracle: the schedule cell of rungs (b)-(e) for each segment, (road, band, c1, c2).
        lqr_rho: the LQR's weight on the dynamic load.
        damper_range: the damper's dissipative range (c_min, c_max) [Ns/m].
        product_road_share, product_band_share: share of the product's samples in each road
            class and band.
        passive_curve: the analytic passive curve, {"c", "accel_rms", "load_rms"} lists.
        segments: the drive as run, (road name, Road, speed [m/s], duration [s]).
    """

    runs: List[LossChainRun]
    oracle: List[Tuple[int, int, float, float]]
    lqr_rho: float
    damper_range: Tuple[float, float]
    product_road_share: List[float]
    product_band_share: List[float]
    passive_curve: Dict[str, List[float]]
    segments: List[Tuple[str, Any, float, float]] = field(default_factory=list)

    def get(self, name: str) -> LossChainRun:
        """The run called ``name``; raises KeyError naming the known ones otherwise."""
        for r in self.runs:
            if r.name == name:
                return r
        raise KeyError(f"no run {name!r}; runs: {', '.join(r.name for r in self.runs)}")

    @property
    def product_share_of_ideal(self) -> float:
        """The share of the ideal semi-active gain (rung c) the product (rung f) keeps."""
        return self.get("f_product").comfort_gain / self.get("c_ideal_semi_active").comfort_gain

    def table(self) -> str:
        """The runs as a Markdown table."""
        lines = [
            "| run | rms zs'' [m/s^2] | rms dyn. load [-] | rms rattle [mm] | passive c [Ns/m] | comfort gain | body-vel. error |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in self.runs:
            err = "-" if r.body_velocity_error is None else f"{100 * r.body_velocity_error:.1f} %"
            star = "*" if r.passive_beyond else ""
            lines.append(
                f"| {r.label} | {r.accel_rms:.4f} | {r.load_rms:.4f} | {1000 * r.rattle_rms:.2f} | "
                f"{r.passive_c:.0f}{star} | {100 * r.comfort_gain:+.1f} % | {err} |"
            )
        return "\n".join(lines)

    def to_rows(self) -> List[Dict[str, Any]]:
        """The runs as dicts (one per run; for csv.DictWriter or pandas)."""
        return [
            {
                "name": r.name, "accel_rms": r.accel_rms, "load_rms": r.load_rms,
                "rattle_rms": r.rattle_rms, "passive_c": r.passive_c,
                "passive_accel_rms": r.passive_accel_rms, "passive_beyond": r.passive_beyond,
                "comfort_gain": r.comfort_gain,
                "body_velocity_error": r.body_velocity_error,
            }
            for r in self.runs
        ]


def _sensors(sensors: SensorSpec) -> Tuple[float, Optional[Tuple[float, float]]]:
    """(relative-displacement noise [m], body accelerometer (noise, bias) or None)."""
    default_noise, default_accel = 1e-4, (0.02, 0.1)
    if isinstance(sensors, str):
        if sensors == "default":
            return default_noise, default_accel
        if sensors == "paper":
            return default_noise, None
        raise ValueError(f"sensors must be \"default\", \"paper\" or a dict, got {sensors!r}")
    if not isinstance(sensors, Mapping):
        raise TypeError(f"sensors must be \"default\", \"paper\" or a dict, got {sensors!r}")
    known = {"rel_displacement_noise_m", "body_accelerometer"}
    unknown = sorted(set(sensors) - known)
    if unknown:
        raise ValueError(f"sensors: unknown key {unknown[0]!r} (known: {', '.join(sorted(known))})")
    noise = float(sensors.get("rel_displacement_noise_m", default_noise))
    acc = sensors.get("body_accelerometer", {})
    if acc is None:
        return noise, None
    if not isinstance(acc, Mapping):
        raise TypeError("sensors.body_accelerometer must be None or a dict with noise_std and bias")
    bad = sorted(set(acc) - {"noise_std", "bias"})
    if bad:
        raise ValueError(f"sensors.body_accelerometer: unknown key {bad[0]!r} (known: bias, noise_std)")
    return noise, (float(acc.get("noise_std", default_accel[0])), float(acc.get("bias", default_accel[1])))


def loss_chain(
    segments: Optional[Sequence[SegmentSpec]] = None,
    *,
    schedule: Optional[DampingSchedule] = None,
    car: Optional[QuarterCar] = None,
    damper: Optional[Damper] = None,
    sensors: SensorSpec = "default",
    seed: int = 1,
    baselines: bool = True,
    warm_up: float = 5.0,
) -> LossChainResult:
    """Runs the loss chain of the scheduled controller on one drive.

    Args:
        segments: ``(road, speed [m/s], duration [s])`` tuples or dicts (as for
            :func:`semiactive.simulate`, without harmonics); default
            :data:`LOSS_CHAIN_SEGMENTS`. At most 3600 s in all.
        schedule: a 3 roads x 4 bands schedule; None optimises the paper's for ``damper``
            (``semiactive.schedule(car, damper=damper)``: coefficients bounded by its hardest
            slope).
        car: the vehicle (paper Table 1 if None).
        damper: the semi-active damper (``Damper.mr_default()`` if None).
        sensors: ``"default"`` (relative displacement with 0.1 mm noise and a body
            accelerometer with 0.02 m/s^2 noise and 0.1 m/s^2 bias), ``"paper"`` (the relative
            displacement only), or a dict ``{"rel_displacement_noise_m": ..,
            "body_accelerometer": None | {"noise_std": .., "bias": ..}}``.
        seed: road and sensor-noise seed; baselines: run the baselines too (about twice the
            time); warm_up: initial time left out of the statistics [s].

    Returns:
        A :class:`LossChainResult`.

    Raises:
        ParameterError, SettingsError, DamperTableError, UnknownNameError (ValueErrors) for bad
        input; KeyboardInterrupt on Ctrl-C.
    """
    car = QuarterCar() if car is None else car
    damper = Damper.mr_default() if damper is None else damper
    seed = _limits.count(seed, "seed", *_limits.SEED_RANGE)
    segs = _segments(LOSS_CHAIN_SEGMENTS if segments is None else segments)
    if any(a is not None or w is not None for *_, a, w in segs):
        raise ValueError("segments: the loss chain takes no harmonic road features")
    noise, accel = _sensors(sensors)
    if schedule is None:
        from semiactive.damping import schedule as optimise

        schedule = optimise(car, damper=damper)
    raw = loss_chain_run(
        car, [(r, v, d) for _, r, v, d, _, _ in segs], schedule, damper, noise, accel, int(seed),
        bool(baselines), float(warm_up),
    )
    runs = [
        LossChainRun(
            name=d["name"], accel_rms=d["accel_rms"], load_rms=d["load_rms"],
            rattle_rms=d["rattle_rms"], rel_error=tuple(d["rel_error"]),
            passive_c=d["passive_c"], passive_accel_rms=d["passive_accel_rms"],
            passive_load_rms=d["passive_load_rms"], passive_beyond=d["passive_beyond"],
            comfort_gain=d["comfort_gain"], body_velocity_error=d["body_velocity_error"],
        )
        for d in raw["rows"]
    ]
    return LossChainResult(
        runs=runs,
        oracle=list(raw["oracle"]),
        lqr_rho=raw["lqr_rho"],
        damper_range=tuple(raw["damper_range"]),
        product_road_share=list(raw["product_road_share"]),
        product_band_share=list(raw["product_band_share"]),
        passive_curve=dict(raw["passive_curve"]),
        segments=[(n, r, v, d) for n, r, v, d, _, _ in segs],
    )


@dataclass(frozen=True)
class FullCarLoopResult:
    """The product at the four corners of a full car against the passive dampers of equal road
    holding (``semiactive_design::full_car_loop``, ``docs/model.md`` §15.4).

    Attributes:
        product, passive_match_run: the simulated runs (dicts: ``seat_accel`` and
            ``seat_weighted`` (ISO 2631-1 ``W_k``) [m/s^2], ``heave_accel`` [m/s^2],
            ``pitch_accel`` and ``roll_accel`` [rad/s^2], ``load`` [-] and ``rattle`` [m] per
            corner (front-left, front-right, rear-left, rear-right), ``road_holding``
            ``sqrt(mean load^2)``, ``rel_error`` (batch standard errors of the seat RMS and the
            road holding)).
        passive_match: the most comfortable passive dampers per axle (``c_front``, ``c_rear``
            [Ns/m]) with the product's road holding or better, exact (``seat_accel``,
            ``road_holding``, ``beyond``: none holds the road as well).
        comfort_gain: ``1 - product seat RMS / passive match seat RMS``.
        weighted_gain: the same for ``a_w``, both simulated.
        schedules: ``{"front": cells, "rear": cells}``, ``cells[road][band] = (c1, c2)``
            [Ns/m], the paper's roads and bands for each axle's corner.
    """

    product: Dict[str, Any]
    passive_match_run: Dict[str, Any]
    passive_match: Dict[str, Any]
    comfort_gain: float
    weighted_gain: float
    schedules: Dict[str, List[List[Tuple[float, float]]]]


def full_car_closed_loop(
    car: Optional[FullCar] = None,
    road: Union[str, Road] = "asphalt",
    speed: float = 20.0,
    *,
    damper: Optional[Damper] = None,
    sensors: SensorSpec = "default",
    tracks: str = "independent",
    duration: float = 200.0,
    seed: int = 1,
    schedule: str = "axles",
) -> FullCarLoopResult:
    """Runs the product at every corner of a full car and compares it with the passive dampers
    of equal road holding.

    Each axle's corner is designed as a quarter car (its share of the sprung mass, its wheel,
    spring and tyre; the paper's roads and bands, the coefficients bounded by ``damper``), and
    its controller runs at both corners of the axle with its own sensors.

    Args:
        car: the vehicle (``FullCar.from_half_car(HalfCar())`` if None).
        road: a :class:`Road` or a preset's name (``Road.preset``); speed [m/s].
        damper: the damper at each corner (``Damper.mr_default()`` if None).
        sensors: as for :func:`loss_chain`.
        tracks: ``"independent"`` or ``"identical"`` left and right wheel paths.
        duration: simulated time [s] (at most 3600; 5 s warm-up).
        seed: road and sensor-noise seed.
        schedule: ``"axles"`` (each axle's corner designed as a quarter car) or ``"full_car"``
            (designed on the full car's own band variances, the paper's constraints at every
            corner; about 1.3 s more).

    Raises:
        ParameterError, SettingsError (ValueErrors) for bad input; KeyboardInterrupt on Ctrl-C.
    """
    car = FullCar.from_half_car(HalfCar()) if car is None else car
    damper = Damper.mr_default() if damper is None else damper
    if isinstance(road, str):
        road = Road.preset(road)
    seed = _limits.count(seed, "seed", *_limits.SEED_RANGE)
    noise, accel = _sensors(sensors)
    raw = full_car_closed_loop_run(
        car, road, float(speed), damper, noise, accel, str(tracks), float(duration), int(seed),
        0.091, str(schedule),
    )
    return FullCarLoopResult(
        product=dict(raw["product"]),
        passive_match_run=dict(raw["passive_match_run"]),
        passive_match=dict(raw["passive_match"]),
        comfort_gain=float(raw["comfort_gain"]),
        weighted_gain=float(raw["weighted_gain"]),
        schedules={k: [list(row) for row in v] for k, v in raw["schedules"].items()},
    )
