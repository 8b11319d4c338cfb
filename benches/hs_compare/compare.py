#!/usr/bin/env python3
"""Side-by-side comparison of our SQP with scipy's SLSQP on the Hock-Schittkowski suite.

Runs ``cargo run --release --example hs_compare`` (our solver; JSON lines), then scipy's SLSQP
(``scipy.optimize.minimize(method="SLSQP")`` with analytic gradients and Jacobians) on the same
problems from the same starts, using the pure-Python transcription ``python/tests/hs_problems.py``,
and prints a markdown table and a summary.

A run counts as *solved* when it reports success (ours: status ``Converged``; SLSQP:
``success``), reaches ``|f - f*| <= 1e-6 max(1, |f*|)`` and violates the constraints and bounds by
at most ``1e-6``. Evaluations: ours counts points where the values (``nf``) and the derivatives
(``ng``) were evaluated; SLSQP's ``nfev``/``njev`` count calls of the objective and of its
gradient (constraints are called alongside).

Usage (from the repository root)::

    python3 benches/hs_compare/compare.py            # builds and runs the Rust example
    python3 benches/hs_compare/compare.py --sqp-json target/hs_sqp.json
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import warnings

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python", "tests"))

import numpy as np  # noqa: E402
import scipy  # noqa: E402
import scipy.optimize  # noqa: E402

import hs_problems  # noqa: E402

TOL = 1e-6


def run_ours(json_path: str | None) -> dict[int, dict]:
    if json_path:
        with open(json_path) as f:
            lines = f.read().splitlines()
    else:
        out = subprocess.run(
            ["cargo", "run", "--quiet", "--release", "--example", "hs_compare"],
            cwd=ROOT, check=True, capture_output=True, text=True,
        )
        lines = out.stdout.splitlines()
    records = [json.loads(line) for line in lines if line.strip()]
    return {r["number"]: r for r in records}


def rel_error(f: float, f_star: float | None) -> float | None:
    if f_star is None or not math.isfinite(f_star) or not math.isfinite(f):
        return None
    return abs(f - f_star) / max(1.0, abs(f_star))


def run_slsqp(p) -> dict:
    args = hs_problems.slsqp_arguments(p)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            r = scipy.optimize.minimize(**args)
        except Exception as e:  # a crash is a failure, recorded as such
            return {"status": f"exception: {type(e).__name__}", "success": False, "nit": 0,
                    "nfev": 0, "njev": 0, "f": math.nan, "violation": math.inf}
    x = np.asarray(r.x, dtype=float)
    return {
        "status": f"{r.status}: {r.message}",
        "success": bool(r.success),
        "nit": int(r.nit),
        "nfev": int(r.nfev),
        "njev": int(r.njev),
        "f": float(r.fun),
        "violation": float(hs_problems.violation(p, x)),
    }


def solved(success: bool, err: float | None, violation: float) -> bool:
    return success and err is not None and err <= TOL and violation <= TOL


def fmt(v, spec=".1e"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return format(v, spec)


def median(values):
    return statistics.median(values) if values else float("nan")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sqp-json", help="JSON lines of our solver (default: run the example)")
    args = ap.parse_args()

    ours = run_ours(args.sqp_json)
    rows = []
    for number in sorted(ours):
        o = ours[number]
        p = hs_problems.by_number(number)
        if p is None:
            continue
        s = run_slsqp(p)
        infeasible_set = 1000 < number < 2000
        s_err = rel_error(s["f"], o["f_star"])
        if infeasible_set:
            o_ok = o["status"] == "Infeasible"
            s_ok = (not s["success"]) and s["violation"] > TOL
        else:
            o_ok = solved(o["converged"], o["error"], o["violation"])
            s_ok = solved(s["success"], s_err, s["violation"])
        rows.append((number, o, s, s_err, o_ok, s_ok, infeasible_set))

    print(f"scipy {scipy.__version__}, numpy {np.__version__}; tolerance {TOL:g} on the relative "
          "objective error and on the violation.\n")
    print("| problem | n | ours: status | it | nf | ng | error | viol | SLSQP: status | it | nf | ng "
          "| error | viol |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for number, o, s, s_err, o_ok, s_ok, _ in rows:
        o_status = ("ok " if o_ok else "**fail** ") + o["status"]
        s_status = ("ok " if s_ok else "**fail** ") + s["status"].split(":")[0]
        print(f"| {o['name']} | {o['n']} | {o_status} | {o['iterations']} | {o['fevals']} | "
              f"{o['gevals']} | {fmt(o['error'])} | {fmt(o['violation'])} | {s_status} | "
              f"{s['nit']} | {s['nfev']} | {s['njev']} | {fmt(s_err)} | {fmt(s['violation'])} |")

    main_rows = [r for r in rows if not r[6]]
    inf_rows = [r for r in rows if r[6]]
    o_solved = sum(r[4] for r in main_rows)
    s_solved = sum(r[5] for r in main_rows)
    both = [r for r in main_rows if r[4] and r[5]]
    only_s = [r[1]["name"] for r in main_rows if r[5] and not r[4]]
    only_o = [r[1]["name"] for r in main_rows if r[4] and not r[5]]
    print()
    print(f"Solved (feasible problems): ours {o_solved} / {len(main_rows)}, "
          f"SLSQP {s_solved} / {len(main_rows)}.")
    print(f"Solved by SLSQP only: {', '.join(only_s) or 'none'}; "
          f"by ours only: {', '.join(only_o) or 'none'}.")
    if inf_rows:
        print(f"Infeasible problems reported as such: ours {sum(r[4] for r in inf_rows)} / "
              f"{len(inf_rows)}, SLSQP (failure with violation > tol) "
              f"{sum(r[5] for r in inf_rows)} / {len(inf_rows)}.")
    if both:
        print(f"Median over the {len(both)} problems both solve: function evaluations ours "
              f"{median([r[1]['fevals'] for r in both])} vs SLSQP "
              f"{median([r[2]['nfev'] for r in both])}; gradient evaluations ours "
              f"{median([r[1]['gevals'] for r in both])} vs SLSQP "
              f"{median([r[2]['njev'] for r in both])}; iterations ours "
              f"{median([r[1]['iterations'] for r in both])} vs SLSQP "
              f"{median([r[2]['nit'] for r in both])}.")
        wins = sum(r[1]["fevals"] <= r[2]["nfev"] for r in both)
        print(f"Ours needs no more function evaluations than SLSQP on {wins} of {len(both)}.")


if __name__ == "__main__":
    main()
