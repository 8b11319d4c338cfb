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
    // With the dual active-set method on, HS71 needs no Clarabel solve (its first QP is solved
    // by it, the later ones on the remembered active set), so the SQP loop's own allocations are
    // what is counted.
    let settings = SqpSettings { qp_dual_active_set: true, ..SqpSettings::default() };
    let mut solver = SqpSolver::new(settings).unwrap();
    let first = solver.solve(&a, &x0).unwrap();
    assert_eq!(first.status, SqpStatus::Converged);
    assert_eq!(first.qp_interior_point_solves, 0, "{first:?}");

    // dhat counts every thread's allocations (the test harness's too), so a sporadic foreign one
    // may land in a window; our own would land there in every repetition. Take the minimum.
    let mut least: Option<Vec<u64>> = None;
    let (mut before, mut after, mut first_step) = (0, 0, 0);
    for _ in 0..5 {
        let mut counts = Vec::with_capacity(64);
        before = dhat::HeapStats::get().total_blocks;
        let sol = solver
            .solve_with_callback(&a, &x0, |_| {
                counts.push(dhat::HeapStats::get().total_blocks);
                ControlFlow::Continue(())
            })
            .unwrap();
        after = dhat::HeapStats::get().total_blocks;
        assert_eq!(sol, first);
        assert!(counts.len() >= 3);
        first_step = counts[0] - before;
        let per_iteration: Vec<u64> = counts.windows(2).map(|w| w[1] - w[0]).collect();
        least = Some(match least {
            None => per_iteration,
            Some(l) => l.iter().zip(&per_iteration).map(|(a, b)| *a.min(b)).collect(),
        });
    }
    let per_iteration = least.unwrap();
    assert!(per_iteration.iter().all(|&n| n == 0), "allocations per iteration: {per_iteration:?}");
    // The whole second solve: the returned solution's vectors only.
    println!(
        "allocations: whole solve {}, up to the first accepted step {}, per later iteration {:?}",
        after - before,
        first_step,
        per_iteration
    );
}
