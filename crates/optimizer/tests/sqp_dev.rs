//! Development printout (not committed).
mod hs_support;
use hs_support::*;
use nalgebra::DVector;
use semiactive_optimizer::sqp::*;

#[test]
fn dev_run() {
    let only: Option<u32> = std::env::var("HS").ok().map(|v| v.parse().unwrap());
    let verbose = only.is_some();
    let mut probs = semiactive_hs_suite::all();
    probs.extend(semiactive_hs_suite::infeasible());
    probs.extend(semiactive_hs_suite::hard_linearisation());
    probs.push(disc4());
    let (mut nok, mut tot) = (0, 0);
    for p in probs.into_iter().filter(|p| only.is_none_or(|n| n == p.number)) {
        let a = HsAdapter::new(&p);
        let mut solver = SqpSolver::new(SqpSettings::default()).unwrap();
        let sol = solver
            .solve_with_callback(&a, &DVector::from_vec(p.x0.clone()), |log| {
                if verbose {
                    println!(
                        "  it {:3} f {:+.10e} viol {:.2e} stat {:.2e}/{:.1e} comp {:.2e} a {:.3e} |d| {:.2e} nu {:.2e} {:?} soc {}",
                        log.iteration, log.objective, log.constraint_violation, log.kkt.stationarity, log.kkt.stationarity_scale,
                        log.kkt.complementarity, log.step_length, log.step_norm, log.penalty, log.kind,
                        log.second_order_correction
                    );
                }
                std::ops::ControlFlow::Continue(())
            })
            .unwrap();
        let err = (sol.objective - p.f_star).abs() / p.f_star.abs().max(1.0);
        let ok =
            sol.status == SqpStatus::Converged && err <= 1e-6 && sol.constraint_violation <= 1e-6;
        let inf_ok = p.number > 1000 && p.number < 2000 && sol.status == SqpStatus::Infeasible;
        tot += 1;
        if ok || inf_ok {
            nok += 1;
        }
        println!(
            "{} HS{:<4} {:?} err {:.1e} f {:.10} (f* {:.10}) viol {:.1e} it {} nf {} ng {} qp {} stat {:.1e} comp {:.1e}{}",
            if ok || inf_ok { "  " } else { "XX" },
            p.number,
            sol.status,
            err,
            sol.objective,
            p.f_star,
            sol.constraint_violation,
            sol.iterations,
            sol.function_evaluations,
            sol.gradient_evaluations,
            sol.qp_solves,
            sol.kkt.stationarity,
            sol.kkt.complementarity,
            if verbose { format!(" x {:?}", sol.x.as_slice()) } else { String::new() }
        );
    }
    println!("{nok}/{tot} ok");
}
