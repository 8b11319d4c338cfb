//! scratch
use semiactive_optimizer::damping::*;
use semiactive_optimizer::sqp::*;
use semiactive_quartercar::*;
fn main() {
    let car = QuarterCar::default();
    let settings = DampingSettings { fd_min: 0.0, fd_max: f64::INFINITY, constraint_rms: RmsScope::FullBand, ..DampingSettings::default() };
    let p = BandProblem::new(&car, &Road::asphalt(), BandPolicy::PAPER[0], &settings).unwrap();
    println!("active {:?}", p.active_constraints());
    let mut s = SqpSolver::new(settings.sqp.clone()).unwrap();
    for x0 in [[0.1666, 1.0], [0.5, 0.5], [1.0, 1.0]] {
        let sol = s.solve_with_callback(&p, &DVector::from_vec(x0.to_vec()), |log| { println!("  {:?}", log); std::ops::ControlFlow::Continue(()) }).unwrap();
        println!("x0 {:?}: {:?} x {:?} f {} it {} kkt {:?}", x0, sol.status, sol.x.as_slice(), sol.objective, sol.iterations, sol.kkt);
    }
}
