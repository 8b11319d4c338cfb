"""Hock-Schittkowski test problems in pure Python + numpy.

The same problems, numbering and conventions as the Rust crate ``semiactive-hs-suite``
(``crates/hs-suite``): minimise ``fun(x)`` subject to ``eq_cons(x) == 0``, ``ineq_cons(x) >= 0``
(scipy's convention) and ``lower <= x <= upper`` (``-inf``/``inf`` where there is no bound).
Every problem is transcribed by hand from the published definitions (Hock & Schittkowski 1981,
"Test Examples for Nonlinear Programming Codes", LNEMS 187; Schittkowski 1987, "More Test
Examples for Nonlinear Programming Codes", LNEMS 282). The Rust crate's doc comments and
``notes`` fields record the sources of ``f_star``/``x_star`` and every discrepancy found.

``benches/hs/check_transcription.py`` checks that this module and the Rust crate agree to
1e-10 (relative) at ``x0`` and at three deterministic points per problem.

Where ``f_star``/``x_star`` are not the published ones (see the Rust notes for the evidence):
HS105 (published f* = 1138.416240 is not attained with the published data; recomputed
1136.307303574), HS106 (published 7049.330923; recomputed optimum 7049.248020508), HS116
(published 97.588409; recomputed 97.58750955807), HS119 (published x5* = 1.126991 is a typo for
1.269906). HS53's objective is HS51's. HS13's x* is a cusp without KKT multipliers.

Extra sets: ``INFEASIBLE`` (numbers 1001-1006, ``f_star`` NaN, ``x_star`` the least-violation
point) and ``HARD_LINEARISATION`` (2001-2002, feasible, but the linearised constraints at ``x0``
are inconsistent).

Usage::

    from hs_problems import PROBLEMS, by_number, slsqp_arguments
    p = by_number(71)
    res = scipy.optimize.minimize(**slsqp_arguments(p))
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, List, Optional

import numpy as np

INF = math.inf
SQRT2 = math.sqrt(2.0)
SQRT3 = math.sqrt(3.0)

Vec = np.ndarray
Fn = Callable[[Vec], Vec]


@dataclass
class Problem:
    """One test problem (see the module docstring for the conventions)."""

    number: int
    name: str
    kind: str  # "equality" | "inequality" | "mixed" | "bound-only"
    n: int
    x0: Vec
    lower: Vec
    upper: Vec
    f_star: float
    x_star: Optional[Vec]
    fun: Callable[[Vec], float]
    grad: Fn
    num_eq: int
    num_ineq: int
    eq_cons: Fn
    eq_jac: Fn
    ineq_cons: Fn
    ineq_jac: Fn
    x0_feasible: bool
    notes: str = ""
    extra: dict = field(default_factory=dict)


def _arr(v) -> Vec:
    return np.asarray(v, dtype=float)


def _none(n: int):
    """Empty constraint function and Jacobian for a problem with n variables."""
    return (lambda x: np.zeros(0)), (lambda x: np.zeros((0, n)))


PROBLEMS: List[Problem] = []
INFEASIBLE: List[Problem] = []
HARD_LINEARISATION: List[Problem] = []


def _add(number, name, kind, x0, lower, upper, f_star, x_star, fun, grad,
         eq=None, eq_jac=None, ineq=None, ineq_jac=None, num_eq=0, num_ineq=0,
         x0_feasible=True, notes="", into=None):
    n = len(x0)
    e0, ej0 = _none(n)
    (PROBLEMS if into is None else into).append(Problem(
        number=number, name=name, kind=kind, n=n, x0=_arr(x0), lower=_arr(lower),
        upper=_arr(upper), f_star=float(f_star),
        x_star=None if x_star is None else _arr(x_star),
        fun=lambda x, f=fun: float(f(np.asarray(x, dtype=float))),
        grad=lambda x, g=grad: _arr(g(np.asarray(x, dtype=float))),
        num_eq=num_eq, num_ineq=num_ineq,
        eq_cons=(lambda x, c=eq: _arr(c(np.asarray(x, dtype=float)))) if eq else e0,
        eq_jac=(lambda x, j=eq_jac: _arr(j(np.asarray(x, dtype=float))).reshape(num_eq, n))
        if eq else ej0,
        ineq_cons=(lambda x, c=ineq: _arr(c(np.asarray(x, dtype=float)))) if ineq else e0,
        ineq_jac=(lambda x, j=ineq_jac: _arr(j(np.asarray(x, dtype=float))).reshape(num_ineq, n))
        if ineq else ej0,
        x0_feasible=x0_feasible, notes=notes))


# ---------------------------------------------------------------------------------------------
# Rosenbrock-type objective shared by HS1, HS2, HS15-HS20.
def _rosen(x):
    return 100.0 * (x[1] - x[0] ** 2) ** 2 + (1.0 - x[0]) ** 2


def _rosen_g(x):
    return [-400.0 * x[0] * (x[1] - x[0] ** 2) - 2.0 * (1.0 - x[0]), 200.0 * (x[1] - x[0] ** 2)]


# HS1
_add(1, "HS1", "bound-only", [-2.0, 1.0], [-INF, -1.5], [INF, INF], 0.0, [1.0, 1.0],
     _rosen, _rosen_g)

# HS2
_hs2_a = math.sqrt(598.0 / 1200.0)
_hs2_x1 = 2.0 * _hs2_a * math.cos(math.acos(1.0 / (400.0 * _hs2_a ** 3)) / 3.0)
_add(2, "HS2", "bound-only", [-2.0, 1.0], [-INF, 1.5], [INF, INF], 0.0504261879,
     [_hs2_x1, 1.5], _rosen, _rosen_g, x0_feasible=False)

# HS3
_add(3, "HS3", "bound-only", [10.0, 1.0], [-INF, 0.0], [INF, INF], 0.0, [0.0, 0.0],
     lambda x: x[1] + 1e-5 * (x[1] - x[0]) ** 2,
     lambda x: [-2e-5 * (x[1] - x[0]), 1.0 + 2e-5 * (x[1] - x[0])])

# HS4
_add(4, "HS4", "bound-only", [1.125, 0.125], [1.0, 0.0], [INF, INF], 8.0 / 3.0, [1.0, 0.0],
     lambda x: (x[0] + 1.0) ** 3 / 3.0 + x[1], lambda x: [(x[0] + 1.0) ** 2, 1.0])

# HS5
_add(5, "HS5", "bound-only", [0.0, 0.0], [-1.5, -3.0], [4.0, 3.0],
     -SQRT3 / 2.0 - math.pi / 3.0, [0.5 - math.pi / 3.0, -0.5 - math.pi / 3.0],
     lambda x: math.sin(x[0] + x[1]) + (x[0] - x[1]) ** 2 - 1.5 * x[0] + 2.5 * x[1] + 1.0,
     lambda x: [math.cos(x[0] + x[1]) + 2.0 * (x[0] - x[1]) - 1.5,
                math.cos(x[0] + x[1]) - 2.0 * (x[0] - x[1]) + 2.5])

# HS6
_add(6, "HS6", "equality", [-1.2, 1.0], [-INF] * 2, [INF] * 2, 0.0, [1.0, 1.0],
     lambda x: (1.0 - x[0]) ** 2, lambda x: [-2.0 * (1.0 - x[0]), 0.0],
     eq=lambda x: [10.0 * (x[1] - x[0] ** 2)], eq_jac=lambda x: [[-20.0 * x[0], 10.0]],
     num_eq=1, x0_feasible=False)

# HS7
_add(7, "HS7", "equality", [2.0, 2.0], [-INF] * 2, [INF] * 2, -SQRT3, [0.0, SQRT3],
     lambda x: math.log(1.0 + x[0] ** 2) - x[1],
     lambda x: [2.0 * x[0] / (1.0 + x[0] ** 2), -1.0],
     eq=lambda x: [(1.0 + x[0] ** 2) ** 2 + x[1] ** 2 - 4.0],
     eq_jac=lambda x: [[4.0 * x[0] * (1.0 + x[0] ** 2), 2.0 * x[1]]], num_eq=1,
     x0_feasible=False)

# HS10
_add(10, "HS10", "inequality", [-10.0, 10.0], [-INF] * 2, [INF] * 2, -1.0, [0.0, 1.0],
     lambda x: x[0] - x[1], lambda x: [1.0, -1.0],
     ineq=lambda x: [-3.0 * x[0] ** 2 + 2.0 * x[0] * x[1] - x[1] ** 2 + 1.0],
     ineq_jac=lambda x: [[-6.0 * x[0] + 2.0 * x[1], 2.0 * x[0] - 2.0 * x[1]]], num_ineq=1,
     x0_feasible=False)

# HS11: x1* is the real root of 2 t^3 + t - 5 = 0 (stationarity of (t-5)^2 + t^4 on x2 = t^2).
_hs11_t = 1.2
for _ in range(60):
    _hs11_t -= (2.0 * _hs11_t ** 3 + _hs11_t - 5.0) / (6.0 * _hs11_t ** 2 + 1.0)
_add(11, "HS11", "inequality", [4.9, 0.1], [-INF] * 2, [INF] * 2, -8.498464223,
     [_hs11_t, _hs11_t ** 2],
     lambda x: (x[0] - 5.0) ** 2 + x[1] ** 2 - 25.0, lambda x: [2.0 * (x[0] - 5.0), 2.0 * x[1]],
     ineq=lambda x: [-x[0] ** 2 + x[1]], ineq_jac=lambda x: [[-2.0 * x[0], 1.0]], num_ineq=1,
     x0_feasible=False)

# HS12
_add(12, "HS12", "inequality", [0.0, 0.0], [-INF] * 2, [INF] * 2, -30.0, [2.0, 3.0],
     lambda x: 0.5 * x[0] ** 2 + x[1] ** 2 - x[0] * x[1] - 7.0 * x[0] - 7.0 * x[1],
     lambda x: [x[0] - x[1] - 7.0, 2.0 * x[1] - x[0] - 7.0],
     ineq=lambda x: [25.0 - 4.0 * x[0] ** 2 - x[1] ** 2],
     ineq_jac=lambda x: [[-8.0 * x[0], -2.0 * x[1]]], num_ineq=1)

# HS13
_add(13, "HS13", "inequality", [-2.0, -2.0], [0.0, 0.0], [INF, INF], 1.0, [1.0, 0.0],
     lambda x: (x[0] - 2.0) ** 2 + x[1] ** 2, lambda x: [2.0 * (x[0] - 2.0), 2.0 * x[1]],
     ineq=lambda x: [(1.0 - x[0]) ** 3 - x[1]],
     ineq_jac=lambda x: [[-3.0 * (1.0 - x[0]) ** 2, -1.0]], num_ineq=1, x0_feasible=False)

# HS14
_add(14, "HS14", "mixed", [2.0, 2.0], [-INF] * 2, [INF] * 2, 9.0 - 23.0 * math.sqrt(7.0) / 8.0,
     [0.5 * (math.sqrt(7.0) - 1.0), 0.25 * (math.sqrt(7.0) + 1.0)],
     lambda x: (x[0] - 2.0) ** 2 + (x[1] - 1.0) ** 2,
     lambda x: [2.0 * (x[0] - 2.0), 2.0 * (x[1] - 1.0)],
     eq=lambda x: [x[0] - 2.0 * x[1] + 1.0], eq_jac=lambda x: [[1.0, -2.0]], num_eq=1,
     ineq=lambda x: [-0.25 * x[0] ** 2 - x[1] ** 2 + 1.0],
     ineq_jac=lambda x: [[-0.5 * x[0], -2.0 * x[1]]], num_ineq=1, x0_feasible=False)

# HS15
_add(15, "HS15", "inequality", [-2.0, 1.0], [-INF, -INF], [0.5, INF], 306.5, [0.5, 2.0],
     _rosen, _rosen_g,
     ineq=lambda x: [x[0] * x[1] - 1.0, x[0] + x[1] ** 2],
     ineq_jac=lambda x: [[x[1], x[0]], [1.0, 2.0 * x[1]]], num_ineq=2, x0_feasible=False)

# HS16
_add(16, "HS16", "inequality", [-2.0, 1.0], [-0.5, -INF], [0.5, 1.0], 0.25, [0.5, 0.25],
     _rosen, _rosen_g,
     ineq=lambda x: [x[0] + x[1] ** 2, x[0] ** 2 + x[1]],
     ineq_jac=lambda x: [[1.0, 2.0 * x[1]], [2.0 * x[0], 1.0]], num_ineq=2, x0_feasible=False)

# HS17
_add(17, "HS17", "inequality", [-2.0, 1.0], [-0.5, -INF], [0.5, 1.0], 1.0, [0.0, 0.0],
     _rosen, _rosen_g,
     ineq=lambda x: [x[1] ** 2 - x[0], x[0] ** 2 - x[1]],
     ineq_jac=lambda x: [[-1.0, 2.0 * x[1]], [2.0 * x[0], -1.0]], num_ineq=2,
     x0_feasible=False)

# HS18
_add(18, "HS18", "inequality", [2.0, 2.0], [2.0, 0.0], [50.0, 50.0], 5.0,
     [math.sqrt(250.0), math.sqrt(2.5)],
     lambda x: 0.01 * x[0] ** 2 + x[1] ** 2, lambda x: [0.02 * x[0], 2.0 * x[1]],
     ineq=lambda x: [x[0] * x[1] - 25.0, x[0] ** 2 + x[1] ** 2 - 25.0],
     ineq_jac=lambda x: [[x[1], x[0]], [2.0 * x[0], 2.0 * x[1]]], num_ineq=2,
     x0_feasible=False)

# HS19: x* as published (x1 = 14.095, x2 = 5 - sqrt(100 - 9.095^2)).
_add(19, "HS19", "inequality", [20.1, 5.84], [13.0, 0.0], [100.0, 100.0], -6961.81381,
     [14.095, 5.0 - math.sqrt(100.0 - 9.095 ** 2)],
     lambda x: (x[0] - 10.0) ** 3 + (x[1] - 20.0) ** 3,
     lambda x: [3.0 * (x[0] - 10.0) ** 2, 3.0 * (x[1] - 20.0) ** 2],
     ineq=lambda x: [(x[0] - 5.0) ** 2 + (x[1] - 5.0) ** 2 - 100.0,
                     -(x[1] - 5.0) ** 2 - (x[0] - 6.0) ** 2 + 82.81],
     ineq_jac=lambda x: [[2.0 * (x[0] - 5.0), 2.0 * (x[1] - 5.0)],
                         [-2.0 * (x[0] - 6.0), -2.0 * (x[1] - 5.0)]], num_ineq=2,
     x0_feasible=False)

# HS20
_add(20, "HS20", "inequality", [-2.0, 1.0], [-0.5, -INF], [0.5, INF], 81.5 - 25.0 * SQRT3,
     [0.5, 0.5 * SQRT3], _rosen, _rosen_g,
     ineq=lambda x: [x[0] + x[1] ** 2, x[0] ** 2 + x[1], x[0] ** 2 + x[1] ** 2 - 1.0],
     ineq_jac=lambda x: [[1.0, 2.0 * x[1]], [2.0 * x[0], 1.0], [2.0 * x[0], 2.0 * x[1]]],
     num_ineq=3, x0_feasible=False)

# HS21
_add(21, "HS21", "inequality", [-1.0, -1.0], [2.0, -50.0], [50.0, 50.0], -99.96, [2.0, 0.0],
     lambda x: 0.01 * x[0] ** 2 + x[1] ** 2 - 100.0, lambda x: [0.02 * x[0], 2.0 * x[1]],
     ineq=lambda x: [10.0 * x[0] - x[1] - 10.0], ineq_jac=lambda x: [[10.0, -1.0]],
     num_ineq=1, x0_feasible=False)

# HS22
_add(22, "HS22", "inequality", [2.0, 2.0], [-INF] * 2, [INF] * 2, 1.0, [1.0, 1.0],
     lambda x: (x[0] - 2.0) ** 2 + (x[1] - 1.0) ** 2,
     lambda x: [2.0 * (x[0] - 2.0), 2.0 * (x[1] - 1.0)],
     ineq=lambda x: [-x[0] - x[1] + 2.0, -x[0] ** 2 + x[1]],
     ineq_jac=lambda x: [[-1.0, -1.0], [-2.0 * x[0], 1.0]], num_ineq=2, x0_feasible=False)

# HS23
_add(23, "HS23", "inequality", [3.0, 1.0], [-50.0, -50.0], [50.0, 50.0], 2.0, [1.0, 1.0],
     lambda x: x[0] ** 2 + x[1] ** 2, lambda x: [2.0 * x[0], 2.0 * x[1]],
     ineq=lambda x: [x[0] + x[1] - 1.0, x[0] ** 2 + x[1] ** 2 - 1.0,
                     9.0 * x[0] ** 2 + x[1] ** 2 - 9.0, x[0] ** 2 - x[1], x[1] ** 2 - x[0]],
     ineq_jac=lambda x: [[1.0, 1.0], [2.0 * x[0], 2.0 * x[1]], [18.0 * x[0], 2.0 * x[1]],
                         [2.0 * x[0], -1.0], [-1.0, 2.0 * x[1]]], num_ineq=5,
     x0_feasible=False)

# HS24
_add(24, "HS24", "inequality", [1.0, 0.5], [0.0, 0.0], [INF, INF], -1.0, [3.0, SQRT3],
     lambda x: ((x[0] - 3.0) ** 2 - 9.0) * x[1] ** 3 / (27.0 * SQRT3),
     lambda x: [2.0 * (x[0] - 3.0) * x[1] ** 3 / (27.0 * SQRT3),
                3.0 * ((x[0] - 3.0) ** 2 - 9.0) * x[1] ** 2 / (27.0 * SQRT3)],
     ineq=lambda x: [x[0] / SQRT3 - x[1], x[0] + SQRT3 * x[1], -x[0] - SQRT3 * x[1] + 6.0],
     ineq_jac=lambda x: [[1.0 / SQRT3, -1.0], [1.0, SQRT3], [-1.0, -SQRT3]], num_ineq=3)

# HS25
_hs25_i = np.arange(1, 100, dtype=float)
_hs25_u = 25.0 + (-50.0 * np.log(0.01 * _hs25_i)) ** (2.0 / 3.0)


def _hs25_parts(x):
    d = _hs25_u - x[1]
    t = d ** x[2]
    e = np.exp(-t / x[0])
    r = -0.01 * _hs25_i + e
    return d, t, e, r


def _hs25_f(x):
    _, _, _, r = _hs25_parts(x)
    return float(np.sum(r * r))


def _hs25_g(x):
    d, t, e, r = _hs25_parts(x)
    dr1 = e * t / x[0] ** 2
    dr2 = e * x[2] * d ** (x[2] - 1.0) / x[0]
    dr3 = -e * t * np.log(d) / x[0]
    return [2.0 * np.sum(r * dr1), 2.0 * np.sum(r * dr2), 2.0 * np.sum(r * dr3)]


_add(25, "HS25", "bound-only", [100.0, 12.5, 3.0], [0.1, 0.0, 0.0], [100.0, 25.6, 5.0], 0.0,
     [50.0, 25.0, 1.5], _hs25_f, _hs25_g)

# HS26
_add(26, "HS26", "equality", [-2.6, 2.0, 2.0], [-INF] * 3, [INF] * 3, 0.0, [1.0, 1.0, 1.0],
     lambda x: (x[0] - x[1]) ** 2 + (x[1] - x[2]) ** 4,
     lambda x: [2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]) + 4.0 * (x[1] - x[2]) ** 3,
                -4.0 * (x[1] - x[2]) ** 3],
     eq=lambda x: [(1.0 + x[1] ** 2) * x[0] + x[2] ** 4 - 3.0],
     eq_jac=lambda x: [[1.0 + x[1] ** 2, 2.0 * x[0] * x[1], 4.0 * x[2] ** 3]], num_eq=1)

# HS27
_add(27, "HS27", "equality", [2.0, 2.0, 2.0], [-INF] * 3, [INF] * 3, 0.04, [-1.0, 1.0, 0.0],
     lambda x: 0.01 * (x[0] - 1.0) ** 2 + (x[1] - x[0] ** 2) ** 2,
     lambda x: [0.02 * (x[0] - 1.0) - 4.0 * x[0] * (x[1] - x[0] ** 2),
                2.0 * (x[1] - x[0] ** 2), 0.0],
     eq=lambda x: [x[0] + x[2] ** 2 + 1.0], eq_jac=lambda x: [[1.0, 0.0, 2.0 * x[2]]],
     num_eq=1, x0_feasible=False)

# HS28
_add(28, "HS28", "equality", [-4.0, 1.0, 1.0], [-INF] * 3, [INF] * 3, 0.0, [0.5, -0.5, 0.5],
     lambda x: (x[0] + x[1]) ** 2 + (x[1] + x[2]) ** 2,
     lambda x: [2.0 * (x[0] + x[1]), 2.0 * (x[0] + x[1]) + 2.0 * (x[1] + x[2]),
                2.0 * (x[1] + x[2])],
     eq=lambda x: [x[0] + 2.0 * x[1] + 3.0 * x[2] - 1.0],
     eq_jac=lambda x: [[1.0, 2.0, 3.0]], num_eq=1)

# HS29
_add(29, "HS29", "inequality", [1.0, 1.0, 1.0], [-INF] * 3, [INF] * 3, -16.0 * SQRT2,
     [4.0, 2.0 * SQRT2, 2.0],
     lambda x: -x[0] * x[1] * x[2],
     lambda x: [-x[1] * x[2], -x[0] * x[2], -x[0] * x[1]],
     ineq=lambda x: [-x[0] ** 2 - 2.0 * x[1] ** 2 - 4.0 * x[2] ** 2 + 48.0],
     ineq_jac=lambda x: [[-2.0 * x[0], -4.0 * x[1], -8.0 * x[2]]], num_ineq=1)

# HS30
_add(30, "HS30", "inequality", [1.0, 1.0, 1.0], [1.0, -10.0, -10.0], [10.0, 10.0, 10.0], 1.0,
     [1.0, 0.0, 0.0],
     lambda x: x[0] ** 2 + x[1] ** 2 + x[2] ** 2, lambda x: [2.0 * x[0], 2.0 * x[1], 2.0 * x[2]],
     ineq=lambda x: [x[0] ** 2 + x[1] ** 2 - 1.0],
     ineq_jac=lambda x: [[2.0 * x[0], 2.0 * x[1], 0.0]], num_ineq=1)

# HS31
_add(31, "HS31", "inequality", [1.0, 1.0, 1.0], [-10.0, 1.0, -10.0], [10.0, 10.0, 1.0], 6.0,
     [1.0 / SQRT3, SQRT3, 0.0],
     lambda x: 9.0 * x[0] ** 2 + x[1] ** 2 + 9.0 * x[2] ** 2,
     lambda x: [18.0 * x[0], 2.0 * x[1], 18.0 * x[2]],
     ineq=lambda x: [x[0] * x[1] - 1.0], ineq_jac=lambda x: [[x[1], x[0], 0.0]], num_ineq=1)

# HS32
_add(32, "HS32", "mixed", [0.1, 0.7, 0.2], [0.0] * 3, [INF] * 3, 1.0, [0.0, 0.0, 1.0],
     lambda x: (x[0] + 3.0 * x[1] + x[2]) ** 2 + 4.0 * (x[0] - x[1]) ** 2,
     lambda x: [2.0 * (x[0] + 3.0 * x[1] + x[2]) + 8.0 * (x[0] - x[1]),
                6.0 * (x[0] + 3.0 * x[1] + x[2]) - 8.0 * (x[0] - x[1]),
                2.0 * (x[0] + 3.0 * x[1] + x[2])],
     eq=lambda x: [1.0 - x[0] - x[1] - x[2]], eq_jac=lambda x: [[-1.0, -1.0, -1.0]], num_eq=1,
     ineq=lambda x: [6.0 * x[1] + 4.0 * x[2] - x[0] ** 3 - 3.0],
     ineq_jac=lambda x: [[-3.0 * x[0] ** 2, 6.0, 4.0]], num_ineq=1)

# HS33
_add(33, "HS33", "inequality", [0.0, 0.0, 3.0], [0.0] * 3, [INF, INF, 5.0], SQRT2 - 6.0,
     [0.0, SQRT2, SQRT2],
     lambda x: (x[0] - 1.0) * (x[0] - 2.0) * (x[0] - 3.0) + x[2],
     lambda x: [3.0 * x[0] ** 2 - 12.0 * x[0] + 11.0, 0.0, 1.0],
     ineq=lambda x: [x[2] ** 2 - x[0] ** 2 - x[1] ** 2, x[0] ** 2 + x[1] ** 2 + x[2] ** 2 - 4.0],
     ineq_jac=lambda x: [[-2.0 * x[0], -2.0 * x[1], 2.0 * x[2]],
                         [2.0 * x[0], 2.0 * x[1], 2.0 * x[2]]], num_ineq=2)

# HS34
_add(34, "HS34", "inequality", [0.0, 1.05, 2.9], [0.0] * 3, [100.0, 100.0, 10.0],
     -math.log(math.log(10.0)), [math.log(math.log(10.0)), math.log(10.0), 10.0],
     lambda x: -x[0], lambda x: [-1.0, 0.0, 0.0],
     ineq=lambda x: [x[1] - math.exp(x[0]), x[2] - math.exp(x[1])],
     ineq_jac=lambda x: [[-math.exp(x[0]), 1.0, 0.0], [0.0, -math.exp(x[1]), 1.0]],
     num_ineq=2)

# HS35
_add(35, "HS35", "inequality", [0.5, 0.5, 0.5], [0.0] * 3, [INF] * 3, 1.0 / 9.0,
     [4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0],
     lambda x: 9.0 - 8.0 * x[0] - 6.0 * x[1] - 4.0 * x[2] + 2.0 * x[0] ** 2 + 2.0 * x[1] ** 2
     + x[2] ** 2 + 2.0 * x[0] * x[1] + 2.0 * x[0] * x[2],
     lambda x: [-8.0 + 4.0 * x[0] + 2.0 * x[1] + 2.0 * x[2], -6.0 + 4.0 * x[1] + 2.0 * x[0],
                -4.0 + 2.0 * x[2] + 2.0 * x[0]],
     ineq=lambda x: [3.0 - x[0] - x[1] - 2.0 * x[2]],
     ineq_jac=lambda x: [[-1.0, -1.0, -2.0]], num_ineq=1)


# HS38 (Colville 4)
def _hs38_f(x):
    return (100.0 * (x[1] - x[0] ** 2) ** 2 + (1.0 - x[0]) ** 2 + 90.0 * (x[3] - x[2] ** 2) ** 2
            + (1.0 - x[2]) ** 2 + 10.1 * ((x[1] - 1.0) ** 2 + (x[3] - 1.0) ** 2)
            + 19.8 * (x[1] - 1.0) * (x[3] - 1.0))


def _hs38_g(x):
    return [-400.0 * x[0] * (x[1] - x[0] ** 2) - 2.0 * (1.0 - x[0]),
            200.0 * (x[1] - x[0] ** 2) + 20.2 * (x[1] - 1.0) + 19.8 * (x[3] - 1.0),
            -360.0 * x[2] * (x[3] - x[2] ** 2) - 2.0 * (1.0 - x[2]),
            180.0 * (x[3] - x[2] ** 2) + 20.2 * (x[3] - 1.0) + 19.8 * (x[1] - 1.0)]


_add(38, "HS38", "bound-only", [-3.0, -1.0, -3.0, -1.0], [-10.0] * 4, [10.0] * 4, 0.0,
     [1.0] * 4, _hs38_f, _hs38_g)

# HS39
_add(39, "HS39", "equality", [2.0] * 4, [-INF] * 4, [INF] * 4, -1.0, [1.0, 1.0, 0.0, 0.0],
     lambda x: -x[0], lambda x: [-1.0, 0.0, 0.0, 0.0],
     eq=lambda x: [x[1] - x[0] ** 3 - x[2] ** 2, x[0] ** 2 - x[1] - x[3] ** 2],
     eq_jac=lambda x: [[-3.0 * x[0] ** 2, 1.0, -2.0 * x[2], 0.0],
                       [2.0 * x[0], -1.0, 0.0, -2.0 * x[3]]], num_eq=2, x0_feasible=False)

# HS40
_add(40, "HS40", "equality", [0.8] * 4, [-INF] * 4, [INF] * 4, -0.25,
     [2.0 ** (-1.0 / 3.0), 2.0 ** (-0.5), 2.0 ** (-11.0 / 12.0), 2.0 ** (-0.25)],
     lambda x: -x[0] * x[1] * x[2] * x[3],
     lambda x: [-x[1] * x[2] * x[3], -x[0] * x[2] * x[3], -x[0] * x[1] * x[3],
                -x[0] * x[1] * x[2]],
     eq=lambda x: [x[0] ** 3 + x[1] ** 2 - 1.0, x[0] ** 2 * x[3] - x[2], x[3] ** 2 - x[1]],
     eq_jac=lambda x: [[3.0 * x[0] ** 2, 2.0 * x[1], 0.0, 0.0],
                       [2.0 * x[0] * x[3], 0.0, -1.0, x[0] ** 2],
                       [0.0, -1.0, 0.0, 2.0 * x[3]]], num_eq=3, x0_feasible=False)

# HS42
_add(42, "HS42", "equality", [1.0] * 4, [-INF] * 4, [INF] * 4, 28.0 - 10.0 * SQRT2,
     [2.0, 2.0, 0.6 * SQRT2, 0.8 * SQRT2],
     lambda x: (x[0] - 1.0) ** 2 + (x[1] - 2.0) ** 2 + (x[2] - 3.0) ** 2 + (x[3] - 4.0) ** 2,
     lambda x: [2.0 * (x[0] - 1.0), 2.0 * (x[1] - 2.0), 2.0 * (x[2] - 3.0), 2.0 * (x[3] - 4.0)],
     eq=lambda x: [x[0] - 2.0, x[2] ** 2 + x[3] ** 2 - 2.0],
     eq_jac=lambda x: [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 2.0 * x[2], 2.0 * x[3]]], num_eq=2,
     x0_feasible=False)

# HS43 (Rosen-Suzuki)
_add(43, "HS43", "inequality", [0.0] * 4, [-INF] * 4, [INF] * 4, -44.0, [0.0, 1.0, 2.0, -1.0],
     lambda x: x[0] ** 2 + x[1] ** 2 + 2.0 * x[2] ** 2 + x[3] ** 2 - 5.0 * x[0] - 5.0 * x[1]
     - 21.0 * x[2] + 7.0 * x[3],
     lambda x: [2.0 * x[0] - 5.0, 2.0 * x[1] - 5.0, 4.0 * x[2] - 21.0, 2.0 * x[3] + 7.0],
     ineq=lambda x: [
         8.0 - x[0] ** 2 - x[1] ** 2 - x[2] ** 2 - x[3] ** 2 - x[0] + x[1] - x[2] + x[3],
         10.0 - x[0] ** 2 - 2.0 * x[1] ** 2 - x[2] ** 2 - 2.0 * x[3] ** 2 + x[0] + x[3],
         5.0 - 2.0 * x[0] ** 2 - x[1] ** 2 - x[2] ** 2 - 2.0 * x[0] + x[1] + x[3]],
     ineq_jac=lambda x: [
         [-2.0 * x[0] - 1.0, -2.0 * x[1] + 1.0, -2.0 * x[2] - 1.0, -2.0 * x[3] + 1.0],
         [-2.0 * x[0] + 1.0, -4.0 * x[1], -2.0 * x[2], -4.0 * x[3] + 1.0],
         [-4.0 * x[0] - 2.0, -2.0 * x[1] + 1.0, -2.0 * x[2], 1.0]], num_ineq=3)


# HS45
def _hs45_g(x):
    return [-np.prod(np.delete(x, i)) / 120.0 for i in range(5)]


_add(45, "HS45", "bound-only", [2.0] * 5, [0.0] * 5, [1.0, 2.0, 3.0, 4.0, 5.0], 1.0,
     [1.0, 2.0, 3.0, 4.0, 5.0],
     lambda x: 2.0 - np.prod(x) / 120.0, _hs45_g, x0_feasible=False)

# HS46
_add(46, "HS46", "equality", [0.5 * SQRT2, 1.75, 0.5, 2.0, 2.0], [-INF] * 5, [INF] * 5, 0.0,
     [1.0] * 5,
     lambda x: (x[0] - x[1]) ** 2 + (x[2] - 1.0) ** 2 + (x[3] - 1.0) ** 4 + (x[4] - 1.0) ** 6,
     lambda x: [2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]), 2.0 * (x[2] - 1.0),
                4.0 * (x[3] - 1.0) ** 3, 6.0 * (x[4] - 1.0) ** 5],
     eq=lambda x: [x[0] ** 2 * x[3] + math.sin(x[3] - x[4]) - 1.0,
                   x[1] + x[2] ** 4 * x[3] ** 2 - 2.0],
     eq_jac=lambda x: [[2.0 * x[0] * x[3], 0.0, 0.0, x[0] ** 2 + math.cos(x[3] - x[4]),
                        -math.cos(x[3] - x[4])],
                       [0.0, 1.0, 4.0 * x[2] ** 3 * x[3] ** 2, 2.0 * x[2] ** 4 * x[3], 0.0]],
     num_eq=2)

# HS47
_add(47, "HS47", "equality", [2.0, SQRT2, -1.0, 2.0 - SQRT2, 0.5], [-INF] * 5, [INF] * 5, 0.0,
     [1.0] * 5,
     lambda x: (x[0] - x[1]) ** 2 + (x[1] - x[2]) ** 3 + (x[2] - x[3]) ** 4 + (x[3] - x[4]) ** 4,
     lambda x: [2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]) + 3.0 * (x[1] - x[2]) ** 2,
                -3.0 * (x[1] - x[2]) ** 2 + 4.0 * (x[2] - x[3]) ** 3,
                -4.0 * (x[2] - x[3]) ** 3 + 4.0 * (x[3] - x[4]) ** 3, -4.0 * (x[3] - x[4]) ** 3],
     eq=lambda x: [x[0] + x[1] ** 2 + x[2] ** 3 - 3.0, x[1] - x[2] ** 2 + x[3] - 1.0,
                   x[0] * x[4] - 1.0],
     eq_jac=lambda x: [[1.0, 2.0 * x[1], 3.0 * x[2] ** 2, 0.0, 0.0],
                       [0.0, 1.0, -2.0 * x[2], 1.0, 0.0], [x[4], 0.0, 0.0, 0.0, x[0]]],
     num_eq=3)

# HS48
_add(48, "HS48", "equality", [3.0, 5.0, -3.0, 2.0, -2.0], [-INF] * 5, [INF] * 5, 0.0, [1.0] * 5,
     lambda x: (x[0] - 1.0) ** 2 + (x[1] - x[2]) ** 2 + (x[3] - x[4]) ** 2,
     lambda x: [2.0 * (x[0] - 1.0), 2.0 * (x[1] - x[2]), -2.0 * (x[1] - x[2]),
                2.0 * (x[3] - x[4]), -2.0 * (x[3] - x[4])],
     eq=lambda x: [x[0] + x[1] + x[2] + x[3] + x[4] - 5.0, x[2] - 2.0 * (x[3] + x[4]) + 3.0],
     eq_jac=lambda x: [[1.0] * 5, [0.0, 0.0, 1.0, -2.0, -2.0]], num_eq=2)

# HS49
_add(49, "HS49", "equality", [10.0, 7.0, 2.0, -3.0, 0.8], [-INF] * 5, [INF] * 5, 0.0, [1.0] * 5,
     lambda x: (x[0] - x[1]) ** 2 + (x[2] - 1.0) ** 2 + (x[3] - 1.0) ** 4 + (x[4] - 1.0) ** 6,
     lambda x: [2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]), 2.0 * (x[2] - 1.0),
                4.0 * (x[3] - 1.0) ** 3, 6.0 * (x[4] - 1.0) ** 5],
     eq=lambda x: [x[0] + x[1] + x[2] + 4.0 * x[3] - 7.0, x[2] + 5.0 * x[4] - 6.0],
     eq_jac=lambda x: [[1.0, 1.0, 1.0, 4.0, 0.0], [0.0, 0.0, 1.0, 0.0, 5.0]], num_eq=2)

# HS50
_add(50, "HS50", "equality", [35.0, -31.0, 11.0, 5.0, -5.0], [-INF] * 5, [INF] * 5, 0.0,
     [1.0] * 5,
     lambda x: (x[0] - x[1]) ** 2 + (x[1] - x[2]) ** 2 + (x[2] - x[3]) ** 4 + (x[3] - x[4]) ** 2,
     lambda x: [2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]) + 2.0 * (x[1] - x[2]),
                -2.0 * (x[1] - x[2]) + 4.0 * (x[2] - x[3]) ** 3,
                -4.0 * (x[2] - x[3]) ** 3 + 2.0 * (x[3] - x[4]), -2.0 * (x[3] - x[4])],
     eq=lambda x: [x[0] + 2.0 * x[1] + 3.0 * x[2] - 6.0, x[1] + 2.0 * x[2] + 3.0 * x[3] - 6.0,
                   x[2] + 2.0 * x[3] + 3.0 * x[4] - 6.0],
     eq_jac=lambda x: [[1.0, 2.0, 3.0, 0.0, 0.0], [0.0, 1.0, 2.0, 3.0, 0.0],
                       [0.0, 0.0, 1.0, 2.0, 3.0]], num_eq=3)

# HS51, and HS53 (the objective of HS51 with the constraints of HS52, and bounds).
def _hs51_f(x):
    return (x[0] - x[1]) ** 2 + (x[1] + x[2] - 2.0) ** 2 + (x[3] - 1.0) ** 2 + (x[4] - 1.0) ** 2


def _hs51_g(x):
    return [2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]) + 2.0 * (x[1] + x[2] - 2.0),
            2.0 * (x[1] + x[2] - 2.0), 2.0 * (x[3] - 1.0), 2.0 * (x[4] - 1.0)]


_add(51, "HS51", "equality", [2.5, 0.5, 2.0, -1.0, 0.5], [-INF] * 5, [INF] * 5, 0.0, [1.0] * 5,
     _hs51_f, _hs51_g,
     eq=lambda x: [x[0] + 3.0 * x[1] - 4.0, x[2] + x[3] - 2.0 * x[4], x[1] - x[4]],
     eq_jac=lambda x: [[1.0, 3.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 1.0, -2.0],
                       [0.0, 1.0, 0.0, 0.0, -1.0]], num_eq=3)


def _hs52_f(x):
    return (4.0 * x[0] - x[1]) ** 2 + (x[1] + x[2] - 2.0) ** 2 + (x[3] - 1.0) ** 2 \
        + (x[4] - 1.0) ** 2


def _hs52_g(x):
    return [8.0 * (4.0 * x[0] - x[1]), -2.0 * (4.0 * x[0] - x[1]) + 2.0 * (x[1] + x[2] - 2.0),
            2.0 * (x[1] + x[2] - 2.0), 2.0 * (x[3] - 1.0), 2.0 * (x[4] - 1.0)]


def _hs52_c(x):
    return [x[0] + 3.0 * x[1], x[2] + x[3] - 2.0 * x[4], x[1] - x[4]]


def _hs52_j(x):
    return [[1.0, 3.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 1.0, -2.0], [0.0, 1.0, 0.0, 0.0, -1.0]]


_add(52, "HS52", "equality", [2.0] * 5, [-INF] * 5, [INF] * 5, 1859.0 / 349.0,
     [-33.0 / 349.0, 11.0 / 349.0, 180.0 / 349.0, -158.0 / 349.0, 11.0 / 349.0],
     _hs52_f, _hs52_g, eq=_hs52_c, eq_jac=_hs52_j, num_eq=3, x0_feasible=False)

_add(53, "HS53", "equality", [2.0] * 5, [-10.0] * 5, [10.0] * 5, 176.0 / 43.0,
     [-33.0 / 43.0, 11.0 / 43.0, 27.0 / 43.0, -5.0 / 43.0, 11.0 / 43.0],
     _hs51_f, _hs51_g, eq=_hs52_c, eq_jac=_hs52_j, num_eq=3, x0_feasible=False)

# HS56
_hs56_a = math.asin(math.sqrt(1.0 / 4.2))
_hs56_b = math.asin(math.sqrt(5.0 / 7.2))
_add(56, "HS56", "equality", [1.0, 1.0, 1.0, _hs56_a, _hs56_a, _hs56_a, _hs56_b], [-INF] * 7,
     [INF] * 7, -3.456,
     [2.4, 1.2, 1.2, math.asin(math.sqrt(4.0 / 7.0)), math.asin(math.sqrt(2.0 / 7.0)),
      math.asin(math.sqrt(2.0 / 7.0)), 0.5 * math.pi],
     lambda x: -x[0] * x[1] * x[2],
     lambda x: [-x[1] * x[2], -x[0] * x[2], -x[0] * x[1], 0.0, 0.0, 0.0, 0.0],
     eq=lambda x: [x[0] - 4.2 * math.sin(x[3]) ** 2, x[1] - 4.2 * math.sin(x[4]) ** 2,
                   x[2] - 4.2 * math.sin(x[5]) ** 2,
                   x[0] + 2.0 * x[1] + 2.0 * x[2] - 7.2 * math.sin(x[6]) ** 2],
     eq_jac=lambda x: [[1.0, 0.0, 0.0, -4.2 * math.sin(2.0 * x[3]), 0.0, 0.0, 0.0],
                       [0.0, 1.0, 0.0, 0.0, -4.2 * math.sin(2.0 * x[4]), 0.0, 0.0],
                       [0.0, 0.0, 1.0, 0.0, 0.0, -4.2 * math.sin(2.0 * x[5]), 0.0],
                       [1.0, 2.0, 2.0, 0.0, 0.0, 0.0, -7.2 * math.sin(2.0 * x[6])]],
     num_eq=4)

# HS60
_add(60, "HS60", "equality", [2.0] * 3, [-10.0] * 3, [10.0] * 3, 0.0325682003,
     [1.104859024, 1.196674194, 1.535262257],
     lambda x: (x[0] - 1.0) ** 2 + (x[0] - x[1]) ** 2 + (x[1] - x[2]) ** 4,
     lambda x: [2.0 * (x[0] - 1.0) + 2.0 * (x[0] - x[1]),
                -2.0 * (x[0] - x[1]) + 4.0 * (x[1] - x[2]) ** 3, -4.0 * (x[1] - x[2]) ** 3],
     eq=lambda x: [x[0] * (1.0 + x[1] ** 2) + x[2] ** 4 - 4.0 - 3.0 * SQRT2],
     eq_jac=lambda x: [[1.0 + x[1] ** 2, 2.0 * x[0] * x[1], 4.0 * x[2] ** 3]], num_eq=1,
     x0_feasible=False)

# HS61
_add(61, "HS61", "equality", [0.0] * 3, [-INF] * 3, [INF] * 3, -143.6461422,
     [5.326770157, -2.118998639, 3.210464239],
     lambda x: 4.0 * x[0] ** 2 + 2.0 * x[1] ** 2 + 2.0 * x[2] ** 2 - 33.0 * x[0] + 16.0 * x[1]
     - 24.0 * x[2],
     lambda x: [8.0 * x[0] - 33.0, 4.0 * x[1] + 16.0, 4.0 * x[2] - 24.0],
     eq=lambda x: [3.0 * x[0] - 2.0 * x[1] ** 2 - 7.0, 4.0 * x[0] - x[2] ** 2 - 11.0],
     eq_jac=lambda x: [[3.0, -4.0 * x[1], 0.0], [4.0, 0.0, -2.0 * x[2]]], num_eq=2,
     x0_feasible=False)

# HS63
_add(63, "HS63", "equality", [2.0] * 3, [0.0] * 3, [INF] * 3, 961.7151721,
     [3.512118414, 0.2169881741, 3.552174034],
     lambda x: 1000.0 - x[0] ** 2 - 2.0 * x[1] ** 2 - x[2] ** 2 - x[0] * x[1] - x[0] * x[2],
     lambda x: [-2.0 * x[0] - x[1] - x[2], -4.0 * x[1] - x[0], -2.0 * x[2] - x[0]],
     eq=lambda x: [8.0 * x[0] + 14.0 * x[1] + 7.0 * x[2] - 56.0,
                   x[0] ** 2 + x[1] ** 2 + x[2] ** 2 - 25.0],
     eq_jac=lambda x: [[8.0, 14.0, 7.0], [2.0 * x[0], 2.0 * x[1], 2.0 * x[2]]], num_eq=2,
     x0_feasible=False)

# HS64
_add(64, "HS64", "inequality", [1.0] * 3, [1e-5] * 3, [INF] * 3, 6299.842428,
     [108.7347175, 85.12613942, 204.3247078],
     lambda x: 5.0 * x[0] + 50000.0 / x[0] + 20.0 * x[1] + 72000.0 / x[1] + 10.0 * x[2]
     + 144000.0 / x[2],
     lambda x: [5.0 - 50000.0 / x[0] ** 2, 20.0 - 72000.0 / x[1] ** 2,
                10.0 - 144000.0 / x[2] ** 2],
     ineq=lambda x: [1.0 - 4.0 / x[0] - 32.0 / x[1] - 120.0 / x[2]],
     ineq_jac=lambda x: [[4.0 / x[0] ** 2, 32.0 / x[1] ** 2, 120.0 / x[2] ** 2]], num_ineq=1,
     x0_feasible=False)

# HS65
_add(65, "HS65", "inequality", [-5.0, 5.0, 0.0], [-4.5, -4.5, -5.0], [4.5, 4.5, 5.0],
     0.9535288567, [3.650461821, 3.65046168, 4.6204170507],
     lambda x: (x[0] - x[1]) ** 2 + (x[0] + x[1] - 10.0) ** 2 / 9.0 + (x[2] - 5.0) ** 2,
     lambda x: [2.0 * (x[0] - x[1]) + 2.0 * (x[0] + x[1] - 10.0) / 9.0,
                -2.0 * (x[0] - x[1]) + 2.0 * (x[0] + x[1] - 10.0) / 9.0, 2.0 * (x[2] - 5.0)],
     ineq=lambda x: [48.0 - x[0] ** 2 - x[1] ** 2 - x[2] ** 2],
     ineq_jac=lambda x: [[-2.0 * x[0], -2.0 * x[1], -2.0 * x[2]]], num_ineq=1,
     x0_feasible=False)

# HS66
_add(66, "HS66", "inequality", [0.0, 1.05, 2.9], [0.0] * 3, [100.0, 100.0, 10.0],
     0.5181632741, [0.1841264879, 1.202167873, 3.327322322],
     lambda x: 0.2 * x[2] - 0.8 * x[0], lambda x: [-0.8, 0.0, 0.2],
     ineq=lambda x: [x[1] - math.exp(x[0]), x[2] - math.exp(x[1])],
     ineq_jac=lambda x: [[-math.exp(x[0]), 1.0, 0.0], [0.0, -math.exp(x[1]), 1.0]],
     num_ineq=2)

# HS71
_add(71, "HS71", "mixed", [1.0, 5.0, 5.0, 1.0], [1.0] * 4, [5.0] * 4, 17.0140173,
     [1.0, 4.7429994, 3.8211503, 1.3794082],
     lambda x: x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2],
     lambda x: [x[3] * (2.0 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1.0,
                x[0] * (x[0] + x[1] + x[2])],
     eq=lambda x: [x[0] ** 2 + x[1] ** 2 + x[2] ** 2 + x[3] ** 2 - 40.0],
     eq_jac=lambda x: [[2.0 * x[0], 2.0 * x[1], 2.0 * x[2], 2.0 * x[3]]], num_eq=1,
     ineq=lambda x: [x[0] * x[1] * x[2] * x[3] - 25.0],
     ineq_jac=lambda x: [[x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3],
                          x[0] * x[1] * x[2]]], num_ineq=1, x0_feasible=False)

# HS72
_add(72, "HS72", "inequality", [1.0] * 4, [0.001] * 4, [4e5, 3e5, 2e5, 1e5], 727.67937,
     [193.4071, 179.5475, 185.0186, 168.7062],
     lambda x: 1.0 + x[0] + x[1] + x[2] + x[3], lambda x: [1.0] * 4,
     ineq=lambda x: [0.0401 - 4.0 / x[0] - 2.25 / x[1] - 1.0 / x[2] - 0.25 / x[3],
                     0.010085 - 0.16 / x[0] - 0.36 / x[1] - 0.64 / x[2] - 0.64 / x[3]],
     ineq_jac=lambda x: [[4.0 / x[0] ** 2, 2.25 / x[1] ** 2, 1.0 / x[2] ** 2, 0.25 / x[3] ** 2],
                         [0.16 / x[0] ** 2, 0.36 / x[1] ** 2, 0.64 / x[2] ** 2,
                          0.64 / x[3] ** 2]], num_ineq=2, x0_feasible=False)


# HS73
def _hs73_q(x):
    return 0.28 * x[0] ** 2 + 0.19 * x[1] ** 2 + 20.5 * x[2] ** 2 + 0.62 * x[3] ** 2


def _hs73_c(x):
    return [2.3 * x[0] + 5.6 * x[1] + 11.1 * x[2] + 1.3 * x[3] - 5.0,
            12.0 * x[0] + 11.9 * x[1] + 41.8 * x[2] + 52.1 * x[3] - 21.0
            - 1.645 * math.sqrt(_hs73_q(x))]


def _hs73_j(x):
    s = math.sqrt(_hs73_q(x))
    k = 1.645 / s
    return [[2.3, 5.6, 11.1, 1.3],
            [12.0 - k * 0.28 * x[0], 11.9 - k * 0.19 * x[1], 41.8 - k * 20.5 * x[2],
             52.1 - k * 0.62 * x[3]]]


_add(73, "HS73", "mixed", [1.0] * 4, [0.0] * 4, [INF] * 4, 29.894378,
     [0.6355216, -0.12e-11, 0.3127019, 0.05177655],
     lambda x: 24.55 * x[0] + 26.75 * x[1] + 39.0 * x[2] + 40.5 * x[3],
     lambda x: [24.55, 26.75, 39.0, 40.5],
     eq=lambda x: [x[0] + x[1] + x[2] + x[3] - 1.0], eq_jac=lambda x: [[1.0] * 4], num_eq=1,
     ineq=_hs73_c, ineq_jac=_hs73_j, num_ineq=2, x0_feasible=False)

# HS76
_add(76, "HS76", "inequality", [0.5] * 4, [0.0] * 4, [INF] * 4, -4.681818181,
     [0.2727273, 2.090909, -0.26e-10, 0.5454545],
     lambda x: x[0] ** 2 + 0.5 * x[1] ** 2 + x[2] ** 2 + 0.5 * x[3] ** 2 - x[0] * x[2]
     + x[2] * x[3] - x[0] - 3.0 * x[1] + x[2] - x[3],
     lambda x: [2.0 * x[0] - x[2] - 1.0, x[1] - 3.0, 2.0 * x[2] - x[0] + x[3] + 1.0,
                x[3] + x[2] - 1.0],
     ineq=lambda x: [5.0 - x[0] - 2.0 * x[1] - x[2] - x[3],
                     4.0 - 3.0 * x[0] - x[1] - 2.0 * x[2] + x[3], x[1] + 4.0 * x[2] - 1.5],
     ineq_jac=lambda x: [[-1.0, -2.0, -1.0, -1.0], [-3.0, -1.0, -2.0, 1.0],
                         [0.0, 1.0, 4.0, 0.0]], num_ineq=3)

# HS77
_add(77, "HS77", "equality", [2.0] * 5, [-INF] * 5, [INF] * 5, 0.24150513,
     [1.166172, 1.182111, 1.380257, 1.506036, 0.6109203],
     lambda x: (x[0] - 1.0) ** 2 + (x[0] - x[1]) ** 2 + (x[2] - 1.0) ** 2 + (x[3] - 1.0) ** 4
     + (x[4] - 1.0) ** 6,
     lambda x: [2.0 * (x[0] - 1.0) + 2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]),
                2.0 * (x[2] - 1.0), 4.0 * (x[3] - 1.0) ** 3, 6.0 * (x[4] - 1.0) ** 5],
     eq=lambda x: [x[0] ** 2 * x[3] + math.sin(x[3] - x[4]) - 2.0 * SQRT2,
                   x[1] + x[2] ** 4 * x[3] ** 2 - 8.0 - SQRT2],
     eq_jac=lambda x: [[2.0 * x[0] * x[3], 0.0, 0.0, x[0] ** 2 + math.cos(x[3] - x[4]),
                        -math.cos(x[3] - x[4])],
                       [0.0, 1.0, 4.0 * x[2] ** 3 * x[3] ** 2, 2.0 * x[2] ** 4 * x[3], 0.0]],
     num_eq=2, x0_feasible=False)


# HS78, HS80, HS81 share the constraints.
def _hs78_c(x):
    return [float(np.sum(x * x)) - 10.0, x[1] * x[2] - 5.0 * x[3] * x[4],
            x[0] ** 3 + x[1] ** 3 + 1.0]


def _hs78_j(x):
    return [list(2.0 * x), [0.0, x[2], x[1], -5.0 * x[4], -5.0 * x[3]],
            [3.0 * x[0] ** 2, 3.0 * x[1] ** 2, 0.0, 0.0, 0.0]]


def _prod_grad(x):
    return [float(np.prod(np.delete(x, i))) for i in range(len(x))]


_HS78_XSTAR = [-1.717143, 1.595709, 1.827247, -0.7636413, -0.7636450]
_add(78, "HS78", "equality", [-2.0, 1.5, 2.0, -1.0, -1.0], [-INF] * 5, [INF] * 5, -2.91970041,
     _HS78_XSTAR, lambda x: float(np.prod(x)), _prod_grad, eq=_hs78_c, eq_jac=_hs78_j,
     num_eq=3, x0_feasible=False)

# HS79
_add(79, "HS79", "equality", [2.0] * 5, [-INF] * 5, [INF] * 5, 0.0787768209,
     [1.191127, 1.362603, 1.472818, 1.635017, 1.679081],
     lambda x: (x[0] - 1.0) ** 2 + (x[0] - x[1]) ** 2 + (x[1] - x[2]) ** 2 + (x[2] - x[3]) ** 4
     + (x[3] - x[4]) ** 4,
     lambda x: [2.0 * (x[0] - 1.0) + 2.0 * (x[0] - x[1]),
                -2.0 * (x[0] - x[1]) + 2.0 * (x[1] - x[2]),
                -2.0 * (x[1] - x[2]) + 4.0 * (x[2] - x[3]) ** 3,
                -4.0 * (x[2] - x[3]) ** 3 + 4.0 * (x[3] - x[4]) ** 3, -4.0 * (x[3] - x[4]) ** 3],
     eq=lambda x: [x[0] + x[1] ** 2 + x[2] ** 3 - 2.0 - 3.0 * SQRT2,
                   x[1] - x[2] ** 2 + x[3] + 2.0 - 2.0 * SQRT2, x[0] * x[4] - 2.0],
     eq_jac=lambda x: [[1.0, 2.0 * x[1], 3.0 * x[2] ** 2, 0.0, 0.0],
                       [0.0, 1.0, -2.0 * x[2], 1.0, 0.0], [x[4], 0.0, 0.0, 0.0, x[0]]],
     num_eq=3, x0_feasible=False)

# HS80
_HS80_LO = [-2.3, -2.3, -3.2, -3.2, -3.2]
_HS80_UP = [2.3, 2.3, 3.2, 3.2, 3.2]
_add(80, "HS80", "equality", [-2.0, 2.0, 2.0, -1.0, -1.0], _HS80_LO, _HS80_UP, 0.0539498478,
     _HS78_XSTAR, lambda x: math.exp(float(np.prod(x))),
     lambda x: [math.exp(float(np.prod(x))) * g for g in _prod_grad(x)],
     eq=_hs78_c, eq_jac=_hs78_j, num_eq=3, x0_feasible=False)


# HS81
def _hs81_f(x):
    return math.exp(float(np.prod(x))) - 0.5 * (x[0] ** 3 + x[1] ** 3 + 1.0) ** 2


def _hs81_g(x):
    e = math.exp(float(np.prod(x)))
    s = x[0] ** 3 + x[1] ** 3 + 1.0
    g = [e * p for p in _prod_grad(x)]
    g[0] -= s * 3.0 * x[0] ** 2
    g[1] -= s * 3.0 * x[1] ** 2
    return g


_add(81, "HS81", "equality", [-2.0, 2.0, 2.0, -1.0, -1.0], _HS80_LO, _HS80_UP, 0.0539498478,
     _HS78_XSTAR, _hs81_f, _hs81_g, eq=_hs78_c, eq_jac=_hs78_j, num_eq=3, x0_feasible=False)


# HS83 (Colville 3): the three ranged constraints give six inequalities.
def _hs83_r(x):
    r1 = 85.334407 + 0.0056858 * x[1] * x[4] + 0.0006262 * x[0] * x[3] - 0.0022053 * x[2] * x[4]
    r2 = 80.51249 + 0.0071317 * x[1] * x[4] + 0.0029955 * x[0] * x[1] + 0.0021813 * x[2] ** 2
    r3 = 9.300961 + 0.0047026 * x[2] * x[4] + 0.0012547 * x[0] * x[2] + 0.0019085 * x[2] * x[3]
    return r1, r2, r3


def _hs83_c(x):
    r1, r2, r3 = _hs83_r(x)
    return [r1, 92.0 - r1, r2 - 90.0, 110.0 - r2, r3 - 20.0, 25.0 - r3]


def _hs83_j(x):
    d1 = [0.0006262 * x[3], 0.0056858 * x[4], -0.0022053 * x[4], 0.0006262 * x[0],
          0.0056858 * x[1] - 0.0022053 * x[2]]
    d2 = [0.0029955 * x[1], 0.0071317 * x[4] + 0.0029955 * x[0], 2.0 * 0.0021813 * x[2], 0.0,
          0.0071317 * x[1]]
    d3 = [0.0012547 * x[2], 0.0,
          0.0047026 * x[4] + 0.0012547 * x[0] + 0.0019085 * x[3], 0.0019085 * x[2],
          0.0047026 * x[2]]
    neg = lambda r: [-v for v in r]  # noqa: E731
    return [d1, neg(d1), d2, neg(d2), d3, neg(d3)]


_add(83, "HS83", "inequality", [78.0, 33.0, 27.0, 27.0, 27.0], [78.0, 33.0, 27.0, 27.0, 27.0],
     [102.0, 45.0, 45.0, 45.0, 45.0], -30665.53867, [78.0, 33.0, 29.99526, 45.0, 36.77581],
     lambda x: 5.3578547 * x[2] ** 2 + 0.8356891 * x[0] * x[4] + 37.293239 * x[0] - 40792.141,
     lambda x: [0.8356891 * x[4] + 37.293239, 0.0, 2.0 * 5.3578547 * x[2], 0.0,
                0.8356891 * x[0]],
     ineq=_hs83_c, ineq_jac=_hs83_j, num_ineq=6, x0_feasible=False)


# HS93 (transformer design)
def _hs93_parts(x):
    a = x[0] + x[1] + x[2]
    b = x[0] + 1.57 * x[1] + x[3]
    return a, b


def _hs93_f(x):
    a, b = _hs93_parts(x)
    return (0.0204 * x[0] * x[3] * a + 0.0187 * x[1] * x[2] * b
            + 0.0607 * x[0] * x[3] * x[4] ** 2 * a + 0.0437 * x[1] * x[2] * x[5] ** 2 * b)


def _hs93_g(x):
    a, b = _hs93_parts(x)
    p = 0.0204 + 0.0607 * x[4] ** 2  # coefficient of x1 x4 a
    q = 0.0187 + 0.0437 * x[5] ** 2  # coefficient of x2 x3 b
    u = x[0] * x[3]
    v = x[1] * x[2]
    return [p * (x[3] * a + u) + q * v,
            p * u + q * (x[2] * b + 1.57 * v),
            p * u + q * x[1] * b,
            p * x[0] * a + q * v,
            2.0 * 0.0607 * x[4] * u * a,
            2.0 * 0.0437 * x[5] * v * b]


def _hs93_c(x):
    a, b = _hs93_parts(x)
    return [0.001 * float(np.prod(x)) - 2.07,
            1.0 - 0.00062 * x[0] * x[3] * x[4] ** 2 * a - 0.00058 * x[1] * x[2] * x[5] ** 2 * b]


def _hs93_j(x):
    a, b = _hs93_parts(x)
    p = 0.00062 * x[4] ** 2
    q = 0.00058 * x[5] ** 2
    u = x[0] * x[3]
    v = x[1] * x[2]
    return [[0.001 * g for g in _prod_grad(x)],
            [-(p * (x[3] * a + u) + q * v), -(p * u + q * (x[2] * b + 1.57 * v)),
             -(p * u + q * x[1] * b), -(p * x[0] * a + q * v), -2.0 * 0.00062 * x[4] * u * a,
             -2.0 * 0.00058 * x[5] * v * b]]


_add(93, "HS93", "inequality", [5.54, 4.4, 12.02, 11.82, 0.702, 0.852], [0.0] * 6, [INF] * 6,
     135.075961, [5.332666, 4.656744, 10.43299, 12.08230, 0.7526074, 0.87865084],
     _hs93_f, _hs93_g, ineq=_hs93_c, ineq_jac=_hs93_j, num_ineq=2)


# HS100
def _hs100_f(x):
    return ((x[0] - 10.0) ** 2 + 5.0 * (x[1] - 12.0) ** 2 + x[2] ** 4 + 3.0 * (x[3] - 11.0) ** 2
            + 10.0 * x[4] ** 6 + 7.0 * x[5] ** 2 + x[6] ** 4 - 4.0 * x[5] * x[6] - 10.0 * x[5]
            - 8.0 * x[6])


def _hs100_g(x):
    return [2.0 * (x[0] - 10.0), 10.0 * (x[1] - 12.0), 4.0 * x[2] ** 3, 6.0 * (x[3] - 11.0),
            60.0 * x[4] ** 5, 14.0 * x[5] - 4.0 * x[6] - 10.0, 4.0 * x[6] ** 3 - 4.0 * x[5] - 8.0]


_add(100, "HS100", "inequality", [1.0, 2.0, 0.0, 4.0, 0.0, 1.0, 1.0], [-INF] * 7, [INF] * 7,
     680.6300573, [2.330499, 1.951372, -0.4775414, 4.365726, -0.6244870, 1.038131, 1.594227],
     _hs100_f, _hs100_g,
     ineq=lambda x: [
         127.0 - 2.0 * x[0] ** 2 - 3.0 * x[1] ** 4 - x[2] - 4.0 * x[3] ** 2 - 5.0 * x[4],
         282.0 - 7.0 * x[0] - 3.0 * x[1] - 10.0 * x[2] ** 2 - x[3] + x[4],
         196.0 - 23.0 * x[0] - x[1] ** 2 - 6.0 * x[5] ** 2 + 8.0 * x[6],
         -4.0 * x[0] ** 2 - x[1] ** 2 + 3.0 * x[0] * x[1] - 2.0 * x[2] ** 2 - 5.0 * x[5]
         + 11.0 * x[6]],
     ineq_jac=lambda x: [
         [-4.0 * x[0], -12.0 * x[1] ** 3, -1.0, -8.0 * x[3], -5.0, 0.0, 0.0],
         [-7.0, -3.0, -20.0 * x[2], -1.0, 1.0, 0.0, 0.0],
         [-23.0, -2.0 * x[1], 0.0, 0.0, 0.0, -12.0 * x[5], 8.0],
         [-8.0 * x[0] + 3.0 * x[1], -2.0 * x[1] + 3.0 * x[0], -4.0 * x[2], 0.0, 0.0, -5.0, 11.0]],
     num_ineq=4)


# HS104
def _hs104_f(x):
    return (0.4 * x[0] ** 0.67 * x[6] ** -0.67 + 0.4 * x[1] ** 0.67 * x[7] ** -0.67 + 10.0
            - x[0] - x[1])


def _hs104_g(x):
    return [0.4 * 0.67 * x[0] ** -0.33 * x[6] ** -0.67 - 1.0,
            0.4 * 0.67 * x[1] ** -0.33 * x[7] ** -0.67 - 1.0, 0.0, 0.0, 0.0, 0.0,
            -0.4 * 0.67 * x[0] ** 0.67 * x[6] ** -1.67,
            -0.4 * 0.67 * x[1] ** 0.67 * x[7] ** -1.67]


def _hs104_c(x):
    f = _hs104_f(x)
    return [1.0 - 0.0588 * x[4] * x[6] - 0.1 * x[0],
            1.0 - 0.0588 * x[5] * x[7] - 0.1 * x[0] - 0.1 * x[1],
            1.0 - 4.0 * x[2] / x[4] - 2.0 * x[2] ** -0.71 / x[4] - 0.0588 * x[2] ** -1.3 * x[6],
            1.0 - 4.0 * x[3] / x[5] - 2.0 * x[3] ** -0.71 / x[5] - 0.0588 * x[3] ** -1.3 * x[7],
            f - 1.0, 4.2 - f]


def _hs104_j(x):
    g = _hs104_g(x)
    return [[-0.1, 0.0, 0.0, 0.0, -0.0588 * x[6], 0.0, -0.0588 * x[4], 0.0],
            [-0.1, -0.1, 0.0, 0.0, 0.0, -0.0588 * x[7], 0.0, -0.0588 * x[5]],
            [0.0, 0.0,
             -4.0 / x[4] + 1.42 * x[2] ** -1.71 / x[4] + 1.3 * 0.0588 * x[2] ** -2.3 * x[6], 0.0,
             (4.0 * x[2] + 2.0 * x[2] ** -0.71) / x[4] ** 2, 0.0, -0.0588 * x[2] ** -1.3, 0.0],
            [0.0, 0.0, 0.0,
             -4.0 / x[5] + 1.42 * x[3] ** -1.71 / x[5] + 1.3 * 0.0588 * x[3] ** -2.3 * x[7], 0.0,
             (4.0 * x[3] + 2.0 * x[3] ** -0.71) / x[5] ** 2, 0.0, -0.0588 * x[3] ** -1.3],
            list(g), [-v for v in g]]


_add(104, "HS104", "inequality", [6.0, 3.0, 0.4, 0.2, 6.0, 6.0, 1.0, 0.5], [0.1] * 8,
     [10.0] * 8, 3.9511634396,
     [6.465114, 2.232709, 0.6673975, 0.5957564, 5.932676, 5.527235, 1.013322, 0.4006682],
     _hs104_f, _hs104_g, ineq=_hs104_c, ineq_jac=_hs104_j, num_ineq=6, x0_feasible=False)

# HS105: the 235 data values y_i (counts of each value, in order, as published).
_HS105_Y = np.array(
    [95.0] + [105.0] + [110.0] * 4 + [115.0] * 4 + [120.0] * 15 + [125.0] * 15 + [130.0] * 15
    + [135.0] * 13 + [140.0] * 21 + [145.0] * 12 + [150.0] * 17 + [155.0] * 4 + [160.0] * 20
    + [165.0] * 8 + [170.0] * 17 + [175.0] * 8 + [180.0] * 6 + [185.0] * 6 + [190.0] * 7
    + [195.0] * 4 + [200.0] * 3 + [205.0] * 3 + [210.0] * 8 + [215.0] + [220.0] * 6
    + [230.0] * 5 + [235.0] + [240.0] * 7 + [245.0] + [250.0] * 2)
assert _HS105_Y.size == 235
_SQRT_2PI = math.sqrt(2.0 * math.pi)


def _hs105_terms(x):
    """Weights, means and standard deviations of the three normal components."""
    w = (x[0], x[1], 1.0 - x[0] - x[1])
    m = (x[2], x[3], x[4])
    s = (x[5], x[6], x[7])
    out = []
    for k in range(3):
        z = (_HS105_Y - m[k]) / s[k]
        e = np.exp(-0.5 * z * z)
        out.append((w[k], s[k], z, e / s[k]))  # density / weight, times sqrt(2 pi)
    return out


def _hs105_f(x):
    t = _hs105_terms(x)
    mix = sum(w * d for (w, _, _, d) in t)
    return float(-np.sum(np.log(mix / _SQRT_2PI)))


def _hs105_g(x):
    t = _hs105_terms(x)
    mix = sum(w * d for (w, _, _, d) in t)
    g = np.zeros(8)
    (w1, s1, z1, d1), (w2, s2, z2, d2), (w3, s3, z3, d3) = t
    g[0] = -np.sum((d1 - d3) / mix)
    g[1] = -np.sum((d2 - d3) / mix)
    g[2] = -np.sum(w1 * d1 * z1 / s1 / mix)
    g[3] = -np.sum(w2 * d2 * z2 / s2 / mix)
    g[4] = -np.sum(w3 * d3 * z3 / s3 / mix)
    g[5] = -np.sum(w1 * d1 * (z1 * z1 - 1.0) / s1 / mix)
    g[6] = -np.sum(w2 * d2 * (z2 * z2 - 1.0) / s2 / mix)
    g[7] = -np.sum(w3 * d3 * (z3 * z3 - 1.0) / s3 / mix)
    return g


_add(105, "HS105", "inequality", [0.1, 0.2, 100.0, 125.0, 175.0, 11.2, 13.2, 15.8],
     [0.001, 0.001, 100.0, 130.0, 170.0, 5.0, 5.0, 5.0],
     [0.499, 0.499, 180.0, 210.0, 240.0, 25.0, 25.0, 25.0], 1136.307303574,
     [0.3527630304, 0.499, 130.2456142, 163.0582182, 222.7669429, 11.87831636, 19.53736808,
      16.41489361],
     _hs105_f, _hs105_g,
     ineq=lambda x: [1.0 - x[0] - x[1]], ineq_jac=lambda x: [[-1.0, -1.0] + [0.0] * 6],
     num_ineq=1, x0_feasible=False)

# HS106 (heat exchanger design)
_add(106, "HS106", "inequality", [5000.0, 5000.0, 5000.0, 200.0, 350.0, 150.0, 225.0, 425.0],
     [100.0, 1000.0, 1000.0, 10.0, 10.0, 10.0, 10.0, 10.0],
     [10000.0, 10000.0, 10000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0], 7049.248020508,
     [579.3066844, 1359.970668, 5109.970668, 182.0176996, 295.6011733, 217.9823004, 286.4165263,
      395.6011733],
     lambda x: x[0] + x[1] + x[2], lambda x: [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
     ineq=lambda x: [
         1.0 - 0.0025 * (x[3] + x[5]), 1.0 - 0.0025 * (x[4] + x[6] - x[3]),
         1.0 - 0.01 * (x[7] - x[4]),
         x[0] * x[5] - 833.33252 * x[3] - 100.0 * x[0] + 83333.333,
         x[1] * x[6] - 1250.0 * x[4] - x[1] * x[3] + 1250.0 * x[3],
         x[2] * x[7] - 1250000.0 - x[2] * x[4] + 2500.0 * x[4]],
     ineq_jac=lambda x: [
         [0.0, 0.0, 0.0, -0.0025, 0.0, -0.0025, 0.0, 0.0],
         [0.0, 0.0, 0.0, 0.0025, -0.0025, 0.0, -0.0025, 0.0],
         [0.0, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, -0.01],
         [x[5] - 100.0, 0.0, 0.0, -833.33252, 0.0, x[0], 0.0, 0.0],
         [0.0, x[6] - x[3], 0.0, -x[1] + 1250.0, -1250.0, 0.0, x[1], 0.0],
         [0.0, 0.0, x[7] - x[4], 0.0, -x[2] + 2500.0, 0.0, 0.0, x[2]]],
     num_ineq=6, x0_feasible=False)


# HS108
def _hs108_f(x):
    return -0.5 * (x[0] * x[3] - x[1] * x[2] + x[2] * x[8] - x[4] * x[8] + x[4] * x[7]
                   - x[5] * x[6])


def _hs108_g(x):
    return [-0.5 * x[3], 0.5 * x[2], -0.5 * (x[8] - x[1]), -0.5 * x[0], -0.5 * (x[7] - x[8]),
            0.5 * x[6], 0.5 * x[5], -0.5 * x[4], -0.5 * (x[2] - x[4])]


def _hs108_c(x):
    return [1.0 - x[2] ** 2 - x[3] ** 2,
            1.0 - x[8] ** 2,
            1.0 - x[4] ** 2 - x[5] ** 2,
            1.0 - x[0] ** 2 - (x[1] - x[8]) ** 2,
            1.0 - (x[0] - x[4]) ** 2 - (x[1] - x[5]) ** 2,
            1.0 - (x[0] - x[6]) ** 2 - (x[1] - x[7]) ** 2,
            1.0 - (x[2] - x[4]) ** 2 - (x[3] - x[5]) ** 2,
            1.0 - (x[2] - x[6]) ** 2 - (x[3] - x[7]) ** 2,
            1.0 - x[6] ** 2 - (x[7] - x[8]) ** 2,
            x[0] * x[3] - x[1] * x[2],
            x[2] * x[8],
            -x[4] * x[8],
            x[4] * x[7] - x[5] * x[6]]


def _hs108_j(x):
    j = np.zeros((13, 9))
    j[0, 2], j[0, 3] = -2.0 * x[2], -2.0 * x[3]
    j[1, 8] = -2.0 * x[8]
    j[2, 4], j[2, 5] = -2.0 * x[4], -2.0 * x[5]
    j[3, 0], j[3, 1], j[3, 8] = -2.0 * x[0], -2.0 * (x[1] - x[8]), 2.0 * (x[1] - x[8])
    j[4, 0], j[4, 4] = -2.0 * (x[0] - x[4]), 2.0 * (x[0] - x[4])
    j[4, 1], j[4, 5] = -2.0 * (x[1] - x[5]), 2.0 * (x[1] - x[5])
    j[5, 0], j[5, 6] = -2.0 * (x[0] - x[6]), 2.0 * (x[0] - x[6])
    j[5, 1], j[5, 7] = -2.0 * (x[1] - x[7]), 2.0 * (x[1] - x[7])
    j[6, 2], j[6, 4] = -2.0 * (x[2] - x[4]), 2.0 * (x[2] - x[4])
    j[6, 3], j[6, 5] = -2.0 * (x[3] - x[5]), 2.0 * (x[3] - x[5])
    j[7, 2], j[7, 6] = -2.0 * (x[2] - x[6]), 2.0 * (x[2] - x[6])
    j[7, 3], j[7, 7] = -2.0 * (x[3] - x[7]), 2.0 * (x[3] - x[7])
    j[8, 6], j[8, 7], j[8, 8] = -2.0 * x[6], -2.0 * (x[7] - x[8]), 2.0 * (x[7] - x[8])
    j[9, 0], j[9, 1], j[9, 2], j[9, 3] = x[3], -x[2], -x[1], x[0]
    j[10, 2], j[10, 8] = x[8], x[2]
    j[11, 4], j[11, 8] = -x[8], -x[4]
    j[12, 4], j[12, 5], j[12, 6], j[12, 7] = x[7], -x[6], -x[5], x[4]
    return j


_add(108, "HS108", "inequality", [1.0] * 9, [-INF] * 8 + [0.0], [INF] * 9, -0.8660254038,
     [0.8841292, 0.4672425, 0.03742076, 0.9992996, 0.8841292, 0.4672424, 0.03742076,
      0.9992996, 0.0],
     _hs108_f, _hs108_g, ineq=_hs108_c, ineq_jac=_hs108_j, num_ineq=13, x0_feasible=False)


# HS110
def _hs110_f(x):
    return float(np.sum(np.log(x - 2.0) ** 2 + np.log(10.0 - x) ** 2) - np.prod(x) ** 0.2)


def _hs110_g(x):
    p = np.prod(x) ** 0.2
    return 2.0 * np.log(x - 2.0) / (x - 2.0) - 2.0 * np.log(10.0 - x) / (10.0 - x) - 0.2 * p / x


_add(110, "HS110", "bound-only", [9.0] * 10, [2.001] * 10, [9.999] * 10, -45.77846971,
     [9.35025655] * 10, _hs110_f, _hs110_g)


# HS113 (Wong 2)
def _hs113_f(x):
    return (x[0] ** 2 + x[1] ** 2 + x[0] * x[1] - 14.0 * x[0] - 16.0 * x[1] + (x[2] - 10.0) ** 2
            + 4.0 * (x[3] - 5.0) ** 2 + (x[4] - 3.0) ** 2 + 2.0 * (x[5] - 1.0) ** 2
            + 5.0 * x[6] ** 2 + 7.0 * (x[7] - 11.0) ** 2 + 2.0 * (x[8] - 10.0) ** 2
            + (x[9] - 7.0) ** 2 + 45.0)


def _hs113_g(x):
    return [2.0 * x[0] + x[1] - 14.0, 2.0 * x[1] + x[0] - 16.0, 2.0 * (x[2] - 10.0),
            8.0 * (x[3] - 5.0), 2.0 * (x[4] - 3.0), 4.0 * (x[5] - 1.0), 10.0 * x[6],
            14.0 * (x[7] - 11.0), 4.0 * (x[8] - 10.0), 2.0 * (x[9] - 7.0)]


def _hs113_c(x):
    return [105.0 - 4.0 * x[0] - 5.0 * x[1] + 3.0 * x[6] - 9.0 * x[7],
            -10.0 * x[0] + 8.0 * x[1] + 17.0 * x[6] - 2.0 * x[7],
            8.0 * x[0] - 2.0 * x[1] - 5.0 * x[8] + 2.0 * x[9] + 12.0,
            -3.0 * (x[0] - 2.0) ** 2 - 4.0 * (x[1] - 3.0) ** 2 - 2.0 * x[2] ** 2 + 7.0 * x[3]
            + 120.0,
            -5.0 * x[0] ** 2 - 8.0 * x[1] - (x[2] - 6.0) ** 2 + 2.0 * x[3] + 40.0,
            -0.5 * (x[0] - 8.0) ** 2 - 2.0 * (x[1] - 4.0) ** 2 - 3.0 * x[4] ** 2 + x[5] + 30.0,
            -x[0] ** 2 - 2.0 * (x[1] - 2.0) ** 2 + 2.0 * x[0] * x[1] - 14.0 * x[4] + 6.0 * x[5],
            3.0 * x[0] - 6.0 * x[1] - 12.0 * (x[8] - 8.0) ** 2 + 7.0 * x[9]]


def _hs113_j(x):
    j = np.zeros((8, 10))
    j[0, [0, 1, 6, 7]] = [-4.0, -5.0, 3.0, -9.0]
    j[1, [0, 1, 6, 7]] = [-10.0, 8.0, 17.0, -2.0]
    j[2, [0, 1, 8, 9]] = [8.0, -2.0, -5.0, 2.0]
    j[3, [0, 1, 2, 3]] = [-6.0 * (x[0] - 2.0), -8.0 * (x[1] - 3.0), -4.0 * x[2], 7.0]
    j[4, [0, 1, 2, 3]] = [-10.0 * x[0], -8.0, -2.0 * (x[2] - 6.0), 2.0]
    j[5, [0, 1, 4, 5]] = [-(x[0] - 8.0), -4.0 * (x[1] - 4.0), -6.0 * x[4], 1.0]
    j[6, [0, 1, 4, 5]] = [-2.0 * x[0] + 2.0 * x[1], -4.0 * (x[1] - 2.0) + 2.0 * x[0], -14.0, 6.0]
    j[7, [0, 1, 8, 9]] = [3.0, -6.0, -24.0 * (x[8] - 8.0), 7.0]
    return j


_add(113, "HS113", "inequality", [2.0, 3.0, 5.0, 5.0, 1.0, 2.0, 7.0, 3.0, 6.0, 10.0],
     [-INF] * 10, [INF] * 10, 24.3062091,
     [2.171996, 2.363683, 8.773926, 5.095984, 0.9906548, 1.430574, 1.321644, 9.828726,
      8.280092, 8.375927],
     _hs113_f, _hs113_g, ineq=_hs113_c, ineq_jac=_hs113_j, num_ineq=8)


# HS116 (3-stage membrane separation)
def _hs116_c(x):
    x1, x2, x3, x4, x5, x6, x7, x8, x9, x10, x11, x12, x13 = x
    return [x3 - x2,
            x2 - x1,
            1.0 - 0.002 * x7 + 0.002 * x8,
            x11 + x12 + x13 - 50.0,
            250.0 - x11 - x12 - x13,
            x13 - 1.262626 * x10 + 1.231059 * x3 * x10,
            x5 - 0.03475 * x2 - 0.975 * x2 * x5 + 0.00975 * x2 ** 2,
            x6 - 0.03475 * x3 - 0.975 * x3 * x6 + 0.00975 * x3 ** 2,
            x4 - 0.03475 * x1 - 0.975 * x1 * x4 + 0.00975 * x1 ** 2,
            x12 - 1.262626 * x9 + 1.231059 * x2 * x9,
            x11 - 1.262626 * x8 + 1.231059 * x1 * x8,
            x5 * x7 - x1 * x8 - x4 * x7 + x4 * x8,
            1.0 - 0.002 * (x2 * x9 + x5 * x8 - x1 * x8 - x6 * x9) - x5 - x6,
            x2 * x9 - x3 * x10 - x6 * x9 - 500.0 * x2 + 500.0 * x6 + x2 * x10,
            x2 - 0.9 - 0.002 * (x2 * x10 - x3 * x10)]


def _hs116_j(x):
    x1, x2, x3, x4, x5, x6, x7, x8, x9, x10, x11, x12, x13 = x
    j = np.zeros((15, 13))
    j[0, [1, 2]] = [-1.0, 1.0]
    j[1, [0, 1]] = [-1.0, 1.0]
    j[2, [6, 7]] = [-0.002, 0.002]
    j[3, [10, 11, 12]] = [1.0, 1.0, 1.0]
    j[4, [10, 11, 12]] = [-1.0, -1.0, -1.0]
    j[5, [2, 9, 12]] = [1.231059 * x10, -1.262626 + 1.231059 * x3, 1.0]
    j[6, [1, 4]] = [-0.03475 - 0.975 * x5 + 0.0195 * x2, 1.0 - 0.975 * x2]
    j[7, [2, 5]] = [-0.03475 - 0.975 * x6 + 0.0195 * x3, 1.0 - 0.975 * x3]
    j[8, [0, 3]] = [-0.03475 - 0.975 * x4 + 0.0195 * x1, 1.0 - 0.975 * x1]
    j[9, [1, 8, 11]] = [1.231059 * x9, -1.262626 + 1.231059 * x2, 1.0]
    j[10, [0, 7, 10]] = [1.231059 * x8, -1.262626 + 1.231059 * x1, 1.0]
    j[11, [0, 3, 4, 6, 7]] = [-x8, -x7 + x8, x7, x5 - x4, -x1 + x4]
    j[12, [0, 1, 4, 5, 7, 8]] = [0.002 * x8, -0.002 * x9, -0.002 * x8 - 1.0, 0.002 * x9 - 1.0,
                                 -0.002 * (x5 - x1), -0.002 * (x2 - x6)]
    j[13, [1, 2, 5, 8, 9]] = [x9 - 500.0 + x10, -x10, -x9 + 500.0, x2 - x6, -x3 + x2]
    j[14, [1, 2, 9]] = [1.0 - 0.002 * x10, 0.002 * x10, -0.002 * (x2 - x3)]
    return j


_add(116, "HS116", "inequality",
     [0.5, 0.8, 0.9, 0.1, 0.14, 0.5, 489.0, 80.0, 650.0, 450.0, 150.0, 150.0, 150.0],
     [0.1, 0.1, 0.1, 0.0001, 0.1, 0.1, 0.1, 0.1, 500.0, 0.1, 1.0, 0.0001, 0.0001],
     [1.0, 1.0, 1.0, 0.1, 0.9, 0.9, 1000.0, 1000.0, 1000.0, 500.0, 150.0, 150.0, 150.0],
     97.58750955807,
     [0.8037731574, 0.8999858007, 0.9709824355, 0.1, 0.1908131762, 0.4606547828, 574.0775736,
      74.07757358, 500.0161602, 0.1, 20.2330907, 77.34768993, 0.006728933396],
     lambda x: x[10] + x[11] + x[12], lambda x: [0.0] * 10 + [1.0, 1.0, 1.0],
     ineq=_hs116_c, ineq_jac=_hs116_j, num_ineq=15, x0_feasible=False)

# HS117 (Colville 2, dual form)
_HS117_A = np.array([
    [-16.0, 2.0, 0.0, 1.0, 0.0],
    [0.0, -2.0, 0.0, 4.0, 2.0],
    [-3.5, 0.0, 2.0, 0.0, 0.0],
    [0.0, -2.0, 0.0, -4.0, -1.0],
    [0.0, -9.0, -2.0, 1.0, -2.8],
    [2.0, 0.0, -4.0, 0.0, 0.0],
    [-1.0, -1.0, -1.0, -1.0, -1.0],
    [-1.0, -2.0, -3.0, -2.0, -1.0],
    [1.0, 2.0, 3.0, 4.0, 5.0],
    [1.0, 1.0, 1.0, 1.0, 1.0]])
_HS117_B = np.array([-40.0, -2.0, -0.25, -4.0, -4.0, -1.0, -40.0, -60.0, 5.0, 1.0])
_HS117_C = np.array([
    [30.0, -20.0, -10.0, 32.0, -10.0],
    [-20.0, 39.0, -6.0, -31.0, 32.0],
    [-10.0, -6.0, 10.0, -6.0, -10.0],
    [32.0, -31.0, -6.0, 39.0, -20.0],
    [-10.0, 32.0, -10.0, -20.0, 30.0]])
_HS117_D = np.array([4.0, 8.0, 10.0, 6.0, 2.0])
_HS117_E = np.array([-15.0, -27.0, -36.0, -18.0, -12.0])


def _hs117_f(x):
    y = x[10:]
    return float(-_HS117_B @ x[:10] + y @ _HS117_C @ y + 2.0 * np.sum(_HS117_D * y ** 3))


def _hs117_g(x):
    y = x[10:]
    g = np.zeros(15)
    g[:10] = -_HS117_B
    g[10:] = (_HS117_C + _HS117_C.T) @ y + 6.0 * _HS117_D * y ** 2
    return g


def _hs117_c(x):
    y = x[10:]
    return 2.0 * (_HS117_C.T @ y) + 3.0 * _HS117_D * y ** 2 + _HS117_E - _HS117_A.T @ x[:10]


def _hs117_j(x):
    y = x[10:]
    j = np.zeros((5, 15))
    j[:, :10] = -_HS117_A.T
    j[:, 10:] = 2.0 * _HS117_C.T + np.diag(6.0 * _HS117_D * y)
    return j


_add(117, "HS117", "inequality", [0.001] * 6 + [60.0] + [0.001] * 8, [0.0] * 15, [INF] * 15,
     32.348679,
     [0.0, 0.0, 5.174136, 0.0, 3.061093, 11.83968, 0.0, 0.0, 0.1039071, 0.0, 0.2999929,
      0.3334709, 0.3999910, 0.4283145, 0.2239607],
     _hs117_f, _hs117_g, ineq=_hs117_c, ineq_jac=_hs117_j, num_ineq=5)


# HS118
def _hs118_f(x):
    f = 0.0
    for k in range(5):
        a, b, c = x[3 * k], x[3 * k + 1], x[3 * k + 2]
        f += 2.3 * a + 0.0001 * a * a + 1.7 * b + 0.0001 * b * b + 2.2 * c + 0.00015 * c * c
    return f


def _hs118_g(x):
    g = np.zeros(15)
    for k in range(5):
        g[3 * k] = 2.3 + 0.0002 * x[3 * k]
        g[3 * k + 1] = 1.7 + 0.0002 * x[3 * k + 1]
        g[3 * k + 2] = 2.2 + 0.0003 * x[3 * k + 2]
    return g


# Ramp rows: for j = 1..4 and the three components m, the difference d = x[3j+m] - x[3j-3+m] + 7
# lies in [0, r_m] with r = (13, 14, 13); then the five demand rows.
_HS118_RANGE = (13.0, 14.0, 13.0)
_HS118_DEMAND = (60.0, 50.0, 70.0, 85.0, 100.0)


def _hs118_c(x):
    c = []
    for j in range(1, 5):
        for m in range(3):
            d = x[3 * j + m] - x[3 * j - 3 + m] + 7.0
            c += [d, _HS118_RANGE[m] - d]
    for k in range(5):
        c.append(x[3 * k] + x[3 * k + 1] + x[3 * k + 2] - _HS118_DEMAND[k])
    return c


def _hs118_j(x):
    j = np.zeros((29, 15))
    row = 0
    for jj in range(1, 5):
        for m in range(3):
            j[row, 3 * jj + m], j[row, 3 * jj - 3 + m] = 1.0, -1.0
            j[row + 1, 3 * jj + m], j[row + 1, 3 * jj - 3 + m] = -1.0, 1.0
            row += 2
    for k in range(5):
        j[row, 3 * k:3 * k + 3] = 1.0
        row += 1
    return j


_add(118, "HS118", "inequality",
     [20.0, 55.0, 15.0, 20.0, 60.0, 20.0, 20.0, 60.0, 20.0, 20.0, 60.0, 20.0, 20.0, 60.0, 20.0],
     [8.0, 43.0, 3.0] + [0.0] * 12, [21.0, 57.0, 16.0] + [90.0, 120.0, 60.0] * 4, 664.82045,
     [8.0, 49.0, 3.0, 1.0, 56.0, 0.0, 1.0, 63.0, 6.0, 3.0, 70.0, 12.0, 5.0, 77.0, 18.0],
     _hs118_f, _hs118_g, ineq=_hs118_c, ineq_jac=_hs118_j, num_ineq=29)

# HS119: a is the 0/1 upper-triangular pattern of the objective, b the 8x16 equality matrix.
_HS119_A_PAIRS = [
    (1, 1), (1, 4), (1, 7), (1, 8), (1, 16), (2, 2), (2, 3), (2, 7), (2, 10), (3, 3), (3, 7),
    (3, 9), (3, 10), (3, 14), (4, 4), (4, 7), (4, 11), (4, 15), (5, 5), (5, 6), (5, 10),
    (5, 12), (5, 16), (6, 6), (6, 8), (6, 15), (7, 7), (7, 11), (7, 13), (8, 8), (8, 10),
    (8, 15), (9, 9), (9, 12), (9, 16), (10, 10), (10, 14), (11, 11), (11, 13), (12, 12),
    (12, 14), (13, 13), (13, 14), (14, 14), (15, 15), (16, 16)]
_HS119_A = np.zeros((16, 16))
for _i, _j in _HS119_A_PAIRS:
    _HS119_A[_i - 1, _j - 1] = 1.0
_HS119_B = np.zeros((8, 16))
# Columns 1-8 of b (rows 1-8), then the identity part and b[7, 9] = -0.36.
_HS119_B[:, 0] = [0.22, -1.46, 1.29, -1.10, 0.0, 0.0, 1.12, 0.0]
_HS119_B[:, 1] = [0.20, 0.0, -0.89, -1.06, 0.0, -1.72, 0.0, 0.45]
_HS119_B[:, 2] = [0.19, -1.30, 0.0, 0.95, 0.0, -0.33, 0.0, 0.26]
_HS119_B[:, 3] = [0.25, 1.82, 0.0, -0.54, -1.43, 0.0, 0.31, -1.10]
_HS119_B[:, 4] = [0.15, -1.15, -1.16, 0.0, 1.51, 1.62, 0.0, 0.58]
_HS119_B[:, 5] = [0.11, 0.0, -0.96, -1.78, 0.59, 1.24, 0.0, 0.0]
_HS119_B[:, 6] = [0.12, 0.80, 0.0, -0.41, -0.33, 0.21, 1.12, -1.03]
_HS119_B[:, 7] = [0.13, 0.0, -0.49, 0.0, -0.43, -0.26, 0.0, 0.10]
_HS119_B[:, 8] = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.36, 0.0]
for _k in range(7):
    _HS119_B[_k + 1, 9 + _k] = 1.0
_HS119_C = np.array([2.5, 1.1, -3.1, -3.5, 1.3, 2.1, 2.3, -1.5])


def _hs119_f(x):
    q = x * x + x + 1.0
    return float(q @ _HS119_A @ q)


def _hs119_g(x):
    q = x * x + x + 1.0
    return ((_HS119_A + _HS119_A.T) @ q) * (2.0 * x + 1.0)


_add(119, "HS119", "equality", [10.0] * 16, [0.0] * 16, [5.0] * 16, 244.899698,
     [0.03984735, 0.7919832, 0.2028703, 0.8443579, 1.269906, 0.9347387, 1.681962, 0.1553009,
      1.567870, 0.0, 0.0, 0.0, 0.6602041, 0.0, 0.6742559, 0.0],
     _hs119_f, _hs119_g, eq=lambda x: _HS119_B @ x - _HS119_C, eq_jac=lambda x: _HS119_B,
     num_eq=8, x0_feasible=False)


# ---------------------------------------------------------------------------------------------
# ---------------------------------------------------------------------------------------------
# Known-infeasible problems (numbers >= 1000). f_star is NaN; x_star is the point that minimises
# the sum of squared constraint violations (bounds kept), where one is known in closed form.
NAN = math.nan

_add(1001, "parallel_halfplanes", "inequality", [0.0, 0.0], [-INF] * 2, [INF] * 2, NAN,
     [0.75, 0.75],
     lambda x: x[0] ** 2 + x[1] ** 2, lambda x: [2.0 * x[0], 2.0 * x[1]],
     ineq=lambda x: [x[0] + x[1] - 2.0, 1.0 - x[0] - x[1]],
     ineq_jac=lambda x: [[1.0, 1.0], [-1.0, -1.0]], num_ineq=2, x0_feasible=False,
     into=INFEASIBLE)

_add(1002, "inconsistent_linear_equalities", "equality", [0.0, 0.0, 0.0], [-INF] * 3, [INF] * 3,
     NAN, [1.0, 1.0, 0.0],
     lambda x: (x[0] - x[1]) ** 2 + x[2] ** 2,
     lambda x: [2.0 * (x[0] - x[1]), -2.0 * (x[0] - x[1]), 2.0 * x[2]],
     eq=lambda x: [x[0] + x[1] - 1.0, x[0] + x[1] - 3.0],
     eq_jac=lambda x: [[1.0, 1.0, 0.0], [1.0, 1.0, 0.0]], num_eq=2, x0_feasible=False,
     into=INFEASIBLE)

_HS1003_T = 0.75 ** (1.0 / 3.0)
_add(1003, "disc_and_far_halfplane", "inequality", [0.0, 0.0], [-INF] * 2, [INF] * 2, NAN,
     [_HS1003_T, _HS1003_T],
     lambda x: x[0] + x[1], lambda x: [1.0, 1.0],
     ineq=lambda x: [1.0 - x[0] ** 2 - x[1] ** 2, x[0] + x[1] - 3.0],
     ineq_jac=lambda x: [[-2.0 * x[0], -2.0 * x[1]], [1.0, 1.0]], num_ineq=2, x0_feasible=False,
     into=INFEASIBLE)

_add(1004, "negative_sum_of_squares", "equality", [1.0, 1.0], [-INF] * 2, [INF] * 2, NAN,
     [0.0, 0.0],
     lambda x: (x[0] - 1.0) ** 2 + (x[1] - 2.0) ** 2,
     lambda x: [2.0 * (x[0] - 1.0), 2.0 * (x[1] - 2.0)],
     eq=lambda x: [x[0] ** 2 + x[1] ** 2 + 1.0],
     eq_jac=lambda x: [[2.0 * x[0], 2.0 * x[1]]], num_eq=1, x0_feasible=False, into=INFEASIBLE)

_add(1005, "bounds_exclude_halfplane", "inequality", [0.5, 0.5], [0.0, 0.0], [1.0, 1.0], NAN,
     [1.0, 1.0],
     lambda x: x[0] ** 2 + x[1] ** 2, lambda x: [2.0 * x[0], 2.0 * x[1]],
     ineq=lambda x: [x[0] + x[1] - 3.0], ineq_jac=lambda x: [[1.0, 1.0]], num_ineq=1,
     x0_feasible=False, into=INFEASIBLE)

_add(1006, "parabola_below_axis", "mixed", [1.0, 1.0], [-INF] * 2, [INF] * 2, NAN, [0.0, -0.5],
     lambda x: x[0] ** 2 + x[1] ** 2, lambda x: [2.0 * x[0], 2.0 * x[1]],
     eq=lambda x: [x[0] ** 2 - x[1]], eq_jac=lambda x: [[2.0 * x[0], -1.0]], num_eq=1,
     ineq=lambda x: [-x[1] - 1.0], ineq_jac=lambda x: [[0.0, -1.0]], num_ineq=1,
     x0_feasible=False, into=INFEASIBLE)

# ---------------------------------------------------------------------------------------------
# Feasible problems whose linearisation at x0 is inconsistent (numbers >= 2000).
_add(2001, "stationary_equality_at_start", "equality", [0.0, 0.0], [-INF] * 2, [INF] * 2, 1.0,
     [1.0, 1.0],
     lambda x: (x[0] - 2.0) ** 2 + (x[1] - 1.0) ** 2,
     lambda x: [2.0 * (x[0] - 2.0), 2.0 * (x[1] - 1.0)],
     eq=lambda x: [x[0] ** 2 - 1.0], eq_jac=lambda x: [[2.0 * x[0], 0.0]], num_eq=1,
     x0_feasible=False, into=HARD_LINEARISATION)

_add(2002, "parabola_band", "inequality", [0.0, -1.0], [-INF] * 2, [INF] * 2, 0.75,
     [math.sqrt(0.5), 0.5],
     lambda x: x[0] ** 2 + x[1] ** 2, lambda x: [2.0 * x[0], 2.0 * x[1]],
     ineq=lambda x: [x[1] - x[0] ** 2, 2.0 * x[0] ** 2 - x[1] - 0.5],
     ineq_jac=lambda x: [[-2.0 * x[0], 1.0], [4.0 * x[0], -1.0]], num_ineq=2,
     x0_feasible=False, into=HARD_LINEARISATION)


def by_number(number: int) -> Optional[Problem]:
    """The problem with this number (HS, infeasible or hard-linearisation set), or None."""
    for p in PROBLEMS + INFEASIBLE + HARD_LINEARISATION:
        if p.number == number:
            return p
    return None


def slsqp_arguments(p: Problem, maxiter: int = 500, ftol: float = 1e-10) -> dict:
    """Keyword arguments for ``scipy.optimize.minimize(**args)`` with method="SLSQP"."""
    cons = []
    if p.num_eq:
        cons.append({"type": "eq", "fun": p.eq_cons, "jac": p.eq_jac})
    if p.num_ineq:
        cons.append({"type": "ineq", "fun": p.ineq_cons, "jac": p.ineq_jac})
    bounds = [(None if math.isinf(lo) else lo, None if math.isinf(up) else up)
              for lo, up in zip(p.lower, p.upper)]
    return {"fun": p.fun, "x0": p.x0.copy(), "jac": p.grad, "bounds": bounds,
            "constraints": cons, "method": "SLSQP",
            "options": {"maxiter": maxiter, "ftol": ftol}}


def violation(p: Problem, x) -> float:
    """Largest violation of the equalities, inequalities and bounds at x (0 when feasible)."""
    x = np.asarray(x, dtype=float)
    v = 0.0
    if p.num_eq:
        v = max(v, float(np.max(np.abs(p.eq_cons(x)))))
    if p.num_ineq:
        v = max(v, float(np.max(np.maximum(0.0, -p.ineq_cons(x)))))
    v = max(v, float(np.max(np.maximum(0.0, p.lower - x))),
            float(np.max(np.maximum(0.0, x - p.upper))))
    return v


# More problems (HS8, HS9, HS36, HS37, HS41, HS44, HS54, HS55, HS57, HS59, HS62, HS74, HS75, HS84)
# live in their own module; PROBLEMS is kept in increasing order of number.
import hs_problems_hs_more_a  # noqa: E402

hs_problems_hs_more_a.register(_add)

# More problems, in their own modules (they import _add from here, so they come last).
import hs_problems_hs_more_b  # noqa: E402,F401

PROBLEMS.sort(key=lambda p: p.number)
