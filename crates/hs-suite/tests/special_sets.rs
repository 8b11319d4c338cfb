//! The infeasible set and the hard-linearisation set.

use semiactive_hs_suite::{HsProblem, hard_linearisation, infeasible};

/// `sum_eq c_i^2 + sum_ineq min(0, c_i)^2`, the squared violation of the constraints.
fn squared_violation(p: &HsProblem, x: &[f64]) -> f64 {
    let c = p.constraint_values(x);
    c[..p.num_eq].iter().map(|v| v * v).sum::<f64>()
        + c[p.num_eq..].iter().map(|v| v.min(0.0).powi(2)).sum::<f64>()
}

#[test]
fn infeasible_problems_are_numbered_named_and_have_nan_f_star() {
    let set = infeasible();
    assert!(set.len() >= 5);
    for p in &set {
        assert!(p.number >= 1000 && p.number < 2000, "{}", p.name);
        assert!(!p.name.is_empty() && !p.name.starts_with("HS"));
        assert!(p.f_star.is_nan(), "{}: f_star must be NaN", p.name);
        assert!(!p.x0_feasible);
    }
}

#[test]
fn least_violation_points_are_infeasible_local_minima_of_the_violation() {
    // On a grid of small steps around x_star (inside the bounds) the squared violation never
    // drops below its value at x_star, and that value is positive.
    for p in infeasible() {
        let x = p.x_star.clone().expect("least-violation point recorded");
        let v0 = squared_violation(&p, &x);
        assert!(v0 > 1e-3, "{}: violation {v0} at the least-violation point", p.name);
        assert!(p.violation(&x) > 0.0);
        for j in 0..p.n {
            for step in [1e-3, -1e-3, 1e-2, -1e-2, 0.1, -0.1] {
                let mut y = x.clone();
                y[j] = (y[j] + step).clamp(p.lower[j], p.upper[j]);
                let v = squared_violation(&p, &y);
                assert!(v >= v0 - 1e-12, "{}: violation {v} < {v0} at {y:?}", p.name);
            }
        }
    }
}

#[test]
fn infeasible_problems_have_no_feasible_sample_point() {
    // Not a proof (the proofs are in the doc comments) but a check that can fail: none of
    // 20000 deterministic points in a box around x0 (clipped to the bounds) is feasible.
    let mut state = 12345u64;
    let mut next = || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for p in infeasible() {
        for _ in 0..20000 {
            let y: Vec<f64> = (0..p.n)
                .map(|j| (p.x0[j] + 10.0 * (2.0 * next() - 1.0)).clamp(p.lower[j], p.upper[j]))
                .collect();
            assert!(p.violation(&y) > 0.0, "{}: feasible point {y:?}", p.name);
        }
    }
}

#[test]
fn hard_linearisation_problems_are_inconsistent_at_x0_only() {
    // A Farkas certificate y for the linearised constraints c(x0) + J(x0) d (= 0 / >= 0):
    // y^T J = 0 with y >= 0 on the inequality rows, and y^T c != 0 (equalities only) or
    // y^T c < 0 (with inequalities): then no step d satisfies all linearised rows.
    let certificates: [(u32, &[f64]); 2] = [(2001, &[1.0]), (2002, &[1.0, 1.0])];
    for (number, y) in certificates {
        let p = hard_linearisation().into_iter().find(|p| p.number == number).expect("exists");
        let m = p.num_constraints();
        assert_eq!(y.len(), m);
        let c = p.constraint_values(&p.x0);
        let mut jac = vec![0.0; m * p.n];
        (p.constraint_jacobian)(&p.x0, &mut jac);
        for j in 0..p.n {
            let yj: f64 = (0..m).map(|i| y[i] * jac[i * p.n + j]).sum();
            assert!(yj.abs() < 1e-14, "{}: y^T J = {yj} in column {j}", p.name);
        }
        let yc: f64 = y.iter().zip(&c).map(|(a, b)| a * b).sum();
        if p.num_ineq == 0 {
            assert!(yc.abs() > 0.1, "{}: y^T c = {yc}", p.name);
        } else {
            assert!(y[p.num_eq..].iter().all(|v| *v >= 0.0));
            assert!(yc < -0.1, "{}: y^T c = {yc}", p.name);
        }
        // ... and yet the problem is feasible: x_star satisfies everything.
        let x = p.x_star.clone().expect("solution recorded");
        assert!(p.violation(&x) < 1e-15, "{}: x_star infeasible", p.name);
        assert!(((p.objective)(&x) - p.f_star).abs() < 1e-15);
        assert!(p.number >= 2000);
    }
}
