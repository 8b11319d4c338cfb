#!/usr/bin/env python3
"""Timings of the Python binding: per-call overhead, batch throughput, minimize against scipy's
SLSQP, the schedule and a simulation. Not a test; results go to docs/bench-notes/python.md.

Each figure is the median of ``--repeat`` runs of ``timeit`` (with the loop count chosen so a
run lasts about 0.2 s). Usage (after ``bash scripts/python-env.sh``)::

    .venv/bin/python python/benches/bench_binding.py [--repeat 7]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import timeit
import warnings

import numpy as np
import scipy.optimize

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))

import hs_problems as hs  # noqa: E402

import semiactive as sa  # noqa: E402


def median_time(stmt, repeat: int) -> float:  # type: ignore[no-untyped-def]
    t = timeit.Timer(stmt)
    n, _ = t.autorange()
    n = max(1, n)
    return statistics.median(x / n for x in t.repeat(repeat=repeat, number=n))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    car, road = sa.QuarterCar(), sa.Road.concrete()
    rows = []

    def row(name: str, seconds: float, per: str = "call") -> None:
        rows.append((name, seconds))
        unit, scale = ("us", 1e6) if seconds >= 1e-6 else ("ns", 1e9)
        print(f"{name:<58} {seconds * scale:10.2f} {unit}/{per}")

    r = a.repeat
    row("variance, scalar, full band", median_time(lambda: sa.variance(car, road, 20.0, 1000.0, 2000.0), r))
    row("variance, scalar, band (4, 8)", median_time(lambda: sa.variance(car, road, 20.0, 1000.0, 2000.0, band=(4.0, 8.0)), r))
    row("variances (six), scalar, band (4, 8)", median_time(lambda: sa.variances(car, road, 20.0, 1000.0, 2000.0, band=(4.0, 8.0)), r))
    row("variance_grad, scalar, band (4, 8)", median_time(lambda: sa.variance_grad(car, road, 20.0, 1000.0, 2000.0, band=(4.0, 8.0)), r))
    n = 100_000
    c2 = np.linspace(1.0, 4000.0, n)
    for label, kw in [("full band", {}), ("band (4, 8)", {"band": (4.0, 8.0)})]:
        t = median_time(lambda kw=kw: sa.variance(car, road, 20.0, 1000.0, c2, **kw), r)
        row(f"variance, batch of {n}, {label}", t / n, "element")
    t = median_time(lambda: sa.variances(car, road, 20.0, 1000.0, c2, band=(4.0, 8.0)), r)
    row(f"variances (six), batch of {n}, band (4, 8)", t / n, "element")
    t = median_time(lambda: sa.variance_grad(car, road, 20.0, 1000.0, c2, band=(4.0, 8.0)), r)
    row(f"variance_grad, batch of {n}, band (4, 8)", t / n, "element")
    f = np.logspace(-1, 2, 1000)
    row("frequency_response, 1000 frequencies", median_time(lambda: sa.frequency_response(car, 1000.0, 2000.0, "sprung_accel", f), r))

    for number in (71, 100, 106):
        p = hs.by_number(number)
        assert p is not None
        cons = []
        if p.num_eq:
            cons.append({"type": "eq", "fun": p.eq_cons, "jac": p.eq_jac})
        if p.num_ineq:
            cons.append({"type": "ineq", "fun": p.ineq_cons, "jac": p.ineq_jac})
        bounds = [(None if np.isinf(lo) else lo, None if np.isinf(up) else up) for lo, up in zip(p.lower, p.upper)]

        def ours(p=p, cons=cons, bounds=bounds):  # type: ignore[no-untyped-def]
            return sa.minimize(p.fun, p.x0.copy(), jac=p.grad, bounds=bounds, constraints=cons, maxiter=500)

        def theirs(p=p):  # type: ignore[no-untyped-def]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                return scipy.optimize.minimize(**hs.slsqp_arguments(p))

        ro, rs = ours(), theirs()
        row(f"minimize {p.name} (nit {ro.nit}, f {ro.fun:.6g})", median_time(ours, r))
        row(f"scipy SLSQP {p.name} (nit {rs.nit}, f {rs.fun:.6g})", median_time(theirs, r))
    row("optimize_band, asphalt 4-8 Hz", median_time(lambda: sa.optimize_band(car, road, 20.0, (4.0, 8.0)), r))
    row("schedule, paper (3 roads x 4 bands)", median_time(lambda: sa.schedule(), r))
    seg = [("asphalt", 20.0, 20.0), ("concrete", 20.0, 20.0), ("rough", 15.0, 20.0)]
    sched = sa.schedule()
    row("simulate, linear law, 60 s at dt 0.5 ms", median_time(lambda: sa.simulate(seg, law="linear"), max(3, r // 2)))
    row("simulate, controller (incl. design), 60 s", median_time(lambda: sa.simulate(seg, schedule=sched), max(3, r // 2)))


if __name__ == "__main__":
    main()
