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

/// Exact sign of the dot product `(a - p) . (b - p)`: negative when `p` lies strictly inside the
/// circle with diameter `ab` (the angle apb is obtuse), zero on it, positive outside. Used by the
/// crust's local test and by segment encroachment.
///
/// ```
/// use crustmesh::predicates::dot_sign;
/// assert_eq!(dot_sign([0.0, 0.0], [2.0, 0.0], [1.0, 0.5]), -1); // inside the diametral circle
/// assert_eq!(dot_sign([0.0, 0.0], [2.0, 0.0], [1.0, 1.0]), 0);  // on it
/// assert_eq!(dot_sign([0.0, 0.0], [2.0, 0.0], [1.0, 1.5]), 1);
/// ```
pub fn dot_sign(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> i32 {
    products_sign(&[(a, b, 1.0)], p)
}

/// Exact sign of `|a - p|^2 - |b - p|^2`: negative when `a` is strictly closer to `p` than `b`.
///
/// ```
/// use crustmesh::predicates::closer_sign;
/// assert_eq!(closer_sign([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]), 0);
/// assert_eq!(closer_sign([0.0, 0.0], [0.5, 0.0], [0.0, 1.0]), -1);
/// ```
pub fn closer_sign(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> i32 {
    products_sign(&[(a, a, 1.0), (b, b, -1.0)], p)
}

/// Exact sign of `sum_k s_k (a_k - p) . (b_k - p)` for signs `s_k` of +1 or -1.
fn products_sign(terms: &[([f64; 2], [f64; 2], f64)], p: [f64; 2]) -> i32 {
    // Fast path: the rounded value, kept when it is far from zero relative to its error bound
    // (each difference and product has a relative error of at most eps, each sum one more).
    let mut approx = 0.0;
    let mut magnitude = 0.0;
    for &(a, b, s) in terms {
        let (ax, ay, bx, by) = (a[0] - p[0], a[1] - p[1], b[0] - p[0], b[1] - p[1]);
        approx += s * (ax * bx + ay * by);
        magnitude += (ax * bx).abs() + (ay * by).abs();
    }
    let bound = (6.0 + 2.0 * terms.len() as f64) * f64::EPSILON * magnitude;
    if approx > bound {
        return 1;
    }
    if approx < -bound {
        return -1;
    }
    // Exact: the differences as two-term expansions, their products as sums of exact products.
    let mut exact: Vec<f64> = Vec::with_capacity(16 * terms.len());
    for &(a, b, s) in terms {
        for d in 0..2 {
            let (du, eu) = two_diff(a[d], p[d]);
            let (dv, ev) = two_diff(b[d], p[d]);
            for (u, v) in [(du, dv), (du, ev), (eu, dv), (eu, ev)] {
                let (hi, lo) = two_product(u, v);
                exact.push(s * hi);
                exact.push(s * lo);
            }
        }
    }
    expansion_sign(&exact)
}

/// `a - b` as `(rounded, error)` with `rounded + error == a - b` exactly (Knuth's two-sum).
#[inline]
fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let x = a - b;
    let bv = a - x;
    let av = x + bv;
    (x, (a - av) + (bv - b))
}

/// `a + b` as `(rounded, error)`, exactly.
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

/// `a * b` as `(rounded, error)`, exactly (Dekker's splitting; no fused multiply-add needed).
#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    let split = |v: f64| {
        let c = 134_217_729.0 * v; // 2^27 + 1
        let hi = c - (c - v);
        (hi, v - hi)
    };
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let err = al * bl - (((x - ah * bh) - al * bh) - ah * bl);
    (x, err)
}

/// The exact sign of a sum of doubles: accumulate them into a nonoverlapping expansion (Shewchuk's
/// grow-expansion) whose largest component carries the sign.
fn expansion_sign(terms: &[f64]) -> i32 {
    let mut expansion: Vec<f64> = Vec::with_capacity(terms.len());
    for &t in terms {
        let mut q = t;
        for e in expansion.iter_mut() {
            let (sum, err) = two_sum(q, *e);
            *e = err;
            q = sum;
        }
        expansion.push(q);
        expansion.retain(|v| *v != 0.0);
    }
    // Components grow in magnitude towards the end; the last nonzero one decides the sign.
    match expansion.last() {
        Some(v) if *v > 0.0 => 1,
        Some(v) if *v < 0.0 => -1,
        _ => 0,
    }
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
    fn exact_dot_and_distance_signs() {
        // Small differences far from the origin, where the rounded products carry large errors.
        let big = 1e15;
        assert_eq!(dot_sign([big, big], [big + 2.0, big], [big + 1.0, big + 1.0]), 0);
        assert_eq!(dot_sign([big, big], [big + 2.0, big], [big + 1.0, big + 0.5]), -1);
        assert_eq!(dot_sign([big, big], [big + 2.0, big], [big + 1.0, big + 1.5]), 1);
        // Differences below the coordinates' precision: 2^-40 off the circle at 2^10.
        let (c, e) = (1024.0, 2f64.powi(-40));
        assert_eq!(dot_sign([c, c], [c + 2.0, c], [c + 1.0, c + 1.0 - e]), -1);
        assert_eq!(dot_sign([c, c], [c + 2.0, c], [c + 1.0, c + 1.0 + e]), 1);
        assert_eq!(closer_sign([big, big], [big + 1.0, big], [big, big + 1.0]), 0);
        assert_eq!(closer_sign([big, big], [big + 1.0, big], [big, big + 1.125]), -1);
    }

    #[test]
    fn constants_are_powers_of_two() {
        assert_eq!(MAX_COORDINATE, 2f64.powi(201));
        assert_eq!(MIN_COORDINATE, 2f64.powi(-142));
    }
}
