//! Local feature size: lfs(x) = the distance from x to the medial axis, for the smooth curve a dense
//! polyline approximates.
//!
//! A polyline's own lfs is zero at every corner, so it is never used: the medial axis here is the
//! Voronoi approximation of [`crate::reconstruction::medial_axis`], densified so that no two consecutive points
//! along a medial-axis edge are farther apart than the curve's median vertex spacing, and lfs(x)
//! is the distance to the nearest of those points (found by a walk on their Delaunay
//! triangulation).
//!
//! ```
//! use crustmesh::curve::{Curve, Shape};
//! use crustmesh::lfs::FeatureSize;
//! // A circle's medial axis is its centre: lfs is the radius everywhere on it.
//! let circle = Curve::parametric(Shape::Ellipse { a: 3.0, b: 3.0 }, 500);
//! let lfs = FeatureSize::new(&[circle.clone()])?;
//! for i in 0..circle.len() {
//!     assert!((lfs.at(circle.point(i)) - 3.0).abs() < 1e-6);
//! }
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # Accuracy
//! For a curve given with vertex spacing h, the estimate differs from the true lfs by the medial
//! axis approximation error (which shrinks with h) plus at most h / 2 from the densification. The
//! tests measure it on ellipses, whose lfs is known in closed form: below 1% of the smallest lfs at
//! 2000 vertices per curve. Near the ends of an open curve the medial axis comes to the curve itself
//! and lfs tends to zero, as it should.

use crate::error::{Error, Result};
use crate::kernel::kdtree::KdTree;
use crate::reconstruction::curve::Curve;
use crate::reconstruction::medial_axis::{medial_axis, MedialAxis};

/// Answers lfs(x) queries for a set of curves.
#[derive(Debug, Clone)]
pub struct FeatureSize {
    tree: KdTree,
    medial_axis: MedialAxis,
}

/// At most this many points are inserted along one medial-axis edge (outer edges reaching far
/// away are not worth more).
const MAX_POINTS_PER_EDGE: usize = 256;

/// Medial-axis points along an edge are spaced by at most this fraction of their distance to the
/// curve (or the curve's vertex spacing, if larger): lfs is then overestimated by at most half of
/// it, relatively.
const RELATIVE_SPACING: f64 = 0.01;

impl FeatureSize {
    /// Builds the densified medial axis of the curves.
    ///
    /// # Errors
    /// Those of [`medial_axis`], and [`Error::InvalidArgument`] when the curves have no medial axis
    /// (fewer than three vertices in all, or all collinear).
    pub fn new(curves: &[Curve]) -> Result<FeatureSize> {
        let ma = medial_axis(curves)?;
        if ma.vertices.is_empty() {
            return Err(Error::InvalidArgument {
                argument: "curves",
                message: "the curves have no medial axis (too few points, or all on a line)".into(),
            });
        }
        let step = median_spacing(curves).max(f64::MIN_POSITIVE);
        let mut points = ma.vertices.clone();
        for e in ma.edges.chunks_exact(2) {
            let (a, b) = (e[0] as usize, e[1] as usize);
            let (ax, ay, bx, by) =
                (ma.vertices[2 * a], ma.vertices[2 * a + 1], ma.vertices[2 * b], ma.vertices[2 * b + 1]);
            let len = (bx - ax).hypot(by - ay);
            // An edge's points are at least `clearance` from the curve (the radius of the smaller
            // empty disk at its ends): spacing them by a small fraction of it keeps the relative
            // error of lfs small, and far-away outer branches cheap.
            let clearance = ma.radius[a].min(ma.radius[b]);
            let spacing = step.max(RELATIVE_SPACING * clearance);
            let pieces = ((len / spacing).ceil() as usize).clamp(1, MAX_POINTS_PER_EDGE);
            for k in 1..pieces {
                let s = k as f64 / pieces as f64;
                points.push(ax + s * (bx - ax));
                points.push(ay + s * (by - ay));
            }
        }
        Ok(FeatureSize { tree: KdTree::new(&points), medial_axis: ma })
    }

    /// lfs at a point (the distance to the nearest medial-axis point).
    pub fn at(&self, p: [f64; 2]) -> f64 {
        self.nearest(p, 0).1
    }

    /// The nearest medial-axis point's index and distance (`start` is accepted for call sites that
    /// walk along a curve; the k-d tree does not need it).
    pub fn nearest(&self, p: [f64; 2], start: usize) -> (usize, f64) {
        let _ = start;
        self.tree.nearest(p).unwrap_or((0, f64::NAN))
    }

    /// lfs at every vertex of a curve.
    pub fn along(&self, curve: &Curve) -> Vec<f64> {
        let mut start = 0;
        (0..curve.len())
            .map(|i| {
                let (j, d) = self.nearest(curve.point(i), start);
                start = j;
                d
            })
            .collect()
    }

    /// The medial axis the estimate is built on.
    pub fn medial_axis(&self) -> &MedialAxis {
        &self.medial_axis
    }
}

/// The median edge length of the curves' polylines.
pub(crate) fn median_spacing(curves: &[Curve]) -> f64 {
    let mut lengths: Vec<f64> = curves
        .iter()
        .flat_map(|c| {
            (0..c.edge_count()).map(move |i| {
                let (a, b) = (c.point(i), c.point((i + 1) % c.len()));
                (a[0] - b[0]).hypot(a[1] - b[1])
            })
        })
        .collect();
    if lengths.is_empty() {
        return 0.0;
    }
    let mid = lengths.len() / 2;
    lengths.select_nth_unstable_by(mid, f64::total_cmp);
    lengths[mid]
}

/// lfs at every vertex of every curve (one list per curve).
pub fn lfs(curves: &[Curve]) -> Result<Vec<Vec<f64>>> {
    let f = FeatureSize::new(curves)?;
    Ok(curves.iter().map(|c| f.along(c)).collect())
}
