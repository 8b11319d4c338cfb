//! Writes `docs/closed-loop.md`: the loss chain on the paper's three roads and a mixed drive,
//! every rung and baseline, the product's defaults against the alternatives, the best fixed cell
//! (the ceiling of the law in the car), the linear and the semi-active schedule in the loop, the
//! cost of the damper's response time, and the body-velocity estimate's error with the default
//! and the paper's sensors.
//!
//! `cargo run --release -p semiactive-design --example closed_loop_doc -- [seconds per road] > docs/closed-loop.md`
//! (default 200 s per road; about two minutes).

use semiactive_controller::{AccelEstimator, ClipLaw, Config};
use semiactive_design::closed_loop::{
    Damper, Execution, LossChain, LossChainOptions, PassiveCurve, Policy, PolicyLaw, RunResult,
    SensorSet, Sensors, command_smoothing_for, drive_weights, loss_chain, product_config,
    product_estimator,
};
use semiactive_design::{DampingModel, DampingSchedule, DampingSettings};
use semiactive_quartercar::simulation::{RoadProfile, RoadSegment, hold_steps, simulate};
use semiactive_quartercar::{QuarterCar, Road};

const LABELS: &[(&str, &str)] = &[
    (
        "a_active_lqr",
        "(a) H2-optimal active (LQR, full state + road filter, same road holding as (f))",
    ),
    ("b_linear", "(b) scheduled linear law (what the analytic design predicts)"),
    (
        "c_ideal_semi_active",
        "(c) ideal semi-active: (b) clipped to the damper's range, true velocities",
    ),
    (
        "d_damper",
        "(d) the product's law ((b)'s cell, ADD above 2 Hz) through the damper's map, current range, 15 ms lag, 1 kHz sampling",
    ),
    ("e_estimators", "(e) + estimators from the default sensors"),
    ("f_product", "(f) + road-class and band detection, dwell, rate limits: the product"),
    ("f_product_weighted", "(f') the product, band detector weighted [1, 1, 1, 4]"),
    ("passive_best", "passive damper of best road holding"),
    ("skyhook_on_off", "on-off skyhook (Karnopp)"),
    ("groundhook", "on-off groundhook"),
    ("hybrid", "hybrid skyhook-groundhook (alpha 0.5)"),
    ("sh_add", "SH-ADD (Savaresi & Spelta 2007, crossover 2 Hz)"),
    ("lqr_clipped", "clipped LQR (gain of (a))"),
];

fn label(name: &str) -> &str {
    LABELS.iter().find(|l| l.0 == name).map_or(name, |l| l.1)
}

fn row(r: &RunResult) -> String {
    let e = |x: f64| if x.is_finite() { format!("{:.1}", 100.0 * x) } else { "-".into() };
    format!(
        "| {} | {:.4} | {:.4} | {:.2} | {} | {:.0}{} | {:.4} | **{:+.1} %** | {} |",
        label(r.name),
        r.accel_rms,
        r.load_rms,
        1000.0 * r.rattle_rms,
        e(r.rel_error[0].max(r.rel_error[1])),
        r.passive.c,
        if r.passive.beyond { "*" } else { "" },
        r.passive.accel_rms,
        100.0 * r.comfort_gain,
        r.body_velocity_error.map_or("-".into(), |x| format!("{:.1} %", 100.0 * x)),
    )
}

/// Grid of the fixed-cell sweep.
const SWEEP_C1: [f64; 6] = [0.0, 150.0, 300.0, 600.0, 1000.0, 1500.0];
const SWEEP_C2: [f64; 5] = [2000.0, 3000.0, 4000.0, 6000.0, 8000.0];

/// Comfort gain at equal road holding of one fixed cell `(c1, c2)` in the loop of rung (e)
/// (the damper's map and lag, the default sensors and the product's estimators, no detection);
/// `config` is the product's configuration for `damper` (its estimator is used), `curve` the
/// drive's passive curve.
fn fixed_cell_gain(
    car: &QuarterCar,
    profile: &RoadProfile,
    damper: &Damper,
    config: &Config<3, 4>,
    curve: &PassiveCurve,
    cell: (f64, f64),
    o: &LossChainOptions,
) -> f64 {
    let hold = hold_steps(o.sample_rate_hz, o.dt).expect("hold");
    let est = (product_estimator(config), SensorSet::new(Sensors::default(), o.seed ^ 0x5EED_5EED));
    let alpha_rad_s = 2.0 * std::f64::consts::PI * o.add_crossover_hz;
    let mut law = PolicyLaw::new(
        *car,
        Policy::LinearAdd { cells: vec![cell], alpha_rad_s },
        Execution::Damper { estimated: true },
        *damper,
        hold,
        Some(est),
        o.warm_up,
    )
    .with_command_smoothing(command_smoothing_for(damper), o.sample_rate_hz);
    let rms = simulate(car, profile, &mut law, &o.simulation_options()).expect("run").rms();
    1.0 - rms[0] / curve.equal_road_holding(rms[5]).accel_rms
}

fn main() {
    let secs: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(200.0);
    let car = QuarterCar::default();
    let damper = Damper::mr_default();
    let for_damper = DampingSettings::default().for_damper(damper.dissipative_range());
    let schedule = DampingSchedule::paper(&for_damper).expect("paper schedule");
    let table = schedule.to_controller::<3, 4>().expect("3 x 4 schedule");
    let paper_bound = DampingSchedule::paper(&DampingSettings::default())
        .and_then(|s| s.to_controller::<3, 4>())
        .expect("3 x 4 schedule");
    let opts = LossChainOptions::default();
    let drives = [
        ("asphalt, 20 m/s", vec![RoadSegment::new(Road::asphalt(), 20.0, secs)]),
        ("concrete, 20 m/s", vec![RoadSegment::new(Road::concrete(), 20.0, secs)]),
        ("rough, 15 m/s", vec![RoadSegment::new(Road::rough(), 15.0, secs)]),
        (
            "mixed: asphalt 20 m/s, rough 15 m/s, concrete 20 m/s (a third each)",
            vec![
                RoadSegment::new(Road::asphalt(), 20.0, secs / 3.0),
                RoadSegment::new(Road::rough(), 15.0, secs / 3.0),
                RoadSegment::new(Road::concrete(), 20.0, secs / 3.0),
            ],
        ),
    ];
    let (c_min, c_max) = damper.dissipative_range();
    println!("# The closed loop: what the product keeps of the design's promise\n");
    println!(
        "Generated by `cargo run --release -p semiactive-design --example closed_loop_doc -- {secs}` \
         ({secs} s per road, seed {}, RK4 at {} ms, controller at {} Hz). Do not edit by hand.\n",
        opts.seed,
        1000.0 * opts.dt,
        opts.sample_rate_hz
    );
    println!(
        "Car: paper Table 1. Damper: `Damper::mr_default()` (soft off-state MR map, equivalent \
         range {c_min:.0}-{c_max:.0} Ns/m, 15 ms response). Schedule: `DampingSchedule::paper` \
         with `DampingSettings::default().for_damper(damper.dissipative_range())` (the paper's \
         problem with the coefficients bounded by the damper's hardest slope, {c_max:.0} Ns/m, \
         instead of the paper's 4000). Law: the schedule's modified skyhook, eq. (6)-(7), mixed \
         with the acceleration-driven damper above 2 Hz (`add_crossover_hz`, Savaresi and Spelta \
         2007: where `zs''^2 > (2 pi 2 Hz)^2 zs'^2`, hard if `zs'' v_rel > 0`, else soft). \
         Sensors: `Sensors::default()` (relative displacement with 0.1 mm noise; body \
         accelerometer with 0.02 m/s^2 noise and 0.1 m/s^2 bias).\n"
    );
    println!(
        "Comfort gain = `1 - rms(zs'') / rms_passive(zs'')`, against the most comfortable passive \
         damper (`c2 = 0`, `c` in 200-6000 Ns/m, analytic, weighted over the segments) whose RMS \
         dynamic load is at most the run's (* : no passive damper holds the road as well; the \
         passive damper of best road holding is used). Baselines run in the loop of rung (e): \
         the user's damper through its map and lag, signals from the product's sensors and \
         estimators. `err` is the larger relative standard error (batch means, 10 s batches) of \
         the two RMS values. See `crates/design/src/closed_loop/loss_chain.rs` for the \
         definitions. The same chain for your car, damper and sensors: `semiactive losses --out \
         DIR [--damper-csv FILE] [--sensors paper]`, or `semiactive.loss_chain(...)` in Python; \
         one baseline alone: `semiactive.simulate(law=\"sh_add\", damper=..., sensors=...)`.\n"
    );
    let mut summary = Vec::new();
    let mut est = Vec::new();
    let mut defaults = Vec::new();
    let mut ceiling = Vec::new();
    let mut schedules = Vec::new();
    let mut lags = Vec::new();
    let (mut ceiling_met, mut sa_better, mut below) = (0, 0, 0);
    let (mut met_goal, mut kept_70, mut sa_tied) = (0, 0, 0);
    let mut vs_sh_add: Vec<(f64, f64)> = Vec::new();
    let sa_table = DampingSchedule::paper(&DampingSettings {
        model: DampingModel::SemiActive,
        ..for_damper.clone()
    })
    .and_then(|s| s.to_controller::<3, 4>())
    .expect("semi-active schedule");
    let bare = LossChainOptions { baselines: false, ..opts };
    let instant = damper.with_response_time(0.0).expect("response time");
    let config = product_config(&car, &table, &damper, &bare).expect("config");
    let config_instant = product_config(&car, &table, &instant, &bare).expect("config");
    for (i, (name, segs)) in drives.into_iter().enumerate() {
        let profile = RoadProfile::new(segs).expect("profile");
        let chain: LossChain =
            loss_chain(&car, &profile, &table, &damper, &Sensors::default(), &opts).expect("chain");
        let chain_p =
            loss_chain(&car, &profile, &table, &damper, &Sensors::paper(), &bare).expect("chain");
        let complementary =
            LossChainOptions { accel_estimator: Some(AccelEstimator::Complementary), ..bare };
        let chain_c =
            loss_chain(&car, &profile, &table, &damper, &Sensors::default(), &complementary)
                .expect("chain");
        println!("## {name}\n");
        let cells: Vec<String> = chain
            .oracle
            .iter()
            .map(|c| format!("road {} band {} (c1 {:.0}, c2 {:.0})", c.road, c.band, c.c1, c.c2))
            .collect();
        println!(
            "Oracle cell(s) of rungs (b)-(e): {}. LQR weight rho = {:.3e}.",
            cells.join("; "),
            chain.lqr_rho
        );
        println!(
            "Product (f): share of time per road class {:?}, per band {:?}.\n",
            chain.product_road_share.iter().map(|x| format!("{:.2}", x)).collect::<Vec<_>>(),
            chain.product_band_share.iter().map(|x| format!("{:.2}", x)).collect::<Vec<_>>()
        );
        println!(
            "| run | rms zs'' [m/s^2] | rms dyn. load [-] | rms rattle [mm] | err [%] | passive c [Ns/m] | passive rms zs'' | comfort gain | body-vel. error |"
        );
        println!("|---|---|---|---|---|---|---|---|---|");
        for r in chain.rungs.iter().chain(chain.baselines.iter()) {
            println!("{}", row(r));
        }
        println!();
        let g = |n: &str| chain.get(n).map_or(f64::NAN, |r| r.comfort_gain);
        let load = |n: &str| chain.get(n).map_or(f64::NAN, |r| r.load_rms);
        let accel = |n: &str| chain.get(n).map_or(f64::NAN, |r| r.accel_rms);
        met_goal += usize::from(i < 3 && g("f_product") >= 0.2);
        if i < 3 {
            let da = accel("f_product") / accel("sh_add") - 1.0;
            let dl = load("f_product") / load("sh_add") - 1.0;
            vs_sh_add.push((da, dl));
        }
        kept_70 += usize::from(i < 3 && g("f_product") >= 0.7 * g("c_ideal_semi_active"));
        summary.push(format!(
            "| {name} | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % | {:.0} % | {:+.1} % | {:.0} % | {:+.1} % | {:+.1} % | {:+.1} % |",
            100.0 * g("c_ideal_semi_active"),
            100.0 * g("e_estimators"),
            100.0 * g("f_product"),
            100.0 * (g("e_estimators") - g("f_product")),
            100.0 * g("f_product") / g("c_ideal_semi_active"),
            100.0 * g("f_product_weighted"),
            100.0 * g("f_product_weighted") / g("c_ideal_semi_active"),
            100.0 * g("sh_add"),
            100.0 * (accel("f_product") / accel("sh_add") - 1.0),
            100.0 * (load("f_product") / load("sh_add") - 1.0),
        ));
        // the product's defaults against the alternatives (product rows only, no baselines)
        let hard = Damper::mr_hard_off_state();
        let clipped = LossChainOptions { clip_law: ClipLaw::Clipped, ..bare };
        let w1 = LossChainOptions { band_weights: Some([1.0; 4]), ..bare };
        let hard_floor = LossChainOptions { c_min: 800.0, ..bare };
        let no_add = LossChainOptions { add_crossover_hz: 0.0, ..bare };
        let sens = Sensors::default();
        let run_on =
            |t: &semiactive_controller::PaperSchedule, d: &Damper, o: &LossChainOptions| {
                loss_chain(&car, &profile, t, d, &sens, o)
                    .expect("chain")
                    .get("f_product")
                    .map_or(f64::NAN, |r| r.comfort_gain)
            };
        let run = |d: &Damper, o: &LossChainOptions| run_on(&table, d, o);
        let gc = |n: &str| chain_c.get(n).map_or(f64::NAN, |r| r.comfort_gain);
        defaults.push(format!(
            "| {name} | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % |",
            100.0 * g("f_product"),
            100.0 * run_on(&paper_bound, &damper, &bare),
            100.0 * run(&damper, &no_add),
            100.0 * run_on(&paper_bound, &damper, &no_add),
            100.0 * gc("f_product"),
            100.0 * run(&damper, &clipped),
            100.0 * run(&damper, &w1),
            100.0 * run(&hard, &hard_floor),
            100.0 * run(&hard, &LossChainOptions { band_weights: Some([1.0; 4]), ..hard_floor }),
        ));
        // the schedules in the loop: linear (the default) and semi-active
        let sa = loss_chain(&car, &profile, &sa_table, &damper, &sens, &bare).expect("chain");
        let gs = |n: &str| sa.get(n).map_or(f64::NAN, |r| r.comfort_gain);
        let cells_of = |c: &LossChain| {
            c.oracle
                .iter()
                .map(|c| format!("({:.0}, {:.0})", c.c1, c.c2))
                .collect::<Vec<_>>()
                .join(" ")
        };
        sa_better += usize::from(gs("f_product") > g("f_product") + 0.005);
        sa_tied += usize::from((gs("f_product") - g("f_product")).abs() <= 0.005);
        schedules.push(format!(
            "| {name} | {} | {:+.1} % | {:+.1} % | {:+.1} % | {} | {:+.1} % | {:+.1} % | {:+.1} % |",
            cells_of(&chain),
            100.0 * g("c_ideal_semi_active"),
            100.0 * g("e_estimators"),
            100.0 * g("f_product"),
            cells_of(&sa),
            100.0 * gs("c_ideal_semi_active"),
            100.0 * gs("e_estimators"),
            100.0 * gs("f_product"),
        ));
        // the damper's response time
        let mut lag_row = format!("| {name} |");
        let unsmoothed = LossChainOptions { command_smoothing_s: Some(0.0), ..bare };
        for (tau, o) in [(0.0, &bare), (0.005, &bare), (0.015, &bare), (0.0, &unsmoothed)] {
            let d = damper.with_response_time(tau).expect("response time");
            let c = loss_chain(&car, &profile, &table, &d, &sens, o).expect("chain");
            let gl = |n: &str| c.get(n).map_or(f64::NAN, |r| r.comfort_gain);
            lag_row += &format!(
                " {:+.1} / {:+.1} / {:+.1} % |",
                100.0 * gl("d_damper"),
                100.0 * gl("e_estimators"),
                100.0 * gl("f_product")
            );
        }
        lags.push(lag_row);
        // the best fixed cell (the paper's three roads only)
        if i < 3 {
            let (lo, hi) = opts.passive_range;
            let curve = PassiveCurve::new(&car, &drive_weights(&profile, opts.warm_up), lo, hi)
                .expect("passive curve");
            let mut best = (f64::NEG_INFINITY, (0.0, 0.0));
            let mut at_4000 = (f64::NEG_INFINITY, 0.0);
            for c1 in SWEEP_C1 {
                for c2 in SWEEP_C2 {
                    let gain =
                        fixed_cell_gain(&car, &profile, &damper, &config, &curve, (c1, c2), &bare);
                    if gain > best.0 {
                        best = (gain, (c1, c2));
                    }
                    if c2 <= 4000.0 && gain > at_4000.0 {
                        at_4000 = (gain, c1);
                    }
                }
            }
            let best_instant =
                fixed_cell_gain(&car, &profile, &instant, &config_instant, &curve, best.1, &bare);
            ceiling_met += usize::from(best.0 >= 0.2);
            below += usize::from(g("f_product") < best.0);
            ceiling.push(format!(
                "| {name} | ({:.0}, {:.0}) | {:+.1} % | {:+.1} % (c1 {:.0}) | {:+.1} % | {:+.1} % |",
                best.1.0,
                best.1.1,
                100.0 * best.0,
                100.0 * at_4000.0,
                at_4000.1,
                100.0 * best_instant,
                100.0 * g("f_product"),
            ));
        }
        let ve = |c: &LossChain, n: &str| {
            c.get(n)
                .and_then(|r| r.body_velocity_error)
                .map_or("-".into(), |x| format!("{:.1} %", 100.0 * x))
        };
        est.push(format!(
            "| {name} | {} | {} | {} | {} | {} | {} |",
            ve(&chain, "e_estimators"),
            ve(&chain, "f_product"),
            ve(&chain_c, "e_estimators"),
            ve(&chain_c, "f_product"),
            ve(&chain_p, "e_estimators"),
            ve(&chain_p, "f_product")
        ));
    }
    println!("## Summary: comfort gain at equal road holding\n");
    println!(
        "Goal: the product >= 20 % on each paper road, keeping >= 70 % of rung (c); moonshot: \
         within 5 % of SH-ADD's comfort with better road holding (the last two columns: the \
         product's RMS sprung acceleration and RMS dynamic load relative to SH-ADD's, negative \
         is better).\n"
    );
    println!(
        "| drive | (c) ideal | (e) estimators | (f) product | detection cost (e)-(f) | (f) / (c) | (f') weighted detector | (f') / (c) | SH-ADD | (f) rms zs'' vs SH-ADD | (f) rms load vs SH-ADD |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for s in summary {
        println!("{s}");
    }
    println!(
        "\nThe product reaches the 20 % goal on {met_goal} of 3 paper roads and keeps 70 % of rung \
         (c) on {kept_70} of 3. Rung (c) is the schedule's linear law clipped at the true \
         velocities with an instantaneous damper; the product runs the mixed skyhook-ADD law, \
         which needs neither, so (d)-(f) can exceed their share of (c) or fall short of it for \
         reasons other than the losses of the chain."
    );
    let worst_accel = vs_sh_add.iter().map(|v| v.0).fold(f64::NEG_INFINITY, f64::max);
    let (lo_load, hi_load) = vs_sh_add
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v.1), b.max(v.1)));
    println!(
        "\nAgainst SH-ADD in the same loop, on the paper roads: RMS sprung acceleration at most \
         {:+.1} % of SH-ADD's (the moonshot asks within 5 %: {}), RMS dynamic load {:+.1} to \
         {:+.1} % of SH-ADD's (the moonshot asks better road holding: {}). With the top-band cell's \
         `c2` at the damper's hardest slope, the mixed law's skyhook region is close to SH-ADD's \
         on-off skyhook (hard whenever `zs' v_rel > 0`), hence the near-equal comfort; what \
         costs the road holding was not isolated.",
        100.0 * worst_accel,
        if worst_accel <= 0.05 { "met" } else { "not met" },
        100.0 * lo_load,
        100.0 * hi_load,
        if hi_load < 0.0 { "met" } else { "not met" },
    );
    println!("\n## The product's defaults against the alternatives\n");
    println!(
        "Comfort gain of the product (f) at equal road holding, default sensors. Default: \
         `Damper::mr_default()` (250 Ns/m + 15 N off-state), the schedule bounded by the \
         damper's hardest slope, the ADD region above 2 Hz, `ClipLaw::Eq6` with `c_min` 0 \
         (the damper's own off-state), band weights [1, 1, 1, 3], the inertial body-velocity \
         filter. The alternatives: the paper's bound `c_max` 4000 Ns/m; no ADD region \
         (`add_crossover_hz` 0: the scheduled law alone); both (the product before the mixed \
         law); the complementary filter (`AccelEstimator::Complementary`, 0.1 Hz, damping 0.5); \
         the projection law `ClipLaw::Clipped`; band weights all 1 (unweighted); the hard \
         damper \
         `Damper::mr_hard_off_state()` (800 Ns/m + 60 N off-state) with eq. (6)'s `c_min` \
         800 Ns/m (these last four on the default schedule).\n"
    );
    println!(
        "| drive | default | c_max 4000 | no ADD | c_max 4000, no ADD (previous product) | complementary filter | clipped law | band weights 1 | hard damper | hard damper, band weights 1 |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for d in defaults {
        println!("{d}");
    }
    println!("\n## The ceiling of the product's law in the car\n");
    println!(
        "One fixed cell `(c1, c2)` of the product's law (the modified skyhook with the ADD region \
         above 2 Hz) in the loop of rung (e) (the damper's map and 15 ms lag, the default sensors \
         and estimators, no detection), over the grid c1 in {{{}}}, c2 in {{{}}} Ns/m: the best \
         cell a perfect detector could hold on each road, the best within the paper's bound \
         c2 <= 4000 Ns/m, and the best cell again with an instantaneous damper (response time \
         0).\n",
        SWEEP_C1.map(|c| format!("{c:.0}")).join(", "),
        SWEEP_C2.map(|c| format!("{c:.0}")).join(", ")
    );
    println!(
        "| drive | best cell | its gain | best with c2 <= 4000 | best cell, instantaneous damper | product (f) |"
    );
    println!("|---|---|---|---|---|---|");
    for c in ceiling {
        println!("{c}");
    }
    println!(
        "\nThe best fixed cell reaches the 20 % goal on {ceiling_met} of 3 roads, and the product \
         (switching between the schedule's cells) stays below the best fixed cell on {below} of \
         3."
    );
    println!("\n## The linear and the semi-active schedule in the loop\n");
    println!(
        "Comfort gain at equal road holding of rungs (c), (e) and (f) with the paper's schedule \
         designed on the linear law (`model = \"linear\"`, the default) and on the clipped law \
         (`model = \"semi_active\"`, `damper_c_min` = the damper's {c_min:.0} Ns/m); oracle cells \
         `(c1, c2)` Ns/m.\n"
    );
    println!(
        "| drive | linear: oracle cell | (c) | (e) | (f) | semi-active: oracle cell | (c) | (e) | (f) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for s in schedules {
        println!("{s}");
    }
    println!(
        "\nThe semi-active schedule gives a better product (f) by more than half a point on \
         {sa_better} of 4 drives and one within half a point (less than the runs' statistical \
         error) on {sa_tied}. Its cells minimise the clipped law's variance in their band only \
         and do not know the ADD region; on these broadband roads the cell the oracle of rungs \
         (c)-(e) picks (the top band's) can then trade the body mode's comfort away (a soft \
         skyhook `(0, ~1000)` on concrete), which the full-band comfort at equal road holding \
         penalises. `docs/semi-active-design.md` has the per-band comparison, where it wins."
    );
    println!("\n## The damper's response time\n");
    println!(
        "Comfort gain at equal road holding of rungs (d) / (e) / (f), the default damper with its \
         response time set to 0, 5 and 15 ms (the default). A damper faster than 5 ms gets the \
         controller's command low-pass making up the difference (`command_smoothing_for`: the ADD \
         law switches on the sign of `zs'' v_rel`, which the force itself flips, and with an \
         instantaneous damper the command would chatter at the sample rate); the last column \
         is the instantaneous damper without it.\n"
    );
    println!("| drive | 0 ms | 5 ms | 15 ms | 0 ms, no command low-pass |");
    println!("|---|---|---|---|---|");
    for l in lags {
        println!("{l}");
    }
    println!("\n## Body-velocity estimate: RMS error / RMS of the true body velocity\n");
    println!("Goal: within 10 % on every paper road with the default sensors.\n");
    println!(
        "| drive | default (inertial filter), rung (e) | default, product | complementary filter, rung (e) | complementary filter, product | paper sensors (rel. displacement only), rung (e) | paper sensors, product |"
    );
    println!("|---|---|---|---|---|---|---|");
    for e in est {
        println!("{e}");
    }
}
