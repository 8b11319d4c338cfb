//! Shapes, bounds, kinds, numbering and the declared feasibility of `x0`.

use semiactive_hs_suite::{HsProblem, ProblemKind, all, by_number, hard_linearisation, infeasible};

/// The problems the brief requires (issue 3 and the hs-suite task).
const REQUIRED: [u32; 76] = [
    1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
    28, 29, 30, 31, 32, 33, 34, 35, 38, 39, 40, 42, 43, 45, 46, 47, 48, 49, 50, 51, 52, 53, 56, 60,
    61, 63, 64, 65, 66, 71, 72, 73, 76, 77, 78, 79, 80, 81, 83, 93, 100, 104, 105, 106, 108, 110,
    113, 116, 117, 118, 119,
];

/// Problems added after the first collection (HS8-HS84 and HS86-HS114 batches).
const ADDED: [u32; 28] = [
    8, 9, 36, 37, 41, 44, 54, 55, 57, 59, 62, 74, 75, 84, 86, 95, 96, 97, 98, 99, 101, 102, 103,
    107, 109, 111, 112, 114,
];

/// Checks the shape and bookkeeping of one problem.
fn check_shape(p: &HsProblem) -> Vec<String> {
    let mut failures = Vec::new();
    let mut fail = |msg: String| failures.push(format!("{}: {msg}", p.name));
    if p.x0.len() != p.n || p.lower.len() != p.n || p.upper.len() != p.n {
        fail(format!(
            "lengths x0 {}, lower {}, upper {} for n = {}",
            p.x0.len(),
            p.lower.len(),
            p.upper.len(),
            p.n
        ));
        return failures;
    }
    if let Some(x) = p.x_star.as_ref().filter(|x| x.len() != p.n) {
        fail(format!("x_star has length {}", x.len()));
    }
    for j in 0..p.n {
        if p.lower[j].is_nan() || p.upper[j].is_nan() || p.lower[j] > p.upper[j] {
            fail(format!("bounds of x{} are [{}, {}]", j + 1, p.lower[j], p.upper[j]));
        }
        if !p.x0[j].is_finite() {
            fail(format!("x0[{j}] = {}", p.x0[j]));
        }
    }
    if p.kind != ProblemKind::from_counts(p.num_eq, p.num_ineq) {
        fail(format!("kind {:?} but {} eq / {} ineq", p.kind, p.num_eq, p.num_ineq));
    }
    if p.notes.is_empty() {
        fail("no notes".into());
    }
    // The functions produce finite values of the right size at x0.
    if !(p.objective)(&p.x0).is_finite() {
        fail("f(x0) not finite".into());
    }
    let mut g = vec![f64::NAN; p.n];
    (p.gradient)(&p.x0, &mut g);
    if g.iter().any(|v| !v.is_finite()) {
        fail(format!("gradient at x0 not finite: {g:?}"));
    }
    let m = p.num_constraints();
    let mut c = vec![f64::NAN; m];
    (p.constraints)(&p.x0, &mut c);
    if c.iter().any(|v| !v.is_finite()) {
        fail(format!("constraints at x0 not finite: {c:?}"));
    }
    let mut jac = vec![f64::NAN; m * p.n];
    (p.constraint_jacobian)(&p.x0, &mut jac);
    if jac.iter().any(|v| !v.is_finite()) {
        fail("Jacobian at x0 not finite".into());
    }
    // The declared feasibility of x0 is what the functions say (feasible as published means
    // exactly feasible; 1e-12 allows for rounding in e.g. sqrt(2)/2 or asin).
    let feasible = p.violation(&p.x0) <= 1e-12;
    if feasible != p.x0_feasible {
        fail(format!(
            "x0_feasible = {} but the violation at x0 is {:e}",
            p.x0_feasible,
            p.violation(&p.x0)
        ));
    }
    failures
}

#[test]
fn every_problem_has_consistent_shapes_kinds_and_x0_feasibility() {
    let failures: Vec<String> = all()
        .iter()
        .chain(infeasible().iter())
        .chain(hard_linearisation().iter())
        .flat_map(check_shape)
        .collect();
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn all_required_problems_are_present_in_order_and_unique() {
    // Every problem issue 3 names (and the first collection's others) is present; more may be.
    let numbers: Vec<u32> = all().iter().map(|p| p.number).collect();
    for required in REQUIRED.into_iter().chain(ADDED) {
        assert!(numbers.contains(&required), "HS{required} is missing");
    }
    assert!(numbers.windows(2).all(|w| w[0] < w[1]), "not strictly increasing: {numbers:?}");
    for p in all() {
        assert_eq!(p.name, format!("HS{}", p.number));
    }
}

#[test]
fn by_number_finds_every_problem_and_nothing_else() {
    for p in all().iter().chain(infeasible().iter()).chain(hard_linearisation().iter()) {
        let q = by_number(p.number).expect("listed problem is found");
        assert_eq!((q.number, q.name, q.n), (p.number, p.name, p.n));
    }
    for missing in [0, 120, 999, 1000, 1999, 3000] {
        assert!(by_number(missing).is_none(), "HS{missing} is not transcribed");
    }
}

#[test]
fn every_kind_of_problem_is_represented() {
    let kinds: Vec<ProblemKind> = all().iter().map(|p| p.kind).collect();
    for kind in
        [ProblemKind::Equality, ProblemKind::Inequality, ProblemKind::Mixed, ProblemKind::BoundOnly]
    {
        assert!(kinds.contains(&kind), "no {} problem", kind.as_str());
    }
}

#[test]
fn violation_measures_constraints_and_bounds() {
    let p = by_number(71).expect("HS71 exists");
    // x0 = (1, 5, 5, 1): sum of squares 52, so the equality is violated by 12.
    assert!((p.violation(&p.x0) - 12.0).abs() < 1e-12);
    // Outside a bound by 0.5, constraints otherwise irrelevant: bound violation counts.
    let p = by_number(45).expect("HS45 exists");
    assert!((p.violation(&[1.5, 1.0, 1.0, 1.0, 1.0]) - 0.5).abs() < 1e-15);
    assert_eq!(p.violation(&[1.0, 2.0, 3.0, 4.0, 5.0]), 0.0);
}
