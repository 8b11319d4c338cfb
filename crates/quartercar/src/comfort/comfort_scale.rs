//! The comfort scale of ISO 2631-1 (1997), Annex C: likely reactions of passengers in public
//! transport to the overall frequency-weighted RMS acceleration `a_w` `m/s^2`.
//!
//! The standard gives overlapping ranges (less than 0.315: not uncomfortable; 0.315-0.63: a little
//! uncomfortable; 0.5-1: fairly uncomfortable; 0.8-1.6: uncomfortable; 1.25-2.5: very
//! uncomfortable; greater than 2: extremely uncomfortable). [`ComfortClass::from_weighted_accel`]
//! assigns each `a_w` the mildest class whose range holds it, so the class boundaries are 0.315,
//! 0.63, 1, 1.6 and 2.5 `m/s^2`; [`ComfortClass::range`] gives the standard's own range.

/// A class of the ISO 2631-1 comfort scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ComfortClass {
    /// `a_w` below 0.315 `m/s^2`.
    NotUncomfortable,
    /// 0.315-0.63 `m/s^2`.
    ALittleUncomfortable,
    /// 0.5-1 `m/s^2`.
    FairlyUncomfortable,
    /// 0.8-1.6 `m/s^2`.
    Uncomfortable,
    /// 1.25-2.5 `m/s^2`.
    VeryUncomfortable,
    /// Above 2 `m/s^2`.
    ExtremelyUncomfortable,
}

impl ComfortClass {
    /// Every class, mildest first.
    pub const ALL: [Self; 6] = [
        Self::NotUncomfortable,
        Self::ALittleUncomfortable,
        Self::FairlyUncomfortable,
        Self::Uncomfortable,
        Self::VeryUncomfortable,
        Self::ExtremelyUncomfortable,
    ];

    /// The class of `a_w` `m/s^2`; `None` for a negative or non-finite value.
    pub fn from_weighted_accel(a_w: f64) -> Option<Self> {
        if !(a_w.is_finite() && a_w >= 0.0) {
            return None;
        }
        Self::ALL.into_iter().find(|c| a_w < c.range().1)
    }

    /// The standard's range `(low, high)` `m/s^2` of the class (`high` infinite for the last).
    pub const fn range(self) -> (f64, f64) {
        match self {
            Self::NotUncomfortable => (0.0, 0.315),
            Self::ALittleUncomfortable => (0.315, 0.63),
            Self::FairlyUncomfortable => (0.5, 1.0),
            Self::Uncomfortable => (0.8, 1.6),
            Self::VeryUncomfortable => (1.25, 2.5),
            Self::ExtremelyUncomfortable => (2.0, f64::INFINITY),
        }
    }

    /// The standard's wording.
    pub const fn label(self) -> &'static str {
        match self {
            Self::NotUncomfortable => "not uncomfortable",
            Self::ALittleUncomfortable => "a little uncomfortable",
            Self::FairlyUncomfortable => "fairly uncomfortable",
            Self::Uncomfortable => "uncomfortable",
            Self::VeryUncomfortable => "very uncomfortable",
            Self::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_follow_the_scale() {
        let c = ComfortClass::from_weighted_accel;
        assert_eq!(c(0.0), Some(ComfortClass::NotUncomfortable));
        assert_eq!(c(0.3149), Some(ComfortClass::NotUncomfortable));
        assert_eq!(c(0.315), Some(ComfortClass::ALittleUncomfortable));
        assert_eq!(c(0.7), Some(ComfortClass::FairlyUncomfortable));
        assert_eq!(c(1.2), Some(ComfortClass::Uncomfortable));
        assert_eq!(c(2.2), Some(ComfortClass::VeryUncomfortable));
        assert_eq!(c(2.5), Some(ComfortClass::ExtremelyUncomfortable));
        assert_eq!(c(-1.0), None);
        assert_eq!(c(f64::NAN), None);
        assert_eq!(ComfortClass::Uncomfortable.label(), "uncomfortable");
    }
}
