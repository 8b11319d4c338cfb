//! Every analytic gradient and constraint Jacobian agrees with finite differences at `x0` and at
//! three deterministic points inside the bounds.

mod common;

use common::{agree, finite_difference_jacobian, sample_points};
use semiactive_hs_suite::{HsProblem, all, hard_linearisation, infeasible};

/// Relative agreement required between analytic and finite-difference derivatives.
const REL: f64 = 1e-6;

/// Checks one problem; returns a description of every disagreement.
fn check(p: &HsProblem) -> Vec<String> {
    let mut failures = Vec::new();
    let m = p.num_constraints();
    for x in sample_points(p) {
        let mut g = vec![f64::NAN; p.n];
        (p.gradient)(&x, &mut g);
        let (g_fd, g_noise) = finite_difference_jacobian(&x, 1, |x, out| out[0] = (p.objective)(x));
        for j in 0..p.n {
            if !agree(g[j], g_fd[j], REL, g_noise[j]) {
                failures.push(format!(
                    "{}: df/dx{} = {} but finite differences give {} at {:?}",
                    p.name,
                    j + 1,
                    g[j],
                    g_fd[j],
                    x
                ));
            }
        }
        if m == 0 {
            continue;
        }
        let mut jac = vec![f64::NAN; m * p.n];
        (p.constraint_jacobian)(&x, &mut jac);
        let (jac_fd, jac_noise) = finite_difference_jacobian(&x, m, p.constraints);
        for i in 0..m {
            for j in 0..p.n {
                let (a, b) = (jac[i * p.n + j], jac_fd[i * p.n + j]);
                if !agree(a, b, REL, jac_noise[i * p.n + j]) {
                    failures.push(format!(
                        "{}: dc{}/dx{} = {} but finite differences give {} at {:?}",
                        p.name,
                        i + 1,
                        j + 1,
                        a,
                        b,
                        x
                    ));
                }
            }
        }
    }
    failures
}

#[test]
fn hs_gradients_and_jacobians_match_finite_differences() {
    let failures: Vec<String> = all().iter().flat_map(check).collect();
    assert!(failures.is_empty(), "{} disagreements:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn special_sets_gradients_and_jacobians_match_finite_differences() {
    let failures: Vec<String> =
        infeasible().iter().chain(hard_linearisation().iter()).flat_map(check).collect();
    assert!(failures.is_empty(), "{} disagreements:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn finite_difference_check_detects_a_wrong_gradient() {
    // The check must be able to fail: a problem with a deliberately wrong gradient is rejected.
    fn wrong_gradient(x: &[f64], g: &mut [f64]) {
        let hs1 = semiactive_hs_suite::by_number(1).expect("HS1 exists");
        (hs1.gradient)(x, g);
        g[0] *= 1.0 + 1e-5;
    }
    let mut p = semiactive_hs_suite::by_number(1).expect("HS1 exists");
    p.gradient = wrong_gradient;
    assert!(!check(&p).is_empty());
}
