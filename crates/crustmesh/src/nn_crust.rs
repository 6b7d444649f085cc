//! NN-crust (Dey and Kumar 1999): every sample joined to its nearest neighbour, and to its
//! "half-neighbour", the nearest sample on the other side.
//!
//! For a sample p with nearest neighbour q, the half-neighbour is the nearest sample s with an angle
//! qps of at least 90 degrees, `(s - p) . (q - p) <= 0`. Both edges are Delaunay edges for an
//! epsilon-sample with epsilon < 1, so both are searched among p's Delaunay neighbours; every
//! comparison is exact ([`closer_sign`], [`dot_sign`]).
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

use crate::delaunay::triangulate;
use crate::error::Result;
use crate::predicates::{closer_sign, dot_sign};
use crate::reconstruction::Reconstruction;

/// The NN-crust of the samples `coords` (x, y per sample).
///
/// # Errors
/// The coordinate errors of [`triangulate`].
pub fn nn_crust(coords: &[f64]) -> Result<Reconstruction> {
    let n = coords.len() / 2;
    let t = triangulate(coords)?;
    let p = |i: u32| [coords[2 * i as usize], coords[2 * i as usize + 1]];
    let (offsets, list) = t.neighbors(n);
    let mut edges = Vec::with_capacity(2 * n);
    for i in 0..n as u32 {
        let neighbours = &list[offsets[i as usize] as usize..offsets[i as usize + 1] as usize];
        // Nearest neighbour, ties to the smaller id.
        let nearest = |candidates: &mut dyn Iterator<Item = u32>| {
            candidates.fold(None, |best: Option<u32>, j| match best {
                None => Some(j),
                Some(b) => match closer_sign(p(i), p(j), p(b)) {
                    s if s < 0 || (s == 0 && j < b) => Some(j),
                    _ => Some(b),
                },
            })
        };
        let Some(q) = nearest(&mut neighbours.iter().copied()) else { continue };
        edges.push([i, q]);
        let opposite = neighbours.iter().copied().filter(|&s| s != q && dot_sign(p(s), p(q), p(i)) <= 0);
        if let Some(s) = nearest(&mut opposite.into_iter()) {
            edges.push([i, s]);
        }
    }
    Ok(Reconstruction::from_edges(n, edges))
}
