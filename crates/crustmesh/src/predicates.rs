//! Exact geometric predicates and the coordinate range in which they are exact.
//!
//! Every orientation and in-circle decision in crustmesh goes through these functions, which use
//! Shewchuk's adaptive-precision arithmetic (the `robust` crate, the same one spade uses). They
//! return the sign of a determinant exactly, as long as no intermediate value overflows or
//! underflows; [`MIN_COORDINATE`] and [`MAX_COORDINATE`] bound the inputs for which that holds and
//! every public entry point rejects coordinates outside them.
//!
//! Conventions (y pointing up, as in Triangle, CGAL and spade):
//! - [`orient2d`] is positive when `a, b, c` turn counter-clockwise.
//! - [`incircle`] is positive when `d` lies strictly inside the circle through the
//!   counter-clockwise triangle `a, b, c`.
//!
//! ```
//! use crustmesh::predicates::{orient2d, incircle};
//! assert!(orient2d([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]) > 0.0);
//! assert!(incircle([0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.5, 0.5]) > 0.0);
//! assert_eq!(incircle([0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]), 0.0); // cocircular
//! ```

use crate::error::{Error, Result};

/// Largest allowed coordinate magnitude: 2^201, the bound spade validates against. Beyond it the
/// in-circle determinant (degree 4) may overflow.
pub const MAX_COORDINATE: f64 = 3.213_876_088_517_980_6e60;

/// Smallest allowed nonzero coordinate magnitude: 2^-142, the bound spade validates against.
/// Below it the predicates' error terms may underflow. Zero itself is allowed.
pub const MIN_COORDINATE: f64 = 1.793_662_034_335_766e-43;

/// Orientation of the triangle `a, b, c`: positive if counter-clockwise (y up), negative if
/// clockwise, zero if collinear. The sign is exact; the magnitude is twice the signed area, up to
/// rounding.
#[inline]
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    robust::orient2d(coord(a), coord(b), coord(c))
}

/// In-circle test: positive if `d` lies inside the circle through `a, b, c` (given
/// counter-clockwise), negative if outside, zero if the four points are cocircular. For a clockwise
/// `a, b, c` the sign flips. The sign is exact.
#[inline]
pub fn incircle(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    robust::incircle(coord(a), coord(b), coord(c), coord(d))
}

#[inline]
fn coord(p: [f64; 2]) -> robust::Coord<f64> {
    robust::Coord { x: p[0], y: p[1] }
}

/// Checks one coordinate value against the exact predicates' range.
#[inline]
pub fn check_coordinate(argument: &'static str, index: usize, value: f64) -> Result<()> {
    let magnitude = value.abs();
    if !value.is_finite() {
        Err(Error::NonFinite { argument, index, value })
    } else if magnitude > MAX_COORDINATE || (magnitude < MIN_COORDINATE && value != 0.0) {
        Err(Error::OutOfRange { argument, index, value })
    } else {
        Ok(())
    }
}

/// Checks a flat coordinate array of dimension `dim`: its length, and every value with
/// [`check_coordinate`]. The error names the first offending index.
pub fn check_coords(argument: &'static str, coords: &[f64], dim: usize) -> Result<()> {
    if coords.len() % dim != 0 {
        return Err(Error::OddLength { argument, len: coords.len(), dim });
    }
    // One pass with a cheap test; the detailed check only runs to name the culprit.
    let all_fine = coords.iter().all(|v| {
        let m = v.abs();
        m <= MAX_COORDINATE && (m >= MIN_COORDINATE || *v == 0.0)
    });
    if all_fine {
        return Ok(());
    }
    for (index, &value) in coords.iter().enumerate() {
        check_coordinate(argument, index, value)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_is_checked() {
        assert!(check_coords("coords", &[0.0, 1.0, -2.5, 1e60], 2).is_ok());
        assert!(matches!(check_coords("coords", &[0.0, 1.0, 1e300, 0.0], 2), Err(Error::OutOfRange { index: 2, .. })));
        assert!(matches!(check_coords("coords", &[0.0, 1e-300], 2), Err(Error::OutOfRange { index: 1, .. })));
        assert!(matches!(check_coords("coords", &[0.0, f64::NAN], 2), Err(Error::NonFinite { index: 1, .. })));
        assert!(matches!(check_coords("coords", &[0.0, 1.0, 2.0], 2), Err(Error::OddLength { len: 3, .. })));
    }

    #[test]
    fn constants_are_powers_of_two() {
        assert_eq!(MAX_COORDINATE, 2f64.powi(201));
        assert_eq!(MIN_COORDINATE, 2f64.powi(-142));
    }
}
