//! The crust (Amenta, Bern, Eppstein 1998): curve reconstruction from samples, through the
//! Voronoi diagram.
//!
//! The algorithm of the course: take the Voronoi vertices V of the samples S, triangulate S and V
//! together, keep the edges whose two ends are samples. [`crust_stages`] does exactly that and
//! returns every stage for the lessons. [`crust`] computes the same edge set from Del(S) alone
//! (Gold and Snoeyink's one-step crust): an edge pq of Del(S) with triangles on both sides, whose
//! circumcentres are c1 and c2, survives in Del(S u V) when some circle through p and q contains
//! neither c1 nor c2; the empty circles through p and q have their centres on the Voronoi edge
//! c1c2, and working that condition out along it, it holds exactly when p lies in the closed disk
//! of diameter c1c2, that is `(c1 - p) . (c2 - p) <= 0` (decided exactly, [`dot_sign`]). A hull
//! edge has one circumcentre c1 and a Voronoi ray instead: c1 must lie on the inner side. Where
//! samples are sparse, Voronoi vertices other than c1 and c2 can also fill every circle through p
//! and q; the circumcentres of the triangles around p and q are checked as well (each excludes a
//! half-line of centres along the Voronoi edge), which makes the one-step result equal the two-step
//! one on the tests' epsilon-samples and point clouds.
//!
//! ```
//! use crustmesh::curve::{Curve, Shape};
//! use crustmesh::crust::crust;
//! let ellipse = Curve::parametric(Shape::Ellipse { a: 2.0, b: 1.0 }, 60);
//! let r = crust(&ellipse.points)?;
//! assert_eq!(r.curves.len(), 1);
//! assert!(r.closed[0] && r.manifold[0] && r.curves[0].len() == 60);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # Guarantees (for an epsilon-sample of a smooth closed curve)
//! - epsilon <= 0.4: every edge between samples adjacent along the curve is in the crust;
//! - epsilon <= 0.25: every crust edge joins samples adjacent along the curve, so the crust is exactly
//!   the polygon through the samples in curve order (the paper states it for epsilon < 0.252).
//!
//! These are the course's theorems; `tests/reconstruction.rs` checks both on random smooth curves.
//!
//! # Limitations
//! Noisy or sparse samples give an edge set with spurious or missing edges; the result still lists
//! every component and flags those that are not manifold. Voronoi vertices beyond the exact
//! predicates' coordinate range (circumcentres of nearly flat triangles) are left out of Del(S u V).

use crate::delaunay::{next_halfedge, triangulate, Triangulation, EMPTY};
use crate::error::Result;
use crate::kernel::geometry::circumcenters;
use crate::kernel::predicates::{dot_sign, orient2d, MAX_COORDINATE, MIN_COORDINATE};
use crate::reconstruction::Reconstruction;

/// The stages of the two-step crust, for the lessons.
#[derive(Debug, Clone, PartialEq)]
pub struct CrustStages {
    /// The Delaunay triangulation of the samples.
    pub delaunay: Triangulation,
    /// The Voronoi vertices used (circumcentres of the Delaunay triangles within the coordinate
    /// range), x, y per vertex.
    pub voronoi_vertices: Vec<f64>,
    /// Samples then Voronoi vertices, x, y per point: what was triangulated.
    pub combined_points: Vec<f64>,
    /// The Delaunay triangulation of samples and Voronoi vertices together.
    pub combined: Triangulation,
    /// Edges of the combined triangulation between two samples (the crust), pairs of sample ids.
    pub kept: Vec<u32>,
    /// Edges of the samples' Delaunay triangulation that the crust drops, pairs of sample ids.
    pub discarded: Vec<u32>,
    /// The crust as curves.
    pub result: Reconstruction,
}

fn in_range(v: f64) -> bool {
    v.is_finite() && v.abs() <= MAX_COORDINATE && (v == 0.0 || v.abs() >= MIN_COORDINATE)
}

/// The crust of the samples `coords` (x, y per sample), from their Delaunay triangulation alone.
///
/// # Errors
/// The coordinate errors of [`triangulate`].
pub fn crust(coords: &[f64]) -> Result<Reconstruction> {
    let t = triangulate(coords)?;
    Ok(Reconstruction::from_edges(coords.len() / 2, one_step_edges(coords, &t)))
}

/// The one-step crust with what it was computed from: the samples' Delaunay triangulation and its
/// Voronoi vertices, for a picture that draws them beside the crust without triangulating again.
#[derive(Debug, Clone, PartialEq)]
pub struct CrustWithDelaunay {
    /// The crust, as [`crust`] gives it.
    pub result: Reconstruction,
    /// The Delaunay triangulation of the samples (counter-clockwise).
    pub delaunay: Triangulation,
    /// The Voronoi vertices: circumcentres of the Delaunay triangles within the exact predicates'
    /// coordinate range (as [`CrustStages::voronoi_vertices`]), x, y per vertex.
    pub voronoi_vertices: Vec<f64>,
}

/// [`crust`], returning the Delaunay triangulation and the Voronoi vertices it used as well.
///
/// # Errors
/// The coordinate errors of [`triangulate`].
pub fn crust_with_delaunay(coords: &[f64]) -> Result<CrustWithDelaunay> {
    let delaunay = triangulate(coords)?;
    let centres = circumcenters(coords, &delaunay.triangles);
    let result = Reconstruction::from_edges(coords.len() / 2, one_step_edges_with(coords, &delaunay, &centres));
    Ok(CrustWithDelaunay { result, delaunay, voronoi_vertices: in_range_vertices(&centres) })
}

/// The circumcentres (x, y pairs) whose coordinates are both within the exact range.
fn in_range_vertices(centres: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(centres.len());
    for c in centres.chunks_exact(2) {
        if in_range(c[0]) && in_range(c[1]) {
            out.extend_from_slice(c);
        }
    }
    out
}

/// The one-step test on every edge of Del(S) (`t`, counter-clockwise).
pub(crate) fn one_step_edges(coords: &[f64], t: &Triangulation) -> Vec<[u32; 2]> {
    one_step_edges_with(coords, t, &circumcenters(coords, &t.triangles))
}

/// [`one_step_edges`] given the circumcentres of `t`'s triangles.
fn one_step_edges_with(coords: &[f64], t: &Triangulation, centres: &[f64]) -> Vec<[u32; 2]> {
    let p = |i: u32| [coords[2 * i as usize], coords[2 * i as usize + 1]];
    if t.is_empty() {
        // Collinear samples: the line through them in order is the only curve there is.
        return t.hull.windows(2).map(|w| [w[0], w[1]]).collect();
    }
    let centre = |tri: usize| [centres[2 * tri], centres[2 * tri + 1]];
    let inedges = t.inedges(coords.len() / 2);
    let mut kept = Vec::new();
    for e in 0..t.halfedges.len() {
        let o = t.halfedges[e];
        if o != EMPTY && (o as usize) < e {
            continue;
        }
        let (a, b) = (t.triangles[e], t.triangles[next_halfedge(e)]);
        let (pa, pb) = (p(a), p(b));
        let c1 = centre(e / 3);
        // The Voronoi edge of a-b, as the range of centres (signed distance t along the unit normal
        // towards the triangle of e) of the empty circles through a and b.
        let range = if o == EMPTY {
            // A hull edge: the ray from c1 outwards. c1 on or beyond the edge kills it.
            if !(in_range(c1[0]) && in_range(c1[1])) {
                kept.push([a, b]);
                continue;
            }
            if orient2d(pa, pb, c1) <= 0.0 {
                continue;
            }
            (f64::NEG_INFINITY, along(pa, pb, c1))
        } else {
            let c2 = centre(o as usize / 3);
            // Exactly: c1 and c2 leave room for an empty circle iff the smaller endpoint lies in
            // the disk of diameter c1c2.
            if dot_sign(c1, c2, p(a.min(b))) > 0 {
                continue;
            }
            let (t1, t2) = (along(pa, pb, c1), along(pa, pb, c2));
            (t1.min(t2), t1.max(t2))
        };
        if room_left(coords, t, centres, &inedges, e, range) {
            kept.push([a, b]);
        }
    }
    kept
}

/// The signed distance from the midpoint of a-b to the projection of `c` on the normal of a-b
/// (positive on the left of a -> b, where e's triangle is).
fn along(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = dx.hypot(dy);
    let (nx, ny) = (-dy / len, dx / len);
    let (mx, my) = (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
    (c[0] - mx) * nx + (c[1] - my) * ny
}

/// Whether some circle through a and b (halfedge `e`), centred at t in `range` along the normal,
/// contains none of the Voronoi vertices near the edge: the circumcentres of the triangles around a
/// and b, the ones that can reach into the circumcircles of the edge's triangles (which the circles
/// of the range stay within). Each vertex w excludes the centres t with
/// `2 t (w - m) . n > |w - m|^2 - h^2` (m the midpoint, h the half-length): a half-line, so the
/// test is an interval intersection.
fn room_left(coords: &[f64], t: &Triangulation, centres: &[f64], inedges: &[i32], e: usize, range: (f64, f64)) -> bool {
    let (a, b) = (t.triangles[e], t.triangles[next_halfedge(e)]);
    let p = |i: u32| [coords[2 * i as usize], coords[2 * i as usize + 1]];
    let (pa, pb) = (p(a), p(b));
    let (dx, dy) = (pb[0] - pa[0], pb[1] - pa[1]);
    let len = dx.hypot(dy);
    let (nx, ny) = (-dy / len, dx / len);
    let (mx, my) = (0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]));
    let h2 = 0.25 * (dx * dx + dy * dy);
    let (mut lo, mut hi) = range;
    for v in [a, b] {
        let start = inedges[v as usize];
        if start == EMPTY {
            continue;
        }
        t.for_each_triangle_around(start as usize, |tri| {
            let (wx, wy) = (centres[2 * tri], centres[2 * tri + 1]);
            if !(in_range(wx) && in_range(wy)) {
                return;
            }
            let (ux, uy) = (wx - mx, wy - my);
            let aw = ux * nx + uy * ny;
            let bw = ux * ux + uy * uy - h2;
            // The circumcentres of the edge's own triangles give the range's ends: clamping keeps
            // rounding from shrinking the range below them.
            if aw > 0.0 {
                hi = hi.min((bw / (2.0 * aw)).max(range.0));
            } else if aw < 0.0 {
                lo = lo.max((bw / (2.0 * aw)).min(range.1));
            } else if bw < 0.0 {
                lo = f64::INFINITY; // inside every circle through a and b
            }
        });
    }
    lo <= hi
}

/// The two-step crust, every stage kept: Voronoi vertices, Del(S u V), kept and discarded edges.
///
/// # Errors
/// The coordinate errors of [`triangulate`].
pub fn crust_stages(coords: &[f64]) -> Result<CrustStages> {
    let n = coords.len() / 2;
    let delaunay = triangulate(coords)?;
    let voronoi_vertices = in_range_vertices(&circumcenters(coords, &delaunay.triangles));
    let mut combined_points = coords.to_vec();
    combined_points.extend_from_slice(&voronoi_vertices);
    let combined = triangulate(&combined_points)?;
    let mut kept_pairs = Vec::new();
    if combined.is_empty() {
        kept_pairs.extend(delaunay.hull.windows(2).map(|w| [w[0], w[1]]));
    }
    for e in 0..combined.halfedges.len() {
        let o = combined.halfedges[e];
        if o != EMPTY && (o as usize) < e {
            continue;
        }
        let (a, b) = (combined.triangles[e], combined.triangles[next_halfedge(e)]);
        if (a as usize) < n && (b as usize) < n {
            kept_pairs.push([a, b]);
        }
    }
    let result = Reconstruction::from_edges(n, kept_pairs);
    let mut discarded = Vec::new();
    for e in 0..delaunay.halfedges.len() {
        let o = delaunay.halfedges[e];
        if o != EMPTY && (o as usize) < e {
            continue;
        }
        let (a, b) = (delaunay.triangles[e], delaunay.triangles[next_halfedge(e)]);
        if !result.has_edge(a, b) {
            discarded.extend_from_slice(&[a.min(b), a.max(b)]);
        }
    }
    Ok(CrustStages {
        delaunay,
        voronoi_vertices,
        combined_points,
        combined,
        kept: result.edges.clone(),
        discarded,
        result,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::delaunay::Orientation;

    /// The samples of `tests/fixtures/crust-flat-triangle.txt` (x y per line, `#` comments).
    fn flat_triangle() -> Vec<f64> {
        include_str!("../../tests/fixtures/crust-flat-triangle.txt")
            .lines()
            .filter(|l| !l.starts_with('#'))
            .flat_map(|l| l.split_whitespace().map(|x| x.parse::<f64>().unwrap()))
            .collect()
    }

    /// The one-step crust depends on the triangulation, not on how it is laid out: the same
    /// triangles, each listed from another corner and in another order, give the same edges (and
    /// the two-step crust's).
    #[test]
    fn the_crust_does_not_depend_on_the_triangulations_layout() {
        let coords = flat_triangle();
        let sorted = |edges: Vec<[u32; 2]>| {
            let mut e: Vec<[u32; 2]> = edges.into_iter().map(|[a, b]| [a.min(b), a.max(b)]).collect();
            e.sort_unstable();
            e
        };
        let staged = crust_stages(&coords).unwrap();
        let expected = sorted(staged.kept.chunks_exact(2).map(|e| [e[0], e[1]]).collect());
        let t = triangulate(&coords).unwrap();
        let n = t.triangles.len() / 3;
        for rotation in 0..3 {
            for reversed in [false, true] {
                let mut triangles = Vec::with_capacity(3 * n);
                for k in 0..n {
                    let k = if reversed { n - 1 - k } else { k };
                    triangles.extend((0..3).map(|i| t.triangles[3 * k + (i + rotation) % 3]));
                }
                let laid_out =
                    Triangulation::from_triangles(coords.len() / 2, triangles, Orientation::CounterClockwise).unwrap();
                let edges = sorted(one_step_edges(&coords, &laid_out));
                assert_eq!(edges, expected, "corner {rotation}, reversed {reversed}");
            }
        }
    }

    /// The crust with its triangulation is the crust, on the triangulation `triangulate` gives,
    /// with the Voronoi vertices the two-step crust inserts.
    #[test]
    fn the_crust_with_its_delaunay_triangulation_is_the_crust() {
        let flat = flat_triangle();
        let ellipse: Vec<f64> = (0..300)
            .flat_map(|i| {
                let a = i as f64 / 300.0 * std::f64::consts::TAU;
                [3.0 * a.cos() + 0.2 * (5.0 * a).sin(), 2.0 * a.sin()]
            })
            .collect();
        let collinear: Vec<f64> = (0..5).flat_map(|i| [i as f64, 2.0 * i as f64]).collect();
        for coords in [flat, ellipse, collinear] {
            let with = crust_with_delaunay(&coords).unwrap();
            assert_eq!(with.result, crust(&coords).unwrap());
            assert_eq!(with.delaunay, triangulate(&coords).unwrap());
            let staged = crust_stages(&coords).unwrap();
            assert_eq!(with.voronoi_vertices, staged.voronoi_vertices);
            // Where no triangle is flat every circumcentre is in range: vertex k is the centre of
            // triangle k, at one distance from its three corners.
            if with.voronoi_vertices.len() == 2 * with.delaunay.len() {
                for (k, tri) in with.delaunay.triangles.chunks_exact(3).enumerate() {
                    let c = [with.voronoi_vertices[2 * k], with.voronoi_vertices[2 * k + 1]];
                    let d: Vec<f64> = tri
                        .iter()
                        .map(|&v| (coords[2 * v as usize] - c[0]).hypot(coords[2 * v as usize + 1] - c[1]))
                        .collect();
                    assert!(
                        (d[0] - d[1]).abs() <= 1e-9 * d[0] && (d[0] - d[2]).abs() <= 1e-9 * d[0],
                        "triangle {k}: {d:?}"
                    );
                }
            }
        }
    }
}
