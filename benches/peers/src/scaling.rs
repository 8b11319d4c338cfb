//! Thread scaling of the batch path against what the machine offers at the same moment.
//!
//! On a machine shared with other work, a two-thread speed-up is bounded by the CPU time the
//! other work leaves. Each round therefore measures, back to back: the machine's own ceiling
//! (the same single-threaded floating-point kernel run twice on one thread, then once on each
//! of two threads at the same time: `ceiling = t_serial / t_parallel`), and the sweep on one and
//! on two threads (`speed-up = t_1 / t_2`). The medians over the rounds are reported; the
//! efficiency is speed-up / ceiling.

use std::hint::black_box;
use std::time::Instant;

use semiactive_optimizer::damping::{BandPolicy, DampingSettings, DesignPoint, NamedRoad, Sweep};
use semiactive_quartercar::{Band, QuarterCar};

use crate::timing::median;

/// A dependent chain of floating-point operations (about 10 ms).
fn kernel() -> f64 {
    let mut x = 1.0_f64;
    for i in 0..4_000_000 {
        x = (x * 1.000_000_1 + 1e-9 * (i & 7) as f64).sqrt() + 0.5;
    }
    x
}

fn seconds(f: impl FnOnce()) -> f64 {
    let t = Instant::now();
    f();
    t.elapsed().as_secs_f64()
}

fn ceiling() -> f64 {
    let serial = seconds(|| {
        black_box(kernel());
        black_box(kernel());
    });
    let parallel = seconds(|| {
        std::thread::scope(|s| {
            let a = s.spawn(kernel);
            black_box(kernel());
            black_box(a.join().ok());
        })
    });
    serial / parallel
}

/// The markdown table.
pub fn report(rounds: usize) -> String {
    let settings = DampingSettings::default();
    let roads = NamedRoad::paper();
    let points: Vec<DesignPoint> = (0..16)
        .map(|k| DesignPoint { car: QuarterCar::paper(), speed: 10.0 + 1.5 * k as f64 })
        .collect();
    let grid_roads: Vec<_> = roads.iter().map(|r| r.road).collect();
    let axis: Vec<f64> = (0..41).map(|k| 100.0 * k as f64 + 50.0).collect();
    let (one, two) = (Sweep::new(1).expect("pool"), Sweep::new(2).expect("pool"));
    let schedules = |s: &Sweep| {
        seconds(|| {
            black_box(s.schedules(&points, &roads, &BandPolicy::PAPER, &settings).expect("ok"));
        })
    };
    let grid = |s: &Sweep| {
        seconds(|| {
            black_box(
                s.variance_grid(&points[..4], &grid_roads, &axis, &axis, &Band::PAPER).expect("ok"),
            );
        })
    };
    // warm-up
    schedules(&one);
    schedules(&two);
    let (mut c, mut s1, mut s2, mut g1, mut g2) = (vec![], vec![], vec![], vec![], vec![]);
    for _ in 0..rounds {
        c.push(ceiling());
        s1.push(schedules(&one));
        s2.push(schedules(&two));
        g1.push(grid(&one));
        g2.push(grid(&two));
    }
    let ratio =
        |a: &[f64], b: &[f64]| -> Vec<f64> { a.iter().zip(b).map(|(x, y)| x / y).collect() };
    let (rs, rg) = (ratio(&s1, &s2), ratio(&g1, &g2));
    let ceiling = median(&c);
    let mut out = String::new();
    out.push_str(&format!(
        "### Sweep thread scaling ({rounds} interleaved rounds)\n\n| batch | 1 thread | 2 \
         threads | speed-up (median of rounds) | machine ceiling (median) | speed-up / ceiling \
         |\n|---|---|---|---|---|---|\n"
    ));
    for (name, t1, t2, r) in [
        ("schedules, 16 points x 12 cells", &s1, &s2, &rs),
        ("variance grid, 4 x 3 x 41 x 41 x 4 bands", &g1, &g2, &rg),
    ] {
        out.push_str(&format!(
            "| {name} | {:.1} ms | {:.1} ms | {:.2}x | {:.2}x | {:.0}% |\n",
            1e3 * median(t1),
            1e3 * median(t2),
            median(r),
            ceiling,
            100.0 * median(r) / ceiling
        ));
    }
    out.push_str(&format!(
        "\nCeiling per round: {}.\n\n",
        c.iter().map(|x| format!("{x:.2}")).collect::<Vec<_>>().join(", ")
    ));
    out
}
