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

use super::expansion::{expansion_sign, two_diff, two_product};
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

// ---- 3D ----

#[inline]
fn c3(p: [f64; 3]) -> robust::Coord3D<f64> {
    robust::Coord3D { x: p[0], y: p[1], z: p[2] }
}

/// Exact orientation of the tetrahedron `a, b, c, d`: positive when `(b - a) . ((c - a) x (d - a))`
/// is (the right-hand rule: `d` on the side the normal of `a, b, c` points to), negative when it is
/// negative, zero when the four points are coplanar. The sign is exact; the magnitude is six times
/// the volume up to rounding. (`robust::orient3d` with its first two arguments swapped.)
#[inline]
pub fn orient3d(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> f64 {
    robust::orient3d(c3(b), c3(a), c3(c), c3(d))
}

/// Exact in-sphere test: for a positive tetrahedron `a, b, c, d` (see [`orient3d`]), positive when
/// `e` lies strictly inside its circumsphere, negative outside, zero on it (the sign flips for a
/// negative tetrahedron). (`robust::insphere` with its first two arguments swapped.)
#[inline]
pub fn insphere(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3], e: [f64; 3]) -> f64 {
    robust::insphere(c3(b), c3(a), c3(c), c3(d), c3(e))
}

/// The perturbed in-sphere test of the module documentation, for the points `ids` (input indices,
/// the first four a positive tetrahedron, the fifth the query) at `pts`: `true` when the query lies
/// inside the circumsphere of the perturbed points. Never a tie for a proper tetrahedron.
///
/// With rows `(x, y, z, |p|^2 + eps_i, 1)`, the 5x5 determinant `D` is negative exactly when the
/// query is inside, and `d(-D)/d lambda_r = (-1)^r orient3d(the other four, in order)` for the
/// 1-based row `r`. The largest index carries the largest perturbation.
pub fn insphere_perturbed(pts: [[f64; 3]; 5], ids: [u32; 5]) -> bool {
    let s = insphere_sign(pts[0], pts[1], pts[2], pts[3], pts[4]);
    if s != 0.0 {
        return s > 0.0;
    }
    sos_insphere(pts, ids)
}

/// The perturbation terms alone (the unperturbed determinant is zero).
pub(crate) fn sos_insphere(pts: [[f64; 3]; 5], ids: [u32; 5]) -> bool {
    let mut rows = [0usize, 1, 2, 3, 4];
    rows.sort_unstable_by(|&i, &j| ids[j].cmp(&ids[i]));
    for r in rows {
        let mut others = [[0.0; 3]; 4];
        let mut m = 0;
        for (i, p) in pts.iter().enumerate() {
            if i != r {
                others[m] = *p;
                m += 1;
            }
        }
        let o = orient3d(others[0], others[1], others[2], others[3]);
        if o != 0.0 {
            // 0-based row r is 1-based r + 1: the sign (-1)^(r + 1).
            let term = if r % 2 == 0 { -o } else { o };
            return term > 0.0;
        }
    }
    false
}

/// The sign of [`orient3d`] (the same exact sign; the magnitude is only an estimate): Shewchuk's
/// first, floating-point stage inlined (the `robust` crate's formula and error bound), the `robust`
/// crate's adaptive stages when it cannot decide.
#[inline(always)]
pub(crate) fn orient3d_sign(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> f64 {
    // robust::orient3d(b, a, c, d), written out.
    let (pa, pb, pc, pd) = (b, a, c, d);
    let (adx, bdx, cdx) = (pa[0] - pd[0], pb[0] - pd[0], pc[0] - pd[0]);
    let (ady, bdy, cdy) = (pa[1] - pd[1], pb[1] - pd[1], pc[1] - pd[1]);
    let (adz, bdz, cdz) = (pa[2] - pd[2], pb[2] - pd[2], pc[2] - pd[2]);
    let (bdxcdy, cdxbdy) = (bdx * cdy, cdx * bdy);
    let (cdxady, adxcdy) = (cdx * ady, adx * cdy);
    let (adxbdy, bdxady) = (adx * bdy, bdx * ady);
    let det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * adz.abs()
        + (cdxady.abs() + adxcdy.abs()) * bdz.abs()
        + (adxbdy.abs() + bdxady.abs()) * cdz.abs();
    let errbound = O3D_ERRBOUND_A * permanent;
    if det > errbound || -det > errbound {
        return det;
    }
    orient3d(a, b, c, d)
}

/// `f64::EPSILON / 2`, the unit roundoff `u` (Shewchuk's `epsilon`).
const U: f64 = f64::EPSILON / 2.0;
/// Shewchuk's error bound of the first `orient3d` stage.
const O3D_ERRBOUND_A: f64 = (7.0 + 56.0 * U) * U;
/// Shewchuk's error bound of the first `insphere` stage.
const ISP_ERRBOUND_A: f64 = (16.0 + 224.0 * U) * U;
/// [`ISP_ERRBOUND_A`] times 6 (the bound of the permanent by the largest differences, see
/// [`insphere_sign`]), with a margin for the rounding of that bound.
const ISP_ERRBOUND_SEMI: f64 = ISP_ERRBOUND_A * 6.0 * (1.0 + 64.0 * U);
/// The error bound of the double-word stage of [`insphere_sign`], relative to the permanent:
/// 2^-90, about 65000 u^2, against about 70 u^2 from the analysis (ten double-word operations deep,
/// each within 7 u^2).
const ISP_ERRBOUND_DW: f64 = 1.0 / (1u128 << 90) as f64;
/// Coordinate differences the double-word stage accepts (nonzero ones): within 2^-100..2^100, so
/// that no product of up to five of them, nor their low words, overflows or leaves the normal range.
const DW_MIN: f64 = 1.0 / (1u128 << 100) as f64;
const DW_MAX: f64 = (1u128 << 100) as f64;

/// The sign of [`insphere`] (the same exact sign; the magnitude is only an estimate), in three
/// stages:
///
/// 1. Shewchuk's floating-point stage (the `robust` crate's formula and error bound), inlined,
///    its error bound first replaced by a cheaper, larger one (semi-static: from the largest
///    coordinate differences, without the permanent);
/// 2. when it cannot decide (nearly cospherical points: samples of a surface), the same
///    determinant in double-word ("double-double") arithmetic: the coordinate differences exact
///    (`TwoSum`), products and sums by the accurate double-word algorithms of Joldes, Muller and
///    Popescu (2017; relative errors at most 7 u^2 and 3 u^2), error bound `2^-90` times the
///    permanent (the analysis gives about `70 u^2`);
/// 3. when that cannot decide either (a tie, or coordinates outside the range where stage 2's
///    analysis holds), the `robust` crate's adaptive exact `insphere`.
#[inline(always)]
pub(crate) fn insphere_sign(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3], e: [f64; 3]) -> f64 {
    // robust::insphere(b, a, c, d, e), written out (stage A of Shewchuk).
    let (pa, pb, pc, pd, pe) = (b, a, c, d, e);
    let (aex, bex, cex, dex) = (pa[0] - pe[0], pb[0] - pe[0], pc[0] - pe[0], pd[0] - pe[0]);
    let (aey, bey, cey, dey) = (pa[1] - pe[1], pb[1] - pe[1], pc[1] - pe[1], pd[1] - pe[1]);
    let (aez, bez, cez, dez) = (pa[2] - pe[2], pb[2] - pe[2], pc[2] - pe[2], pd[2] - pe[2]);
    let (aexbey, bexaey) = (aex * bey, bex * aey);
    let ab = aexbey - bexaey;
    let (bexcey, cexbey) = (bex * cey, cex * bey);
    let bc = bexcey - cexbey;
    let (cexdey, dexcey) = (cex * dey, dex * cey);
    let cd = cexdey - dexcey;
    let (dexaey, aexdey) = (dex * aey, aex * dey);
    let da = dexaey - aexdey;
    let (aexcey, cexaey) = (aex * cey, cex * aey);
    let ac = aexcey - cexaey;
    let (bexdey, dexbey) = (bex * dey, dex * bey);
    let bd = bexdey - dexbey;
    let abc = aez * bc - bez * ac + cez * ab;
    let bcd = bez * cd - cez * bd + dez * bc;
    let cda = cez * da + dez * ac + aez * cd;
    let dab = dez * ab + aez * bd + bez * da;
    let alift = aex * aex + aey * aey + aez * aez;
    let blift = bex * bex + bey * bey + bez * bez;
    let clift = cex * cex + cey * cey + cez * cez;
    let dlift = dex * dex + dey * dey + dez * dez;
    let det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
    // Semi-static first: every term of the permanent is at most `mx my mz` times a lift, six terms
    // per lift, so `6 mx my mz (sum of lifts)` bounds it (with a margin for its own rounding).
    let mx = aex.abs().max(bex.abs()).max(cex.abs().max(dex.abs()));
    let my = aey.abs().max(bey.abs()).max(cey.abs().max(dey.abs()));
    let mz = aez.abs().max(bez.abs()).max(cez.abs().max(dez.abs()));
    let semi = ISP_ERRBOUND_SEMI * (mx * my * mz) * ((alift + blift) + (clift + dlift));
    if det > semi || -det > semi {
        return det;
    }
    let (aezp, bezp, cezp, dezp) = (aez.abs(), bez.abs(), cez.abs(), dez.abs());
    let (aexbeyp, bexaeyp) = (aexbey.abs(), bexaey.abs());
    let (bexceyp, cexbeyp) = (bexcey.abs(), cexbey.abs());
    let (cexdeyp, dexceyp) = (cexdey.abs(), dexcey.abs());
    let (dexaeyp, aexdeyp) = (dexaey.abs(), aexdey.abs());
    let (aexceyp, cexaeyp) = (aexcey.abs(), cexaey.abs());
    let (bexdeyp, dexbeyp) = (bexdey.abs(), dexbey.abs());
    let permanent = ((cexdeyp + dexceyp) * bezp + (dexbeyp + bexdeyp) * cezp + (bexceyp + cexbeyp) * dezp) * alift
        + ((dexaeyp + aexdeyp) * cezp + (aexceyp + cexaeyp) * dezp + (cexdeyp + dexceyp) * aezp) * blift
        + ((aexbeyp + bexaeyp) * dezp + (bexdeyp + dexbeyp) * aezp + (dexaeyp + aexdeyp) * bezp) * clift
        + ((bexceyp + cexbeyp) * aezp + (cexaeyp + aexceyp) * bezp + (aexbeyp + bexaeyp) * cezp) * dlift;
    let errbound = ISP_ERRBOUND_A * permanent;
    if det > errbound || -det > errbound {
        return det;
    }
    let diffs = [aex, bex, cex, dex, aey, bey, cey, dey, aez, bez, cez, dez];
    if permanent > 0.0 && diffs.iter().all(|&x| x == 0.0 || (DW_MIN..=DW_MAX).contains(&x.abs())) {
        let s = super::expansion::dw::insphere(pa, pb, pc, pd, pe);
        let bound = ISP_ERRBOUND_DW * permanent;
        if s > bound || -s > bound {
            return s;
        }
    }
    insphere(a, b, c, d, e)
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

    #[test]
    fn filtered_stages_give_the_exact_signs() {
        // Nearly cospherical 5-tuples (the double-word stage decides most), exactly cospherical ones
        // (ties: the exact stage), and scales outside the double-word range (the exact stage).
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut stages = [0usize; 3];
        for round in 0..20_000 {
            let (centre, r, spread) = match round % 5 {
                0 => ([0.0; 3], 1.0, 1.0),
                1 => ([0.3, -0.7, 0.1], 1e-3, 0.01),
                2 => ([1e3, 2e3, -5e2], 7.0, 0.001),
                3 => ([0.0; 3], 1e-40, 1.0),
                _ => ([1e40, 0.0, 0.0], 1e35, 0.1),
            };
            // Five points on a small cap (or the whole sphere): a sliver-like tetrahedron and a query.
            let base = on_sphere(&mut state, [0.0; 3], 1.0);
            let mut q = [[0.0; 3]; 5];
            for p in q.iter_mut() {
                let d = on_sphere(&mut state, [0.0; 3], 1.0);
                let mut u = [base[0] + spread * d[0], base[1] + spread * d[1], base[2] + spread * d[2]];
                let n = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                for x in u.iter_mut() {
                    *x /= n;
                }
                *p = [centre[0] + r * u[0], centre[1] + r * u[1], centre[2] + r * u[2]];
            }
            let exact = insphere(q[0], q[1], q[2], q[3], q[4]);
            let fast = insphere_sign(q[0], q[1], q[2], q[3], q[4]);
            assert_eq!(exact.partial_cmp(&0.0), fast.partial_cmp(&0.0), "{q:?}");
            let o = orient3d(q[0], q[1], q[2], q[3]);
            assert_eq!(o.partial_cmp(&0.0), orient3d_sign(q[0], q[1], q[2], q[3]).partial_cmp(&0.0), "{q:?}");
            let s = super::super::expansion::dw::insphere(q[1], q[0], q[2], q[3], q[4]);
            stages[usize::from(s != 0.0) + usize::from(s.partial_cmp(&0.0) == exact.partial_cmp(&0.0))] += 1;
        }
        // Integer points on a sphere: exact ties, decided by the exact stage.
        let ring = [[3.0, 4.0, 0.0], [0.0, 3.0, 4.0], [4.0, 0.0, 3.0], [-5.0, 0.0, 0.0], [0.0, 0.0, -5.0]];
        assert_eq!(insphere_sign(ring[0], ring[1], ring[2], ring[3], ring[4]), 0.0);
        assert!(stages[2] > 10_000, "{stages:?}");
    }

    const O: [f64; 3] = [0.0, 0.0, 0.0];
    const X: [f64; 3] = [1.0, 0.0, 0.0];
    const Y: [f64; 3] = [0.0, 1.0, 0.0];
    const Z: [f64; 3] = [0.0, 0.0, 1.0];

    #[test]
    fn sign_conventions() {
        // Right-hand rule: the unit tetrahedron is positive, its volume times 6 is 1.
        assert_eq!(orient3d(O, X, Y, Z), 1.0);
        assert_eq!(orient3d(X, O, Y, Z), -1.0);
        // The robust crate's own convention is the opposite one.
        assert!(robust::orient3d(c3(O), c3(X), c3(Y), c3(Z)) < 0.0);
        assert!(insphere(O, X, Y, Z, [0.25, 0.25, 0.25]) > 0.0);
        assert!(insphere(O, X, Y, Z, [2.0, 2.0, 2.0]) < 0.0);
        assert_eq!(insphere(O, X, Y, Z, [1.0, 1.0, 1.0]), 0.0); // the cube's corner is on the sphere
    }

    fn rng(state: &mut u64) -> f64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn on_sphere(state: &mut u64, centre: [f64; 3], r: f64) -> [f64; 3] {
        let z = 2.0 * rng(state) - 1.0;
        let t = core::f64::consts::TAU * rng(state);
        let s = (1.0 - z * z).sqrt();
        [centre[0] + r * s * t.cos(), centre[1] + r * s * t.sin(), centre[2] + r * z]
    }
}
