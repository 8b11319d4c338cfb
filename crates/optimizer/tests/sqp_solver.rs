//! Integration tests of the SQP solver through its public API: bad input, abort propagation,
//! NaN back-off, the Maratos effect and the second-order correction, elastic mode, infeasibility,
//! solver reuse, callbacks, fixed variables and unconstrained problems.

mod hs_support;

use std::cell::Cell;
use std::ops::ControlFlow;

use hs_support::{HsAdapter, disc4, hs71};
use nalgebra::{DMatrix, DVector};
use semiactive_optimizer::sqp::*;

/// Writes a vector function of `x`.
type VecFn = fn(&DVector<f64>, &mut DVector<f64>);
/// Writes a Jacobian at `x`.
type MatFn = fn(&DVector<f64>, &mut DMatrix<f64>);

/// A small problem built from closures-free plain data, with knobs for the tests.
#[derive(Default)]
struct Toy {
    n: usize,
    /// Objective and gradient.
    f: Option<fn(&DVector<f64>) -> f64>,
    df: Option<VecFn>,
    /// Inequalities g >= 0 and their Jacobian.
    mi: usize,
    g: Option<VecFn>,
    dg: Option<MatFn>,
    /// Equalities h = 0 and their Jacobian.
    me: usize,
    h: Option<VecFn>,
    dh: Option<MatFn>,
    lower: Option<Vec<f64>>,
    upper: Option<Vec<f64>>,
    /// Abort with this message at the given objective call (1-based).
    abort_at: Option<usize>,
    calls: Cell<usize>,
    /// Points where the objective was evaluated.
    visited: std::cell::RefCell<Vec<Vec<f64>>>,
}

#[derive(Debug, PartialEq)]
struct Boom(&'static str, usize);

impl std::fmt::Display for Boom {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "boom: {} at call {}", self.0, self.1)
    }
}

impl ProblemSize for Toy {
    type Error = Boom;
    fn num_variables(&self) -> usize {
        self.n
    }
    fn num_inequalities(&self) -> usize {
        self.mi
    }
    fn num_equalities(&self) -> usize {
        self.me
    }
}
impl Objective for Toy {
    fn objective(&self, x: &DVector<f64>) -> Result<f64, Boom> {
        let call = self.calls.get() + 1;
        self.calls.set(call);
        self.visited.borrow_mut().push(x.as_slice().to_vec());
        if self.abort_at == Some(call) {
            return Err(Boom("callback raised", call));
        }
        Ok((self.f.unwrap())(x))
    }
}
impl Gradient for Toy {
    fn gradient(&self, x: &DVector<f64>, g: &mut DVector<f64>) -> Result<(), Boom> {
        (self.df.unwrap())(x, g);
        Ok(())
    }
}
impl Constraints for Toy {
    fn inequalities(&self, x: &DVector<f64>, v: &mut DVector<f64>) -> Result<(), Boom> {
        if let Some(g) = self.g {
            g(x, v);
        }
        Ok(())
    }
    fn equalities(&self, x: &DVector<f64>, v: &mut DVector<f64>) -> Result<(), Boom> {
        if let Some(h) = self.h {
            h(x, v);
        }
        Ok(())
    }
}
impl ConstraintJacobian for Toy {
    fn inequality_jacobian(&self, x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<(), Boom> {
        if let Some(dg) = self.dg {
            dg(x, j);
        }
        Ok(())
    }
    fn equality_jacobian(&self, x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<(), Boom> {
        if let Some(dh) = self.dh {
            dh(x, j);
        }
        Ok(())
    }
}
impl Bounds for Toy {
    fn bounds(&self, lower: &mut DVector<f64>, upper: &mut DVector<f64>) {
        lower.fill(f64::NEG_INFINITY);
        upper.fill(f64::INFINITY);
        if let Some(l) = &self.lower {
            lower.copy_from_slice(l);
        }
        if let Some(u) = &self.upper {
            upper.copy_from_slice(u);
        }
    }
}
impl NonlinearProgram for Toy {}

fn v(x: &[f64]) -> DVector<f64> {
    DVector::from_vec(x.to_vec())
}

fn solver() -> SqpSolver {
    SqpSolver::new(SqpSettings::default()).unwrap()
}

/// N&W Example 15.4: min 2 (x1^2 + x2^2 - 1) - x1 s.t. x1^2 + x2^2 - 1 = 0; x* = (1, 0), mu* = 3/2,
/// and the Hessian of the Lagrangian is exactly I, which is B_0.
fn maratos() -> Toy {
    Toy {
        n: 2,
        f: Some(|x| 2.0 * (x[0] * x[0] + x[1] * x[1] - 1.0) - x[0]),
        df: Some(|x, g| {
            g[0] = 4.0 * x[0] - 1.0;
            g[1] = 4.0 * x[1];
        }),
        me: 1,
        h: Some(|x, h| h[0] = x[0] * x[0] + x[1] * x[1] - 1.0),
        dh: Some(|x, j| {
            j[(0, 0)] = 2.0 * x[0];
            j[(0, 1)] = 2.0 * x[1];
        }),
        ..Default::default()
    }
}

fn first_iteration(problem: &Toy, x0: &DVector<f64>, settings: SqpSettings) -> (f64, bool) {
    let mut first = None;
    let mut s = SqpSolver::new(settings).unwrap();
    let sol = s
        .solve_with_callback(problem, x0, |log| {
            if log.iteration == 1 {
                first = Some((log.step_length, log.second_order_correction));
            }
            ControlFlow::Continue(())
        })
        .unwrap();
    assert_eq!(sol.status, SqpStatus::Converged);
    assert!((sol.x[0] - 1.0).abs() < 1e-7 && sol.x[1].abs() < 1e-7, "{}", sol.x);
    assert!((sol.multipliers.equalities[0] - 1.5).abs() < 1e-6);
    first.unwrap()
}

#[test]
fn second_order_correction_overcomes_the_maratos_effect() {
    // On the constraint, near the solution: the full SQP step increases the l1 merit.
    let theta = 0.1_f64;
    let x0 = v(&[theta.cos(), theta.sin()]);
    let (alpha, corrected) = first_iteration(&maratos(), &x0, SqpSettings::default());
    assert!(corrected && alpha == 1.0, "SOC step should be accepted: alpha {alpha}");
    let no_soc = SqpSettings { second_order_correction: false, ..Default::default() };
    let (alpha, corrected) = first_iteration(&maratos(), &x0, no_soc);
    assert!(!corrected && alpha < 1.0, "without SOC the full step is cut: alpha {alpha}");
}

#[test]
fn evaluation_error_aborts_and_reaches_the_caller_unchanged() {
    let mut p = maratos();
    p.abort_at = Some(3);
    let err = solver().solve(&p, &v(&[0.5, 0.5])).unwrap_err();
    assert_eq!(err, SolveError::Aborted(Boom("callback raised", 3)));
    assert_eq!(p.calls.get(), 3, "no evaluation after the abort");
}

#[test]
fn non_finite_trial_values_make_the_line_search_back_off() {
    // f = (x - 2)^2, but NaN beyond x = 2.5; B_0 = I sends the first step from 0 to 4.
    let p = Toy {
        n: 1,
        f: Some(|x| if x[0] > 2.5 { f64::NAN } else { (x[0] - 2.0).powi(2) }),
        df: Some(|x, g| g[0] = 2.0 * (x[0] - 2.0)),
        ..Default::default()
    };
    let sol = solver().solve(&p, &v(&[0.0])).unwrap();
    assert_eq!(sol.status, SqpStatus::Converged);
    assert!((sol.x[0] - 2.0).abs() < 1e-8);
    let visited = p.visited.borrow();
    assert!(visited.iter().any(|x| x[0] > 2.5), "a NaN point was tried: {visited:?}");
    // Constraint values may be NaN too: g = 2.5 - x >= 0 written as sqrt so NaN past 2.5.
    let q = Toy {
        n: 1,
        f: Some(|x| -x[0]),
        df: Some(|_, g| g[0] = -1.0),
        mi: 1,
        g: Some(|x, g| g[0] = (2.5 - x[0]).sqrt() - 0.5),
        dg: Some(|x, j| j[(0, 0)] = -0.5 / (2.5 - x[0]).sqrt()),
        ..Default::default()
    };
    let sol = solver().solve(&q, &v(&[0.0])).unwrap();
    assert_eq!(sol.status, SqpStatus::Converged);
    assert!((sol.x[0] - 2.25).abs() < 1e-7, "{}", sol.x);
}

#[test]
fn non_finite_start_values_are_a_numerical_error_status() {
    let p = Toy {
        n: 1,
        f: Some(|x| x[0].ln()),
        df: Some(|x, g| g[0] = 1.0 / x[0]),
        ..Default::default()
    };
    let sol = solver().solve(&p, &v(&[-1.0])).unwrap();
    assert_eq!(sol.status, SqpStatus::NumericalError);
}

#[test]
fn bad_input_is_an_error_naming_the_field() {
    let p = maratos();
    let mut s = solver();
    match s.solve(&p, &v(&[1.0])).unwrap_err() {
        SolveError::Dimension { field: "x0", expected: 2, found: 1 } => {}
        other => panic!("{other:?}"),
    }
    match s.solve(&p, &v(&[1.0, f64::NAN])).unwrap_err() {
        e @ SolveError::NonFiniteStart { index: 1, .. } => assert!(e.to_string().contains("x0[1]")),
        other => panic!("{other:?}"),
    }
    let inverted = Toy { lower: Some(vec![0.0, 2.0]), upper: Some(vec![1.0, 1.0]), ..maratos() };
    match s.solve(&inverted, &v(&[0.5, 0.5])).unwrap_err() {
        e @ SolveError::InvertedBounds { index: 1, .. } => {
            assert!(e.to_string().contains("lower[1]"))
        }
        other => panic!("{other:?}"),
    }
    let nan_bound = Toy { lower: Some(vec![f64::NAN, 0.0]), ..maratos() };
    match s.solve(&nan_bound, &v(&[0.5, 0.5])).unwrap_err() {
        SolveError::InvalidBound { field: "lower", index: 0, .. } => {}
        other => panic!("{other:?}"),
    }
    let bad_upper = Toy { upper: Some(vec![f64::NEG_INFINITY, 1.0]), ..maratos() };
    assert!(matches!(
        s.solve(&bad_upper, &v(&[0.5, 0.5])).unwrap_err(),
        SolveError::InvalidBound { field: "upper", index: 0, .. }
    ));
    let empty = Toy { n: 0, ..maratos() };
    assert_eq!(s.solve(&empty, &DVector::zeros(0)).unwrap_err(), SolveError::NoVariables);
    let err = SqpSolver::new(SqpSettings { armijo: 2.0, ..Default::default() }).unwrap_err();
    assert_eq!(err.field, "armijo");
    let err = minimize(&p, &v(&[0.5, 0.5]), SqpSettings { qp_tol: 0.0, ..Default::default() });
    assert!(matches!(err, Err(MinimizeError::Settings(e)) if e.field == "qp_tol"));
}

#[test]
fn start_outside_the_bounds_is_projected_and_iterates_stay_inside() {
    // min -(x0 + 2 x1) on [0, 1]^2 with x0^2 + x1^2 <= 1.5: optimum (sqrt 0.5, 1) on the upper
    // bound of x1, with lambda = sqrt 0.5 and z_u = 2 - sqrt 2. Evaluated only inside the box.
    let p = Toy {
        n: 2,
        f: Some(|x| -(x[0] + 2.0 * x[1])),
        df: Some(|_, g| {
            g[0] = -1.0;
            g[1] = -2.0;
        }),
        mi: 1,
        g: Some(|x, g| g[0] = 1.5 - x[0] * x[0] - x[1] * x[1]),
        dg: Some(|x, j| {
            j[(0, 0)] = -2.0 * x[0];
            j[(0, 1)] = -2.0 * x[1];
        }),
        lower: Some(vec![0.0, 0.0]),
        upper: Some(vec![1.0, 1.0]),
        ..Default::default()
    };
    let sol = solver().solve(&p, &v(&[-5.0, 7.0])).unwrap();
    assert_eq!(sol.status, SqpStatus::Converged);
    assert_eq!(p.visited.borrow()[0], vec![0.0, 1.0]);
    for x in p.visited.borrow().iter() {
        assert!(x.iter().all(|&xi| (0.0..=1.0).contains(&xi)), "outside the bounds: {x:?}");
    }
    let f_star = -(2.0 + 0.5f64.sqrt());
    assert!((sol.objective - f_star).abs() < 1e-8, "{}", sol.objective);
    assert_eq!(sol.x[1], 1.0);
    let zu = sol.multipliers.upper_bounds[1];
    assert!((zu - (2.0 - 2f64.sqrt())).abs() < 1e-6, "{:?}", sol.multipliers);
    assert!((sol.multipliers.inequalities[0] - 0.5f64.sqrt()).abs() < 1e-6);
}

#[test]
fn elastic_mode_handles_an_inconsistent_linearisation() {
    // min x0 + x1 s.t. x0^2 + x1^2 = 1.5 on [0, 1]^2, from (0.1, 0.3): the linearised equality
    // asks for 0.2 d0 + 0.6 d1 = 1.4, but the bounds allow at most 0.6. The minima are the ends
    // of the arc in the box, (1, sqrt 0.5) and (sqrt 0.5, 1).
    let p = Toy {
        n: 2,
        f: Some(|x| x[0] + x[1]),
        df: Some(|_, g| g.fill(1.0)),
        me: 1,
        h: Some(|x, h| h[0] = x[0] * x[0] + x[1] * x[1] - 1.5),
        dh: Some(|x, j| {
            j[(0, 0)] = 2.0 * x[0];
            j[(0, 1)] = 2.0 * x[1];
        }),
        lower: Some(vec![0.0, 0.0]),
        upper: Some(vec![1.0, 1.0]),
        ..Default::default()
    };
    let mut kinds = Vec::new();
    let sol = solver()
        .solve_with_callback(&p, &v(&[0.1, 0.3]), |log| {
            kinds.push(log.kind);
            ControlFlow::Continue(())
        })
        .unwrap();
    assert_eq!(kinds[0], StepKind::Elastic, "{kinds:?}");
    assert_eq!(sol.status, SqpStatus::Converged);
    let f_star = 1.0 + 0.5f64.sqrt();
    assert!((sol.objective - f_star).abs() < 1e-8, "{} vs {f_star}", sol.objective);
    assert!(sol.constraint_violation < 1e-9);
}

#[test]
fn infeasible_problem_ends_infeasible_at_the_least_violation_point() {
    // 1 - x0^2 - x1^2 >= 0 and x0 + x1 - 3 >= 0 cannot both hold; the l1 violation is least at
    // (1, 1)/sqrt 2, where it is 3 - sqrt 2.
    let p = Toy {
        n: 2,
        f: Some(|x| x[0] * x[0] + 2.0 * x[1]),
        df: Some(|x, g| {
            g[0] = 2.0 * x[0];
            g[1] = 2.0;
        }),
        mi: 2,
        g: Some(|x, g| {
            g[0] = 1.0 - x[0] * x[0] - x[1] * x[1];
            g[1] = x[0] + x[1] - 3.0;
        }),
        dg: Some(|x, j| {
            j[(0, 0)] = -2.0 * x[0];
            j[(0, 1)] = -2.0 * x[1];
            j[(1, 0)] = 1.0;
            j[(1, 1)] = 1.0;
        }),
        ..Default::default()
    };
    let sol = solver().solve(&p, &v(&[0.0, -1.0])).unwrap();
    assert_eq!(sol.status, SqpStatus::Infeasible, "{sol:?}");
    let r = std::f64::consts::FRAC_1_SQRT_2;
    assert!((sol.x[0] - r).abs() < 1e-4 && (sol.x[1] - r).abs() < 1e-4, "{}", sol.x);
    assert!((sol.constraint_violation - (3.0 - 2f64.sqrt())).abs() < 1e-6);
}

#[test]
fn solver_reuse_gives_identical_results_across_shapes() {
    let (p71, p4) = (hs71(), disc4());
    let (a71, a4) = (HsAdapter::new(&p71), HsAdapter::new(&p4));
    let (x71, x4) = (v(&p71.x0), v(&p4.x0));
    let mut s = solver();
    let first = s.solve(&a71, &x71).unwrap();
    let again = s.solve(&a71, &x71).unwrap();
    assert_eq!(first, again);
    let other = s.solve(&a4, &x4).unwrap();
    assert_eq!(other.status, SqpStatus::Converged);
    let back = s.solve(&a71, &x71).unwrap();
    assert_eq!(first, back);
    assert_eq!(first, solver().solve(&a71, &x71).unwrap());
}

#[test]
fn callback_can_stop_the_solve() {
    let p = hs71();
    let a = HsAdapter::new(&p);
    let sol = solver()
        .solve_with_callback(&a, &v(&p.x0), |log| {
            if log.iteration == 2 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
        })
        .unwrap();
    assert_eq!(sol.status, SqpStatus::Stopped);
    assert_eq!(sol.iterations, 2);
}

#[test]
fn one_evaluate_call_per_point_when_derivatives_come_with_values() {
    let p = hs71();
    let a = HsAdapter::new(&p);
    let settings = SqpSettings { derivatives_with_values: true, ..Default::default() };
    let sol = SqpSolver::new(settings).unwrap().solve(&a, &v(&p.x0)).unwrap();
    assert_eq!(sol.status, SqpStatus::Converged);
    assert_eq!(sol.function_evaluations, sol.gradient_evaluations);
    assert!((sol.objective - p.f_star).abs() < 1e-6 * p.f_star);
}

#[test]
fn fixed_variables_stay_fixed() {
    // HS71 with x1 fixed at 1 (its optimal value): same optimum, x1 never moves.
    let mut p = hs71();
    p.lower[0] = 1.0;
    p.upper[0] = 1.0;
    let a = HsAdapter::new(&p);
    let sol = solver().solve(&a, &v(&p.x0)).unwrap();
    assert_eq!(sol.status, SqpStatus::Converged);
    assert_eq!(sol.x[0], 1.0);
    assert!((sol.objective - p.f_star).abs() < 1e-6 * p.f_star);
}

#[test]
fn unconstrained_rosenbrock() {
    let p = Toy {
        n: 2,
        f: Some(|x| 100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2)),
        df: Some(|x, g| {
            g[0] = -400.0 * x[0] * (x[1] - x[0] * x[0]) - 2.0 * (1.0 - x[0]);
            g[1] = 200.0 * (x[1] - x[0] * x[0]);
        }),
        ..Default::default()
    };
    let sol = solver().solve(&p, &v(&[-1.2, 1.0])).unwrap();
    assert_eq!(sol.status, SqpStatus::Converged);
    assert!((sol.x[0] - 1.0).abs() < 1e-6 && (sol.x[1] - 1.0).abs() < 1e-6, "{}", sol.x);
}

#[test]
fn iteration_limit_is_a_status() {
    let p = hs71();
    let a = HsAdapter::new(&p);
    let settings = SqpSettings { max_iterations: 2, ..Default::default() };
    let sol = SqpSolver::new(settings).unwrap().solve(&a, &v(&p.x0)).unwrap();
    assert_eq!(sol.status, SqpStatus::MaxIterations);
    assert_eq!(sol.iterations, 2);
}

#[test]
fn the_solver_can_move_to_another_thread() {
    fn assert_send<T: Send>(_: &T) {}
    let solver = solver();
    assert_send(&solver);
    let handle = std::thread::spawn(move || {
        let mut solver = solver;
        let p = hs71();
        let a = HsAdapter::new(&p);
        solver.solve(&a, &v(&p.x0)).unwrap().status
    });
    assert_eq!(handle.join().unwrap(), SqpStatus::Converged);
}

/// A larger problem (60 variables, 1 nonlinear and 20 linear inequalities, 1 equality, bounds):
/// min sum_i (x_i - a_i)^2 + (x_i - x_{i+1})^2 / 2 s.t. |x|^2 <= 10, sum x_i = 3,
/// x_{3k} - x_{3k+1} >= -0.1 (k < 20), -1 <= x <= 2. Convex, so the KKT point found is the
/// global minimum; checked against the KKT conditions recomputed here.
#[test]
fn sixty_variables_converge_to_a_verified_kkt_point() {
    const N: usize = 60;
    struct Big;
    fn a(i: usize) -> f64 {
        ((i * 7 % 11) as f64 - 5.0) / 2.0
    }
    impl ProblemSize for Big {
        type Error = std::convert::Infallible;
        fn num_variables(&self) -> usize {
            N
        }
        fn num_inequalities(&self) -> usize {
            21
        }
        fn num_equalities(&self) -> usize {
            1
        }
    }
    impl Objective for Big {
        fn objective(&self, x: &DVector<f64>) -> Result<f64, Self::Error> {
            let mut f = 0.0;
            for i in 0..N {
                f += (x[i] - a(i)).powi(2);
                if i + 1 < N {
                    f += 0.5 * (x[i] - x[i + 1]).powi(2);
                }
            }
            Ok(f)
        }
    }
    impl Gradient for Big {
        fn gradient(&self, x: &DVector<f64>, g: &mut DVector<f64>) -> Result<(), Self::Error> {
            for i in 0..N {
                g[i] = 2.0 * (x[i] - a(i));
                if i + 1 < N {
                    g[i] += x[i] - x[i + 1];
                }
                if i > 0 {
                    g[i] -= x[i - 1] - x[i];
                }
            }
            Ok(())
        }
    }
    impl Constraints for Big {
        fn inequalities(&self, x: &DVector<f64>, c: &mut DVector<f64>) -> Result<(), Self::Error> {
            c[0] = 10.0 - x.norm_squared();
            for k in 0..20 {
                c[k + 1] = x[3 * k] - x[3 * k + 1] + 0.1;
            }
            Ok(())
        }
        fn equalities(&self, x: &DVector<f64>, c: &mut DVector<f64>) -> Result<(), Self::Error> {
            c[0] = x.sum() - 3.0;
            Ok(())
        }
    }
    impl ConstraintJacobian for Big {
        fn inequality_jacobian(
            &self,
            x: &DVector<f64>,
            j: &mut DMatrix<f64>,
        ) -> Result<(), Self::Error> {
            j.fill(0.0);
            for i in 0..N {
                j[(0, i)] = -2.0 * x[i];
            }
            for k in 0..20 {
                j[(k + 1, 3 * k)] = 1.0;
                j[(k + 1, 3 * k + 1)] = -1.0;
            }
            Ok(())
        }
        fn equality_jacobian(
            &self,
            _: &DVector<f64>,
            j: &mut DMatrix<f64>,
        ) -> Result<(), Self::Error> {
            j.fill(1.0);
            Ok(())
        }
    }
    impl Bounds for Big {
        fn bounds(&self, lower: &mut DVector<f64>, upper: &mut DVector<f64>) {
            lower.fill(-1.0);
            upper.fill(2.0);
        }
    }
    impl NonlinearProgram for Big {}

    let sol = solver().solve(&Big, &DVector::zeros(N)).unwrap();
    assert_eq!(sol.status, SqpStatus::Converged, "{:?}", sol.kkt);
    assert!(sol.constraint_violation <= 1e-8);
    // Recompute stationarity independently.
    let mut g = DVector::zeros(N);
    Big.gradient(&sol.x, &mut g).unwrap();
    let mut ji = DMatrix::zeros(21, N);
    Big.inequality_jacobian(&sol.x, &mut ji).unwrap();
    let m = &sol.multipliers;
    let residual = &g
        - ji.transpose() * &m.inequalities
        - DVector::from_element(N, m.equalities[0])
        - &m.lower_bounds
        + &m.upper_bounds;
    assert!(residual.amax() <= 1e-6 * g.amax().max(1.0), "stationarity {}", residual.amax());
    assert!(m.inequalities.iter().all(|&l| l >= 0.0));
    println!(
        "60 variables: {} iterations, {} QPs ({} in Clarabel)",
        sol.iterations, sol.qp_solves, sol.qp_interior_point_solves
    );
}
