//! Steiner points for skinny triangles: the circumcentre (Ruppert) or Ungor's off-centre.
//!
//! For a skinny triangle with shortest edge pq (midpoint m), the circumcentre c lies on the
//! bisector of pq. The off-centre is the point o on the same bisector, on c's side, at which the
//! triangle pqo has the smallest angle exactly the bound alpha (an isosceles triangle with apex angle
//! alpha: |mo| = |pq| / 2 * cot(alpha / 2)); when o is closer to pq than c, it is inserted instead.
//! The new triangle pqo is then good on its own, and fewer points are needed (Ungor reports 30-40%
//! fewer). Like Triangle 1.6, the distance is scaled by 0.95 (its factor 0.475 instead of 0.5), which
//! keeps rounding from making pqo just barely skinny.
//!
//! ```
//! use crustmesh::off_center::steiner_point;
//! // A needle: the off-centre sits near its short edge, well before the circumcentre.
//! let (p, q, r) = ([0.0, 0.0], [1.0, 0.0], [0.5, 20.0]);
//! let (point, off) = steiner_point(p, q, r, 30.0, true);
//! assert!(off && point[1] < 5.0);
//! ```

use crate::kernel::geometry::circumcenter;

/// Triangle's robustness factor on the off-centre distance (0.475 / 0.5).
pub const OFF_CENTER_FACTOR: f64 = 0.95;

/// The Steiner point for the triangle abc under the angle bound `alpha` (degrees): the off-centre
/// when `use_off_centers` and it is closer to the shortest edge than the circumcentre, else the
/// circumcentre. Returns the point and whether it is an off-centre.
pub fn steiner_point(a: [f64; 2], b: [f64; 2], c: [f64; 2], alpha: f64, use_off_centers: bool) -> ([f64; 2], bool) {
    let centre = circumcenter(a, b, c);
    if !use_off_centers {
        return (centre, false);
    }
    let len2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
    // The shortest edge.
    let (p, q) =
        [(a, b), (b, c), (c, a)].into_iter().min_by(|x, y| len2(x.0, x.1).total_cmp(&len2(y.0, y.1))).unwrap_or((a, b));
    let m = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
    let (dx, dy) = (centre[0] - m[0], centre[1] - m[1]);
    let to_centre = dx.hypot(dy);
    let half = 0.5 * len2(p, q).sqrt();
    let alpha = alpha.to_radians().clamp(1e-6, std::f64::consts::FRAC_PI_3);
    let offset = OFF_CENTER_FACTOR * half / (0.5 * alpha).tan();
    if !(to_centre.is_finite() && to_centre > 0.0) || offset >= to_centre {
        return (centre, false);
    }
    let s = offset / to_centre;
    ([m[0] + s * dx, m[1] + s * dy], true)
}
