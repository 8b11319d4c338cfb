//! At the stored `x*` of every HS problem, `f(x*)` agrees with `f*`, the constraints and bounds
//! hold, all to the precision of the published digits.
//!
//! A published `x*` has 7-10 significant digits, so its values of `f` and `c` can only be
//! trusted to about `1e-7` times their sensitivity to a relative perturbation of `x`. The checks
//! therefore scale the tolerance `TOL = 1e-6` by that sensitivity:
//! - `|f(x*) - f*| <= TOL (|f*| + sum_j |df/dx_j x_j|)`, plus `1e-12` for `f* = 0`;
//! - `|c_i(x*)| <= TOL (1 + sum_j |dc_i/dx_j x_j|)` for equalities, and
//!   `c_i(x*) >= -TOL (1 + sum_j |dc_i/dx_j x_j|)` for inequalities;
//! - `lower_j - TOL (1 + |x_j|) <= x_j <= upper_j + TOL (1 + |x_j|)`.
//!
//! For constraints of moderate size this is the plain `1e-6` of the brief; it is looser only
//! where the constraint's terms are large (HS106's terms are ~1e6).

use semiactive_hs_suite::{HsProblem, all, hard_linearisation};

/// Relative precision of the published solutions.
const TOL: f64 = 1e-6;

/// `sum_j |row_j x_j|`, the sensitivity of a function with gradient `row` to relative
/// perturbations of `x`.
fn sensitivity(row: &[f64], x: &[f64]) -> f64 {
    row.iter().zip(x).map(|(a, b)| (a * b).abs()).sum()
}

/// Checks the stored solution of one problem; returns a description of every failure.
fn check_solution(p: &HsProblem) -> Vec<String> {
    let mut failures = Vec::new();
    let Some(x) = &p.x_star else {
        return vec![format!("{}: no x_star", p.name)];
    };
    if x.len() != p.n {
        return vec![format!("{}: x_star has length {} != n = {}", p.name, x.len(), p.n)];
    }
    let f = (p.objective)(x);
    let mut g = vec![0.0; p.n];
    (p.gradient)(x, &mut g);
    let f_tol = TOL * (p.f_star.abs() + sensitivity(&g, x)) + 1e-12;
    if (f - p.f_star).abs() > f_tol || !f.is_finite() {
        failures.push(format!("{}: f(x*) = {f:.12e} but f* = {:.12e}", p.name, p.f_star));
    }
    let m = p.num_constraints();
    let c = p.constraint_values(x);
    let mut jac = vec![0.0; m * p.n];
    (p.constraint_jacobian)(x, &mut jac);
    for (i, ci) in c.iter().enumerate() {
        let tol = TOL * (1.0 + sensitivity(&jac[i * p.n..(i + 1) * p.n], x));
        let bad = if i < p.num_eq { ci.abs() > tol } else { *ci < -tol };
        if bad || !ci.is_finite() {
            failures.push(format!("{}: c{}(x*) = {ci:.3e} (tolerance {tol:.1e})", p.name, i + 1));
        }
    }
    for (j, xj) in x.iter().enumerate() {
        let tol = TOL * (1.0 + xj.abs());
        if *xj < p.lower[j] - tol || *xj > p.upper[j] + tol {
            failures.push(format!(
                "{}: x*{} = {xj} outside [{}, {}]",
                p.name,
                j + 1,
                p.lower[j],
                p.upper[j]
            ));
        }
    }
    failures
}

#[test]
fn published_solutions_are_consistent() {
    let failures: Vec<String> = all().iter().flat_map(check_solution).collect();
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn hard_linearisation_solutions_are_consistent() {
    let failures: Vec<String> = hard_linearisation().iter().flat_map(check_solution).collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn solution_check_detects_a_wrong_f_star_or_an_infeasible_x_star() {
    let mut p = semiactive_hs_suite::by_number(71).expect("HS71 exists");
    p.f_star *= 1.0 + 1e-4;
    assert!(!check_solution(&p).is_empty(), "a wrong f* must be rejected");
    let mut p = semiactive_hs_suite::by_number(71).expect("HS71 exists");
    if let Some(x) = p.x_star.as_mut() {
        x[1] += 1e-3;
    }
    assert!(!check_solution(&p).is_empty(), "a perturbed x* must be rejected");
    // The published x5* = 1.126991 of HS119 (see its notes) is rejected.
    let mut p = semiactive_hs_suite::by_number(119).expect("HS119 exists");
    if let Some(x) = p.x_star.as_mut() {
        x[4] = 1.126991;
    }
    assert!(!check_solution(&p).is_empty(), "HS119 with the published typo must be rejected");
}

#[test]
fn published_points_that_the_notes_call_wrong_are_rejected() {
    // HS105: the published x* does not give the published (or any optimal) f*.
    let mut p = semiactive_hs_suite::by_number(105).expect("HS105 exists");
    p.x_star = Some(vec![
        0.4128928, 0.4033526, 131.2613, 164.3135, 217.4222, 12.28018, 15.77170, 20.74682,
    ]);
    p.f_star = 1138.416240;
    assert!(!check_solution(&p).is_empty());
    // HS116 and HS106: the published f* lies above the recomputed optimum by more than the
    // tolerance (9.2e-6 and 1.2e-5 relative).
    for (number, published) in [(116, 97.588409), (106, 7049.330923)] {
        let p = semiactive_hs_suite::by_number(number).expect("problem exists");
        let gap = (published - p.f_star) / p.f_star;
        assert!(gap > 5e-6, "HS{number}: published f* only {gap:e} above the stored one");
    }
}
