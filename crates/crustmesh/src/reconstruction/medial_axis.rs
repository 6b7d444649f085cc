//! The medial axis of curves, approximated by the Voronoi diagram of a dense sample.
//!
//! The medial axis is the closure of the centres of maximal empty disks, disks touching the curve
//! in two or more points (bitangent). For a dense sample S of a smooth curve, the Voronoi vertices of
//! S lie close to it, and the Voronoi edges dual to the Delaunay edges that are *not* curve edges
//! form a graph along it; the Voronoi edges dual to curve edges cross the curve and are left out.
//! Each Voronoi vertex is labelled inner or outer by the side of the closed curves its Delaunay
//! triangle lies on (a flood over the triangulation that changes side at every edge of a closed
//! curve).
//!
//! ```
//! use crustmesh::curve::{Curve, Shape};
//! use crustmesh::medial_axis::medial_axis;
//! let ellipse = Curve::parametric(Shape::Ellipse { a: 2.0, b: 1.0 }, 400);
//! let ma = medial_axis(&[ellipse])?;
//! // The inner medial axis of an ellipse is the segment between its centres of curvature on the
//! // major axis, |x| <= a - b^2 / a = 1.5.
//! for (i, p) in ma.vertices.chunks_exact(2).enumerate() {
//!     if ma.inner[i] {
//!         assert!(p[1].abs() < 0.02 && p[0].abs() < 1.5 + 0.02);
//!     }
//! }
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # Guarantees and limitations
//! The approximation converges to the medial axis as the sample gets denser (Amenta, Bern and
//! Eppstein: Voronoi vertices of an epsilon-sample lie within O(epsilon) lfs of the medial axis in
//! 2D). It needs consecutive curve vertices to be Delaunay neighbours, which holds for any
//! epsilon-sample with epsilon < 1; a polyline too coarse for its curvature is reported as an error
//! naming the first edge that is not a Delaunay edge. Outer branches reaching the convex hull are
//! cut where their last finite Voronoi vertex is.

use crate::delaunay::{next_halfedge, triangulate, Triangulation, EMPTY};
use crate::error::{Error, Result};
use crate::kernel::geometry::circumcenters;
use crate::kernel::predicates::{MAX_COORDINATE, MIN_COORDINATE};
use crate::reconstruction::curve::Curve;

/// The approximate medial axis: points and the Voronoi edges between them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MedialAxis {
    /// x, y per medial-axis point (a Voronoi vertex of the sample).
    pub vertices: Vec<f64>,
    /// Pairs of vertex ids: the Voronoi edges along the medial axis.
    pub edges: Vec<u32>,
    /// Per vertex: inside the closed curves (even-odd) or not.
    pub inner: Vec<bool>,
    /// Per vertex: the radius of its empty disk (the distance to the nearest curve vertex).
    pub radius: Vec<f64>,
}

/// All curve vertices in one flat array, with the curve edges as pairs of global ids.
pub(crate) fn gather(curves: &[Curve]) -> (Vec<f64>, Vec<[u32; 2]>, Vec<bool>) {
    let mut coords = Vec::new();
    let mut edges = Vec::new();
    let mut edge_closed = Vec::new();
    for c in curves {
        let base = (coords.len() / 2) as u32;
        let m = c.len() as u32;
        coords.extend_from_slice(&c.points);
        for i in 0..c.edge_count() as u32 {
            edges.push([base + i, base + (i + 1) % m]);
            edge_closed.push(c.closed);
        }
    }
    (coords, edges, edge_closed)
}

/// The Delaunay triangulation of dense curves, with each halfedge marked as a curve edge (and of
/// a closed curve or not), and each triangle labelled inside (odd) or outside.
pub(crate) struct CurveTriangulation {
    pub coords: Vec<f64>,
    pub t: Triangulation,
    /// Per triangle: inside the closed curves.
    pub inside: Vec<bool>,
    /// Per halfedge: the edge is an edge of one of the curves.
    pub on_curve: Vec<bool>,
}

pub(crate) fn curve_triangulation(curves: &[Curve]) -> Result<CurveTriangulation> {
    for (k, c) in curves.iter().enumerate() {
        if c.len() < if c.closed { 3 } else { 2 } {
            return Err(Error::InvalidArgument {
                argument: "curves",
                message: format!("curve {k} has {} points", c.len()),
            });
        }
    }
    let (coords, edges, edge_closed) = gather(curves);
    // Degenerate curves get their own message (the Delaunay-neighbour check below would call them
    // too coarse): a repeated vertex, or everything on one line (no triangle at all).
    for &[a, b] in &edges {
        let (a, b) = (a as usize, b as usize);
        if coords[2 * a] == coords[2 * b] && coords[2 * a + 1] == coords[2 * b + 1] {
            return Err(Error::InvalidArgument {
                argument: "curves",
                message: format!("curve vertices {a} and {b} coincide: remove the repeated point"),
            });
        }
    }
    let t = triangulate(&coords)?;
    if t.triangles.is_empty() {
        return Err(Error::InvalidArgument {
            argument: "curves",
            message: "every curve vertex lies on one line: the curves bound nothing and have no medial axis".into(),
        });
    }
    // Mark curve edges on halfedges: sort the curve edges, look each halfedge up.
    let mut keyed: Vec<([u32; 2], bool, usize)> = edges
        .iter()
        .zip(&edge_closed)
        .enumerate()
        .map(|(k, (e, &c))| ([e[0].min(e[1]), e[0].max(e[1])], c, k))
        .collect();
    keyed.sort_unstable();
    let mut on_curve = vec![false; t.halfedges.len()];
    let mut flips = vec![false; t.halfedges.len()];
    let mut found = vec![false; edges.len()];
    for e in 0..t.triangles.len() {
        let (a, b) = (t.triangles[e], t.triangles[next_halfedge(e)]);
        let key = [a.min(b), a.max(b)];
        if let Ok(i) = keyed.binary_search_by(|probe| probe.0.cmp(&key)) {
            on_curve[e] = true;
            flips[e] = keyed[i].1;
            found[keyed[i].2] = true;
        }
    }
    if let Some(k) = found.iter().position(|&f| !f) {
        let [a, b] = edges[k];
        return Err(Error::InvalidArgument {
            argument: "curves",
            message: format!(
                "curve vertices {a} and {b} are not Delaunay neighbours: the polyline is too coarse for its curvature \
                 (or crosses itself); resample it more densely"
            ),
        });
    }
    // Flood the side labels from the hull (the outside has label "out").
    let nt = t.len();
    let mut label: Vec<Option<bool>> = vec![None; nt];
    let mut stack: Vec<usize> = Vec::new();
    for e in 0..t.halfedges.len() {
        if t.halfedges[e] == EMPTY && label[e / 3].is_none() {
            label[e / 3] = Some(flips[e]);
            stack.push(e / 3);
        }
    }
    while let Some(tri) = stack.pop() {
        let here = label[tri].unwrap_or(false);
        for (&o, &flip) in t.halfedges[3 * tri..3 * tri + 3].iter().zip(&flips[3 * tri..3 * tri + 3]) {
            if o == EMPTY {
                continue;
            }
            let other = o as usize / 3;
            let expected = here ^ flip;
            match label[other] {
                None => {
                    label[other] = Some(expected);
                    stack.push(other);
                }
                Some(l) if l != expected => {
                    return Err(Error::InvalidArgument {
                        argument: "curves",
                        message:
                            "the closed curves do not bound regions consistently (a curve crosses itself or another)"
                                .into(),
                    })
                }
                Some(_) => {}
            }
        }
    }
    let inside = label.into_iter().map(|l| l.unwrap_or(false)).collect();
    Ok(CurveTriangulation { coords, t, inside, on_curve })
}

/// The approximate medial axis of dense curves (closed or open, several components).
///
/// # Errors
/// [`Error::InvalidArgument`] when a curve is too short, too coarse (an edge is not Delaunay) or
/// crosses itself; the coordinate errors of [`triangulate`].
pub fn medial_axis(curves: &[Curve]) -> Result<MedialAxis> {
    let ct = curve_triangulation(curves)?;
    let centres = circumcenters(&ct.coords, &ct.t.triangles);
    let usable = |t: usize| {
        let (x, y) = (centres[2 * t], centres[2 * t + 1]);
        let ok = |v: f64| v.is_finite() && v.abs() <= MAX_COORDINATE && (v == 0.0 || v.abs() >= MIN_COORDINATE);
        ok(x) && ok(y)
    };
    // Keep the triangles with a usable circumcentre; number them as medial-axis vertices.
    let mut id = vec![u32::MAX; ct.t.len()];
    let mut ma = MedialAxis::default();
    for t in 0..ct.t.len() {
        if usable(t) {
            id[t] = ma.inner.len() as u32;
            ma.vertices.extend_from_slice(&centres[2 * t..2 * t + 2]);
            ma.inner.push(ct.inside[t]);
            let v = ct.t.triangles[3 * t] as usize;
            ma.radius.push((centres[2 * t] - ct.coords[2 * v]).hypot(centres[2 * t + 1] - ct.coords[2 * v + 1]));
        }
    }
    for e in 0..ct.t.halfedges.len() {
        let o = ct.t.halfedges[e];
        if o == EMPTY || (o as usize) < e || ct.on_curve[e] {
            continue;
        }
        let (a, b) = (id[e / 3], id[o as usize / 3]);
        if a != u32::MAX && b != u32::MAX {
            ma.edges.extend_from_slice(&[a, b]);
        }
    }
    Ok(ma)
}
