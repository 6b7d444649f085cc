//! The exact power test of weighted points: the predicate of regular (weighted Delaunay)
//! tetrahedralizations, which sliver exudation ([`crate::meshing3d::mesh3d::exudation`]) uses.
//!
//! A weighted point `(p, w)` is lifted to `(p, |p|^2 - w)`; a point is in conflict with a
//! tetrahedron when its lifted image lies below the hyperplane through the lifted corners, that
//! is when its power distance to the tetrahedron's orthosphere, `|p - z|^2 - r^2`, is below its
//! weight. With all weights zero this is [`insphere`](super::insphere).
//!
//! # Guarantees
//!
//! [`power_test`] has the exact sign: a floating-point determinant with an error bound that is
//! far above the worst case (a factor of about 4500 over the unit roundoff) decides when it
//! can, and an exact expansion evaluation (Shewchuk's arithmetic: two-sum, Dekker products)
//! decides the rest. Exact when no intermediate overflows or underflows (coordinates and
//! weights of ordinary magnitude).
//!
//! # References
//!
//! - J. R. Shewchuk, *Adaptive precision floating-point arithmetic and fast robust geometric
//!   predicates*, Discrete & Computational Geometry 18, 1997.
//! - H. Edelsbrunner and N. R. Shah, *Incremental topological flipping works for regular
//!   triangulations*, Algorithmica 15, 1996.

use super::expansion::Expansion;

/// The sign of the power test: for a positive tetrahedron `pts[0..4]` (see
/// [`orient3d`](super::orient3d)) with weights `weights[0..4]`, positive when the weighted point
/// `(pts[4], weights[4])` is in conflict with it (its power distance to the orthosphere is below
/// its weight), negative when it is not, zero when it is orthogonal. The sign is exact; the
/// magnitude is only an estimate.
///
/// ```
/// use crustmesh::delaunay3d::power::power_test;
/// let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// let far = [2.0, 2.0, 2.0]; // power distance 6 to the circumsphere
/// assert!(power_test([t[0], t[1], t[2], t[3], far], [0.0; 5]) < 0.0);
/// assert!(power_test([t[0], t[1], t[2], t[3], far], [0.0, 0.0, 0.0, 0.0, 6.5]) > 0.0);
/// assert_eq!(power_test([t[0], t[1], t[2], t[3], far], [0.0, 0.0, 0.0, 0.0, 6.0]), 0.0);
/// ```
pub fn power_test(pts: [[f64; 3]; 5], weights: [f64; 5]) -> f64 {
    let (value, permanent) = float_determinant(pts, weights, weights[4]);
    // The rounding error of the floating-point cofactor expansion is a small multiple of the unit
    // roundoff times the permanent; 1e-12 is a wide margin over it.
    if value.abs() > 1e-12 * permanent {
        return value;
    }
    exact_sign(pts, weights)
}

/// The weight the query point `q` needs to be orthogonal to the orthosphere of the positive
/// tetrahedron `t` with weights `w`: its power distance to that sphere (floating point; infinite
/// for a flat tetrahedron). `q` is in conflict with `t` for weights above it.
pub fn critical_weight(t: [[f64; 3]; 4], w: [f64; 4], q: [f64; 3]) -> f64 {
    let pts = [t[0], t[1], t[2], t[3], q];
    let weights = [w[0], w[1], w[2], w[3], 0.0];
    let (d0, _) = float_determinant(pts, weights, 0.0);
    // The determinant grows linearly with the query's weight, at the rate of the determinant
    // with a column of ones.
    let rows = rows_of(pts);
    let k = det4(rows, [1.0; 4]);
    if k == 0.0 || !k.is_finite() {
        return f64::INFINITY;
    }
    -d0 / k
}

/// The rows of the determinant: the corners relative to the query, in the order of
/// [`insphere`](super::insphere) (the first two swapped, as `robust::insphere` counts
/// orientation the other way).
fn rows_of(pts: [[f64; 3]; 5]) -> [[f64; 3]; 4] {
    let e = pts[4];
    let d = |p: [f64; 3]| [p[0] - e[0], p[1] - e[1], p[2] - e[2]];
    [d(pts[1]), d(pts[0]), d(pts[2]), d(pts[3])]
}

fn det3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// The 4x4 determinant with rows `r[i]` and last column `l[i]`, by cofactors of that column.
fn det4(r: [[f64; 3]; 4], l: [f64; 4]) -> f64 {
    -l[0] * det3(r[1], r[2], r[3]) + l[1] * det3(r[0], r[2], r[3]) - l[2] * det3(r[0], r[1], r[3])
        + l[3] * det3(r[0], r[1], r[2])
}

/// The power determinant in floating point, with the query's weight `we`, and its permanent
/// (the same expansion in absolute values, lifted entries counted with the weights' magnitudes).
fn float_determinant(pts: [[f64; 3]; 5], weights: [f64; 5], we: f64) -> (f64, f64) {
    let r = rows_of(pts);
    let w = [weights[1], weights[0], weights[2], weights[3]];
    let sq = |a: [f64; 3]| a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    let lift: [f64; 4] = std::array::from_fn(|i| sq(r[i]) - (w[i] - we));
    let value = det4(r, lift);
    let abs = |a: [f64; 3]| [a[0].abs(), a[1].abs(), a[2].abs()];
    let ra = [abs(r[0]), abs(r[1]), abs(r[2]), abs(r[3])];
    let la: [f64; 4] = std::array::from_fn(|i| sq(r[i]) + w[i].abs() + we.abs());
    let perm3 = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        a[0] * (b[1] * c[2] + b[2] * c[1]) + a[1] * (b[0] * c[2] + b[2] * c[0]) + a[2] * (b[0] * c[1] + b[1] * c[0])
    };
    let permanent = la[0] * perm3(ra[1], ra[2], ra[3])
        + la[1] * perm3(ra[0], ra[2], ra[3])
        + la[2] * perm3(ra[0], ra[1], ra[3])
        + la[3] * perm3(ra[0], ra[1], ra[2]);
    (value, permanent)
}

/// The exact sign of the power determinant, in expansion arithmetic.
fn exact_sign(pts: [[f64; 3]; 5], weights: [f64; 5]) -> f64 {
    let e = pts[4];
    let order = [1, 0, 2, 3];
    let rows: Vec<[Expansion; 3]> =
        order.iter().map(|&i| std::array::from_fn(|k| Expansion::difference(pts[i][k], e[k]))).collect();
    let lift: Vec<Expansion> = order
        .iter()
        .zip(&rows)
        .map(|(&i, r)| {
            let sq = r[0].mul(&r[0]).add(&r[1].mul(&r[1])).add(&r[2].mul(&r[2]));
            sq.add(&Expansion::difference(weights[4], weights[i]))
        })
        .collect();
    let det3 = |a: &[Expansion; 3], b: &[Expansion; 3], c: &[Expansion; 3]| {
        let m0 = b[1].mul(&c[2]).sub(&b[2].mul(&c[1]));
        let m1 = b[0].mul(&c[2]).sub(&b[2].mul(&c[0]));
        let m2 = b[0].mul(&c[1]).sub(&b[1].mul(&c[0]));
        a[0].mul(&m0).sub(&a[1].mul(&m1)).add(&a[2].mul(&m2))
    };
    let d = lift[1]
        .mul(&det3(&rows[0], &rows[2], &rows[3]))
        .add(&lift[3].mul(&det3(&rows[0], &rows[1], &rows[2])))
        .sub(&lift[0].mul(&det3(&rows[1], &rows[2], &rows[3])))
        .sub(&lift[2].mul(&det3(&rows[0], &rows[1], &rows[3])));
    d.sign()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::predicates::{insphere, orient3d};

    /// A deterministic generator (xorshift) of doubles in [-1, 1).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
        fn point(&mut self) -> [f64; 3] {
            [self.next(), self.next(), self.next()]
        }
    }

    fn positive(mut t: [[f64; 3]; 4]) -> Option<[[f64; 3]; 4]> {
        let o = orient3d(t[0], t[1], t[2], t[3]);
        if o == 0.0 {
            return None;
        }
        if o < 0.0 {
            t.swap(0, 1);
        }
        Some(t)
    }

    #[test]
    fn zero_weights_agree_with_insphere_exactly() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for _ in 0..2000 {
            let Some(t) = positive([rng.point(), rng.point(), rng.point(), rng.point()]) else { continue };
            let e = rng.point();
            let pts = [t[0], t[1], t[2], t[3], e];
            assert_eq!(power_test(pts, [0.0; 5]).signum(), insphere(t[0], t[1], t[2], t[3], e).signum());
            assert_eq!(exact_sign(pts, [0.0; 5]), insphere(t[0], t[1], t[2], t[3], e).signum());
        }
        // Cospherical: the cube's corners.
        let c = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
        assert_eq!(power_test(c, [0.0; 5]), 0.0);
        // Equal weights change nothing (the lift moves by a constant).
        assert_eq!(power_test(c, [0.3; 5]), 0.0);
    }

    #[test]
    fn the_query_weight_crosses_zero_at_the_critical_weight() {
        let mut rng = Rng(12345);
        let mut checked = 0;
        for _ in 0..500 {
            let Some(t) = positive([rng.point(), rng.point(), rng.point(), rng.point()]) else { continue };
            let w = [0.01 * rng.next().abs(), 0.0, 0.02 * rng.next().abs(), 0.0];
            let q = rng.point();
            let c = critical_weight(t, w, q);
            if !c.is_finite() {
                continue;
            }
            let pts = [t[0], t[1], t[2], t[3], q];
            let at = |wq: f64| power_test(pts, [w[0], w[1], w[2], w[3], wq]);
            let margin = 1e-6 * (1.0 + c.abs());
            assert!(at(c + margin) > 0.0, "above the critical weight, in conflict");
            assert!(at(c - margin) < 0.0, "below it, not");
            checked += 1;
        }
        assert!(checked > 400);
    }

    #[test]
    fn exact_sign_decides_near_ties() {
        // A query a tiny step off the circumsphere of a cospherical set: the float filter cannot
        // decide, the expansion can.
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let on = [1.0, 1.0, 1.0];
        let eps = f64::EPSILON;
        let inside = [1.0 - eps, 1.0, 1.0];
        let outside = [1.0 + 2.0 * eps, 1.0, 1.0];
        let tw = |q: [f64; 3], wq: f64| power_test([t[0], t[1], t[2], t[3], q], [0.0, 0.0, 0.0, 0.0, wq]);
        assert_eq!(tw(on, 0.0), 0.0);
        assert!(tw(inside, 0.0) > 0.0);
        assert!(tw(outside, 0.0) < 0.0);
        // On the sphere with the tiniest positive weight: in conflict; negative: not.
        assert!(tw(on, 1e-200) > 0.0);
        assert!(tw(on, -1e-200) < 0.0);
        // A corner's weight counts by the query's barycentric coordinate: (1, 1, 1) is
        // -2 (0, 0, 0) + (1, 0, 0) + (0, 1, 0) + (0, 0, 1), so a heavier (1, 0, 0) pushes it out
        // and a heavier origin pulls it in.
        assert!(power_test([t[0], t[1], t[2], t[3], on], [0.0, 1e-200, 0.0, 0.0, 0.0]) < 0.0);
        assert!(power_test([t[0], t[1], t[2], t[3], on], [1e-200, 0.0, 0.0, 0.0, 0.0]) > 0.0);
    }

    #[test]
    fn expansions_are_exact() {
        let a = Expansion::difference(1.0, 1e-30);
        let b = a.mul(&a).sub(&Expansion(vec![1.0])).sub(&Expansion(vec![-2e-30])); // = 1e-60
        assert_eq!(b.sign(), 1.0);
        let z = a.sub(&a);
        assert_eq!(z.sign(), 0.0);
        let p = Expansion(vec![3.0]).scale(1.0 / 3.0).sub(&Expansion(vec![1.0]));
        // 3 * fl(1/3) is not 1: the product is exact, so its sign is found.
        assert_eq!(p.sign(), (3.0f64).mul_add(1.0 / 3.0, -1.0).signum());
    }
}
