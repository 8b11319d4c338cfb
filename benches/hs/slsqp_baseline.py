#!/usr/bin/env python3
"""Run scipy's SLSQP once from the standard start of every Hock-Schittkowski problem in
python/tests/hs_problems.py and count the problems it solves.

Solved means ``|f - f*| <= 1e-6 * max(1, |f*|)`` and constraint/bound violation ``<= 1e-6`` at
the returned point (whatever SLSQP's own success flag says). Settings: analytic gradients and
Jacobians, ``maxiter=500``, ``ftol=1e-10``.

Usage (from the repository root): ``python3 benches/hs/slsqp_baseline.py``
"""

from __future__ import annotations

import math
import pathlib
import sys
import warnings

import numpy as np
import scipy
from scipy.optimize import minimize

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "tests"))

import hs_problems  # noqa: E402


def main() -> int:
    solved = 0
    rows = []
    for p in hs_problems.PROBLEMS:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            with np.errstate(all="ignore"):
                try:
                    r = minimize(**hs_problems.slsqp_arguments(p))
                    x, f, nit, nfev, njev, msg = r.x, float(r.fun), r.nit, r.nfev, r.njev, r.message
                except Exception as exc:  # a failing evaluation counts as unsolved
                    x, f, nit, nfev, njev, msg = p.x0, math.nan, 0, 0, 0, f"exception: {exc}"
        viol = hs_problems.violation(p, x) if np.all(np.isfinite(x)) else math.inf
        err = abs(f - p.f_star) / max(1.0, abs(p.f_star)) if math.isfinite(f) else math.inf
        ok = err <= 1e-6 and viol <= 1e-6
        solved += ok
        rows.append((p.name, p.kind, ok, f, p.f_star, err, viol, nit, nfev, njev, str(msg)))
    print(f"scipy {scipy.__version__} SLSQP from x0 (maxiter=500, ftol=1e-10)")
    print(f"{'problem':8} {'kind':10} {'ok':3} {'f':>16} {'f*':>16} {'rel err':>8} "
          f"{'viol':>8} {'nit':>4} {'nfev':>5} {'njev':>5}  message")
    for name, kind, ok, f, fs, err, viol, nit, nfev, njev, msg in rows:
        print(f"{name:8} {kind:10} {'yes' if ok else 'no':3} {f:16.9g} {fs:16.9g} {err:8.1e} "
              f"{viol:8.1e} {nit:4d} {nfev:5d} {njev:5d}  {msg}")
    print(f"SLSQP solved {solved} of {len(rows)} problems to 1e-6 relative in f with violation "
          f"<= 1e-6")
    return 0


if __name__ == "__main__":
    sys.exit(main())
