"""The subcommands of the ``semiactive`` command line."""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any, Dict, List, Optional, Tuple

from semiactive._native import OUTPUTS, output_unit, variances as native_variances
from semiactive.progress import track
from semiactive.settings import BandTuple, Settings, load_settings

EXIT_UNAVAILABLE = 2

_SETTINGS_FLAGS = (
    "ms",
    "mu",
    "k",
    "kt",
    "rattle_space",
    "speed",
    "roads",
    "c1",
    "c2",
    "c_max",
    "fd_max",
    "fd_min",
    "constraint_rms",
)


def settings_from_args(args: argparse.Namespace) -> Settings:
    """The settings of ``--config`` with the flags that were given applied on top."""
    overrides = {k: getattr(args, k, None) for k in _SETTINGS_FLAGS}
    bands = getattr(args, "bands", None)
    if bands:
        overrides["bands"] = [[_band_edge(f1, "F1"), _band_edge(f2, "F2")] for f1, f2 in bands]
    return load_settings(args.config, **overrides)


def _band_edge(text: str, name: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"--band {name} must be a number [Hz] or inf, got {text!r}") from None


def _unavailable(command: str, needs: str) -> int:
    print(
        f"semiactive {command}: not available yet: it needs {needs}, "
        "which this build of semiactive does not include",
        file=sys.stderr,
    )
    return EXIT_UNAVAILABLE


def paper(args: argparse.Namespace) -> int:
    """``semiactive paper --out DIR``: needs the damping optimiser (not in this build)."""
    settings_from_args(args)
    return _unavailable("paper", "the damping optimiser (optimize_band, schedule)")


def schedule(args: argparse.Namespace) -> int:
    """``semiactive schedule``: needs the damping optimiser (not in this build)."""
    settings_from_args(args)
    return _unavailable("schedule", "the damping optimiser (optimize_band, schedule)")


def simulate(args: argparse.Namespace) -> int:
    """``semiactive simulate``: needs the controller and the simulation (not in this build)."""
    settings_from_args(args)
    if not (math.isfinite(args.duration) and args.duration > 0):
        raise ValueError(f"--duration must be positive and finite [s], got {args.duration}")
    return _unavailable("simulate", "the controller and the time-domain simulation")


def variance_tables(
    settings: Settings, bands: List[Optional[BandTuple]], rms: bool, quiet: bool = True
) -> List[Dict[str, Any]]:
    """For each band (None: the full band), one row per road of the settings with the six
    output variances (or RMS values) at the settings' speed, c1 and c2."""
    s = settings
    jobs = [(b, name, road) for b in bands for name, road in s.roads]
    results: Dict[Tuple[Optional[BandTuple], str], Dict[str, float]] = {}
    for band, name, road in track(jobs, "variances", enabled=not quiet, min_duration=1.0):
        v = native_variances(s.car, road, s.speed, s.c1, s.c2, band=band)
        results[(band, name)] = {k: math.sqrt(x) if rms else x for k, x in v.items()}
    tables = []
    for band in bands:
        rows = [
            {"road": name, "a": road.a, "sigma": road.sigma, "values": results[(band, name)]}
            for name, road in s.roads
        ]
        tables.append({"band": list(band) if band is not None else [0.0, None], "rows": rows})
    return tables


def variances(args: argparse.Namespace) -> int:
    """``semiactive variances``: prints the variance (or RMS) table of the car on the roads."""
    s = settings_from_args(args)
    bands: List[Optional[BandTuple]]
    if args.all_bands:
        bands = [None, *s.bands]
    elif args.bands:
        bands = list(s.bands)
    else:
        bands = [None]
    tables = variance_tables(s, bands, args.rms, quiet=args.quiet)
    quantity = "rms" if args.rms else "variance"
    if args.json:
        doc = {
            "car": s.car.to_dict(),
            "speed": s.speed,
            "c1": s.c1,
            "c2": s.c2,
            "quantity": quantity,
            "units": {o: _unit(o, args.rms) for o in OUTPUTS},
            "tables": tables,
        }
        print(json.dumps(doc, indent=2))
        return 0
    print(f"{s.car!r} at {s.speed:g} m/s, c1 = {s.c1:g} Ns/m, c2 = {s.c2:g} Ns/m")
    print(f"{'RMS values' if args.rms else 'variances'} of the six outputs")
    for table in tables:
        f1, f2 = table["band"]
        label = f"{f1:g}+ Hz" if f2 is None else f"{f1:g}-{f2:g} Hz"
        if f1 == 0.0 and f2 is None:
            label = "full band (0 Hz and up)"
        print()
        print(f"band {label}")
        print(_format_rows(table["rows"], args.rms))
    return 0


def _unit(output: str, rms: bool) -> str:
    u = output_unit(output)
    if u == "-" or rms:
        return u
    return f"({u})^2" if "/" in u else f"{u}^2"


def _format_rows(rows: List[Dict[str, Any]], rms: bool) -> str:
    name_w = max(8, *(len(r["road"]) for r in rows))
    heads = [f"{o} [{_unit(o, rms)}]" for o in OUTPUTS]
    widths = [max(11, len(h)) for h in heads]
    lines = [
        f"{'road':<{name_w}}  {'a [rad/m]':>9}  {'sigma [m]':>9}  "
        + "  ".join(f"{h:>{w}}" for h, w in zip(heads, widths))
    ]
    for r in rows:
        vals = "  ".join(f"{r['values'][o]:>{w}.4e}" for o, w in zip(OUTPUTS, widths))
        lines.append(f"{r['road']:<{name_w}}  {r['a']:>9.4g}  {r['sigma']:>9.4g}  {vals}")
    return "\n".join(lines)
