//! Export of the controller's offline-designed tables ([`KalmanTable`], [`InertialTable`],
//! [`RoadRmsTable`]) as Rust
//! `const` source, so that firmware can embed a whole design (host only: needs `std`).
//!
//! Floats use Rust's shortest round-trip formatting: the embedded value equals the designed one
//! bit for bit.

use std::fmt::Write as _;
use std::string::String;

use crate::error::ConfigError;
use crate::estimator::{InertialTable, KalmanTable, RoadRmsTable};
use crate::schedule_export::{check_identifier, check_path};

/// `x` as a Rust `f32` literal.
fn lit(x: f32) -> String {
    format!("{x:?}_f32")
}

fn row(xs: &[f32]) -> String {
    let items: Vec<String> = xs.iter().map(|&x| lit(x)).collect();
    format!("[{}]", items.join(", "))
}

/// The `ad` and `bd` fields of a tabulated model node.
fn model_rows<const N: usize>(s: &mut String, ad: &[[f32; N]; N], bd: &[f32; N]) {
    s.push_str("            ad: [\n");
    for r in ad {
        let _ = writeln!(s, "                {},", row(r));
    }
    s.push_str("            ],\n");
    let _ = writeln!(s, "            bd: {},", row(bd));
}

impl KalmanTable {
    /// Rust source defining `pub const <const_name>: <crate_path>::KalmanTable`.
    ///
    /// # Errors
    /// The table's [`KalmanTable::validate`] error, or [`ConfigError::OutOfRange`] naming
    /// `const_name` or `crate_path` if they are not identifiers.
    pub fn to_rust_source(
        &self,
        const_name: &str,
        crate_path: &str,
    ) -> Result<String, ConfigError> {
        self.validate()?;
        check_identifier("const_name", const_name)?;
        check_path(crate_path)?;
        let p = crate_path;
        let mut s = String::new();
        let _ = writeln!(s, "/// Steady-state Kalman filter tabulated over speed (generated).");
        let _ = writeln!(s, "pub const {const_name}: {p}::KalmanTable = {p}::KalmanTable {{");
        let _ = writeln!(s, "    speeds: {},", row(&self.speeds));
        s.push_str("    nodes: [\n");
        for n in &self.nodes {
            let _ = writeln!(s, "        {p}::KalmanNode {{");
            model_rows(&mut s, &n.ad, &n.bd);
            let _ = writeln!(s, "            gain: {},", row(&n.gain));
            s.push_str("        },\n");
        }
        s.push_str("    ],\n};\n");
        Ok(s)
    }
}

impl InertialTable {
    /// Rust source defining `pub const <const_name>: <crate_path>::InertialTable`.
    ///
    /// # Errors
    /// The table's [`InertialTable::validate`] error, or [`ConfigError::OutOfRange`] naming
    /// `const_name` or `crate_path` if they are not identifiers.
    pub fn to_rust_source(
        &self,
        const_name: &str,
        crate_path: &str,
    ) -> Result<String, ConfigError> {
        self.validate()?;
        check_identifier("const_name", const_name)?;
        check_path(crate_path)?;
        let p = crate_path;
        let mut s = String::new();
        let _ = writeln!(s, "/// Inertial body-velocity filter tabulated over speed (generated).");
        let _ = writeln!(s, "pub const {const_name}: {p}::InertialTable = {p}::InertialTable {{");
        let _ = writeln!(s, "    speeds: {},", row(&self.speeds));
        let _ = writeln!(s, "    prime_samples: {}_u32,", self.prime_samples);
        let stages: Vec<String> = self.stage_samples.iter().map(|n| format!("{n}_u32")).collect();
        let _ = writeln!(s, "    stage_samples: [{}],", stages.join(", "));
        s.push_str("    nodes: [\n");
        for n in &self.nodes {
            let _ = writeln!(s, "        {p}::InertialNode {{");
            model_rows(&mut s, &n.ad, &n.bd);
            s.push_str("            gains: [\n");
            for g in &n.gains {
                let _ = writeln!(s, "                {},", row(g));
            }
            s.push_str("            ],\n");
            s.push_str("        },\n");
        }
        s.push_str("    ],\n};\n");
        Ok(s)
    }
}

impl<const ROADS: usize> RoadRmsTable<ROADS> {
    /// Rust source defining `pub const <const_name>: <crate_path>::RoadRmsTable<ROADS>`.
    ///
    /// # Errors
    /// [`ConfigError`] naming `road_rms.rms` if a value is not positive and finite, or
    /// `const_name` / `crate_path` if they are not identifiers.
    pub fn to_rust_source(
        &self,
        const_name: &str,
        crate_path: &str,
    ) -> Result<String, ConfigError> {
        for &x in self.rms.iter().flatten() {
            crate::error::check_range("road_rms.rms", x, f32::MIN_POSITIVE, 10.0)?;
        }
        crate::error::check_increasing("road_rms.speeds", &self.speeds)?;
        check_identifier("const_name", const_name)?;
        check_path(crate_path)?;
        let p = crate_path;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "/// Predicted RMS of the relative displacement per speed and road class (generated)."
        );
        let _ = writeln!(
            s,
            "pub const {const_name}: {p}::RoadRmsTable<{ROADS}> = {p}::RoadRmsTable {{"
        );
        let _ = writeln!(s, "    speeds: {},", row(&self.speeds));
        s.push_str("    rms: [\n");
        for r in &self.rms {
            let _ = writeln!(s, "        {},", row(r));
        }
        s.push_str("    ],\n};\n");
        Ok(s)
    }
}
