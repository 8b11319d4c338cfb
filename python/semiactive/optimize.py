"""``minimize``: the project's SQP solver with scipy's calling conventions.

>>> import semiactive as sa
>>> r = sa.minimize(lambda x: (x[0] - 1) ** 2 + (x[1] - 2) ** 2, [0.0, 0.0],
...                 constraints={"type": "ineq", "fun": lambda x: 1 - x @ x})
>>> r.success, r.x.round(4)
(True, array([0.4472, 0.8944]))

The solver (``semiactive_optimizer::sqp``, in Rust) is a line-search SQP with a damped-BFGS
Hessian of the Lagrangian, an l1 merit function, elastic mode for inconsistent linearisations
and QP subproblems solved by Clarabel.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import NDArray

from semiactive._native import BoundsError, SemiactiveError, SettingsError, sqp_minimize

#: Status codes of :class:`OptimizeResult` (``status``), by the solver's status name.
STATUS_CODES: Dict[str, int] = {
    "Converged": 0,
    "MaxIterations": 1,
    "MaxFunctionEvaluations": 2,
    "Infeasible": 3,
    "LineSearchFailure": 4,
    "QpFailure": 5,
    "NumericalError": 6,
    "Stopped": 7,
    "Unsolved": 8,
}


class OptimizeResult(dict):  # type: ignore[type-arg]
    """The result of :func:`minimize`, a dict with attribute access (like scipy's).

    Attributes:
        x: the solution (always within the bounds; the least-violation point if infeasible).
        fun: the objective at ``x``.
        success: whether the optimality conditions hold to ``tol``.
        status: an integer code (0 converged, see :data:`STATUS_CODES`); ``status_name`` names it.
        message: a one-line description of the outcome.
        nit: number of SQP iterations.
        nfev: number of calls of ``fun`` (finite differences included).
        njev: number of objective gradients evaluated.
        multipliers: Lagrange multipliers of the constraints, equality constraints first, then
            inequalities, in the order given (scipy's SLSQP order), with
            ``grad f = sum mu_i grad h_i + sum lambda_j grad g_j + z_lower - z_upper`` and
            ``lambda >= 0``.
        multipliers_eq, multipliers_ineq: the same split by kind.
        multipliers_lower, multipliers_upper: bound multipliers ``z_lower``, ``z_upper >= 0``.
        constraint_violation: the largest constraint violation at ``x``.
        kkt: the scaled KKT residuals (stationarity, feasibility, complementarity).
    """

    def __getattr__(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __repr__(self) -> str:
        keys = ["message", "success", "status", "fun", "x", "nit", "nfev", "njev"]
        width = max(len(k) for k in keys)
        lines = [f"{k.rjust(width)}: {self[k]!r}" for k in keys if k in self]
        return "\n".join(lines)


Constraint = Mapping[str, Any]


def minimize(
    fun: Callable[..., Any],
    x0: Any,
    jac: Union[None, bool, Callable[[NDArray[np.float64]], Any]] = None,
    bounds: Optional[Any] = None,
    constraints: Union[Constraint, Sequence[Constraint]] = (),
    tol: float = 1e-8,
    maxiter: int = 200,
) -> OptimizeResult:
    """Minimises ``fun(x)`` subject to constraints and bounds, with scipy's conventions.

    Args:
        fun: the objective ``fun(x) -> float`` (``x`` a 1-D float array); with ``jac=True`` it
            returns ``(f, gradient)``.
        x0: the start point (1-D); projected into the bounds.
        jac: the gradient: a callable ``jac(x) -> array (n,)``, ``True`` (``fun`` returns it),
            or ``None`` for finite differences (central, one-sided next to a bound).
        bounds: ``None``, a sequence of ``(min, max)`` pairs (``None`` for no bound), or an
            object with ``lb`` and ``ub`` (such as ``scipy.optimize.Bounds``).
        constraints: a dict or a sequence of dicts ``{"type": "ineq" | "eq", "fun": c,
            "jac": J (optional), "args": tuple (optional)}``; ``"ineq"`` means ``c(x) >= 0``.
            ``c`` returns a scalar or a 1-D array; ``J`` an array of shape ``(m, n)``.
        tol: absolute tolerance of stationarity, feasibility and complementarity (the relative
            stationarity tolerance is ``10 tol``).
        maxiter: iteration limit.

    Returns:
        An :class:`OptimizeResult`. Not converging is a status, not an exception.

    Raises:
        SemiactiveError (a ValueError) or a subclass for bad input: ShapeError (sizes),
        BoundsError, SettingsError (tol, maxiter), ParameterError (non-finite x0).
        An exception raised by ``fun``, ``jac`` or a constraint propagates unchanged.
    """
    if not callable(fun):
        raise TypeError("fun must be callable")
    x = np.asarray(x0, dtype=float)
    if x.ndim != 1 or x.size == 0:
        raise SemiactiveError(f"x0 must be a non-empty 1-D array, got shape {x.shape}")
    n = x.size
    if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not (tol > 0 and math.isfinite(tol)):
        raise SettingsError(f"tol must be a positive finite number, got {tol!r}")
    if isinstance(maxiter, bool) or not isinstance(maxiter, int) or maxiter < 1:
        raise SettingsError(f"maxiter must be an integer >= 1, got {maxiter!r}")
    lower, upper = _bounds(bounds, n)
    ineq, eq = _constraints(constraints)
    raw = sqp_minimize(fun, x, jac, lower, upper, ineq, eq, float(tol), int(maxiter))
    result = OptimizeResult(raw)
    result["status"] = STATUS_CODES.get(result["status_name"], 8)
    result["multipliers"] = np.concatenate([result["multipliers_eq"], result["multipliers_ineq"]])
    return result


def _bounds(bounds: Any, n: int) -> Tuple[List[float], List[float]]:
    if bounds is None:
        return [-math.inf] * n, [math.inf] * n
    if hasattr(bounds, "lb") and hasattr(bounds, "ub"):
        lb = np.broadcast_to(np.asarray(bounds.lb, dtype=float), (n,))
        ub = np.broadcast_to(np.asarray(bounds.ub, dtype=float), (n,))
        return [float(v) for v in lb], [float(v) for v in ub]
    try:
        pairs = list(bounds)
    except TypeError:
        raise BoundsError("bounds must be None, a sequence of (min, max) pairs or have lb/ub") from None
    if len(pairs) != n:
        raise BoundsError(f"bounds: expected {n} (min, max) pairs (one per variable), got {len(pairs)}")
    lower, upper = [], []
    for i, pair in enumerate(pairs):
        try:
            lo, hi = pair
        except (TypeError, ValueError):
            raise BoundsError(f"bounds[{i}] must be a pair (min, max), got {pair!r}") from None
        lower.append(-math.inf if lo is None else _float(lo, f"bounds[{i}][0]"))
        upper.append(math.inf if hi is None else _float(hi, f"bounds[{i}][1]"))
    return lower, upper


def _float(v: Any, where: str) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        raise BoundsError(f"{where} must be a number or None, got {v!r}") from None


Block = Tuple[Callable[..., Any], Optional[Callable[..., Any]]]


def _constraints(constraints: Any) -> Tuple[List[Block], List[Block]]:
    if isinstance(constraints, Mapping):
        constraints = [constraints]
    ineq: List[Block] = []
    eq: List[Block] = []
    for i, c in enumerate(constraints):
        if not isinstance(c, Mapping):
            raise SemiactiveError(f"constraints[{i}] must be a dict with 'type' and 'fun'")
        unknown = sorted(set(c) - {"type", "fun", "jac", "args"})
        if unknown:
            raise SemiactiveError(f"constraints[{i}]: unknown key {unknown[0]!r}")
        kind = c.get("type")
        if kind not in ("ineq", "eq"):
            raise SemiactiveError(f"constraints[{i}]['type'] must be 'ineq' or 'eq', got {kind!r}")
        f = c.get("fun")
        if not callable(f):
            raise TypeError(f"constraints[{i}]['fun'] must be callable")
        j = c.get("jac")
        if j is not None and not callable(j):
            raise TypeError(f"constraints[{i}]['jac'] must be callable or absent")
        args = tuple(c.get("args", ()))
        if args:
            f = _bind(f, args)
            j = _bind(j, args) if j is not None else None
        (ineq if kind == "ineq" else eq).append((f, j))
    return ineq, eq


def _bind(f: Callable[..., Any], args: Tuple[Any, ...]) -> Callable[..., Any]:
    def bound(x: Any) -> Any:
        return f(x, *args)

    return bound
