//! Prints the loss chain on the paper's three roads (and a mixed drive):
//! `cargo run --release -p semiactive-design --example loss_chain -- [seconds per road] [paper]`
//! (`paper`: the relative-displacement-only sensors; `hard`: the hard off-state damper;
//! `clipped`: the projection law in the product instead of eq. 6).

use semiactive_controller::ClipLaw;
use semiactive_design::closed_loop::{Damper, LossChainOptions, Sensors, loss_chain};
use semiactive_design::{DampingSchedule, DampingSettings};
use semiactive_quartercar::simulation::{RoadProfile, RoadSegment};
use semiactive_quartercar::{QuarterCar, Road};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let secs: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(60.0);
    let has = |w: &str| args.iter().any(|a| a == w);
    let car = QuarterCar::default();
    let mut settings = DampingSettings::default();
    if let Some(v) = args.iter().find_map(|a| a.strip_prefix("cmax=")) {
        settings.c_max = v.parse().unwrap();
    }
    let schedule = DampingSchedule::paper(&settings).unwrap();
    let table = schedule.to_controller::<3, 4>().unwrap();
    let sensors = if has("paper") { Sensors::paper() } else { Sensors::default() };
    let mut damper = Damper::mr_default();
    if has("hard") {
        damper = Damper::mr_hard_off_state();
    }
    if let Some(v) = args.iter().find_map(|a| a.strip_prefix("viscous=")) {
        let (a, b) = v.split_once(':').unwrap();
        damper = Damper::viscous(a.parse().unwrap(), b.parse().unwrap(), 0.015).unwrap();
    }
    let mut opts = LossChainOptions::default();
    if has("clipped") {
        opts.clip_law = ClipLaw::Clipped;
    }
    for a in &args {
        if let Some(v) = a.strip_prefix("fc=") {
            opts.accel_crossover_hz = Some(v.parse().unwrap());
        }
        if let Some(v) = a.strip_prefix("w=") {
            let w: Vec<f32> = v.split(':').map(|x| x.parse().unwrap()).collect();
            opts.band_weights = Some([w[0], w[1], w[2], w[3]]);
        }
        if let Some(v) = a.strip_prefix("cmin=") {
            opts.c_min = v.parse().unwrap();
        }
        if let Some(v) = a.strip_prefix("seed=") {
            opts.seed = v.parse().unwrap();
        }
        if let Some(v) = a.strip_prefix("add=") {
            opts.add_crossover_hz = v.parse().unwrap();
        }
        if let Some(v) = a.strip_prefix("z=") {
            opts.accel_damping = Some(v.parse().unwrap());
        }
        if let Some(v) = a.strip_prefix("tau=") {
            damper = damper.with_response_time(v.parse().unwrap()).unwrap();
        }
        if a == "ref=kalman" {
            opts.accel_reference = Some(semiactive_controller::AccelReference::Kalman);
        }
        if a == "complementary" {
            opts.accel_estimator = Some(semiactive_controller::AccelEstimator::Complementary);
        }
        if a == "nobase" {
            opts.baselines = false;
        }
    }
    println!("damper range {:?}", damper.dissipative_range());
    let drives = [
        ("asphalt 20", vec![RoadSegment::new(Road::asphalt(), 20.0, secs)]),
        ("concrete 20", vec![RoadSegment::new(Road::concrete(), 20.0, secs)]),
        ("rough 15", vec![RoadSegment::new(Road::rough(), 15.0, secs)]),
        (
            "mixed",
            vec![
                RoadSegment::new(Road::asphalt(), 20.0, secs / 3.0),
                RoadSegment::new(Road::rough(), 15.0, secs / 3.0),
                RoadSegment::new(Road::concrete(), 20.0, secs / 3.0),
            ],
        ),
    ];
    for (name, segs) in drives {
        let profile = RoadProfile::new(segs).unwrap();
        let t = std::time::Instant::now();
        let chain = loss_chain(&car, &profile, &table, &damper, &sensors, &opts).unwrap();
        println!(
            "== {name}  ({:.1} s)  oracle {:?}",
            t.elapsed().as_secs_f64(),
            chain
                .oracle
                .iter()
                .map(|c| (c.road, c.band, c.c1 as i64, c.c2 as i64))
                .collect::<Vec<_>>()
        );
        println!(
            "product road share {:?} band share {:?}",
            chain.product_road_share, chain.product_band_share
        );
        for r in chain.rungs.iter().chain(chain.baselines.iter()) {
            println!(
                "{:22} acc {:.4} load {:.4} rattle {:.4}  passive c {:6.0} acc {:.4}{}  gain {:6.1} %  vb_err {}",
                r.name,
                r.accel_rms,
                r.load_rms,
                r.rattle_rms,
                r.passive.c,
                r.passive.accel_rms,
                if r.passive.beyond { "*" } else { " " },
                100.0 * r.comfort_gain,
                r.body_velocity_error.map_or("-".into(), |e| format!("{:.1} %", 100.0 * e))
            );
        }
    }
}
