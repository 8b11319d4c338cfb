//! The ISO 2631-1 weighting as a digital filter for simulated signals: each second-order section
//! of [`Weighting::sections`] by the bilinear transform `s = K (1 - z^-1) / (1 + z^-1)`, `K`
//! prewarped (`K = w / tan(w dt / 2)`) at the section's corner `w` (the denominator's natural
//! frequency; for `W_k`'s upward step the geometric mean of the numerator's and the
//! denominator's), in direct form II transposed. Exact at each corner; elsewhere the bilinear
//! transform's frequency warping, below 1 % up to 100 Hz at a 2 kHz sample rate.

use super::Weighting;

/// One digital second-order section.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Section {
    b: [f64; 3],
    a: [f64; 2],
    z: [f64; 2],
}

impl Section {
    fn new(num: [f64; 3], den: [f64; 3], dt: f64) -> Self {
        let corner_den = (den[0] / den[2]).sqrt();
        let w = if num[2] != 0.0 && num[0] != 0.0 {
            (corner_den * (num[0] / num[2]).sqrt()).sqrt()
        } else {
            corner_den
        };
        let k = w / (0.5 * w * dt).tan();
        let z = |c: [f64; 3]| {
            [
                c[0] + c[1] * k + c[2] * k * k,
                2.0 * c[0] - 2.0 * c[2] * k * k,
                c[0] - c[1] * k + c[2] * k * k,
            ]
        };
        let (bz, az) = (z(num), z(den));
        Self { b: bz.map(|x| x / az[0]), a: [az[1] / az[0], az[2] / az[0]], z: [0.0; 2] }
    }

    fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.z[0];
        self.z[0] = self.b[1] * x - self.a[0] * y + self.z[1];
        self.z[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// A weighting filter running at a fixed sample period, from rest.
#[derive(Debug, Clone, PartialEq)]
pub struct DigitalWeighting {
    sections: Vec<Section>,
}

impl DigitalWeighting {
    /// `weighting` sampled every `dt` `s` (`None` unless `0 < dt` and the highest corner,
    /// 100 Hz, is below a quarter of the sample rate: `dt < 2.5 ms`).
    pub fn new(weighting: Weighting, dt: f64) -> Option<Self> {
        if !(dt.is_finite() && dt > 0.0 && dt < 2.5e-3) {
            return None;
        }
        let sections = weighting.sections().into_iter().map(|(n, d)| Section::new(n, d, dt));
        Some(Self { sections: sections.collect() })
    }

    /// The weighted value of the next sample `x` (acceleration `m/s^2`).
    pub fn step(&mut self, x: f64) -> f64 {
        self.sections.iter_mut().fold(x, |v, s| s.step(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A long sine through the filter has the weighting's magnitude at its frequency (within the
    /// bilinear transform's warping), at the standard's frequencies from 0.5 to 80 Hz.
    #[test]
    fn sine_gain_matches_the_weighting() {
        let dt = 5e-4;
        for f in [0.5, 1.0, 2.0, 5.0, 8.0, 12.5, 20.0, 40.0, 80.0] {
            let mut filter = DigitalWeighting::new(Weighting::Wk, dt).unwrap();
            let w = 2.0 * core::f64::consts::PI * f;
            let n = (40.0 / dt) as usize;
            let (mut sum, mut count) = (0.0, 0);
            for k in 0..n {
                let y = filter.step((w * k as f64 * dt).sin());
                if k >= n / 2 {
                    sum += y * y;
                    count += 1;
                }
            }
            let gain = (2.0 * sum / f64::from(count)).sqrt();
            let want = Weighting::Wk.magnitude_at_hz(f);
            assert!((gain / want - 1.0).abs() < 0.01, "{f} Hz: {gain} vs {want}");
        }
        assert!(DigitalWeighting::new(Weighting::Wk, 0.01).is_none());
    }
}
