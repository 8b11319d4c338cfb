"""The peer solvers of one band problem, each run through the same multi-start
(problem.multi_start):

- scipy.optimize.minimize(method="SLSQP") with the model's objective, gradient, constraints and
  Jacobian;
- CasADi's IPOPT over a Python callback of the same model (casadi.Callback with a Jacobian
  callback; the Hessian by IPOPT's limited-memory BFGS, as IPOPT needs for a black box);
- CasADi's IPOPT over CasADi's own symbolic expressions (model_casadi), with exact Hessians by
  automatic differentiation, the seeding grid evaluated by the same expressions (Function.map).

Settings: SLSQP ftol 1e-10, maxiter 200; IPOPT tol 1e-9, max_iter 200, bound_relax_factor 0
(the iterates stay in the box, where the model is defined), everything else at its default. The objective is scaled to about 1 at the box centre and the constraints are normalised
margins, so these tolerances mean the same for all.
"""

from __future__ import annotations

import warnings
from typing import Dict, List, Optional, Tuple

import casadi as ca
import numpy as np
import scipy.optimize

import model_casadi as mc
from problem import (
    C_MAX,
    FD_MAX,
    FD_MIN,
    G,
    BandNLP,
    BandSpec,
    Candidate,
    best_of,
    grid_points,
    margins_values,
    score_grid,
    select_starts,
)

SLSQP_OPTIONS = {"ftol": 1e-10, "maxiter": 200}
IPOPT_OPTIONS = {
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "print_time": 0,
    "ipopt.tol": 1e-9,
    "ipopt.max_iter": 200,
    # iterates stay inside [0, 1]^2: the model is undefined for negative damping
    "ipopt.bound_relax_factor": 0.0,
}
IPOPT_OK = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


def slsqp(nlp: BandNLP, x0: np.ndarray) -> Tuple[np.ndarray, bool, int]:
    """One SLSQP run from x0 on [0, 1]^2."""
    cons = [{"type": "ineq", "fun": nlp.g, "jac": nlp.dg}] if nlp.m else []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = scipy.optimize.minimize(
            nlp.f, x0, jac=nlp.df, bounds=[(0.0, 1.0)] * 2, constraints=cons, method="SLSQP",
            options=SLSQP_OPTIONS,
        )
    return r.x, bool(r.success), int(r.nit)


class _ModelJacobian(ca.Callback):
    """d(f, g)/dx of the current NLP (inputs x and the nominal outputs f, g)."""

    def __init__(self, owner: "IpoptCallback", opts: Dict) -> None:
        ca.Callback.__init__(self)
        self.owner = owner
        self.construct("model_jac", opts)

    def get_n_in(self) -> int:
        return 3

    def get_n_out(self) -> int:
        return 2

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense([(2, 1), (1, 1), (self.owner.m, 1)][i])

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense([(1, 2), (self.owner.m, 2)][i])

    def eval(self, arg: List) -> List:
        _, df, _, dg = self.owner.nlp.evaluate(np.asarray(arg[0]).ravel())
        return [df.reshape(1, 2), dg]


class IpoptCallback(ca.Callback):
    """(f, g) of the current NLP as a CasADi function; `nlp` is swapped between problems with
    the same number of constraints, so one IPOPT instance serves them all."""

    def __init__(self, m: int, opts: Optional[Dict] = None) -> None:
        ca.Callback.__init__(self)
        self.m = m
        self.nlp: Optional[BandNLP] = None
        self._jacobians: List[_ModelJacobian] = []
        self.construct("model", opts or {})

    def get_n_in(self) -> int:
        return 1

    def get_n_out(self) -> int:
        return 2

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(2, 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(1, 1) if i == 0 else ca.Sparsity.dense(self.m, 1)

    def eval(self, arg: List) -> List:
        assert self.nlp is not None
        f, _, g, _ = self.nlp.evaluate(np.asarray(arg[0]).ravel())
        return [f, g]

    def has_jacobian(self) -> bool:
        return True

    def get_jacobian(self, name: str, inames: List, onames: List, opts: Dict) -> ca.Function:
        jac = _ModelJacobian(self, opts)
        self._jacobians.append(jac)  # CasADi holds no Python reference: keep every one alive
        return jac


class IpoptOverCallback:
    """IPOPT (limited-memory Hessian) over the model of the NLP it is given, one solver per
    constraint count, built once."""

    def __init__(self) -> None:
        self._solvers: Dict[int, Tuple[IpoptCallback, ca.Function]] = {}

    def solver(self, m: int) -> Tuple[IpoptCallback, ca.Function]:
        if m not in self._solvers:
            cb = IpoptCallback(m)
            x = ca.MX.sym("x", 2)
            f, g = cb(x)
            opts = dict(IPOPT_OPTIONS, **{"ipopt.hessian_approximation": "limited-memory"})
            self._solvers[m] = (cb, ca.nlpsol("ipopt_cb", "ipopt", {"x": x, "f": f, "g": g}, opts))
        return self._solvers[m]

    def __call__(self, nlp: BandNLP, x0: np.ndarray) -> Tuple[np.ndarray, bool, int]:
        cb, solver = self.solver(nlp.m)
        cb.nlp = nlp
        r = solver(x0=x0, lbx=0.0, ubx=1.0, lbg=0.0, ubg=np.inf)
        st = solver.stats()
        return np.asarray(r["x"]).ravel(), st["return_status"] in IPOPT_OK, int(st["iter_count"])


class IpoptSymbolic:
    """IPOPT over CasADi's symbolic model of a band policy (objective output, band,
    constraints), with the plant (ms, mu, k, kt, a, sigma, v), the rattle space and the objective
    scale as parameters: built once per policy, solved for any car / road / speed."""

    def __init__(
        self, objective: str, band: Tuple[float, Optional[float]], constraints: Tuple[str, ...],
        plants: List[List[float]],
    ) -> None:
        """`plants`: the parameter vectors (ms, mu, k, kt, a, sigma, v) it will be used for; the
        quadrature's panel count is the smallest that has converged to 1e-8 over the seeding
        grid for all of them (model_casadi.choose_panels)."""
        self.constraints = constraints
        x = ca.SX.sym("x", 2)
        p = ca.SX.sym("p", 9)  # plant (7), rattle space, objective scale
        c1, c2 = x[0] * C_MAX, x[1] * C_MAX
        f1, f2 = band
        self.panels = mc.choose_panels(objective, f1, f2, plants, grid_points() * C_MAX)
        obj = mc.band_variance(p, c1, c2, objective, f1, f2, panels=self.panels)
        full = mc.full_band_variances(p, c1, c2, ("rel_velocity", "sprung_velocity", "rattle_space", "tyre_deflection"))
        v, s, rattle, tyre = (ca.sqrt(q) for q in full)
        force = c1 * v + c2 * s
        static = G * (p[0] + p[1]) / p[3]
        rows = {
            "fd_max": 1.0 - force / FD_MAX,
            "fd_min": force / FD_MIN - 1.0,
            "rattle_space": 1.0 - rattle / p[7],
            "tyre_deflection": 1.0 - tyre / static,
        }
        g = ca.vertcat(*(rows[n] for n in constraints))
        # the seeding grid: objective and RMS values at the 48 points, one mapped call
        self.raw = ca.Function("raw", [x, p], [obj, ca.vertcat(v, s, rattle, tyre)]).map(len(grid_points()))
        self.solver = ca.nlpsol("ipopt_sym", "ipopt", {"x": x, "p": p, "f": obj / p[8], "g": g}, IPOPT_OPTIONS)
        self.m = len(constraints)

    @staticmethod
    def plant(spec: BandSpec) -> List[float]:
        """(ms, mu, k, kt, a, sigma, v) of a problem."""
        c, r = spec.car, spec.road
        return [c.ms, c.mu, c.k, c.kt, r.a, r.sigma, spec.speed]

    @classmethod
    def params(cls, spec: BandSpec) -> List[float]:
        return cls.plant(spec) + [spec.car.rattle_space]

    def solve(self, spec: BandSpec) -> Candidate:
        pts = grid_points()
        base = self.params(spec)
        obj, rms = self.raw(pts.T, base + [1.0])
        obj, rms = np.asarray(obj).ravel(), np.asarray(rms).T
        reference = float(obj[int(np.flatnonzero((pts[:, 0] == 0.5) & (pts[:, 1] == 0.5))[0])])
        c1, c2 = pts[:, 0] * C_MAX, pts[:, 1] * C_MAX
        starts = select_starts(score_grid(spec, obj, margins_values(spec, c1, c2, rms), pts))
        p = base + [reference]
        results = []
        for s0 in starts:
            r = self.solver(x0=s0.x, p=p, lbx=0.0, ubx=1.0, lbg=0.0, ubg=np.inf)
            st = self.solver.stats()
            x = np.clip(np.asarray(r["x"]).ravel(), 0.0, 1.0)
            g = np.asarray(r["g"]).ravel()
            viol = float(np.sum(np.maximum(-g, 0.0))) if g.size else 0.0
            results.append(Candidate(x, float(r["f"]) * reference, viol, st["return_status"] in IPOPT_OK, int(st["iter_count"])))
        best = best_of(results)
        best.nit = sum(r.nit for r in results)
        return best
