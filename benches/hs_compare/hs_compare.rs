//! Solves every Hock-Schittkowski problem of `semiactive_hs_suite` (plus the infeasible and
//! hard-linearisation sets) from its standard start and prints one JSON object per line:
//! number, name, status, iterations, function and gradient evaluations, objective, f*, relative
//! error and constraint violation. `benches/hs_compare/compare.py` runs scipy's SLSQP on the same
//! problems (`python/tests/hs_problems.py`) and prints the side-by-side table.
//!
//! Run: `cargo run --release --example hs_compare > target/hs_sqp.json`.

#[path = "../../crates/optimizer/tests/hs_support/mod.rs"]
mod hs_adapter;

use hs_adapter::HsAdapter;
use semiactive::optimizer::sqp::{DVector, SqpSettings, SqpSolver};

fn main() {
    let mut problems = semiactive_hs_suite::all();
    problems.extend(semiactive_hs_suite::infeasible());
    problems.extend(semiactive_hs_suite::hard_linearisation());
    let mut solver = SqpSolver::new(SqpSettings::default()).expect("default settings are valid");
    for p in &problems {
        let sol = solver
            .solve(&HsAdapter::new(p), &DVector::from_vec(p.x0.clone()))
            .expect("suite problems are valid input");
        let error = if p.f_star.is_finite() {
            (sol.objective - p.f_star).abs() / p.f_star.abs().max(1.0)
        } else {
            f64::NAN
        };
        let record = serde_json::json!({
            "number": p.number,
            "name": p.name,
            "n": p.n,
            "status": format!("{:?}", sol.status),
            "converged": sol.status.is_converged(),
            "iterations": sol.iterations,
            "fevals": sol.function_evaluations,
            "gevals": sol.gradient_evaluations,
            "qp_solves": sol.qp_solves,
            "qp_clarabel": sol.qp_interior_point_solves,
            "f": sol.objective,
            "f_star": if p.f_star.is_finite() { Some(p.f_star) } else { None },
            "error": if error.is_finite() { Some(error) } else { None },
            "violation": p.violation(sol.x.as_slice()),
            "x": sol.x.as_slice(),
        });
        println!("{record}");
    }
}
