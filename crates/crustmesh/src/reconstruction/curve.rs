//! Curves for the course: smooth closed or open curves given densely as polylines, the parametric
//! families of the lessons, freehand strokes smoothed and resampled, and the geometry the
//! reconstruction algorithms ask of them (arc length, inside/outside, simplicity).
//!
//! ```
//! use crustmesh::curve::{Curve, Shape};
//! let c = Curve::parametric(Shape::Ellipse { a: 2.0, b: 1.0 }, 400);
//! assert!(c.closed && c.len() == 400);
//! assert!((c.length() - 9.688448).abs() < 1e-3); // the ellipse's perimeter
//! assert!(c.contains([0.5, 0.2]) && !c.contains([2.5, 0.0]));
//! ```

use crate::error::{Error, Result};
use crate::kernel::predicates::{check_coords, orient2d};
use std::f64::consts::TAU;

/// A smooth curve, given densely as a polyline (`Curve`, README.md).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// x, y per vertex.
    pub points: Vec<f64>,
    /// Whether the last vertex joins the first.
    pub closed: bool,
}

/// The parametric families of the course (checked by [`Shape::check`]; in options objects
/// `{ kind: "ellipse", a, b }`, `"superellipse"`, `"rose"`, `"spiralBand"`, `"neck"`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "kind", rename_all = "camelCase", deny_unknown_fields))]
pub enum Shape {
    /// x = a cos t, y = b sin t.
    Ellipse {
        /// Semi-axis along x.
        a: f64,
        /// Semi-axis along y.
        b: f64,
    },
    /// |x/a|^p + |y/b|^p = 1 (p > 2: a rounded square; 1 < p < 2: a rounded diamond).
    Superellipse {
        /// Semi-axis along x.
        a: f64,
        /// Semi-axis along y.
        b: f64,
        /// Exponent (> 1 for a smooth convex curve).
        p: f64,
    },
    /// The rose r = 1 + a cos(k t), simple for 0 <= a < 1.
    Rose {
        /// Amplitude of the petals (in [0, 1) for a simple curve).
        a: f64,
        /// Number of petals.
        k: u32,
    },
    /// A closed band along an Archimedean spiral: the spiral r = r0 + g t / 2pi for `turns` turns,
    /// walked out on one side and back on the other, `width` apart, with round ends.
    SpiralBand {
        /// Number of turns.
        turns: f64,
        /// Width of the band (smaller than the gap between turns).
        width: f64,
    },
    /// Two lobes joined by a narrow neck: r = 1 + 0.2 cos 2t scaled so that the neck's half-width
    /// is `neck` (0 < neck < 1).
    Neck {
        /// Half-width of the neck relative to the lobes (0 < neck < 1).
        neck: f64,
    },
}

/// The most vertices of a parametric or freehand curve.
pub const MAX_CURVE_VERTICES: usize = 1_000_000;

/// The most smoothing passes of a freehand curve.
pub const MAX_FREEHAND_PASSES: usize = 1000;

impl Shape {
    /// Checks the parameters: positive semi-axes, `p > 1` (a smooth superellipse), a simple rose
    /// (`0 <= a < 1`, `k >= 1`), a spiral band with `0 < turns <= 20` and `0 < width < 1`, a neck in
    /// (0, 1).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `shape`.
    pub fn check(&self) -> Result<()> {
        let bad = |message: String| Err(Error::InvalidArgument { argument: "shape", message });
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                bad(format!("{name} = {v} must be a positive number"))
            }
        };
        match *self {
            Shape::Ellipse { a, b } => positive("a", a).and(positive("b", b)),
            Shape::Superellipse { a, b, p } => {
                positive("a", a)?;
                positive("b", b)?;
                if !(p > 1.0 && p.is_finite()) {
                    return bad(format!("p = {p} must be above 1 for a smooth curve"));
                }
                Ok(())
            }
            Shape::Rose { a, k } if !(0.0..1.0).contains(&a) || k == 0 => {
                bad("a rose needs 0 <= a < 1 (simple) and k >= 1".into())
            }
            Shape::SpiralBand { turns, width } if !(turns > 0.0 && turns <= 20.0 && width > 0.0 && width < 1.0) => {
                bad("a spiral band needs 0 < turns <= 20 and 0 < width < 1".into())
            }
            Shape::Neck { neck } if !(neck > 0.0 && neck < 1.0) => bad("neck must be in (0, 1)".into()),
            _ => Ok(()),
        }
    }
}

/// Checks a curve's vertex count `n` (3 to [`MAX_CURVE_VERTICES`]).
fn check_vertex_count(n: usize) -> Result<()> {
    if !(3..=MAX_CURVE_VERTICES).contains(&n) {
        return Err(Error::InvalidArgument {
            argument: "n",
            message: format!("{n} vertices; between 3 and {MAX_CURVE_VERTICES}"),
        });
    }
    Ok(())
}

impl Curve {
    /// [`Curve::parametric`] after checking the shape ([`Shape::check`]) and `n` (3 to
    /// [`MAX_CURVE_VERTICES`]).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `shape` or `n`.
    pub fn parametric_checked(shape: Shape, n: usize) -> Result<Curve> {
        shape.check()?;
        check_vertex_count(n)?;
        Ok(Curve::parametric(shape, n))
    }

    /// A curve from flat coordinates, checked (finite, in range, at least two points, three for a
    /// closed curve).
    pub fn new(points: Vec<f64>, closed: bool) -> Result<Curve> {
        check_coords("curve", &points, 2)?;
        let need = if closed { 3 } else { 2 };
        if points.len() / 2 < need {
            return Err(Error::InvalidArgument {
                argument: "curve",
                message: format!(
                    "{} points: a {} curve needs at least {need}",
                    points.len() / 2,
                    if closed { "closed" } else { "open" }
                ),
            });
        }
        Ok(Curve { points, closed })
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.points.len() / 2
    }

    /// True when there are no vertices.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Vertex `i`.
    #[inline]
    pub fn point(&self, i: usize) -> [f64; 2] {
        [self.points[2 * i], self.points[2 * i + 1]]
    }

    /// Number of edges (`len` for closed curves, `len - 1` for open ones).
    pub fn edge_count(&self) -> usize {
        if self.closed {
            self.len()
        } else {
            self.len().saturating_sub(1)
        }
    }

    /// Total length.
    pub fn length(&self) -> f64 {
        (0..self.edge_count()).map(|i| dist(self.point(i), self.point((i + 1) % self.len()))).sum()
    }

    /// `n` vertices of a parametric shape, evenly spaced by arc length.
    pub fn parametric(shape: Shape, n: usize) -> Curve {
        // Sample the parameter finely, then resample by arc length.
        let fine = (n * 16).max(4096);
        let points: Vec<f64> = match shape {
            Shape::SpiralBand { turns, width } => spiral_band(turns, width, fine),
            _ => (0..fine).filter_map(|i| polar_point(shape, TAU * i as f64 / fine as f64)).flatten().collect(),
        };
        Curve { points, closed: true }.resampled(n)
    }

    /// The curve through `n` vertices evenly spaced by arc length (the first vertex is kept).
    pub fn resampled(&self, n: usize) -> Curve {
        let m = self.len();
        if m < 2 || n < 2 {
            return self.clone();
        }
        let edges = self.edge_count();
        let mut cumulative = Vec::with_capacity(edges + 1);
        cumulative.push(0.0);
        for i in 0..edges {
            let d = dist(self.point(i), self.point((i + 1) % m));
            cumulative.push(cumulative[i] + d);
        }
        let total = cumulative[edges];
        let count = if self.closed { n } else { n - 1 };
        let mut out = Vec::with_capacity(2 * n);
        let mut e = 0;
        for k in 0..n {
            let s = total * k as f64 / count as f64;
            while e + 1 < edges && cumulative[e + 1] < s {
                e += 1;
            }
            let len = cumulative[e + 1] - cumulative[e];
            let t = if len > 0.0 { ((s - cumulative[e]) / len).clamp(0.0, 1.0) } else { 0.0 };
            let (a, b) = (self.point(e), self.point((e + 1) % m));
            out.push(a[0] + t * (b[0] - a[0]));
            out.push(a[1] + t * (b[1] - a[1]));
        }
        Curve { points: out, closed: self.closed }
    }

    /// A freehand stroke made smooth: `passes` rounds of Laplacian smoothing (each vertex moves half
    /// way to its neighbours' mean; the ends of an open stroke stay), then resampled to `n` vertices
    /// evenly spaced.
    ///
    /// # Errors
    /// Those of [`Curve::new`]; [`Error::InvalidArgument`] naming `passes` (more than
    /// [`MAX_FREEHAND_PASSES`]) or `n` (not 3 to [`MAX_CURVE_VERTICES`]).
    pub fn freehand(points: &[f64], closed: bool, passes: usize, n: usize) -> Result<Curve> {
        if passes > MAX_FREEHAND_PASSES {
            return Err(Error::InvalidArgument {
                argument: "passes",
                message: format!("{passes}: expected at most {MAX_FREEHAND_PASSES}"),
            });
        }
        check_vertex_count(n)?;
        let mut c = Curve::new(points.to_vec(), closed)?;
        // Resample first so that smoothing acts evenly whatever the pointer's event rate was.
        c = c.resampled(n.max(c.len()));
        let m = c.len();
        for _ in 0..passes {
            let prev = c.points.clone();
            for i in 0..m {
                if !closed && (i == 0 || i == m - 1) {
                    continue;
                }
                let (a, b) = ((i + m - 1) % m, (i + 1) % m);
                for d in 0..2 {
                    let mean = 0.5 * (prev[2 * a + d] + prev[2 * b + d]);
                    c.points[2 * i + d] = 0.5 * prev[2 * i + d] + 0.5 * mean;
                }
            }
        }
        Ok(c.resampled(n))
    }

    /// Whether a point is inside the closed curve (even-odd rule; always false for open curves).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        self.closed && winding_crossings(self, p) % 2 == 1
    }

    /// True when no two non-adjacent edges of the polyline touch (exact orientation tests).
    pub fn is_simple(&self) -> bool {
        let m = self.len();
        let edges = self.edge_count();
        // A sweep over x: edges sorted by their left end, compared with the active ones.
        let mut order: Vec<usize> = (0..edges).collect();
        let left = |e: usize| self.point(e)[0].min(self.point((e + 1) % m)[0]);
        let right = |e: usize| self.point(e)[0].max(self.point((e + 1) % m)[0]);
        order.sort_by(|&a, &b| left(a).total_cmp(&left(b)));
        let mut active: Vec<usize> = Vec::new();
        for &e in &order {
            let x = left(e);
            active.retain(|&f| right(f) >= x);
            for &f in &active {
                let adjacent = (e + 1) % m == f || (f + 1) % m == e;
                if !adjacent
                    && segments_touch(self.point(e), self.point((e + 1) % m), self.point(f), self.point((f + 1) % m))
                {
                    return false;
                }
            }
            active.push(e);
        }
        true
    }
}

/// Number of edges crossed by the ray from `p` towards +x.
fn winding_crossings(c: &Curve, p: [f64; 2]) -> usize {
    let m = c.len();
    let mut crossings = 0;
    for i in 0..c.edge_count() {
        let (a, b) = (c.point(i), c.point((i + 1) % m));
        if (a[1] > p[1]) != (b[1] > p[1]) {
            // The crossing is right of p iff p is on the left of the upward edge.
            let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
            if orient2d(lo, hi, p) > 0.0 {
                crossings += 1;
            }
        }
    }
    crossings
}

/// Whether closed segments `ab` and `cd` share a point (exact).
fn segments_touch(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (o1, o2, o3, o4) = (orient2d(a, b, c), orient2d(a, b, d), orient2d(c, d, a), orient2d(c, d, b));
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return true;
    }
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        r[0] >= p[0].min(q[0]) && r[0] <= p[0].max(q[0]) && r[1] >= p[1].min(q[1]) && r[1] <= p[1].max(q[1])
    };
    (o1 == 0.0 && on(a, b, c)) || (o2 == 0.0 && on(a, b, d)) || (o3 == 0.0 && on(c, d, a)) || (o4 == 0.0 && on(c, d, b))
}

#[inline]
fn dist(p: [f64; 2], q: [f64; 2]) -> f64 {
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// The point at parameter `t` of the shapes given in closed form (the spiral band is built whole).
fn polar_point(shape: Shape, t: f64) -> Option<[f64; 2]> {
    Some(match shape {
        Shape::Ellipse { a, b } => [a * t.cos(), b * t.sin()],
        Shape::Superellipse { a, b, p } => {
            let (c, s) = (t.cos(), t.sin());
            let e = 2.0 / p;
            [a * c.signum() * c.abs().powf(e), b * s.signum() * s.abs().powf(e)]
        }
        Shape::Rose { a, k } => {
            let r = 1.0 + a * (k as f64 * t).cos();
            [r * t.cos(), r * t.sin()]
        }
        Shape::Neck { neck } => {
            // A peanut: r(t) such that r(pi/2) = neck * r(0): r = 1 - (1 - neck) sin^2 t, made
            // smooth and simple for 0 < neck < 1.
            let r = 1.0 - (1.0 - neck) * t.sin().powi(2);
            [1.5 * r * t.cos(), r * t.sin()]
        }
        Shape::SpiralBand { .. } => return None,
    })
}

/// The closed band around an Archimedean spiral: out along the outer side, a round end, back along
/// the inner side, a round end.
fn spiral_band(turns: f64, width: f64, n: usize) -> Vec<f64> {
    let gap = 1.0; // distance between successive turns
    let r0 = 0.75 * gap;
    let half = 0.5 * width.clamp(0.01, 0.9 * gap);
    let total = turns.max(0.5) * TAU;
    let centre = |t: f64| {
        let r = r0 + gap * t / TAU;
        [r * t.cos(), r * t.sin()]
    };
    let normal = |t: f64| {
        // The outward normal of the spiral at t (perpendicular to its tangent).
        let r = r0 + gap * t / TAU;
        let dr = gap / TAU;
        let (tx, ty) = (dr * t.cos() - r * t.sin(), dr * t.sin() + r * t.cos());
        let l = tx.hypot(ty);
        [ty / l, -tx / l]
    };
    let side = n / 2 - 32;
    let mut pts = Vec::with_capacity(2 * n);
    for i in 0..=side {
        let t = total * i as f64 / side as f64;
        let (c, nn) = (centre(t), normal(t));
        pts.extend_from_slice(&[c[0] + half * nn[0], c[1] + half * nn[1]]);
    }
    let cap = |pts: &mut Vec<f64>, t: f64, from: [f64; 2]| {
        let c = centre(t);
        let a0 = from[1].atan2(from[0]);
        for k in 1..16 {
            let a = a0 + std::f64::consts::PI * k as f64 / 16.0; // around the end, not into the band
            pts.extend_from_slice(&[c[0] + half * a.cos(), c[1] + half * a.sin()]);
        }
    };
    cap(&mut pts, total, normal(total));
    for i in (0..=side).rev() {
        let t = total * i as f64 / side as f64;
        let (c, nn) = (centre(t), normal(t));
        pts.extend_from_slice(&[c[0] - half * nn[0], c[1] - half * nn[1]]);
    }
    let n0 = normal(0.0);
    cap(&mut pts, 0.0, [-n0[0], -n0[1]]);
    pts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn families_are_simple_closed_curves() {
        for shape in [
            Shape::Ellipse { a: 2.0, b: 1.0 },
            Shape::Superellipse { a: 1.0, b: 1.0, p: 4.0 },
            Shape::Rose { a: 0.4, k: 5 },
            Shape::SpiralBand { turns: 2.5, width: 0.4 },
            Shape::Neck { neck: 0.15 },
        ] {
            let c = Curve::parametric(shape, 800);
            assert_eq!(c.len(), 800, "{shape:?}");
            assert!(c.is_simple(), "{shape:?} is simple");
            // Evenly spaced.
            let l = c.length() / 800.0;
            for i in 0..800 {
                let d = dist(c.point(i), c.point((i + 1) % 800));
                assert!((d - l).abs() < 0.05 * l, "{shape:?}: spacing {d} vs {l}");
            }
        }
        let crossing = Curve { points: vec![0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0], closed: true };
        assert!(!crossing.is_simple());
    }

    #[test]
    fn freehand_strokes_are_smoothed() {
        // A jagged square becomes a smooth simple curve with the same rough extent.
        let jagged: Vec<f64> = (0..40)
            .flat_map(|i| {
                let t = i as f64 / 40.0 * TAU;
                let r = if i % 2 == 0 { 1.0 } else { 1.08 };
                [r * t.cos(), r * t.sin()]
            })
            .collect();
        let c = Curve::freehand(&jagged, true, 20, 200).unwrap();
        assert_eq!(c.len(), 200);
        assert!(c.is_simple());
        assert!(c.contains([0.0, 0.0]));
        assert!(Curve::freehand(&[0.0, 0.0], true, 3, 10).is_err());
    }
}
