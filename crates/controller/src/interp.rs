//! Panic-free location of a value on a grid, shared by the look-up tables.

/// Locates `x` on the strictly increasing `grid`: returns `(i, t)` with
/// `x ~= grid[i] + t (grid[i + 1] - grid[i])` and `t` in `[0, 1]`.
///
/// Values below the grid give `(0, 0)`, values above it `(n - 2, 1)`, NaN gives `(0, 0)`; a grid
/// of fewer than two points gives `(0, 0)`. Never panics.
pub(crate) fn locate(grid: &[f32], x: f32) -> (usize, f32) {
    let mut last = (0, 0.0);
    for (i, w) in grid.windows(2).enumerate() {
        if let [lo, hi] = *w {
            if x.is_nan() || x <= lo {
                // below the first point (or NaN): clamp to the start of this segment
                return (i, 0.0);
            }
            if x <= hi {
                let span = hi - lo;
                let t = if span > 0.0 { (x - lo) / span } else { 0.0 };
                return (i, t.clamp(0.0, 1.0));
            }
            last = (i, 1.0);
        }
    }
    last
}

/// Linear interpolation `a + t (b - a)`.
#[inline]
pub(crate) fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + t * (b - a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locates_inside_and_saturates_outside() {
        let g = [0.0, 1.0, 3.0];
        assert_eq!(locate(&g, 0.5), (0, 0.5));
        assert_eq!(locate(&g, 2.0), (1, 0.5));
        assert_eq!(locate(&g, 1.0), (0, 1.0));
        assert_eq!(locate(&g, -5.0), (0, 0.0));
        assert_eq!(locate(&g, 9.0), (1, 1.0));
        assert_eq!(locate(&g, f32::NAN), (0, 0.0));
        assert_eq!(locate(&[], 1.0), (0, 0.0));
        assert_eq!(locate(&[2.0], 1.0), (0, 0.0));
    }
}
