use crate::HsProblem;
pub(super) fn all() -> Vec<HsProblem> {
    vec![]
}
