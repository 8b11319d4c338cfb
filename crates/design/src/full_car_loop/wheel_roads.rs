//! The four wheels' roads of a full car on a straight drive: a common and a difference profile
//! (`zr_left = c + d`, `zr_right = c - d`, [`TrackCoherence::profiles`]), each an exact
//! first-order process ([`RoadGenerator`]), and the rear wheels on the front wheels' samples
//! `lag = round(wheelbase / (speed dt))` steps later. Streamed through a ring buffer of
//! `lag + 2` samples: memory does not grow with the duration.

use std::collections::VecDeque;

use semiactive_quartercar::Road;
use semiactive_quartercar::full_car::TrackCoherence;
use semiactive_quartercar::simulation::{RoadGenerator, RoadProfile, SimulationError};

/// One profile's generator (or zero).
#[derive(Debug, Clone)]
struct Profile {
    source: Option<(RoadGenerator, RoadProfile)>,
}

impl Profile {
    fn new(road: Option<Road>, speed: f64, seed: u64) -> Result<Self, SimulationError> {
        let source = match road {
            Some(r) => {
                // the profile's speed matters, not its length: the generator holds the last
                // segment past its end
                let profile = RoadProfile::constant(r, speed, 1.0)?;
                Some((RoadGenerator::new(&profile, seed), profile))
            }
            None => None,
        };
        Ok(Self { source })
    }

    /// The present sample, then advance by `dt`.
    fn next(&mut self, dt: f64) -> f64 {
        match &mut self.source {
            Some((g, p)) => {
                let z = g.displacement(p);
                g.advance(p, dt);
                z
            }
            None => 0.0,
        }
    }
}

/// The wheels' roads, sample by sample.
#[derive(Debug, Clone)]
pub struct WheelRoads {
    common: Profile,
    difference: Profile,
    dt: f64,
    lag: usize,
    /// `(c, d)` of samples `k ..= k + lag + 1`
    window: VecDeque<(f64, f64)>,
}

impl WheelRoads {
    /// The roads for `road` at `speed` `m/s` with the wheel paths related by `coherence`, the
    /// axles `wheelbase` `m` apart, sampled every `dt` `s`, from `seed` (the difference profile
    /// from `seed + 1`).
    ///
    /// # Errors
    /// [`SimulationError`] for a bad speed or road.
    pub fn new(
        road: &Road,
        coherence: TrackCoherence,
        speed: f64,
        wheelbase: f64,
        dt: f64,
        seed: u64,
    ) -> Result<Self, SimulationError> {
        let (c, d) = coherence.profiles(road);
        let mut common = Profile::new(c, speed, seed)?;
        let mut difference = Profile::new(d, speed, seed.wrapping_add(1))?;
        let lag = (wheelbase / (speed * dt)).round() as usize;
        let mut window = VecDeque::with_capacity(lag + 2);
        for _ in 0..lag + 2 {
            window.push_back((common.next(dt), difference.next(dt)));
        }
        Ok(Self { common, difference, dt, lag, window })
    }

    /// The rear axle's delay in steps.
    pub const fn lag(&self) -> usize {
        self.lag
    }

    /// The four wheels' roads `m` ([`Corner::ALL`](semiactive_quartercar::full_car::Corner)
    /// order) at the present step plus `frac` (0..=1) of a step, linear between samples.
    pub fn at(&self, frac: f64) -> [f64; 4] {
        let lerp = |i: usize| {
            let (a, b) = (self.window[i], self.window[i + 1]);
            (a.0 + frac * (b.0 - a.0), a.1 + frac * (b.1 - a.1))
        };
        let (front, rear) = (lerp(self.lag), lerp(0));
        [front.0 + front.1, front.0 - front.1, rear.0 + rear.1, rear.0 - rear.1]
    }

    /// Moves to the next step.
    pub fn advance(&mut self) {
        self.window.pop_front();
        let dt = self.dt;
        self.window.push_back((self.common.next(dt), self.difference.next(dt)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rear wheels see the front wheels' samples `lag` steps later; identical paths give
    /// the same road left and right, independent ones different roads.
    #[test]
    fn rear_is_front_delayed_and_coherence_holds() {
        let road = Road::rough();
        let mut w =
            WheelRoads::new(&road, TrackCoherence::Independent, 15.0, 2.7, 5e-4, 3).unwrap();
        assert_eq!(w.lag(), 360);
        let mut front = Vec::new();
        let mut rear = Vec::new();
        for _ in 0..1000 {
            let z = w.at(0.0);
            front.push((z[0], z[1]));
            rear.push((z[2], z[3]));
            w.advance();
        }
        for k in 0..(1000 - 360) {
            assert_eq!(rear[k + 360], front[k]);
        }
        assert!(front.iter().any(|(l, r)| (l - r).abs() > 1e-6));
        let same = WheelRoads::new(&road, TrackCoherence::Identical, 15.0, 2.7, 5e-4, 3).unwrap();
        let z = same.at(0.3);
        assert!(z[0] == z[1] && z[2] == z[3]);
    }
}
