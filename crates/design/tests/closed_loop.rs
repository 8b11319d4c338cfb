//! The loss chain on a short asphalt run: the orderings that must hold whatever the seed (with
//! margins several times the statistical error of 20 s runs, about 3-5 % on an RMS value).

use semiactive_controller::PaperSchedule;
use semiactive_design::closed_loop::{Damper, LossChainOptions, Sensors, loss_chain};
use semiactive_quartercar::simulation::RoadProfile;
use semiactive_quartercar::{QuarterCar, Road};

#[test]
fn loss_chain_orders_the_rungs_and_the_accelerometer_helps() {
    let car = QuarterCar::default();
    let profile = RoadProfile::constant(Road::asphalt(), 20.0, 25.0).unwrap();
    let schedule = PaperSchedule::paper_table4();
    let damper = Damper::mr_default();
    let opts = LossChainOptions { rms_table_duration_s: 10.0, ..Default::default() };
    let chain = loss_chain(&car, &profile, &schedule, &damper, &Sensors::default(), &opts).unwrap();
    let g = |n: &str| chain.get(n).unwrap().comfort_gain;
    for r in chain.rungs.iter().chain(chain.baselines.iter()) {
        assert!(r.accel_rms.is_finite() && r.load_rms > 0.0, "{r:?}");
    }
    // the active LQR is the limit of every semi-active run at equal road holding
    for n in ["c_ideal_semi_active", "d_damper", "e_estimators", "f_product", "sh_add"] {
        assert!(g("a_active_lqr") > g(n) + 0.03, "{n}: {} vs {}", g("a_active_lqr"), g(n));
    }
    // the simulated passive damper sits on the analytic passive curve
    assert!(g("passive_best").abs() < 0.06, "{}", g("passive_best"));
    // a semi-active damper with true velocities beats the passive one clearly
    assert!(g("c_ideal_semi_active") > 0.1, "{}", g("c_ideal_semi_active"));
    // the body accelerometer cuts the body-velocity error against the paper's sensors
    let paper = LossChainOptions { baselines: false, ..opts };
    let p = loss_chain(&car, &profile, &schedule, &damper, &Sensors::paper(), &paper).unwrap();
    let err = |c: &semiactive_design::closed_loop::LossChain| {
        c.get("e_estimators").unwrap().body_velocity_error.unwrap()
    };
    assert!(err(&chain) < 0.6 * err(&p), "{} vs {}", err(&chain), err(&p));
}

#[test]
fn bad_options_and_sensors_are_refused_by_name() {
    let car = QuarterCar::default();
    let profile = RoadProfile::constant(Road::asphalt(), 20.0, 2.0).unwrap();
    let schedule = PaperSchedule::paper_table4();
    let damper = Damper::mr_default();
    let bad = Sensors { rel_displacement_noise_m: f64::NAN, ..Default::default() };
    let e = loss_chain(&car, &profile, &schedule, &damper, &bad, &LossChainOptions::default());
    assert!(e.unwrap_err().to_string().contains("sensors.rel_displacement_noise_m"));
    let opts = LossChainOptions { passive_range: (500.0, 100.0), ..Default::default() };
    let e = loss_chain(&car, &profile, &schedule, &damper, &Sensors::default(), &opts);
    assert!(e.unwrap_err().to_string().contains("passive_range"));
}

/// The product's default law and schedule against the paper's: on each paper road, the mixed
/// skyhook-ADD law with the schedule bounded by the damper's hardest slope gains clearly more
/// comfort at equal road holding than the scheduled law alone on the paper's 4000 Ns/m bound (the
/// 200 s runs of `docs/closed-loop.md`: 20-24 % against 13-15 %; the 60 s runs here have about
/// 2 % relative error on each RMS value, so the margins are wide).
#[test]
fn the_mixed_law_on_the_dampers_schedule_beats_the_paper_law() {
    use semiactive_design::{DampingSchedule, DampingSettings};
    let car = QuarterCar::default();
    let damper = Damper::mr_default();
    let for_damper = DampingSettings::default().for_damper(damper.dissipative_range());
    let ours = DampingSchedule::paper(&for_damper).unwrap().to_controller::<3, 4>().unwrap();
    let paper = DampingSchedule::paper(&DampingSettings::default())
        .unwrap()
        .to_controller::<3, 4>()
        .unwrap();
    let opts =
        LossChainOptions { rms_table_duration_s: 20.0, baselines: false, ..Default::default() };
    let scheduled_only = LossChainOptions { add_crossover_hz: 0.0, ..opts };
    for (road, speed) in [(Road::asphalt(), 20.0), (Road::concrete(), 20.0), (Road::rough(), 15.0)]
    {
        let profile = RoadProfile::constant(road, speed, 60.0).unwrap();
        let sensors = Sensors::default();
        let gain = |s, o| {
            let c = loss_chain(&car, &profile, s, &damper, &sensors, o).unwrap();
            c.get("f_product").unwrap().comfort_gain
        };
        let (g_ours, g_paper) = (gain(&ours, &opts), gain(&paper, &scheduled_only));
        assert!(g_ours > 0.17, "{road:?}: product gains {g_ours}");
        assert!(g_ours > g_paper + 0.03, "{road:?}: {g_ours} vs the paper law's {g_paper}");
    }
}
