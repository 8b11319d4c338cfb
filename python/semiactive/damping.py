"""The paper's damping optimisation: one band (:func:`optimize_band`, native) and the whole
schedule of roads x bands (:func:`schedule`).

For each road and band of road-excitation frequency, the coefficients ``(c1, c2)`` [Ns/m] of the
modified skyhook law ``u = c1 (zs' - zu') + c2 zs'`` that minimise a band variance (sprung-mass
acceleration for comfort, dynamic tyre load for road holding in 8-12 Hz) subject to the RMS
damper-force limits (23)-(24), the rattle space (25) and the tyre deflection (26), over the box
``[0, c_max]^2``; solved by a grid-seeded multi-start SQP in Rust with the GIL released.
"""

from __future__ import annotations

from typing import Any, Callable, List, Mapping, Optional, Sequence, Tuple, Union

from semiactive._native import (
    DampingResult,
    DampingSchedule,
    DampingSettings,
    baselines,
    QuarterCar,
    Road,
    optimize_band,
    optimize_schedule,
    paper_policy,
    pareto_front,
)
from semiactive.progress import Progress

RoadSpec = Union[str, Road, Tuple[str, Road]]
BandTuple = Tuple[float, Optional[float]]

#: Deprecated alias of :class:`DampingSchedule` (the Rust name, used on both sides now).
Schedule = DampingSchedule

__all__ = [
    "DampingResult",
    "DampingSchedule",
    "DampingSettings",
    "Schedule",
    "baselines",
    "normalise_roads",
    "optimize_band",
    "paper_policy",
    "pareto_front",
    "schedule",
]


def normalise_roads(roads: Optional[Sequence[RoadSpec]]) -> List[Tuple[str, Road]]:
    """``(name, Road)`` pairs from names (``"asphalt"``, ``"C"``, ... via Road.preset), Road
    objects (named by their repr) or pairs; None gives the paper's three roads."""
    if roads is None:
        return list(Road.paper_roads())
    if isinstance(roads, (str, Road)):
        roads = [roads]
    out: List[Tuple[str, Road]] = []
    for item in roads:
        if isinstance(item, str):
            out.append((item, Road.preset(item)))
        elif isinstance(item, Road):
            out.append((repr(item), item))
        elif isinstance(item, tuple) and len(item) == 2 and isinstance(item[1], Road):
            out.append((str(item[0]), item[1]))
        else:
            raise TypeError(f"a road must be a name, a Road or a (name, Road) pair, got {item!r}")
    return out


def schedule(
    car: Optional[QuarterCar] = None,
    roads: Optional[Sequence[RoadSpec]] = None,
    speed: Optional[float] = None,
    bands: Optional[Sequence[BandTuple]] = None,
    settings: Union[DampingSettings, Mapping[str, Any], None] = None,
    objective: Optional[str] = None,
    constraints: Optional[Sequence[str]] = None,
    progress: Union[None, bool, Callable[[int, int], Any]] = None,
    damper: Optional[Any] = None,
    **overrides: Any,
) -> DampingSchedule:
    """The optimal damping of every road (rows) and band (columns).

    Args:
        car: the vehicle (paper Table 1 if None).
        roads: road names, Road objects or (name, Road) pairs (the paper's three if None).
        speed: vehicle speed [m/s] (None: the settings' speed; the paper does not state it).
        bands: (f1_hz, f2_hz) pairs [Hz], f2_hz None for infinity (the paper's four if None).
        settings: a :class:`DampingSettings` (None: the defaults, from Rust).
        objective, constraints: override the paper's choice for every band (None: the
            paper's per band, see :func:`paper_policy`).
        progress: True shows a progress line on stderr; a callable is called as
            ``progress(done, total)`` after each cell.
        damper: a :class:`semiactive.Damper`: the schedule for that damper, the coefficients
            bounded by its hardest equivalent slope instead of the paper's 4000 Ns/m
            (``c_max``, ``damper_c_min`` and ``damper_c_max`` from its
            ``dissipative_range``, as Rust's ``DampingSettings::for_damper``; explicit
            ``overrides`` win). The closed loop's default: with the default MR damper it gains
            20-24 % comfort at equal road holding against about 19 % at 4000
            (``docs/closed-loop.md``).
        **overrides: any field of :class:`DampingSettings` (``fd_max``, ``fd_min``, ``c_off``,
            ``c_max``, ``constraint_rms``, ``seed_grid``, ``starts``, ...), applied on top of
            ``settings``; fd_max=inf switches (23) off, fd_min=0 with c_off=0 switches (24) off.

    Returns:
        A :class:`DampingSchedule` (infeasible cells are a status, not an error).

    Raises:
        SettingsError: an unknown field or a bad value (the message names it); the other
        :class:`SemiactiveError` subclasses for a bad car, road or band. Ctrl-C raises
        KeyboardInterrupt.
    """
    pairs = normalise_roads(roads)
    if damper is not None:
        if not hasattr(damper, "dissipative_range"):
            raise TypeError(f"damper must be a semiactive.Damper, got {damper!r}")
        c_min, c_max = damper.dissipative_range
        for key, value in (("c_max", c_max), ("damper_c_min", c_min), ("damper_c_max", c_max)):
            overrides.setdefault(key, value)
    if speed is not None:
        overrides["speed"] = speed
    callback: Optional[Callable[[int, int], Any]]
    display: Optional[Progress] = None
    if progress is True:
        n_bands = len(bands) if bands is not None else 4
        display = Progress(len(pairs) * n_bands, "schedule")

        def callback(done: int, total: int) -> None:
            assert display is not None
            display.advance(done - display.done)

    elif progress is None or progress is False:
        callback = None
    else:
        callback = progress
    try:
        return optimize_schedule(
            QuarterCar() if car is None else car,
            pairs,
            None if bands is None else [(b[0], b[1]) for b in bands],
            settings,
            objective,
            None if constraints is None else list(constraints),
            callback,
            **overrides,
        )
    finally:
        if display is not None:
            display.finish()
