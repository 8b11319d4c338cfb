#!/usr/bin/env python3
"""Check that the Rust (crates/hs-suite) and Python (python/tests/hs_problems.py) transcriptions
of the Hock-Schittkowski problems agree.

For every problem the Rust example ``hs_dump`` writes its data and f, gradient, constraints and
Jacobian at x0 and at three deterministic points inside the bounds; this script evaluates the
Python problem with the same number at the same points and compares everything to 1e-10
relative (``|a - b| <= 1e-10 * max(1, |a|, |b|)``). The data (n, counts, kind, x0, bounds,
x0_feasible, f_star, x_star) must agree too, and both sides must list the same problems.

Usage (from the repository root):
    python3 benches/hs/check_transcription.py            # builds and runs the Rust dump
    python3 benches/hs/check_transcription.py dump.json  # uses a saved dump

Exits with status 1 on any disagreement, printing each one.
"""

from __future__ import annotations

import json
import math
import pathlib
import subprocess
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "tests"))

import hs_problems  # noqa: E402

REL = 1e-10


def rust_dump(argv: list[str]) -> list[dict]:
    if len(argv) > 1:
        return json.loads(pathlib.Path(argv[1]).read_text())
    out = subprocess.run(
        ["cargo", "run", "-q", "-p", "semiactive-hs-suite", "--example", "hs_dump"],
        cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def as_float(v) -> float:
    if v is None:
        return math.nan
    if v == "inf":
        return math.inf
    if v == "-inf":
        return -math.inf
    return float(v)


def as_array(v) -> np.ndarray:
    return np.array([as_float(x) for x in v], dtype=float)


def compare(what: str, rust, py, errors: list[str]) -> None:
    a = np.atleast_1d(np.asarray(rust, dtype=float)).ravel()
    b = np.atleast_1d(np.asarray(py, dtype=float)).ravel()
    if a.shape != b.shape:
        errors.append(f"{what}: shape {a.shape} (Rust) vs {b.shape} (Python)")
        return
    for i, (x, y) in enumerate(zip(a, b)):
        if math.isnan(x) and math.isnan(y):
            continue
        if math.isinf(x) or math.isinf(y):
            if x != y:
                errors.append(f"{what}[{i}]: {x} (Rust) vs {y} (Python)")
            continue
        if not abs(x - y) <= REL * max(1.0, abs(x), abs(y)):
            errors.append(f"{what}[{i}]: {x!r} (Rust) vs {y!r} (Python)")


def check_problem(r: dict, p: hs_problems.Problem, errors: list[str]) -> None:
    name = f"{r['name']} ({r['number']})"
    for key in ("n", "num_eq", "num_ineq", "kind", "x0_feasible"):
        if r[key] != getattr(p, key):
            errors.append(f"{name} {key}: {r[key]} (Rust) vs {getattr(p, key)} (Python)")
    compare(f"{name} x0", as_array(r["x0"]), p.x0, errors)
    compare(f"{name} lower", as_array(r["lower"]), p.lower, errors)
    compare(f"{name} upper", as_array(r["upper"]), p.upper, errors)
    compare(f"{name} f_star", as_float(r["f_star"]), p.f_star, errors)
    if (r["x_star"] is None) != (p.x_star is None):
        errors.append(f"{name} x_star: present on one side only")
    elif r["x_star"] is not None:
        compare(f"{name} x_star", as_array(r["x_star"]), p.x_star, errors)
    for k, pt in enumerate(r["points"]):
        x = as_array(pt["x"])
        where = f"{name} point {k}"
        compare(f"{where} f", as_float(pt["f"]), p.fun(x), errors)
        compare(f"{where} gradient", as_array(pt["g"]), p.grad(x), errors)
        c = np.concatenate([p.eq_cons(x), p.ineq_cons(x)])
        compare(f"{where} constraints", as_array(pt["c"]), c, errors)
        jac = np.vstack([p.eq_jac(x).reshape(p.num_eq, p.n), p.ineq_jac(x).reshape(p.num_ineq, p.n)])
        compare(f"{where} jacobian", as_array(pt["jac"]), jac, errors)


def main(argv: list[str]) -> int:
    dump = rust_dump(argv)
    errors: list[str] = []
    python_all = hs_problems.PROBLEMS + hs_problems.INFEASIBLE + hs_problems.HARD_LINEARISATION
    rust_numbers = [r["number"] for r in dump]
    python_numbers = [p.number for p in python_all]
    if rust_numbers != python_numbers:
        errors.append(f"problem lists differ: Rust {rust_numbers} vs Python {python_numbers}")
    checked = 0
    for r in dump:
        p = hs_problems.by_number(r["number"])
        if p is None:
            continue
        check_problem(r, p, errors)
        checked += 1
    for e in errors:
        print("DISAGREE", e)
    evaluations = sum(len(r["points"]) for r in dump)
    print(f"{checked} problems, {evaluations} evaluation points compared to {REL:g} relative: "
          f"{len(errors)} disagreements")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
