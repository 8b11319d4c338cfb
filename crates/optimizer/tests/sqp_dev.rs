mod hs_support;
use hs_support::*;
use nalgebra::DVector;
use semiactive_optimizer::sqp::*;

#[test]
fn dev_run() {
    for p in [hs71(), hs6(), disc4()] {
        let a = HsAdapter::new(&p);
        let mut solver = SqpSolver::new(SqpSettings::default()).unwrap();
        let sol = solver
            .solve_with_callback(&a, &DVector::from_vec(p.x0.clone()), |log| {
                println!(
                    "  it {:3} f {:+.10e} viol {:.2e} stat {:.2e} comp {:.2e} a {:.3e} |d| {:.2e} nu {:.2e} {:?} soc {}",
                    log.iteration, log.objective, log.constraint_violation, log.kkt.stationarity,
                    log.kkt.complementarity, log.step_length, log.step_norm, log.penalty, log.kind,
                    log.second_order_correction
                );
                std::ops::ControlFlow::Continue(())
            })
            .unwrap();
        println!(
            "HS{} {:?} f {:.10} (f* {:.10}) viol {:.2e} it {} nf {} ng {} qp {} x {:?}",
            p.number,
            sol.status,
            sol.objective,
            p.f_star,
            sol.constraint_violation,
            sol.iterations,
            sol.function_evaluations,
            sol.gradient_evaluations,
            sol.qp_solves,
            sol.x.as_slice()
        );
    }
}
