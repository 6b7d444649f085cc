//! Circumcircles and small planar helpers shared by the algorithms and the lessons.
//!
//! These are constructions (they compute new coordinates in floating point), not predicates: no
//! combinatorial decision in crustmesh rests on them.

/// A circle given by its centre and radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre.
    pub center: [f64; 2],
    /// Radius.
    pub radius: f64,
}

/// The circumcentre of the triangle `a, b, c`, computed relative to `a` for accuracy, with the
/// denominator (twice the signed area) from the adaptive `orient2d`: it is zero only for a truly
/// collinear triangle, so a nearly flat one gets a large finite centre whichever corner comes
/// first (the plain floating-point determinant can round to zero in one rotation and not in
/// another). For a degenerate (collinear) triangle the coordinates are infinite or NaN.
///
/// ```
/// let c = crustmesh::geometry::circumcenter([0.0, 0.0], [2.0, 0.0], [0.0, 2.0]);
/// assert_eq!(c, [1.0, 1.0]);
/// ```
#[inline]
pub fn circumcenter(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> [f64; 2] {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    let bl = bx * bx + by * by;
    let cl = cx * cx + cy * cy;
    let det = bx * cy - by * cx;
    // The floating-point determinant is accurate unless it is small against its terms.
    let det = if det.abs() > 1e-10 * (bx * cy).abs().max((by * cx).abs()) {
        det
    } else {
        crate::kernel::predicates::orient2d(a, b, c)
    };
    let d = 0.5 / det;
    [a[0] + (cy * bl - by * cl) * d, a[1] + (bx * cl - cx * bl) * d]
}

/// The circumcircle of the triangle `a, b, c`.
pub fn circumcircle(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Circle {
    let center = circumcenter(a, b, c);
    Circle { center, radius: distance(center, a) }
}

/// Euclidean distance.
#[inline]
pub fn distance(p: [f64; 2], q: [f64; 2]) -> f64 {
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// Signed area of a closed polygon given as a list of points (positive when counter-clockwise with
/// y up), by the shoelace formula.
pub fn polygon_area(points: &[[f64; 2]]) -> f64 {
    let n = points.len();
    let mut twice = 0.0;
    for i in 0..n {
        let (p, q) = (points[i], points[(i + 1) % n]);
        twice += p[0] * q[1] - q[0] * p[1];
    }
    0.5 * twice
}

/// The circumcentres of all triangles of a triangulation, `[x, y]` per triangle, flat.
///
/// Each is computed from the triangle's corners in increasing id order, so a triangle gets the
/// same circumcentre to the last bit however it is listed (from which corner, in which sense):
/// rebuilding a triangulation after one point moved leaves the circumcentres of the triangles it
/// did not change as they were (a picture redrawing only what changed relies on it).
pub fn circumcenters(coords: &[f64], triangles: &[u32]) -> Vec<f64> {
    let p = |i: u32| [coords[2 * i as usize], coords[2 * i as usize + 1]];
    let mut out = Vec::with_capacity(triangles.len() / 3 * 2);
    for t in triangles.chunks_exact(3) {
        let mut t = [t[0], t[1], t[2]];
        t.sort_unstable();
        let c = circumcenter(p(t[0]), p(t[1]), p(t[2]));
        out.extend_from_slice(&c);
    }
    out
}

/// `u - v` in 3D.
#[inline]
pub fn sub3(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [u[0] - v[0], u[1] - v[1], u[2] - v[2]]
}

/// `u . v` in 3D.
#[inline]
pub fn dot3(u: [f64; 3], v: [f64; 3]) -> f64 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// `|u|^2` in 3D.
#[inline]
pub fn norm2_3(u: [f64; 3]) -> f64 {
    dot3(u, u)
}

/// `|u|` in 3D (no scaling: see [`normalized3`] for vectors near the ends of the range).
#[inline]
pub fn norm3(u: [f64; 3]) -> f64 {
    dot3(u, u).sqrt()
}

/// `u x v` (right-hand rule).
#[inline]
pub fn cross3(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
}

/// `u / |u|`, scaled first so that squaring neither overflows nor underflows; `None` for a zero
/// or non-finite vector.
pub fn normalized3(u: [f64; 3]) -> Option<[f64; 3]> {
    let m = u[0].abs().max(u[1].abs()).max(u[2].abs());
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let s = [u[0] / m, u[1] / m, u[2] / m];
    let len = dot3(s, s).sqrt();
    Some([s[0] / len, s[1] / len, s[2] / len])
}

/// The centre of the sphere through `a, b, c, d` (floating point).
pub fn circumcenter_3d(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> [f64; 3] {
    let (sub, cross, dot) = (sub3, cross3, dot3);
    let (u, v, w) = (sub(b, a), sub(c, a), sub(d, a));
    let (vw, wu, uv) = (cross(v, w), cross(w, u), cross(u, v));
    let den = 2.0 * dot(u, vw);
    let (lu, lv, lw) = (dot(u, u), dot(v, v), dot(w, w));
    let mut o = [0.0; 3];
    for k in 0..3 {
        o[k] = a[k] + (lu * vw[k] + lv * wu[k] + lw * uv[k]) / den;
    }
    o
}

/// The centre of the circle through the triangle `a, b, c` in 3D (in its plane: the centre of the
/// smallest sphere through the three points), floating point; not finite for a degenerate
/// (collinear) triangle.
///
/// ```
/// use crustmesh::geometry::triangle_circumcenter_3d;
/// let o = triangle_circumcenter_3d([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
/// assert!(o.iter().all(|x| (x - 1.0 / 3.0).abs() < 1e-15));
/// ```
pub fn triangle_circumcenter_3d(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let (u, v) = (sub3(b, a), sub3(c, a));
    let n = cross3(u, v);
    let (w, z) = (cross3(n, u), cross3(v, n));
    let f = 1.0 / (2.0 * dot3(n, n));
    let (lu, lv) = (dot3(u, u), dot3(v, v));
    [0, 1, 2].map(|k| a[k] + f * (lv * w[k] + lu * z[k]))
}

/// `atan2(y, x)` in radians, computed with `+ - * /` only (argument reduction to
/// `|t| <= tan(pi/12)` and the Taylor series to `t^25`, error about 1e-16): the same bits on every
/// platform (native libm and wasm may round `f64::atan2` differently), so that decisions taken on
/// angles, and the meshes that follow from them, are the same natively and in the browser.
///
/// ```
/// use crustmesh::geometry::atan2_portable;
/// for (y, x) in [(1.0, 1.0), (1.0, -2.0), (-3.0, 0.5), (0.0, -1.0), (1e-300, 1.0), (2.0, 0.0)] {
///     let (a, b): (f64, f64) = (atan2_portable(y, x), f64::atan2(y, x));
///     assert!((a - b).abs() <= 4e-16 * b.abs().max(1e-300), "{y} {x}: {a} {b}");
/// }
/// ```
pub fn atan2_portable(y: f64, x: f64) -> f64 {
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};
    if y.is_nan() || x.is_nan() {
        return f64::NAN;
    }
    let (ay, ax) = (y.abs(), x.abs());
    if ay == 0.0 && ax == 0.0 {
        return if x.is_sign_negative() { PI.copysign(y) } else { 0.0f64.copysign(y) };
    }
    // atan of t in [0, 1].
    let unit = |t: f64| -> f64 {
        const TAN_PI_12: f64 = 0.267_949_192_431_122_7; // 2 - sqrt(3)
        const SQRT3: f64 = 1.732_050_807_568_877_2;
        let (t, offset) = if t > TAN_PI_12 { ((t * SQRT3 - 1.0) / (t + SQRT3), FRAC_PI_6) } else { (t, 0.0) };
        let t2 = t * t;
        let mut sum = 0.0;
        for k in (0..13).rev() {
            let term = 1.0 / (2 * k + 1) as f64;
            sum = if k % 2 == 0 { term } else { -term } + t2 * sum;
        }
        offset + t * sum
    };
    let a = if ay.is_infinite() || ax.is_infinite() {
        match (ay.is_infinite(), ax.is_infinite()) {
            (true, true) => core::f64::consts::FRAC_PI_4,
            (true, false) => FRAC_PI_2,
            _ => 0.0,
        }
    } else if ay <= ax {
        unit(ay / ax)
    } else {
        FRAC_PI_2 - unit(ax / ay)
    };
    let a = if x.is_sign_negative() { PI - a } else { a };
    a.copysign(y)
}

/// Degrees from radians with one multiplication (the same bits on every platform).
pub fn degrees(radians: f64) -> f64 {
    radians * (180.0 / core::f64::consts::PI)
}
