//! scratch
use semiactive_optimizer::damping::*;
use semiactive_quartercar::*;
fn main() {
    let car = QuarterCar::default();
    let mut settings = DampingSettings::default();
    let args: Vec<String> = std::env::args().collect();
    if args.len() > 1 { settings.speed = args[1].parse().unwrap(); }
    if args.len() > 2 { settings.fd_min = args[2].parse().unwrap(); }
    if args.len() > 3 { settings.fd_max = args[3].parse().unwrap(); }
    if args.len() > 4 && args[4] == "band" { settings.constraint_rms = RmsScope::Band; }
    let mut opt = BandOptimizer::new(settings).unwrap();
    let t = std::time::Instant::now();
    for (name, road) in Road::paper_roads() {
        for p in BandPolicy::PAPER {
            let r = opt.optimize(&car, &road, p).unwrap();
            let cons: Vec<String> = r.constraints.iter().map(|c| format!("{}={:.3}/{:.3}{}", c.constraint, c.value, c.limit, if c.active {"*"} else {""})).collect();
            println!("{name:9} {:8} c1 {:7.1} c2 {:7.1} {:?} obj {:.4e} it {} fe {} {}", p.band.to_string(), r.c1, r.c2, r.status, r.objective, r.iterations, r.function_evaluations, cons.join(" "));
        }
    }
    println!("elapsed {:?}", t.elapsed());
}
