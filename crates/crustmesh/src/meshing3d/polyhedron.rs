//! Polyhedral domains: closed, outward-oriented, non-self-intersecting triangle surfaces, the
//! input of 3D meshing.
//!
//! [`Polyhedron::validated`] checks everything a mesher relies on and names the first problem
//! with the ids involved: array lengths, coordinates in the exact predicates' range, ids in range,
//! no unused vertex, no degenerate triangle, a closed oriented 2-manifold (every edge in exactly
//! two triangles traversing it in opposite directions, every vertex a single fan), no
//! self-intersection, and outward orientation (positive volume). Constructors give test domains:
//! [`cube`], [`octahedron`], [`icosphere`], [`torus`] and [`wedge`] (one sharp edge).
//!
//! ```
//! use crustmesh::polyhedron::{cube, Polyhedron};
//! let c = cube(2.0);
//! let p = Polyhedron::validated(&c.vertices, &c.triangles)?;
//! assert_eq!(p.volume(), 8.0);
//! assert_eq!(p.sharp_edges(100.0).len(), 12); // the cube's 90-degree edges
//! // The same faces, all reversed: inward.
//! let inward: Vec<u32> = c.triangles.chunks(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
//! let e = Polyhedron::validated(&c.vertices, &inward).unwrap_err();
//! assert!(e.to_string().contains("inward"));
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # Self-intersection
//!
//! Two triangles are tested when their bounding boxes overlap (a sweep along the longest axis of
//! the bounding box; boxes compared in `f64` from the exact coordinates, touching boxes overlap).
//! The test is exact ([`orient3d`] and [`orient2d`] signs only) and treats triangles as closed
//! sets, so touching counts:
//!
//! - **No shared vertex**: they conflict when they have any point in common. Two closed triangles
//!   meet iff an edge of one meets the other; a segment meets a triangle iff its ends are not
//!   strictly on one side of the plane and, when it crosses the plane, the three `orient3d` of the
//!   segment with the triangle's edges have no opposite strict signs; a segment in the plane is
//!   tested in 2D, on the coordinate plane onto which the triangle's exact projection is not
//!   degenerate (tried in the order of the dominant axes of its floating-point normal).
//! - **One shared vertex** `v` (triangles `v a b` and `v c d`): they conflict iff segment `a b`
//!   meets `v c d` or segment `c d` meets `v a b` (the intersection is then more than `v`).
//! - **A shared edge** `u w`: the intersection of non-coplanar triangles is the edge; coplanar ones
//!   conflict iff their apexes are on the same side of the edge (folded onto each other).
//! - **Three shared vertices**: duplicate triangles conflict.
//!
//! So two solids that touch (along a face, an edge or at a corner) are rejected: with separate
//! vertex ids as a self-intersection (a contact), with merged ids as non-manifold edges (a shared
//! face or edge) or a non-manifold vertex (a shared corner).
//!
//! # Guarantees
//!
//! - A validated polyhedron bounds a solid: its triangles form a closed, consistently oriented
//!   2-manifold whose triangles meet only at shared edges and vertices (decided exactly), with
//!   positive volume, hence outward normals (right-hand rule).
//! - Every error is [`Error::OddLength`], [`Error::NonFinite`], [`Error::OutOfRange`] or
//!   [`Error::InvalidArgument`] (argument `"vertices"` or `"triangles"`), whose message names the
//!   problem and the first triangle, edge or vertex ids found.
//!
//! # Limitations
//!
//! - Several components are allowed (disjoint solids, or a cavity: an inward component inside an
//!   outward one), but their nesting is not checked: an outward component inside another one
//!   passes although it does not bound a solid with it.
//! - The sign of the volume is a floating-point sum (about the bounding box centre), not exact; it
//!   decides orientation correctly unless the volume is tiny compared with the rounding of the sum.
//! - The sweep is `O(n log n + k)` for `k` overlapping box pairs, which is small for meshes of
//!   well-shaped triangles; surfaces of many long thin triangles spanning the sweep axis are slower
//!   (quadratic at worst).
//! - [`Polyhedron::sharp_edges`] uses floating-point normals: a threshold, not an exact decision.
//!
//! # References
//!
//! - O. Devillers and P. Guigue, *Faster Triangle-Triangle Intersection Tests*, INRIA research
//!   report 4488, 2002 (the orientation-based formulation used here).
//! - J. R. Shewchuk, *Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
//!   Predicates*, Discrete & Computational Geometry 18, 1997.
//! - H. Si, *TetGen, a Delaunay-Based Quality Tetrahedral Mesh Generator*, ACM TOMS 41, 2015
//!   (the input checks of a piecewise linear complex).

use crate::error::{Error, Result};
use crate::kernel::geometry::{cross3 as cross, dot3 as dot, sub3 as sub};
use crate::kernel::predicates::orient3d;
use crate::kernel::predicates::{check_coordinate, orient2d};
use crate::reconstruction3d::manifold::{self, ManifoldReport};
use std::collections::HashMap;

type P3 = [f64; 3];

/// A closed, outward-oriented triangle surface bounding a solid.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Polyhedron {
    /// x, y, z per vertex, flat.
    pub vertices: Vec<f64>,
    /// Three vertex ids per triangle, counter-clockwise seen from outside.
    pub triangles: Vec<u32>,
}

fn invalid(message: String) -> Error {
    Error::InvalidArgument { argument: "triangles", message }
}

#[inline]
fn point(vertices: &[f64], i: u32) -> P3 {
    let i = i as usize * 3;
    [vertices[i], vertices[i + 1], vertices[i + 2]]
}

#[inline]
fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// The projection `k` onto a coordinate plane: 0 is (x, y), 1 is (y, z), 2 is (z, x).
#[inline]
fn proj(k: usize, p: P3) -> [f64; 2] {
    match k {
        0 => [p[0], p[1]],
        1 => [p[1], p[2]],
        _ => [p[2], p[0]],
    }
}

/// A projection under which `a, b, c` stay a proper triangle, and its orientation sign there;
/// `None` when the three points are collinear (all three projections degenerate).
fn projection(a: P3, b: P3, c: P3) -> Option<(usize, i8)> {
    let n = cross(sub(b, a), sub(c, a));
    // Projection k drops axis (k + 2) % 3: (x, y) drops z, (y, z) drops x, (z, x) drops y.
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| n[(j + 2) % 3].abs().total_cmp(&n[(i + 2) % 3].abs()));
    order.into_iter().find_map(|k| {
        let s = sign(orient2d(proj(k, a), proj(k, b), proj(k, c)));
        (s != 0).then_some((k, s))
    })
}

fn on_segment_2d(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> bool {
    a[0].min(b[0]) <= p[0] && p[0] <= a[0].max(b[0]) && a[1].min(b[1]) <= p[1] && p[1] <= a[1].max(b[1])
}

/// Whether the closed segments `p q` and `a b` meet (exact).
fn segments_meet_2d(p: [f64; 2], q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> bool {
    let d1 = sign(orient2d(a, b, p));
    let d2 = sign(orient2d(a, b, q));
    let d3 = sign(orient2d(p, q, a));
    let d4 = sign(orient2d(p, q, b));
    if d1 * d2 < 0 && d3 * d4 < 0 {
        return true;
    }
    (d1 == 0 && on_segment_2d(p, a, b))
        || (d2 == 0 && on_segment_2d(q, a, b))
        || (d3 == 0 && on_segment_2d(a, p, q))
        || (d4 == 0 && on_segment_2d(b, p, q))
}

/// Whether `p` is in the closed triangle `t` of orientation sign `s` (nonzero).
fn in_triangle_2d(p: [f64; 2], t: [[f64; 2]; 3], s: i8) -> bool {
    (0..3).all(|i| sign(orient2d(t[i], t[(i + 1) % 3], p)) * s >= 0)
}

/// Whether the closed segment `p q` meets the closed proper triangle `t` of orientation `s` (2D).
fn segment_meets_triangle_2d(p: [f64; 2], q: [f64; 2], t: [[f64; 2]; 3], s: i8) -> bool {
    in_triangle_2d(p, t, s) || in_triangle_2d(q, t, s) || (0..3).any(|i| segments_meet_2d(p, q, t[i], t[(i + 1) % 3]))
}

/// Whether the closed segment `p q` meets the closed proper triangle `t` (exact).
fn segment_meets_triangle(p: P3, q: P3, t: [P3; 3]) -> bool {
    let sp = sign(orient3d(t[0], t[1], t[2], p));
    let sq = sign(orient3d(t[0], t[1], t[2], q));
    if sp * sq > 0 {
        return false;
    }
    if sp == 0 && sq == 0 {
        let Some((k, s)) = projection(t[0], t[1], t[2]) else { return false };
        let t2 = [proj(k, t[0]), proj(k, t[1]), proj(k, t[2])];
        return segment_meets_triangle_2d(proj(k, p), proj(k, q), t2, s);
    }
    // The segment reaches the plane; its line pierces the closed triangle iff the orientations
    // of the line with the three edges have no opposite strict signs.
    let s = [0, 1, 2].map(|i| sign(orient3d(p, q, t[i], t[(i + 1) % 3])));
    !(s.contains(&1) && s.contains(&-1))
}

/// Whether two closed proper triangles have a point in common (exact).
fn triangles_meet(a: [P3; 3], b: [P3; 3]) -> bool {
    let sb = b.map(|p| sign(orient3d(a[0], a[1], a[2], p)));
    if sb.iter().all(|&s| s > 0) || sb.iter().all(|&s| s < 0) {
        return false;
    }
    let sa = a.map(|p| sign(orient3d(b[0], b[1], b[2], p)));
    if sa.iter().all(|&s| s > 0) || sa.iter().all(|&s| s < 0) {
        return false;
    }
    if sb.iter().all(|&s| s == 0) {
        let Some((k, s)) = projection(a[0], a[1], a[2]) else { return false };
        let a2 = a.map(|p| proj(k, p));
        let b2 = b.map(|p| proj(k, p));
        let sb2 = sign(orient2d(b2[0], b2[1], b2[2]));
        return (0..3).any(|i| segment_meets_triangle_2d(a2[i], a2[(i + 1) % 3], b2, sb2))
            || in_triangle_2d(b2[0], a2, s);
    }
    (0..3).any(|i| segment_meets_triangle(a[i], a[(i + 1) % 3], b))
        || (0..3).any(|i| segment_meets_triangle(b[i], b[(i + 1) % 3], a))
}

/// How two triangles of a surface conflict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Conflict {
    /// No shared vertex, a common point.
    Meet,
    /// One shared vertex, and another common point.
    AtVertex(u32),
    /// A shared edge, coplanar, apexes on the same side.
    Folded(u32, u32),
    /// The same three vertices.
    Duplicate,
}

fn conflict(vertices: &[f64], t: [u32; 3], u: [u32; 3]) -> Option<Conflict> {
    let p = |i: u32| point(vertices, i);
    let shared: Vec<usize> = (0..3).filter(|&i| u.contains(&t[i])).collect();
    match shared.len() {
        0 => triangles_meet(t.map(p), u.map(p)).then_some(Conflict::Meet),
        1 => {
            let v = t[shared[0]];
            let i = shared[0];
            let j = u.iter().position(|&x| x == v).expect("shared");
            let (a, b) = (p(t[(i + 1) % 3]), p(t[(i + 2) % 3]));
            let (c, d) = (p(u[(j + 1) % 3]), p(u[(j + 2) % 3]));
            (segment_meets_triangle(a, b, u.map(p)) || segment_meets_triangle(c, d, t.map(p)))
                .then_some(Conflict::AtVertex(v))
        }
        2 => {
            let (ku, kw) = (t[shared[0]], t[shared[1]]);
            let apex_t = *t.iter().find(|x| **x != ku && **x != kw).expect("apex");
            let apex_u = *u.iter().find(|x| **x != ku && **x != kw).expect("apex");
            let (a, b, c, d) = (p(ku), p(kw), p(apex_t), p(apex_u));
            if orient3d(a, b, c, d) != 0.0 {
                return None;
            }
            let (k, s) = projection(a, b, c)?;
            let sd = sign(orient2d(proj(k, a), proj(k, b), proj(k, d)));
            (sd == s).then_some(Conflict::Folded(ku.min(kw), ku.max(kw)))
        }
        _ => Some(Conflict::Duplicate),
    }
}

/// The first pair of conflicting triangles, by a sweep over bounding boxes.
fn first_conflict(vertices: &[f64], tris: &[[u32; 3]]) -> Option<(usize, usize, Conflict)> {
    let boxes: Vec<(P3, P3)> = tris
        .iter()
        .map(|t| {
            let (a, b, c) = (point(vertices, t[0]), point(vertices, t[1]), point(vertices, t[2]));
            let lo = [0, 1, 2].map(|k| a[k].min(b[k]).min(c[k]));
            let hi = [0, 1, 2].map(|k| a[k].max(b[k]).max(c[k]));
            (lo, hi)
        })
        .collect();
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for (l, h) in &boxes {
        for k in 0..3 {
            lo[k] = lo[k].min(l[k]);
            hi[k] = hi[k].max(h[k]);
        }
    }
    let axis = (0..3).max_by(|&i, &j| (hi[i] - lo[i]).total_cmp(&(hi[j] - lo[j]))).unwrap_or(0);
    let (o1, o2) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut order: Vec<u32> = (0..tris.len() as u32).collect();
    order.sort_unstable_by(|&i, &j| boxes[i as usize].0[axis].total_cmp(&boxes[j as usize].0[axis]));
    let mut active: Vec<u32> = Vec::new();
    let mut found: Option<(usize, usize, Conflict)> = None;
    for &t in &order {
        let (tl, th) = boxes[t as usize];
        active.retain(|&s| boxes[s as usize].1[axis] >= tl[axis]);
        for &s in &active {
            let (sl, sh) = boxes[s as usize];
            if sl[o1] > th[o1] || sh[o1] < tl[o1] || sl[o2] > th[o2] || sh[o2] < tl[o2] {
                continue;
            }
            if let Some(c) = conflict(vertices, tris[s as usize], tris[t as usize]) {
                let pair = (s.min(t) as usize, s.max(t) as usize, c);
                // Report the pair with the smallest ids among those of this sweep step.
                if found.map_or(true, |f| (pair.0, pair.1) < (f.0, f.1)) {
                    found = Some(pair);
                }
            }
        }
        if found.is_some() {
            return found;
        }
        active.push(t);
    }
    None
}

/// The vertex with the most fans, if some vertex has more than one (for a surface whose edges
/// are manifold and consistently oriented).
fn pinched_vertex(tris: &[[u32; 3]]) -> Option<(u32, usize)> {
    // Link edges (vertex, from, to) of every corner.
    let mut link: Vec<(u32, u32, u32)> = Vec::with_capacity(3 * tris.len());
    for t in tris {
        for k in 0..3 {
            link.push((t[k], t[(k + 1) % 3], t[(k + 2) % 3]));
        }
    }
    link.sort_unstable();
    let mut visited = Vec::new();
    let mut i = 0;
    while i < link.len() {
        let v = link[i].0;
        let mut j = i;
        while j < link.len() && link[j].0 == v {
            j += 1;
        }
        let group = &link[i..j];
        visited.clear();
        visited.resize(group.len(), false);
        let mut fans = 0;
        for start in 0..group.len() {
            if visited[start] {
                continue;
            }
            fans += 1;
            let mut at = start;
            loop {
                visited[at] = true;
                match group.binary_search_by_key(&group[at].2, |e| e.1) {
                    Ok(k) if !visited[k] => at = k,
                    _ => break,
                }
            }
        }
        if fans > 1 {
            return Some((v, fans));
        }
        i = j;
    }
    None
}

/// The directed edges of the triangles as (smaller id, larger id, from, triangle), sorted: the
/// two sides of an undirected edge are next to each other.
fn directed_edges(tris: &[[u32; 3]]) -> Vec<(u32, u32, u32, u32)> {
    let mut directed: Vec<(u32, u32, u32, u32)> = Vec::with_capacity(3 * tris.len());
    for (t, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            directed.push((a.min(b), a.max(b), a, t as u32));
        }
    }
    directed.sort_unstable();
    directed
}

/// Whether two entries of [`directed_edges`] are sides of the same undirected edge.
fn same_edge(x: &(u32, u32, u32, u32), y: &(u32, u32, u32, u32)) -> bool {
    x.0 == y.0 && x.1 == y.1
}

/// The error naming the first edge or vertex that keeps the triangles from being a closed
/// oriented 2-manifold.
fn manifold_error(tris: &[[u32; 3]], report: &ManifoldReport) -> Error {
    let directed = directed_edges(tris);
    let mut open = None;
    let mut flipped = None;
    for g in directed.chunk_by(same_edge) {
        let (a, b) = (g[0].0, g[0].1);
        match g.len() {
            1 => {
                open.get_or_insert((a, b, g[0].3));
            }
            2 if g[0].2 == g[1].2 => {
                let to = if g[0].2 == a { b } else { a };
                flipped.get_or_insert((g[0].2, to, g[0].3, g[1].3));
            }
            2 => {}
            k => {
                let list: Vec<String> = g.iter().take(8).map(|e| e.3.to_string()).collect();
                return invalid(format!(
                    "non-manifold edge ({a}, {b}): it belongs to {k} triangles ({}); a closed 2-manifold has exactly \
                     two at each edge ({} such edges)",
                    list.join(", "),
                    report.non_manifold_edges
                ));
            }
        }
    }
    if let Some((a, b, t)) = open {
        return invalid(format!(
            "the surface is not closed: edge ({a}, {b}) belongs to triangle {t} only ({} boundary loop(s), a hole)",
            report.boundary_loops.len()
        ));
    }
    if let Some((a, b, t, u)) = flipped {
        return invalid(format!(
            "triangles {t} and {u} both traverse edge {a} -> {b}: inconsistent orientation (a flipped face; {} \
             misoriented edges)",
            report.misoriented_edges
        ));
    }
    if let Some((v, fans)) = pinched_vertex(tris) {
        return invalid(format!(
            "non-manifold vertex {v}: its triangles form {fans} separate fans (surfaces touching at a vertex)"
        ));
    }
    invalid(format!("not a closed oriented 2-manifold: {report:?}"))
}

impl Polyhedron {
    /// Checks a triangle surface as the boundary of a solid (see the [module docs](self)) and
    /// returns it as a polyhedron, or an error naming the first problem and the ids involved.
    pub fn validated(vertices: &[f64], triangles: &[u32]) -> Result<Polyhedron> {
        if vertices.len() % 3 != 0 {
            return Err(Error::OddLength { argument: "vertices", len: vertices.len(), dim: 3 });
        }
        if triangles.len() % 3 != 0 {
            return Err(Error::OddLength { argument: "triangles", len: triangles.len(), dim: 3 });
        }
        for (index, &value) in vertices.iter().enumerate() {
            check_coordinate("vertices", index, value)?;
        }
        let n = vertices.len() / 3;
        if triangles.is_empty() {
            return Err(invalid("no triangles: a polyhedron has at least four".into()));
        }
        if let Some((k, &id)) = triangles.iter().enumerate().find(|(_, &id)| id as usize >= n) {
            return Err(invalid(format!(
                "triangle {} (triangles[{k}]) uses vertex {id}, out of range: there are {n} vertices",
                k / 3
            )));
        }
        let tris: Vec<[u32; 3]> = triangles.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        for (t, &[a, b, c]) in tris.iter().enumerate() {
            if a == b || b == c || a == c {
                let v = if a == b || a == c { a } else { b };
                return Err(invalid(format!("triangle {t} ({a} {b} {c}) repeats vertex {v}: a degenerate triangle")));
            }
        }
        let mut used = vec![false; n];
        tris.iter().flatten().for_each(|&v| used[v as usize] = true);
        if let Some(v) = used.iter().position(|&u| !u) {
            return Err(Error::InvalidArgument {
                argument: "vertices",
                message: format!("vertex {v} is used by no triangle: a mesher input must not carry unused vertices"),
            });
        }
        for (t, &[a, b, c]) in tris.iter().enumerate() {
            if projection(point(vertices, a), point(vertices, b), point(vertices, c)).is_none() {
                return Err(invalid(format!(
                    "triangle {t} ({a} {b} {c}) is degenerate: its three vertices are collinear (zero area)"
                )));
            }
        }
        let report = manifold::check(n, triangles);
        if !report.is_closed_manifold() {
            return Err(manifold_error(&tris, &report));
        }
        if let Some((s, t, c)) = first_conflict(vertices, &tris) {
            let (ts, tt) = (tris[s], tris[t]);
            let names =
                format!("triangles {s} ({} {} {}) and {t} ({} {} {})", ts[0], ts[1], ts[2], tt[0], tt[1], tt[2]);
            return Err(invalid(match c {
                Conflict::Meet => format!("self-intersection: {names} intersect (or touch)"),
                Conflict::AtVertex(v) => {
                    format!("self-intersection: {names} share vertex {v} and also intersect elsewhere")
                }
                Conflict::Folded(a, b) => format!(
                    "self-intersection: {names} share edge ({a}, {b}) and are folded onto each other (coplanar, on \
                     the same side of the edge)"
                ),
                Conflict::Duplicate => format!("self-intersection: {names} are the same triangle (duplicate)"),
            }));
        }
        let poly = Polyhedron { vertices: vertices.to_vec(), triangles: triangles.to_vec() };
        let volume = poly.volume();
        if volume < 0.0 {
            return Err(invalid(format!(
                "the faces are oriented inward (signed volume {volume} < 0): reverse every triangle"
            )));
        }
        if volume.is_nan() || volume == 0.0 {
            return Err(invalid(format!("the surface encloses no volume (signed volume {volume})")));
        }
        Ok(poly)
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.vertices.len() / 3
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len() / 3
    }

    /// The enclosed volume (positive for outward faces), by the divergence theorem about the
    /// bounding box centre (for accuracy far from the origin).
    pub fn volume(&self) -> f64 {
        let (lo, hi) = self.bounding_box();
        let c = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        let p = |i: u32| sub(point(&self.vertices, i), c);
        self.triangles.chunks_exact(3).map(|t| dot(p(t[0]), cross(p(t[1]), p(t[2])))).sum::<f64>() / 6.0
    }

    /// The smallest and largest coordinates of the vertices (zeros when there are none).
    pub fn bounding_box(&self) -> ([f64; 3], [f64; 3]) {
        if self.vertices.len() < 3 {
            return ([0.0; 3], [0.0; 3]);
        }
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in self.vertices.chunks_exact(3) {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        (lo, hi)
    }

    /// The creases a mesher must keep: the edges whose interior dihedral angle (degrees, measured
    /// inside the solid, in `(0, 360)`) is below `angle_degrees` or above `360 - angle_degrees`.
    /// Each edge once, `[smaller id, larger id]`, sorted.
    ///
    /// At an edge traversed `u -> w` by the triangle of outward normal `n1` (and `w -> u` by the one
    /// of normal `n2`), the normals turn by `phi = atan2((n1 x n2) . e, n1 . n2)` around the unit
    /// direction `e` of `u -> w`; the interior angle is `180 - phi` degrees (90 at a cube's edge,
    /// 180 on a flat edge, above 180 at a reflex edge). Edges not shared by exactly two opposite
    /// triangles are skipped.
    pub fn sharp_edges(&self, angle_degrees: f64) -> Vec<[u32; 2]> {
        let tris: Vec<[u32; 3]> = self.triangles.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        let p = |i: u32| point(&self.vertices, i);
        let normal = |t: [u32; 3]| cross(sub(p(t[1]), p(t[0])), sub(p(t[2]), p(t[0])));
        let directed = directed_edges(&tris);
        let mut out = Vec::new();
        for g in directed.chunk_by(same_edge) {
            if g.len() == 2 && g[0].2 != g[1].2 {
                let (lo, hi) = (g[0].0, g[0].1);
                // g[0] traverses lo -> hi when its from is lo.
                let (first, second) = if g[0].2 == lo { (g[0].3, g[1].3) } else { (g[1].3, g[0].3) };
                let e = sub(p(hi), p(lo));
                let (n1, n2) = (normal(tris[first as usize]), normal(tris[second as usize]));
                let y = dot(cross(n1, n2), e) / dot(e, e).sqrt();
                let phi = crate::kernel::geometry::degrees(crate::kernel::geometry::atan2_portable(y, dot(n1, n2)));
                let interior = 180.0 - phi;
                if interior < angle_degrees || interior > 360.0 - angle_degrees {
                    out.push([lo, hi]);
                }
            }
        }
        out
    }

    /// [`manifold::check`] of the triangles.
    pub fn report(&self) -> ManifoldReport {
        manifold::check(self.vertex_count(), &self.triangles)
    }
}

/// Splits quads `a b c d` (counter-clockwise from outside) into two triangles each.
fn quads(qs: &[[u32; 4]]) -> Vec<u32> {
    qs.iter().flat_map(|q| [q[0], q[1], q[2], q[0], q[2], q[3]]).collect()
}

/// The sharp edges ([`Polyhedron::sharp_edges`]) of the closed surface `vertices`, `triangles`,
/// validated first as [`Polyhedron::validated`] validates it; `angle_degrees` in [0, 180].
///
/// # Errors
/// Those of [`Polyhedron::validated`]; [`Error::InvalidArgument`] naming `angle`.
pub fn surface_sharp_edges(vertices: &[f64], triangles: &[u32], angle_degrees: f64) -> Result<Vec<[u32; 2]>> {
    if !(angle_degrees.is_finite() && (0.0..=180.0).contains(&angle_degrees)) {
        return Err(Error::InvalidArgument {
            argument: "angle",
            message: format!("{angle_degrees}: expected degrees in [0, 180]"),
        });
    }
    Ok(Polyhedron::validated(vertices, triangles)?.sharp_edges(angle_degrees))
}

/// The most subdivisions of a [`named`] icosphere (`20 * 4^7 = 327 680` triangles).
pub const MAX_SUBDIVISIONS: u32 = 7;
/// The most quads of a [`named`] torus (`2^20`, two triangles each).
pub const MAX_TORUS_QUADS: usize = 1 << 20;

/// One of the test domains by name, its parameters checked, validated: `kind` "cube" (`params`
/// [size]), "octahedron" [radius], "icosphere" [radius, subdivisions], "torus" [majorRadius,
/// minorRadius, majorSegments, minorSegments] or "wedge" [angle in degrees, in (0, 180)].
///
/// # Errors
/// [`Error::InvalidArgument`] naming `kind`, `params` (the count) or `params.<name>`.
///
/// ```
/// let torus = crustmesh::polyhedron::named("torus", &[2.0, 0.5, 12.0, 6.0])?;
/// assert_eq!(torus.triangle_count(), 2 * 12 * 6);
/// assert!(crustmesh::polyhedron::named("torus", &[0.5, 2.0, 12.0, 6.0]).is_err());
/// # Ok::<(), crustmesh::Error>(())
/// ```
pub fn named(kind: &str, params: &[f64]) -> Result<Polyhedron> {
    fn bad<T>(argument: &'static str, message: String) -> Result<T> {
        Err(Error::InvalidArgument { argument, message })
    }
    let count = match kind {
        "cube" | "octahedron" | "wedge" => 1,
        "icosphere" => 2,
        "torus" => 4,
        other => {
            return bad(
                "kind",
                format!("{other:?}: expected \"cube\", \"octahedron\", \"icosphere\", \"torus\" or \"wedge\""),
            )
        }
    };
    if params.len() != count {
        return bad("params", format!("{} values for {kind}: expected {count}", params.len()));
    }
    let positive = |v: f64, name: &'static str| -> Result<f64> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            bad(name, format!("{v}: expected a positive number"))
        }
    };
    let whole = |v: f64, name: &'static str, lo: f64, hi: f64| -> Result<f64> {
        if v.is_finite() && v.fract() == 0.0 && (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            bad(name, format!("{v}: expected an integer from {lo} to {hi}"))
        }
    };
    let p = match kind {
        "cube" => cube(positive(params[0], "params.size")?),
        "octahedron" => octahedron(positive(params[0], "params.radius")?),
        "icosphere" => icosphere(
            positive(params[0], "params.radius")?,
            whole(params[1], "params.subdivisions", 0.0, MAX_SUBDIVISIONS as f64)? as u32,
        ),
        "torus" => {
            let (big, small) = (positive(params[0], "params.majorRadius")?, positive(params[1], "params.minorRadius")?);
            if small >= big {
                return bad("params.minorRadius", format!("{small}: expected less than majorRadius ({big})"));
            }
            let most = (MAX_TORUS_QUADS / 3) as f64;
            let nu = whole(params[2], "params.majorSegments", 3.0, most)?;
            let nv = whole(params[3], "params.minorSegments", 3.0, most)?;
            if nu * nv > MAX_TORUS_QUADS as f64 {
                return bad(
                    "params",
                    format!("majorSegments * minorSegments = {}: expected at most {MAX_TORUS_QUADS}", nu * nv),
                );
            }
            torus(big, small, nu as usize, nv as usize)
        }
        _ => {
            let a = params[0];
            if !(a.is_finite() && a > 0.0 && a < 180.0) {
                return bad("params.angle", format!("{a}: expected degrees in (0, 180)"));
            }
            wedge(a)
        }
    };
    Polyhedron::validated(&p.vertices, &p.triangles)
}

/// The cube `[0, size]^3`: 8 vertices, 12 triangles, outward.
pub fn cube(size: f64) -> Polyhedron {
    let mut vertices = Vec::with_capacity(24);
    for i in 0..8 {
        vertices.extend([(i & 1) as f64 * size, ((i >> 1) & 1) as f64 * size, ((i >> 2) & 1) as f64 * size]);
    }
    let faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    Polyhedron { vertices, triangles: quads(&faces) }
}

/// Orients each triangle so its normal points away from the origin (for convex surfaces around it).
fn orient_from_origin(vertices: &[f64], triangles: &mut [u32]) {
    for t in triangles.chunks_exact_mut(3) {
        let (a, b, c) = (point(vertices, t[0]), point(vertices, t[1]), point(vertices, t[2]));
        let n = cross(sub(b, a), sub(c, a));
        if dot(n, [a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]]) < 0.0 {
            t.swap(1, 2);
        }
    }
}

/// The regular octahedron with vertices at distance `r` from the origin on the axes.
pub fn octahedron(r: f64) -> Polyhedron {
    let vertices = vec![r, 0.0, 0.0, -r, 0.0, 0.0, 0.0, r, 0.0, 0.0, -r, 0.0, 0.0, 0.0, r, 0.0, 0.0, -r];
    let mut triangles = Vec::with_capacity(24);
    for x in [0, 1] {
        for y in [2, 3] {
            for z in [4, 5] {
                triangles.extend([x, y, z]);
            }
        }
    }
    orient_from_origin(&vertices, &mut triangles);
    Polyhedron { vertices, triangles }
}

/// The icosahedron inscribed in the sphere of `radius` about the origin, each triangle split into
/// four `subdivisions` times, new vertices pushed onto the sphere: `20 * 4^subdivisions`
/// triangles.
pub fn icosphere(radius: f64, subdivisions: u32) -> Polyhedron {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let base = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let on_sphere = |p: P3| {
        let s = radius / dot(p, p).sqrt();
        [p[0] * s, p[1] * s, p[2] * s]
    };
    let mut vertices: Vec<f64> = base.iter().flat_map(|&p| on_sphere(p)).collect();
    let mut triangles: Vec<u32> = vec![
        0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3,
        4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1,
    ];
    orient_from_origin(&vertices, &mut triangles);
    for _ in 0..subdivisions {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::with_capacity(triangles.len() / 2);
        let mut next = Vec::with_capacity(4 * triangles.len());
        for tri in triangles.chunks_exact(3) {
            let mut m = [0u32; 3];
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                m[k] = *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                    let (pa, pb) = (point(&vertices, a), point(&vertices, b));
                    vertices.extend(on_sphere([pa[0] + pb[0], pa[1] + pb[1], pa[2] + pb[2]]));
                    (vertices.len() / 3 - 1) as u32
                });
            }
            let [a, b, c] = [tri[0], tri[1], tri[2]];
            next.extend([a, m[0], m[2], b, m[1], m[0], c, m[2], m[1], m[0], m[1], m[2]]);
        }
        triangles = next;
    }
    Polyhedron { vertices, triangles }
}

/// The torus about the z axis with major radius `big_r` and minor radius `small_r` (below
/// `big_r`), `n_major` by `n_minor` quads (each at least 3), two triangles each.
pub fn torus(big_r: f64, small_r: f64, n_major: usize, n_minor: usize) -> Polyhedron {
    let (nu, nv) = (n_major.max(3), n_minor.max(3));
    let mut vertices = Vec::with_capacity(3 * nu * nv);
    for i in 0..nu {
        let u = std::f64::consts::TAU * i as f64 / nu as f64;
        for j in 0..nv {
            let v = std::f64::consts::TAU * j as f64 / nv as f64;
            let w = big_r + small_r * v.cos();
            vertices.extend([w * u.cos(), w * u.sin(), small_r * v.sin()]);
        }
    }
    let id = |i: usize, j: usize| ((i % nu) * nv + j % nv) as u32;
    let mut qs = Vec::with_capacity(nu * nv);
    for i in 0..nu {
        for j in 0..nv {
            // Increasing u then increasing v: counter-clockwise seen from outside.
            qs.push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Polyhedron { vertices, triangles: quads(&qs) }
}

/// A triangular prism with one sharp edge: its cross-section (in the x, z plane) has the corners
/// `(0, 0)`, `(1, 0)` and `(cos a, sin a)` for `a = angle_degrees` (in `(0, 180)`), extruded along
/// `y` from 0 to 1. The edge from vertex 0 to vertex 3 (along the y axis) has the interior dihedral
/// angle `a`, the other two long edges `(180 - a) / 2`, the end edges 90.
pub fn wedge(angle_degrees: f64) -> Polyhedron {
    let a = angle_degrees.to_radians();
    let section = [[0.0, 0.0], [1.0, 0.0], [a.cos(), a.sin()]];
    let mut vertices = Vec::with_capacity(18);
    for y in [0.0, 1.0] {
        for s in section {
            vertices.extend([s[0], y, s[1]]);
        }
    }
    // Caps 0 1 2 and 3 5 4; the side at cap edge k -> k+1 traverses it backwards.
    let mut triangles = vec![0, 1, 2, 3, 5, 4];
    for k in 0..3u32 {
        let (a, b) = (k, (k + 1) % 3);
        triangles.extend([b, a, a + 3, b, a + 3, b + 3]);
    }
    let poly = Polyhedron { vertices, triangles };
    if poly.volume() < 0.0 {
        let triangles = poly.triangles.chunks_exact(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
        return Polyhedron { vertices: poly.vertices, triangles };
    }
    poly
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_triangle_cases() {
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        // Crossing, missing, touching at a vertex, lying in the plane inside, in the plane outside.
        assert!(segment_meets_triangle([0.2, 0.2, -1.0], [0.2, 0.2, 1.0], t));
        assert!(!segment_meets_triangle([0.8, 0.8, -1.0], [0.8, 0.8, 1.0], t));
        assert!(segment_meets_triangle([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], t));
        assert!(segment_meets_triangle([0.1, 0.1, 0.0], [0.2, 0.1, 0.0], t));
        assert!(!segment_meets_triangle([2.0, 2.0, 0.0], [3.0, 2.0, 0.0], t));
        assert!(segment_meets_triangle([-1.0, 0.5, 0.0], [2.0, 0.5, 0.0], t));
        // A vertical triangle: the (x, y) projection is degenerate, another one is used.
        let v = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(segment_meets_triangle([0.2, 0.0, 0.2], [0.3, 0.0, 0.1], v));
        assert!(!segment_meets_triangle([0.8, 0.0, 0.8], [0.9, 0.0, 0.9], v));
    }

    #[test]
    fn coplanar_triangles() {
        let a = [[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [0.0, 4.0, 0.0]];
        let inside = [[0.5, 0.5, 0.0], [1.0, 0.5, 0.0], [0.5, 1.0, 0.0]];
        let apart = [[5.0, 5.0, 0.0], [6.0, 5.0, 0.0], [5.0, 6.0, 0.0]];
        assert!(triangles_meet(a, inside));
        assert!(triangles_meet(inside, a));
        assert!(!triangles_meet(a, apart));
    }

    fn conflict_of(points: &[P3], t: [u32; 3], u: [u32; 3]) -> Option<Conflict> {
        let flat: Vec<f64> = points.iter().flatten().copied().collect();
        conflict(&flat, t, u)
    }

    #[test]
    fn shared_vertex_and_edge_cases() {
        // 0 is the shared vertex; triangle (0 1 2) in the plane z = 0.
        let pts = [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 2.0, 0.0],
            [0.5, 0.5, -1.0],
            [0.5, 0.5, 1.0],
            [-1.0, 0.0, 1.0],
            [0.0, -1.0, 1.0],
            [1.0, 0.1, 0.0],
            [0.1, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 5.0],
        ];
        let t = [0, 1, 2];
        assert_eq!(conflict_of(&pts, t, [0, 3, 4]), Some(Conflict::AtVertex(0))); // 3-4 pierces t
        assert_eq!(conflict_of(&pts, [0, 3, 4], t), Some(Conflict::AtVertex(0)));
        assert_eq!(conflict_of(&pts, t, [0, 5, 6]), None);
        assert_eq!(conflict_of(&pts, t, [0, 7, 8]), Some(Conflict::AtVertex(0))); // coplanar, inside
        assert_eq!(conflict_of(&pts, t, [0, 9, 10]), None); // coplanar, opposite quadrant
        assert_eq!(conflict_of(&pts, t, [0, 11, 10]), Some(Conflict::AtVertex(0))); // along edge 0-1
                                                                                    // Shared edge (0, 1): non-coplanar, coplanar on the other side, coplanar folded.
        assert_eq!(conflict_of(&pts, t, [1, 0, 12]), None);
        assert_eq!(conflict_of(&pts, t, [1, 0, 10]), None);
        assert_eq!(conflict_of(&pts, t, [1, 0, 7]), Some(Conflict::Folded(0, 1)));
        assert_eq!(conflict_of(&pts, t, [2, 1, 0]), Some(Conflict::Duplicate));
    }

    #[test]
    fn triangle_test_is_symmetric_and_invariant() {
        // Small integer coordinates make coplanar, collinear and touching configurations common.
        // The answer must not depend on the order of the triangles or their corners, on a cyclic
        // permutation of the axes (which changes the projections used), or on an exact translation
        // and scaling.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut coord = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 33) as f64 % 3.0
        };
        let (mut met, mut apart) = (0, 0);
        for _ in 0..20000 {
            let mut tri = || [[coord(), coord(), coord()], [coord(), coord(), coord()], [coord(), coord(), coord()]];
            let (a, b) = (tri(), tri());
            if projection(a[0], a[1], a[2]).is_none() || projection(b[0], b[1], b[2]).is_none() {
                continue;
            }
            let r = triangles_meet(a, b);
            if r {
                met += 1;
            } else {
                apart += 1;
            }
            assert_eq!(triangles_meet(b, a), r, "{a:?} {b:?}");
            assert_eq!(triangles_meet([a[1], a[2], a[0]], [b[0], b[2], b[1]]), r, "{a:?} {b:?}");
            let axes = |t: [P3; 3]| t.map(|p| [p[1], p[2], p[0]]);
            assert_eq!(triangles_meet(axes(a), axes(b)), r, "{a:?} {b:?}");
            let moved = |t: [P3; 3]| t.map(|p| p.map(|x| 4.0 * x - 7.0));
            assert_eq!(triangles_meet(moved(a), moved(b)), r, "{a:?} {b:?}");
            // A shared corner position means a common point.
            if a.iter().any(|p| b.contains(p)) {
                assert!(r, "{a:?} {b:?}");
            }
        }
        assert!(met > 1000 && apart > 1000, "{met} {apart}");
    }

    #[test]
    #[ignore = "timing: run with --release -- --ignored --nocapture"]
    fn timing_self_intersection() {
        for p in [icosphere(1.0, 6), torus(3.0, 1.0, 400, 125), icosphere(1.0, 7)] {
            let tris: Vec<[u32; 3]> = p.triangles.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
            let start = std::time::Instant::now();
            assert_eq!(first_conflict(&p.vertices, &tris), None);
            println!("{} triangles: self-intersection test in {:?}", tris.len(), start.elapsed());
        }
    }
}
