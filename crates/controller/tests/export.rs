//! The schedule's and tables' source exports compile and reproduce the values exactly.
//!
//! `data/paper_schedule.rs` is the generator's output for the paper's Table 4 stand-in. This test
//! `include!`s it (so it must compile as Rust and name this crate's types correctly), checks that
//! the constant equals the in-memory schedule bit for bit, and that the generator still produces
//! exactly that file (regenerate with `UPDATE_EXPORTS=1 cargo test -p semiactive-controller
//! --test export`). The C header is written to a temporary directory and compiled with the
//! system C compiler (`cc`), with a program that prints the values back.

use semiactive_controller::PaperSchedule;

mod generated {
    include!("data/paper_schedule.rs");
}

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/paper_schedule.rs");

#[test]
fn rust_source_compiles_and_round_trips() {
    let s = PaperSchedule::paper_table4();
    let source = s.to_rust_source("PAPER_SCHEDULE", "semiactive_controller").unwrap();
    if std::env::var_os("UPDATE_EXPORTS").is_some() {
        std::fs::write(DATA, &source).unwrap();
    }
    let on_disk = std::fs::read_to_string(DATA).unwrap();
    assert_eq!(on_disk, source, "generator output changed: rerun with UPDATE_EXPORTS=1");
    assert_eq!(generated::PAPER_SCHEDULE, s);
    // bit for bit, including the statuses
    for (a, b) in generated::PAPER_SCHEDULE.cells.iter().flatten().zip(s.cells.iter().flatten()) {
        assert_eq!(a.c1.to_bits(), b.c1.to_bits());
        assert_eq!(a.c2.to_bits(), b.c2.to_bits());
        assert_eq!(a.status, b.status);
    }
}

#[test]
fn c_header_is_valid_c_and_holds_the_values() {
    let s = PaperSchedule::paper_table4();
    let header = s.to_c_header("sa").unwrap();
    let Ok(out) = std::process::Command::new("cc").arg("--version").output() else {
        eprintln!("NOTE: no C compiler `cc` on this machine; the header was not compiled");
        return;
    };
    assert!(out.status.success());
    let dir = std::env::temp_dir().join(format!("semiactive-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("sa_schedule.h"), &header).unwrap();
    // included twice: the guard must work
    let program = r#"
#include <stdio.h>
#include "sa_schedule.h"
#include "sa_schedule.h"
int main(void) {
    for (int r = 0; r < SA_ROADS; ++r)
        for (int b = 0; b < SA_BANDS; ++b)
            printf("%.9g %.9g %u\n", SA_C1[r][b], SA_C2[r][b], (unsigned)SA_STATUS[r][b]);
    printf("%.9g %.9g %.9g\n", SA_BAND_LOWER_HZ[3], SA_ROAD_SIGMA[2], SA_SPEED);
    return 0;
}
"#;
    std::fs::write(dir.join("main.c"), program).unwrap();
    let syntax = std::process::Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", "-x", "c"])
        .arg(dir.join("sa_schedule.h"))
        .output()
        .unwrap();
    assert!(syntax.status.success(), "{}", String::from_utf8_lossy(&syntax.stderr));
    let exe = dir.join("main");
    let build = std::process::Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-Wno-unused-const-variable", "-o"])
        .arg(&exe)
        .arg(dir.join("main.c"))
        .output()
        .unwrap();
    assert!(build.status.success(), "{}", String::from_utf8_lossy(&build.stderr));
    let run = std::process::Command::new(&exe).output().unwrap();
    let text = String::from_utf8(run.stdout).unwrap();
    let mut lines = text.lines();
    for cell in s.cells.iter().flatten() {
        let line = lines.next().unwrap();
        let v: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(v[0].parse::<f32>().unwrap(), cell.c1, "{line}");
        assert_eq!(v[1].parse::<f32>().unwrap(), cell.c2, "{line}");
        assert_eq!(v[2].parse::<u8>().unwrap(), cell.status.code(), "{line}");
    }
    let v: Vec<f32> =
        lines.next().unwrap().split_whitespace().map(|x| x.parse().unwrap()).collect();
    assert_eq!(v, vec![12.0, 0.012, 20.0]);
    let _ = std::fs::remove_dir_all(&dir);
}
