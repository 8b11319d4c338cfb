//! Side-by-side comparison of semiactive's Rust code with the peer crates a user would pick
//! instead, on this machine, in one run; prints markdown tables (medians over repeated runs, and
//! ratios peer / ours: above 1 means ours is faster).
//!
//! 1. The SQP on the Hock-Schittkowski set of `semiactive_hs_suite::all()`, against
//!    `sqp-craft-solver` (dense-BFGS SQP, Clarabel QPs) and `slsqp` (NLopt's SLSQP in Rust).
//! 2. The same three on the damping problem: the 12 cells of the paper schedule, 3 starts each.
//! 3. Variance evaluation per call: our closed forms against a Lyapunov solve and quadrature.
//! 4. The thread scaling of `damping::Sweep` (1 and 2 threads) against the machine's own
//!    two-thread ceiling measured in the same rounds.
//!
//! Run (from the repository root):
//!
//! ```text
//! cargo run --release --manifest-path benches/peers/Cargo.toml            # everything
//! cargo run --release --manifest-path benches/peers/Cargo.toml -- hs      # one section
//! cargo run --release --manifest-path benches/peers/Cargo.toml -- --quick # smoke run
//! ```

mod damping;
mod hs;
mod problem;
mod scaling;
mod solvers;
mod timing;
mod variance;

use timing::Plan;

fn first_line_with(path: &str, key: &str) -> String {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with(key))
                .map(|l| l.split_once(':').map_or(l, |(_, v)| v).trim().to_string())
        })
        .unwrap_or_else(|| "?".into())
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let quick = args.iter().any(|a| a == "--quick");
    let plan = if quick { Plan::QUICK } else { Plan::FULL };
    let sections: Vec<&str> =
        args.iter().map(String::as_str).filter(|a| !a.starts_with("--")).collect();
    let wanted = |s: &str| sections.is_empty() || sections.contains(&s);
    for s in &sections {
        if !["hs", "damping", "variance", "scaling"].contains(s) {
            eprintln!("unknown section {s:?}: expected hs, damping, variance or scaling");
            std::process::exit(2);
        }
    }

    println!("## Peer comparison (Rust)\n");
    println!(
        "Machine: {}, {} logical CPUs; load average at start {}; plan: {} samples per \
         measurement, at most {} ms each{}.\n",
        first_line_with("/proc/cpuinfo", "model name"),
        std::thread::available_parallelism().map_or(0, |n| n.get()),
        load(),
        plan.samples,
        plan.budget.as_millis(),
        if quick { " (--quick: smoke run, figures not for quoting)" } else { "" },
    );
    println!(
        "Our QP path: {}.\n",
        if args.iter().any(|a| a == "--dual-active-set") {
            "remembered active set, then the dual active-set method, then Clarabel (--dual-active-set)"
        } else {
            "remembered active set, then Clarabel (the default settings)"
        }
    );
    if wanted("hs") {
        let rows = hs::run(plan);
        println!("{}", hs::report(&rows));
    }
    if wanted("damping") {
        let rows = damping::run(plan);
        println!("{}", damping::report(&rows));
    }
    if wanted("variance") {
        println!("{}", variance::report(plan));
    }
    if wanted("scaling") {
        println!("{}", scaling::report(if quick { 3 } else { 21 }));
    }
    println!("Load average at the end: {}.", load());
}
