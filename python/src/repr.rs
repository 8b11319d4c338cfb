//! Small helpers for `__repr__` and `__hash__` of the value classes.

use std::hash::{DefaultHasher, Hash, Hasher};

/// A float written so that Python's `eval` reads it back exactly (Rust's shortest round-trip
/// form, e.g. `412.5`, `43300.0`, `1e-5`).
pub fn float_repr(x: f64) -> String {
    format!("{x:?}")
}

/// A hash of the bit patterns of `values`, consistent with `==` on validated (finite, non-zero)
/// floats.
pub fn hash_floats(values: &[f64]) -> u64 {
    let mut h = DefaultHasher::new();
    for v in values {
        // +0.0 and -0.0 compare equal; validated parameters are positive, but be safe.
        let v = if *v == 0.0 { 0.0 } else { *v };
        v.to_bits().hash(&mut h);
    }
    h.finish()
}

/// A multi-index written as a Python tuple: `(3,)`, `(1, 2)`.
pub fn index_repr(index: &[usize]) -> String {
    match index {
        [i] => format!("({i},)"),
        _ => {
            let parts: Vec<String> = index.iter().map(|i| i.to_string()).collect();
            format!("({})", parts.join(", "))
        }
    }
}
