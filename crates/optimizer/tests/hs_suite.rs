//! The Hock-Schittkowski suite (`semiactive_hs_suite`): every problem from its standard start.
//!
//! Each problem of `all()` must end `Converged` with `|f - f*| <= 1e-6 max(1, |f*|)` and a
//! constraint violation `<= 1e-6`, except the few recorded in [`exceptions`] with the evidence
//! that the test re-checks: a different strict local minimum (the first-order sufficient
//! condition: `n` active constraints with linearly independent gradients and positive
//! multipliers, which makes the point a strict local minimiser), a problem without KKT point, or
//! a failure of ours (HS54), pinned down so that any change of behaviour shows.
//! Every `infeasible()` problem must end `Infeasible`; every `hard_linearisation()` one must be
//! solved like the main suite.

mod hs_support;

use hs_support::HsAdapter;
use nalgebra::{DMatrix, DVector};
use semiactive_hs_suite::HsProblem;
use semiactive_optimizer::sqp::{SqpSettings, SqpSolution, SqpSolver, SqpStatus};

fn solve(p: &HsProblem) -> SqpSolution {
    let mut solver = SqpSolver::new(SqpSettings::default()).unwrap();
    solver.solve(&HsAdapter::new(p), &DVector::from_vec(p.x0.clone())).unwrap()
}

fn relative_error(p: &HsProblem, sol: &SqpSolution) -> f64 {
    (sol.objective - p.f_star).abs() / p.f_star.abs().max(1.0)
}

fn summary(p: &HsProblem, sol: &SqpSolution) -> String {
    format!(
        "HS{} {:?}: f = {:.12} (f* = {:.12}, rel. err {:.1e}), violation {:.1e}, {} it, \
         {} f-evals, {} g-evals, x = {:?}, KKT {:?}",
        p.number,
        sol.status,
        sol.objective,
        p.f_star,
        relative_error(p, sol),
        sol.constraint_violation,
        sol.iterations,
        sol.function_evaluations,
        sol.gradient_evaluations,
        sol.x.as_slice(),
        sol.kkt
    )
}

/// Checks that `sol` is a strict local minimiser by the first-order sufficient condition:
/// KKT holds, exactly `n` constraints (bounds included) are active, their gradients are linearly
/// independent and all their multipliers are positive.
fn strict_vertex_minimum(p: &HsProblem, sol: &SqpSolution) -> Result<(), String> {
    if sol.status != SqpStatus::Converged {
        return Err(format!("not converged: {:?}", sol.status));
    }
    let n = p.n;
    let x = sol.x.as_slice();
    let mut jac = vec![0.0; p.num_constraints() * n];
    (p.constraint_jacobian)(x, &mut jac);
    let c = p.constraint_values(x);
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut multipliers = Vec::new();
    for i in 0..p.num_constraints() {
        let is_eq = i < p.num_eq;
        if is_eq || c[i].abs() <= 1e-7 {
            rows.push(jac[i * n..(i + 1) * n].to_vec());
            multipliers.push(if is_eq {
                sol.multipliers.equalities[i].abs()
            } else {
                sol.multipliers.inequalities[i - p.num_eq]
            });
        }
    }
    for j in 0..n {
        let mut e = vec![0.0; n];
        e[j] = 1.0;
        if (x[j] - p.lower[j]).abs() <= 1e-9 {
            rows.push(e.clone());
            multipliers.push(sol.multipliers.lower_bounds[j]);
        }
        if (p.upper[j] - x[j]).abs() <= 1e-9 {
            rows.push(e);
            multipliers.push(sol.multipliers.upper_bounds[j]);
        }
    }
    if rows.len() != n {
        return Err(format!("{} active constraints, need {n}", rows.len()));
    }
    let m = DMatrix::from_fn(n, n, |i, j| rows[i][j]);
    let smallest = m.singular_values().min();
    if smallest < 1e-6 {
        return Err(format!("active gradients nearly dependent (sigma_min {smallest:.1e})"));
    }
    if let Some(bad) = multipliers.iter().find(|&&l| l <= 1e-6) {
        return Err(format!("a multiplier is not positive: {bad:.1e} in {multipliers:?}"));
    }
    Ok(())
}

/// Checks that `sol` is a strict local minimiser by the second-order sufficient conditions:
/// KKT holds, every active inequality and bound has a positive multiplier (strict
/// complementarity), and the Hessian of the Lagrangian, by central differences of its gradient,
/// is positive definite on the null space of the active constraints' gradients.
fn second_order_sufficient(p: &HsProblem, sol: &SqpSolution) -> Result<(), String> {
    if sol.status != SqpStatus::Converged {
        return Err(format!("not converged: {:?}", sol.status));
    }
    let n = p.n;
    let m = p.num_constraints();
    let x = sol.x.as_slice().to_vec();
    let c = p.constraint_values(&x);
    let mut lambda = vec![0.0; m];
    let mut active: Vec<Vec<f64>> = Vec::new();
    let mut jac = vec![0.0; m * n];
    (p.constraint_jacobian)(&x, &mut jac);
    for i in 0..m {
        if i < p.num_eq {
            lambda[i] = sol.multipliers.equalities[i];
            active.push(jac[i * n..(i + 1) * n].to_vec());
        } else {
            lambda[i] = sol.multipliers.inequalities[i - p.num_eq];
            if c[i].abs() <= 1e-7 {
                if lambda[i] <= 1e-8 {
                    return Err(format!("constraint {i} active with multiplier {:.1e}", lambda[i]));
                }
                active.push(jac[i * n..(i + 1) * n].to_vec());
            }
        }
    }
    for j in 0..n {
        let on_lower = (x[j] - p.lower[j]).abs() <= 1e-9;
        let on_upper = (p.upper[j] - x[j]).abs() <= 1e-9;
        if on_lower || on_upper {
            let z = if on_lower {
                sol.multipliers.lower_bounds[j]
            } else {
                sol.multipliers.upper_bounds[j]
            };
            if z <= 1e-8 {
                return Err(format!("bound of x{j} active with multiplier {z:.1e}"));
            }
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            active.push(e);
        }
    }
    // Gradient of the Lagrangian at a point.
    let grad_lagrangian = |y: &[f64]| -> Vec<f64> {
        let mut g = vec![0.0; n];
        (p.gradient)(y, &mut g);
        let mut jy = vec![0.0; m * n];
        (p.constraint_jacobian)(y, &mut jy);
        for i in 0..m {
            for j in 0..n {
                g[j] -= lambda[i] * jy[i * n + j];
            }
        }
        g
    };
    let mut hessian = DMatrix::zeros(n, n);
    for j in 0..n {
        let h = 1e-5 * x[j].abs().max(1.0);
        let (mut xp, mut xm) = (x.clone(), x.clone());
        xp[j] += h;
        xm[j] -= h;
        let (gp, gm) = (grad_lagrangian(&xp), grad_lagrangian(&xm));
        for i in 0..n {
            hessian[(i, j)] = (gp[i] - gm[i]) / (2.0 * h);
        }
    }
    let hessian = (&hessian + hessian.transpose()) * 0.5;
    // Null space of the active gradients.
    let na = active.len();
    let basis = if na == 0 {
        DMatrix::identity(n, n)
    } else {
        let a = DMatrix::from_fn(na, n, |i, j| active[i][j]);
        let svd = (a.transpose() * &a).symmetric_eigen();
        let scale = svd.eigenvalues.max().max(1e-300);
        let cols: Vec<_> = (0..n)
            .filter(|&k| svd.eigenvalues[k] <= 1e-10 * scale)
            .map(|k| svd.eigenvectors.column(k).into_owned())
            .collect();
        if cols.is_empty() {
            return Ok(()); // a vertex: the critical cone is {0}
        }
        DMatrix::from_columns(&cols)
    };
    let reduced = basis.transpose() * hessian * &basis;
    let eig = reduced.symmetric_eigen().eigenvalues;
    let (lo, hi) = (eig.min(), eig.amax().max(1e-300));
    if lo <= 1e-6 * hi {
        return Err(format!("reduced Hessian not positive definite: eigenvalues {eig:?}"));
    }
    Ok(())
}

/// How a recorded exception is re-checked.
enum Evidence {
    /// A different strict local minimum at this point, with this objective.
    LocalMinimum { x: &'static [f64], f: f64 },
    /// The problem has no KKT point at its solution; the check is what we do reach.
    NoKktPoint(fn(&HsProblem, &SqpSolution) -> Result<(), String>),
    /// Our solver fails on the problem; the check pins down how, so that a change of behaviour
    /// (for the better or the worse) makes the test fail until the record is updated.
    KnownFailure(fn(&HsProblem, &SqpSolution) -> Result<(), String>),
}

/// The problems whose published optimum is not reached from the standard start, with the reason.
fn exceptions(number: u32) -> Option<(Evidence, &'static str)> {
    match number {
        16 => Some((
            Evidence::LocalMinimum {
                x: &[-0.5, std::f64::consts::FRAC_1_SQRT_2],
                f: 23.144660940672622,
            },
            "x0 = (-2, 1) is projected onto x1 = -0.5; the iterates stay on that bound and end at \
             the vertex x1 = -0.5, x1 + x2^2 = 0 (f = 23.1447), a strict local minimum (two \
             active constraints, independent gradients, positive multipliers). scipy's SLSQP ends \
             at the same point.",
        )),
        20 => Some((
            Evidence::LocalMinimum { x: &[-0.5, 0.8660254037844386], f: 40.19872981077807 },
            "x0 = (-2, 1) is projected onto x1 = -0.5; the iterates end at the vertex x1 = -0.5, \
             x1^2 + x2^2 = 1 (f = 40.1987), a strict local minimum; the published x* = (0.5, \
             0.866) mirrors it. scipy's SLSQP ends at the same point.",
        )),
        97 | 98 => Some((
            Evidence::LocalMinimum {
                x: &[0.0, 0.0, 0.06332174338883448, 0.0, 0.0, 0.0134],
                f: 4.071246356513222,
            },
            "HS97/HS98 (the same first two constraints; the last two are inactive at both points): \
             the iterates from x0 = 0 end at the vertex x1 = x2 = x4 = x5 = 0, x6 = 0.0134 (upper \
             bound), 204.2 x3 + 1495.5 x6 = 32.97 (first constraint active), f = 4.0712, a strict \
             local minimum: six active constraints with independent gradients and positive \
             multipliers (0.310 for the constraint, 2.32, 19.96, 26.8, 46.5 for the lower bounds of \
             x1, x2, x4, x5, 458.9 for the upper bound of x6). The published f* = 3.1358091 is the \
             vertex x1 = 0.26856, x5 = 0.028, x6 = 0.0134. With bfgs_initial_scaling = false our \
             solver reaches f* in 6 iterations; scipy's SLSQP ends near f* (3.13581) but reports \
             failure (HS97: 'Inequality constraints incompatible', violation 1.2e-6; HS98: \
             'Positive directional derivative for linesearch').",
        )),
        54 => Some((
            Evidence::KnownFailure(|p, sol| {
                // The first step (B = I) moves x5 by -0.61, twelve standard deviations of the
                // Gaussian-shaped objective f = -exp(-Q/2), onto its plateau, where the gradient
                // is about 1e-31: a numerical stationary point, not a minimum.
                let mut g = vec![0.0; p.n];
                (p.gradient)(sol.x.as_slice(), &mut g);
                let flat = g.iter().all(|v| v.abs() <= 1e-20);
                if !(flat && sol.objective - p.f_star > 0.5) {
                    return Err(format!(
                        "no longer stops on the plateau: f = {}, |grad f| = {:.1e}",
                        sol.objective,
                        g.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
                    ));
                }
                Ok(())
            }),
            "NOT SOLVED (our failure, counted as such in docs/bench-notes/sqp.md). The variables' \
             scales run from 1e-3 to 1e8 and the identity start of the quasi-Newton matrix gives a \
             first step that restores the equality x1 + 4000 x2 = 17600 (violation 5600 at x0; the \
             l1 merit accepts the step for that) and overshoots x5 onto the plateau of \
             f = -exp(-Q/2), where f = -7e-34 and the gradient 1.8e-31 passes every stationarity \
             test. scipy's SLSQP stops at the same point and reports success. With the variables \
             scaled by the objective's standard deviations the solver reaches f* in 5 iterations.",
        )),
        13 => Some((
            Evidence::NoKktPoint(|p, sol| {
                // The iterates approach the cusp x* = (1, 0) with multipliers growing without
                // bound, switch to the elastic QP past the multiplier limit, and the solve ends
                // without a KKT certificate (a line-search failure at x = (1.00055, 0)), feasible
                // to 1e-6 and within 2e-3 of f* (below it: the cubic constraint allows
                // x1 = 1 + v^(1/3) at a violation v).
                if sol.status == SqpStatus::Converged {
                    return Err("claims convergence although no KKT point exists".into());
                }
                let err = relative_error(p, sol);
                if sol.constraint_violation > 1e-6 || err > 2e-3 {
                    return Err(format!(
                        "violation {:.1e}, error {err:.1e}",
                        sol.constraint_violation
                    ));
                }
                Ok(())
            }),
            "x* = (1, 0) is a cusp where no constraint qualification holds and no KKT multipliers \
             exist (see the suite's notes), so a KKT test cannot certify it. scipy's SLSQP also \
             fails (iteration limit, f = 0.9999933).",
        )),
        55 => Some((
            Evidence::LocalMinimum {
                x: &[1.0, 5.0 / 3.0, 1.0 / 3.0, 0.0, 1.0 / 3.0, 5.0 / 3.0],
                f: 20.0 / 3.0,
            },
            "the feasible set is the segment x(t) = (t, (t + 4)/3, (5 - 4t)/3, 1 - t, (2 - t)/3, \
             (1 + 4t)/3), 0 <= t <= 1 (the six equalities have rank 5), on which f = (t + 16)/3 \
             + exp(t - t^2); f'(1) = -2/3 < 0, so the end t = 1 (x1 = 1, x4 = 0 at their \
             bounds, f = 20/3) is a strict local minimum besides the published t = 0 (f = 19/3). \
             x0 = (1, 2, 0, 0, 0, 2) has x1 = 1, x4 = 0 already; the first QP step lands on t = 1. \
             scipy's SLSQP ends at the same point.",
        )),
        59 => Some((
            Evidence::LocalMinimum {
                x: &[46.399576660012904, 52.219689784776165],
                f: -6.754566019134586,
            },
            "an interior stationary point (no constraint or bound active: x1 x2 - 700 = 1723, \
             x2 - x1^2/125 = 35, (x2 - 50)^2 - 5 (x1 - 55) = 47.9) with a positive definite \
             Hessian (eigenvalues 0.0335, 0.1406), so a strict local minimum (f = -6.75457) \
             besides the published one (f* = -7.80424 on x1 x2 = 700). x0 = (90, 10) violates \
             x1 <= 75 and is projected onto it. scipy's SLSQP ends at the same point.",
        )),
        _ => None,
    }
}

#[test]
fn every_problem_reaches_the_published_optimum_or_a_recorded_exception() {
    let mut failures = Vec::new();
    let mut solved = 0;
    let problems = semiactive_hs_suite::all();
    for p in &problems {
        let sol = solve(p);
        let line = summary(p, &sol);
        println!("{line}");
        match exceptions(p.number) {
            None => {
                let ok = sol.status == SqpStatus::Converged
                    && relative_error(p, &sol) <= 1e-6
                    && sol.constraint_violation <= 1e-6
                    && p.violation(sol.x.as_slice()) <= 1e-6;
                if ok {
                    solved += 1;
                } else {
                    failures.push(line);
                }
            }
            Some((Evidence::LocalMinimum { x, f }, why)) => {
                let near =
                    sol.x.iter().zip(x).all(|(a, b)| (a - b).abs() <= 1e-6 * b.abs().max(1.0));
                let check =
                    strict_vertex_minimum(p, &sol).or_else(|_| second_order_sufficient(p, &sol));
                if !(near && (sol.objective - f).abs() <= 1e-6 * f.abs().max(1.0) && check.is_ok())
                {
                    failures.push(format!(
                        "{line}\n  recorded exception no longer holds ({why}): {check:?}"
                    ));
                }
            }
            Some((Evidence::NoKktPoint(check) | Evidence::KnownFailure(check), why)) => {
                if let Err(e) = check(p, &sol) {
                    failures
                        .push(format!("{line}\n  recorded exception no longer holds ({why}): {e}"));
                }
            }
        }
    }
    println!("{solved} of {} problems reach f*", problems.len());
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn infeasible_problems_end_infeasible() {
    let problems = semiactive_hs_suite::infeasible();
    assert!(!problems.is_empty(), "the suite has no infeasible problems");
    let mut failures = Vec::new();
    for p in &problems {
        let sol = solve(p);
        println!("{}", summary(p, &sol));
        if sol.status != SqpStatus::Infeasible {
            failures.push(summary(p, &sol));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn hard_linearisation_problems_are_solved() {
    let problems = semiactive_hs_suite::hard_linearisation();
    assert!(!problems.is_empty(), "the suite has no hard-linearisation problems");
    let mut failures = Vec::new();
    for p in &problems {
        let sol = solve(p);
        println!("{}", summary(p, &sol));
        let ok = sol.status == SqpStatus::Converged
            && relative_error(p, &sol) <= 1e-6
            && sol.constraint_violation <= 1e-6;
        if !ok {
            failures.push(summary(p, &sol));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
