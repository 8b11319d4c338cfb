//! tmp
use crate::HsProblem;
pub(crate) fn all() -> Vec<HsProblem> {
    vec![]
}
