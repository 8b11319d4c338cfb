//! Hysteresis-and-dwell switching between discrete choices (road class, excitation band).
//!
//! The caller proposes a choice each sample (already subject to its own hysteresis margin: it
//! proposes a change only when the challenger beats the incumbent by that margin). The selector
//! switches only when the same proposal has stood for `dwell` consecutive samples and at least
//! `dwell` samples have passed since the last switch, so the schedule cannot chatter faster than
//! once per dwell time.

/// The selector's state: the active choice and the pending challenger.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Selector {
    current: u8,
    candidate: u8,
    count: u32,
    since_switch: u32,
}

impl Selector {
    /// A selector starting at `initial`.
    pub const fn new(initial: u8) -> Self {
        Self { current: initial, candidate: initial, count: 0, since_switch: 0 }
    }

    /// The active choice.
    pub const fn current(&self) -> u8 {
        self.current
    }

    /// Feeds one proposal; returns `true` if the active choice changed.
    #[inline]
    pub fn update(&mut self, proposal: u8, dwell: u32) -> bool {
        self.since_switch = self.since_switch.saturating_add(1);
        if proposal == self.current {
            self.candidate = self.current;
            self.count = 0;
            return false;
        }
        if proposal == self.candidate {
            self.count = self.count.saturating_add(1);
        } else {
            self.candidate = proposal;
            self.count = 1;
        }
        if self.count >= dwell && self.since_switch >= dwell {
            self.current = self.candidate;
            self.count = 0;
            self.since_switch = 0;
            true
        } else {
            false
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn needs_a_steady_proposal_for_the_dwell() {
        let mut s = Selector::new(0);
        for _ in 0..4 {
            assert!(!s.update(1, 5));
        }
        assert!(!s.update(0, 5)); // interrupted: starts again
        for _ in 0..4 {
            assert!(!s.update(1, 5));
        }
        assert!(s.update(1, 5));
        assert_eq!(s.current(), 1);
        // right after a switch, even a steady proposal waits for the dwell
        for _ in 0..4 {
            assert!(!s.update(2, 5));
        }
        assert!(s.update(2, 5));
        // alternating proposals never switch
        for k in 0..100 {
            assert!(!s.update(if k % 2 == 0 { 0 } else { 1 }, 5));
        }
    }
}
