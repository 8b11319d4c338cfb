//! Criterion benchmarks of the SQP solver: HS71 (4 variables, 1 equality, 1 inequality, bounds)
//! and a 2-variable problem with 4 nonlinear inequalities and bounds (the shape of the damping
//! problem), with one reused solver (the intended use) and with a new solver per solve.
//!
//! Run: `cargo bench --bench sqp`.

#[path = "../crates/optimizer/tests/hs_support/mod.rs"]
mod hs_adapter;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hs_adapter::{HsAdapter, disc4, hs71};
use semiactive::optimizer::sqp::{DVector, SqpSettings, SqpSolver, SqpStatus};
use semiactive_hs_suite::HsProblem;

fn bench_problem(c: &mut Criterion, name: &str, p: &HsProblem) {
    let adapter = HsAdapter::new(p);
    let x0 = DVector::from_vec(p.x0.clone());
    let mut solver = SqpSolver::new(SqpSettings::default()).unwrap();
    let check = solver.solve(&adapter, &x0).unwrap();
    assert_eq!(check.status, SqpStatus::Converged, "{name}");
    c.bench_function(&format!("sqp/{name}/reused_solver"), |b| {
        b.iter(|| black_box(solver.solve(&adapter, black_box(&x0)).unwrap().objective))
    });
    c.bench_function(&format!("sqp/{name}/new_solver"), |b| {
        b.iter(|| {
            let mut s = SqpSolver::new(SqpSettings::default()).unwrap();
            black_box(s.solve(&adapter, black_box(&x0)).unwrap().objective)
        })
    });
}

fn benches(c: &mut Criterion) {
    bench_problem(c, "hs71", &hs71());
    bench_problem(c, "2var_4ineq", &disc4());
}

criterion_group!(sqp, benches);
criterion_main!(sqp);
