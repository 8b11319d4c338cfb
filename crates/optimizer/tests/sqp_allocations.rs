//! The SQP loop allocates nothing of its own: counted by dhat's global allocator, the iterations
//! whose QPs are all solved on the remembered active set (no Clarabel call) allocate nothing at
//! all. (Clarabel allocates in its own solves; the returned solution is allocated once per
//! solve.) One test per binary: dhat's profiler is process-wide.

mod hs_support;

use std::ops::ControlFlow;

use hs_support::{HsAdapter, hs71};
use nalgebra::DVector;
use semiactive_optimizer::sqp::{SqpSettings, SqpSolver, SqpStatus};

#[global_allocator]
static ALLOC: dhat::Alloc = dhat::Alloc;

#[test]
fn iterations_without_clarabel_allocate_nothing() {
    let _profiler = dhat::Profiler::builder().testing().build();
    let p = hs71();
    let a = HsAdapter::new(&p);
    let x0 = DVector::from_vec(p.x0.clone());
    let mut solver = SqpSolver::new(SqpSettings::default()).unwrap();
    let first = solver.solve(&a, &x0).unwrap();
    assert_eq!(first.status, SqpStatus::Converged);
    // HS71 needs Clarabel for its first QP only (the active set does not change afterwards).
    assert_eq!(first.qp_interior_point_solves, 1, "{first:?}");

    let mut counts = Vec::with_capacity(64);
    let before = dhat::HeapStats::get().total_blocks;
    let sol = solver
        .solve_with_callback(&a, &x0, |_| {
            counts.push(dhat::HeapStats::get().total_blocks);
            ControlFlow::Continue(())
        })
        .unwrap();
    let after = dhat::HeapStats::get().total_blocks;
    assert_eq!(sol, first);
    assert!(counts.len() >= 3);
    let per_iteration: Vec<u64> = counts.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(per_iteration.iter().all(|&n| n == 0), "allocations per iteration: {per_iteration:?}");
    // The whole second solve: Clarabel's first QP, plus the solution's vectors.
    println!(
        "allocations: whole solve {}, up to the first accepted step {}, per later iteration {:?}",
        after - before,
        counts[0] - before,
        per_iteration
    );
}
