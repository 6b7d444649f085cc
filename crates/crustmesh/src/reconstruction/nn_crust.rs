//! NN-crust (Dey and Kumar 1999): every sample joined to its nearest neighbour, and to its
//! "half-neighbour", the nearest sample on the other side.
//!
//! For a sample p with nearest neighbour q, the half-neighbour is the nearest sample s with an angle
//! qps of at least 90 degrees, `(s - p) . (q - p) <= 0`. Both edges are Delaunay edges for an
//! epsilon-sample with epsilon < 1, so both are searched among p's Delaunay neighbours, in two
//! passes over the halfedges. Every comparison is exact: a floating-point comparison decides when it
//! is clear, [`closer_sign`] and [`dot_sign`] when it is close.
//!
//! ```
//! use crustmesh::curve::{Curve, Shape};
//! use crustmesh::nn_crust::nn_crust;
//! let rose = Curve::parametric(Shape::Rose { a: 0.3, k: 5 }, 120);
//! let r = nn_crust(&rose.points)?;
//! assert_eq!(r.curves.len(), 1);
//! assert!(r.closed[0] && r.manifold[0]);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # Guarantees
//! For an epsilon-sample of smooth closed curves with epsilon < 1/3 the result is exactly the
//! polygons through the samples in curve order. It also works in any dimension and for open curves
//! in practice; with noise or undersampling, spurious or missing edges are flagged through the
//! manifold flags of the result.

use crate::delaunay::{next_halfedge, triangulate, EMPTY};
use crate::error::Result;
use crate::kernel::predicates::{closer_sign, dot_sign};
use crate::reconstruction::Reconstruction;

/// Relative gap below which two squared distances (or a dot product and its terms) are decided
/// exactly rather than in floating point: well above the rounding error of their computation.
const CLOSE: f64 = 1e-12;

/// The NN-crust of the samples `coords` (x, y per sample).
///
/// # Errors
/// The coordinate errors of [`triangulate`].
pub fn nn_crust(coords: &[f64]) -> Result<Reconstruction> {
    let n = coords.len() / 2;
    let t = triangulate(coords)?;
    if t.is_empty() {
        let pairs = t.hull.windows(2).map(|w| [w[0], w[1]]).collect();
        return Ok(Reconstruction::from_edges(n, pairs));
    }
    let p = |i: u32| [coords[2 * i as usize], coords[2 * i as usize + 1]];
    let d2 = |a: u32, b: u32| {
        let (dx, dy) =
            (coords[2 * a as usize] - coords[2 * b as usize], coords[2 * a as usize + 1] - coords[2 * b as usize + 1]);
        dx * dx + dy * dy
    };
    // Every directed Delaunay edge (a, b) once: halfedges, and the reverse of hull halfedges.
    let for_each_edge = |f: &mut dyn FnMut(u32, u32)| {
        for e in 0..t.triangles.len() {
            let (a, b) = (t.triangles[e], t.triangles[next_halfedge(e)]);
            f(a, b);
            if t.halfedges[e] == EMPTY {
                f(b, a);
            }
        }
    };
    // Is candidate c closer to a than the current best (ties to the smaller id)?
    let better = |a: u32, c: u32, best: u32, best_d: f64| {
        let d = d2(a, c);
        if d < best_d * (1.0 - CLOSE) {
            true
        } else if d > best_d * (1.0 + CLOSE) {
            false
        } else {
            match closer_sign(p(a), p(c), p(best)) {
                s if s < 0 => true,
                0 => c < best,
                _ => false,
            }
        }
    };
    const NONE: u32 = u32::MAX;
    let mut nearest = vec![NONE; n];
    let mut nearest_d = vec![f64::INFINITY; n];
    for_each_edge(&mut |a, b| {
        let best = nearest[a as usize];
        if best == NONE || better(a, b, best, nearest_d[a as usize]) {
            nearest[a as usize] = b;
            nearest_d[a as usize] = d2(a, b);
        }
    });
    let mut half = vec![NONE; n];
    let mut half_d = vec![f64::INFINITY; n];
    for_each_edge(&mut |a, s| {
        let q = nearest[a as usize];
        if s == q {
            return;
        }
        // On the other side of a from q: (s - a) . (q - a) <= 0, exactly.
        let (pa, ps, pq) = (p(a), p(s), p(q));
        let (ux, uy, vx, vy) = (ps[0] - pa[0], ps[1] - pa[1], pq[0] - pa[0], pq[1] - pa[1]);
        let dot = ux * vx + uy * vy;
        let scale = (ux * vx).abs() + (uy * vy).abs();
        let opposite = if dot.abs() > CLOSE * scale { dot < 0.0 } else { dot_sign(ps, pq, pa) <= 0 };
        if !opposite {
            return;
        }
        let best = half[a as usize];
        if best == NONE || better(a, s, best, half_d[a as usize]) {
            half[a as usize] = s;
            half_d[a as usize] = d2(a, s);
        }
    });
    let mut pairs = Vec::with_capacity(2 * n);
    for a in 0..n as u32 {
        for b in [nearest[a as usize], half[a as usize]] {
            if b != NONE {
                pairs.push([a, b]);
            }
        }
    }
    Ok(Reconstruction::from_edges(n, pairs))
}
