//! The Voronoi diagram of a point set, its cells clipped to a bounding box.
//!
//! ```
//! use crustmesh::{triangulate, voronoi};
//! let coords = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
//! let t = triangulate(&coords)?;
//! let v = voronoi(&coords, &t, [0.0, 0.0, 1.0, 1.0])?;
//! // Four quarter squares of area 1/4 each.
//! for i in 0..4 {
//!     let area = crustmesh::geometry::polygon_area(&v.cell(i));
//!     assert!((area - 0.25).abs() < 1e-15);
//! }
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # Semantics (d3-delaunay's `voronoi(bounds)`)
//! The cell of point `i` is the set of points of the box `[xmin, ymin, xmax, ymax]` at least as
//! close to `i` as to any other input point. Cells of hull points, which are unbounded, are clipped
//! like the others. A point outside the box keeps the part of its cell inside the box (possibly
//! empty); a merged duplicate has an empty cell.
//!
//! # Guarantees
//! Each cell is computed by clipping the box with the bisectors of the point's Delaunay
//! neighbours, so it is convex by construction (up to rounding of the computed corners), and the
//! cells tile the box: their areas add up to the box's area up to rounding. The input is never
//! moved or jittered (d3-delaunay jitters collinear input; crustmesh does not need to).
//!
//! # Limitations
//! Corners are floating-point constructions: for points much closer together than their
//! coordinates' magnitude (relative distance near 2^-52) the tiny cells between them are only
//! approximate, though still convex and still inside the box.

use crate::delaunay::{Orientation, Triangulation};
use crate::error::{Error, Result};
use crate::kernel::geometry::circumcenters;

/// Voronoi cells clipped to a box, and the Voronoi vertices (circumcentres of the triangles).
#[derive(Debug, Clone, PartialEq)]
pub struct Voronoi {
    /// `[x, y]` per triangle: the circumcentre of triangle `t` is at `2t`.
    pub circumcenters: Vec<f64>,
    /// The corners of all cells, `[x, y]` per corner, flat: cell `i` owns corners
    /// `offsets[i]..offsets[i + 1]`.
    pub cell_coords: Vec<f64>,
    /// Corner offsets per cell (length `n + 1`).
    pub offsets: Vec<u32>,
    /// The clipping box `[xmin, ymin, xmax, ymax]`.
    pub bounds: [f64; 4],
    orientation: Orientation,
}

/// Computes the Voronoi diagram of `coords` from their triangulation `t`, clipped to
/// `bounds = [xmin, ymin, xmax, ymax]`. Cells are listed in the triangulation's rotational sense.
///
/// # Errors
/// [`Error::InvalidBounds`] when a bound is not finite or `xmax < xmin` or `ymax < ymin`.
pub fn voronoi(coords: &[f64], t: &Triangulation, bounds: [f64; 4]) -> Result<Voronoi> {
    let [xmin, ymin, xmax, ymax] = bounds;
    if !bounds.iter().all(|b| b.is_finite()) {
        return Err(Error::InvalidBounds { reason: "every bound must be a finite number" });
    }
    if xmax < xmin || ymax < ymin {
        return Err(Error::InvalidBounds {
            reason: "expected [xmin, ymin, xmax, ymax] with xmin <= xmax and ymin <= ymax",
        });
    }
    let n = coords.len() / 2;
    let (offsets_nb, neighbors) = t.neighbors(n);
    let mut used = vec![t.is_empty(); n];
    for &v in &t.triangles {
        used[v as usize] = true;
    }
    if t.is_empty() {
        // Collinear or fewer than three points: the hull lists each distinct point once.
        used.iter_mut().for_each(|u| *u = false);
        for &v in &t.hull {
            used[v as usize] = true;
        }
    }
    let box_corners = [[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]];
    let mut cell_coords = Vec::with_capacity(n * 12);
    let mut offsets = Vec::with_capacity(n + 1);
    offsets.push(0u32);
    let mut poly: Vec<[f64; 2]> = Vec::with_capacity(16);
    let mut scratch: Vec<[f64; 2]> = Vec::with_capacity(16);
    for i in 0..n {
        let p = [coords[2 * i], coords[2 * i + 1]];
        if used[i] {
            poly.clear();
            poly.extend_from_slice(&box_corners);
            for &j in &neighbors[offsets_nb[i] as usize..offsets_nb[i + 1] as usize] {
                let q = [coords[2 * j as usize], coords[2 * j as usize + 1]];
                clip_by_bisector(&mut poly, &mut scratch, p, q);
                if poly.is_empty() {
                    break;
                }
            }
            if t.orientation() == Orientation::Clockwise {
                poly.reverse();
            }
            for c in &poly {
                cell_coords.extend_from_slice(c);
            }
        }
        offsets.push((cell_coords.len() / 2) as u32);
    }
    Ok(Voronoi {
        circumcenters: circumcenters(coords, &t.triangles),
        cell_coords,
        offsets,
        bounds,
        orientation: t.orientation(),
    })
}

/// Keeps the part of the convex polygon `poly` that is at least as close to `p` as to `q`
/// (Sutherland-Hodgman against one half-plane).
fn clip_by_bisector(poly: &mut Vec<[f64; 2]>, scratch: &mut Vec<[f64; 2]>, p: [f64; 2], q: [f64; 2]) {
    let d = [q[0] - p[0], q[1] - p[1]];
    let m = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
    let side = |v: [f64; 2]| (v[0] - m[0]) * d[0] + (v[1] - m[1]) * d[1];
    scratch.clear();
    let len = poly.len();
    for k in 0..len {
        let a = poly[k];
        let b = poly[(k + 1) % len];
        let (sa, sb) = (side(a), side(b));
        if sa <= 0.0 {
            scratch.push(a);
        }
        if (sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0) {
            let s = sa / (sa - sb);
            scratch.push([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
        }
    }
    std::mem::swap(poly, scratch);
}

impl Voronoi {
    /// Number of cells (one per input point, possibly empty).
    pub fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    /// True when there are no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The corners of cell `i` (an open ring, empty for a point without a cell).
    pub fn cell(&self, i: usize) -> Vec<[f64; 2]> {
        let (a, b) = (self.offsets[i] as usize, self.offsets[i + 1] as usize);
        self.cell_coords[2 * a..2 * b].chunks_exact(2).map(|c| [c[0], c[1]]).collect()
    }

    /// The rotational sense of the cells (that of the triangulation they came from).
    pub fn orientation(&self) -> Orientation {
        self.orientation
    }
}
