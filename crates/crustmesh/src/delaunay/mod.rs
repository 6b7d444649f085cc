//! The Delaunay triangulation of a planar point set, in Delaunator's flat data model.
//!
//! ```
//! use crustmesh::delaunay::triangulate;
//! // A unit square with its centre: four triangles around the centre.
//! let coords = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.5, 0.5];
//! let t = triangulate(&coords).unwrap();
//! assert_eq!(t.len(), 4);
//! assert_eq!(t.hull.len(), 4);
//! crustmesh::check::check_triangulation(&coords, &t).unwrap();
//! ```
//!
//! # The data model
//! Triangle `t` has vertices `triangles[3t], triangles[3t+1], triangles[3t+2]`, which are indices
//! into the input (point `i` is `coords[2i], coords[2i+1]`). Halfedge `e` goes from
//! `triangles[e]` to `triangles[next_halfedge(e)]`, belongs to triangle `e / 3`, and
//! `halfedges[e]` is the opposite halfedge in the adjacent triangle, or [`EMPTY`] (-1) on the hull.
//! `hull` lists the convex hull's vertices in the same rotational sense as the triangles.
//!
//! # Guarantees
//! - Every decision is made with exact predicates: the result is a true Delaunay triangulation of
//!   the distinct input points (no edge has a fourth point strictly inside a circumcircle), every
//!   triangle has positive area, and every distinct input point is a vertex, however close two
//!   points are.
//! - Triangles are counter-clockwise with y up ([`Orientation::CounterClockwise`], the convention
//!   of Triangle, CGAL and spade); [`Triangulation::reverse_orientation`] turns them into
//!   Delaunator's order, which the npm package returns.
//! - Exact duplicate points become one vertex: the smallest input index is used, the other copies
//!   appear in no triangle.
//! - Fewer than three distinct points, or all points on one line: no triangles, and `hull` lists the
//!   distinct points in order along the line (Delaunator's behaviour).
//! - The result is deterministic: the same input gives the same arrays, natively and in wasm.
//!
//! # Limitations
//! - Coordinates must be finite, with magnitudes in the exact predicates' range
//!   ([`crate::kernel::predicates::MIN_COORDINATE`], [`crate::kernel::predicates::MAX_COORDINATE`]), and at most
//!   [`MAX_POINTS`] points; otherwise an [`Error`] names the first offending value.
//! - Among cocircular points the choice of diagonals is whatever spade's insertion made; it is a
//!   valid Delaunay triangulation, not a canonical one.
//!
//! # References
//! Delaunator's data model (mapbox/delaunator); spade's incremental insertion on Shewchuk's
//! adaptive predicates, in the order of a Hilbert curve (Amenta, Choi and Rote's observation that
//! spatially sorted insertion makes incremental Delaunay fast in practice).

pub(crate) mod cdt;
pub mod check;
pub mod voronoi;

use crate::error::{Error, Result};
use crate::kernel::predicates::check_coords;
use spade::{DelaunayTriangulation, Point2, Triangulation as _};

/// The halfedge value for "no opposite halfedge" (a hull edge).
pub const EMPTY: i32 = -1;

/// The largest number of points accepted. Triangle and halfedge ids must fit in 32 bits, and a
/// 32-bit wasm module has at most 4 GiB of memory: about 200 bytes a point are needed while
/// triangulating, so ten million points is the documented limit.
pub const MAX_POINTS: usize = 10_000_000;

/// The rotational sense of the triangles of a [`Triangulation`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orientation {
    /// Counter-clockwise with y pointing up: `orient2d(a, b, c) > 0`. The Rust default.
    CounterClockwise,
    /// Delaunator's order, the reverse: counter-clockwise on a y-down screen. The npm default.
    Clockwise,
}

impl Orientation {
    /// A counter-clockwise triangle's vertices in this orientation: unchanged, or (clockwise) its
    /// second and third vertex swapped. Every mesh triangle the crate hands out in another
    /// orientation goes through here ([`crate::Mesh2D::oriented_triangles`], the refiner's
    /// [`crate::ruppert::Event::in_orientation`]).
    pub fn triangle(self, t: [u32; 3]) -> [u32; 3] {
        match self {
            Orientation::CounterClockwise => t,
            Orientation::Clockwise => [t[0], t[2], t[1]],
        }
    }

    /// The exact orientation of `a, b, c` in this sense: positive when they turn this way
    /// (counter-clockwise: [`crate::kernel::predicates::orient2d`]; clockwise, Delaunator's and npm
    /// `robust-predicates`' convention: its negation).
    pub fn orient2d(self, a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
        let d = crate::kernel::predicates::orient2d(a, b, c);
        match self {
            Orientation::CounterClockwise => d,
            Orientation::Clockwise => -d,
        }
    }
}

/// A Delaunay triangulation in Delaunator's flat data model. See the [module docs](self).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Triangulation {
    /// Three input point ids per triangle.
    pub triangles: Vec<u32>,
    /// The opposite halfedge of each halfedge, or [`EMPTY`] on the hull.
    pub halfedges: Vec<i32>,
    /// Convex hull vertex ids, in the triangles' rotational sense (for collinear input: in order
    /// along the line).
    pub hull: Vec<u32>,
    orientation: Orientation,
}

/// Next halfedge in the same triangle.
#[inline]
pub fn next_halfedge(e: usize) -> usize {
    if e % 3 == 2 {
        e - 2
    } else {
        e + 1
    }
}

/// Previous halfedge in the same triangle.
#[inline]
pub fn prev_halfedge(e: usize) -> usize {
    if e % 3 == 0 {
        e + 2
    } else {
        e - 1
    }
}

/// The triangle a halfedge belongs to.
#[inline]
pub fn triangle_of_edge(e: usize) -> usize {
    e / 3
}

use crate::kernel::order::{hilbert_order, scaffold_order};

/// Inserts the points one by one in [`scaffold_order`], each insertion starting its walk at the
/// previous point, and returns the triangulation with the input index of every vertex. (The
/// constrained triangulation of the meshing module uses [`brio_order`].)
///
/// Why not spade's `bulk_load` (a circle sweep): it is as fast on spread-out points but degrades
/// towards quadratic time when many points are collinear (points along segments, a polygon's
/// densified edges, medial-axis samples): 3.5 s against 0.3 s here for 128k such points, natively.
/// Along the Hilbert curve consecutive points are close, so each walk is short and each insertion is local:
/// O(n log n) for the sort, and about linear for the insertions on all inputs tried.
fn insert_in_order(coords: &[f64], order: Vec<u32>) -> Result<(DelaunayTriangulation<Point2<f64>>, Vec<u32>)> {
    let n = coords.len() / 2;
    let mut dt: DelaunayTriangulation<Point2<f64>> = DelaunayTriangulation::with_capacity(n, 3 * n, 2 * n);
    let mut ids = Vec::with_capacity(n);
    let mut hint = None;
    let spade_error =
        |e: spade::InsertionError| Error::InvalidArgument { argument: "coords", message: format!("{e:?}") };
    for i in order {
        let p = Point2::new(coords[2 * i as usize], coords[2 * i as usize + 1]);
        let before = dt.num_vertices();
        let handle = match hint {
            None => dt.insert(p),
            Some(h) => dt.insert_with_hint(p, h),
        }
        .map_err(spade_error)?;
        if dt.num_vertices() > before {
            ids.push(i);
        }
        hint = Some(handle);
    }
    Ok((dt, ids))
}

/// Triangulates the points `coords = [x0, y0, x1, y1, ...]`. See the [module docs](self) for the
/// guarantees. The input is only read.
///
/// # Errors
/// [`Error::OddLength`], [`Error::NonFinite`], [`Error::OutOfRange`], [`Error::TooManyPoints`].
pub fn triangulate(coords: &[f64]) -> Result<Triangulation> {
    triangulate_oriented(coords, Orientation::CounterClockwise)
}

/// [`triangulate`] with the triangles built directly in the given [`Orientation`] (the npm package
/// asks for [`Orientation::Clockwise`], Delaunator's order, at no extra cost).
pub fn triangulate_oriented(coords: &[f64], orientation: Orientation) -> Result<Triangulation> {
    triangulate_in_order(coords, orientation, scaffold_order)
}

/// [`triangulate`] inserting in the plain Hilbert order. 3D meshing's facet triangulations use it:
/// among cocircular points (a cube's faces) its diagonals are the ones boundary recovery was
/// tuned with, and another choice, as valid, makes subfaces the tetrahedralization lacks.
pub(crate) fn triangulate_hilbert(coords: &[f64]) -> Result<Triangulation> {
    triangulate_in_order(coords, Orientation::CounterClockwise, hilbert_order)
}

fn triangulate_in_order(
    coords: &[f64],
    orientation: Orientation,
    order: fn(&[f64]) -> Vec<u32>,
) -> Result<Triangulation> {
    check_coords("coords", coords, 2)?;
    let n = coords.len() / 2;
    if n > MAX_POINTS {
        return Err(Error::TooManyPoints { count: n, limit: MAX_POINTS });
    }
    let (dt, mut ids) = insert_in_order(coords, order(coords))?;
    if ids.len() < n {
        smallest_duplicate_ids(coords, &mut ids);
    }

    if dt.num_inner_faces() == 0 {
        return Ok(Triangulation {
            triangles: Vec::new(),
            halfedges: Vec::new(),
            hull: collinear_hull(coords),
            orientation,
        });
    }

    let (triangles, halfedges) = flat_arrays(&dt, &ids, orientation);
    let mut hull = hull_ccw(&dt, &ids);
    if orientation == Orientation::Clockwise {
        hull.reverse();
    }
    Ok(Triangulation { triangles, halfedges, hull, orientation })
}

/// Builds `triangles` and `halfedges` from spade's edge structure in one sequential pass over its
/// directed edges, in the requested orientation.
///
/// Spade numbers inner faces 1..=F (face 0 is the outer face; insertions never delete faces),
/// so face `f` becomes triangle `f - 1`. Within a face, each directed edge `d` knows its `next` and
/// `prev` in its own entry, so its slot in the triangle is decided locally: counting from the
/// face's smallest directed-edge index `m`, counter-clockwise layouts follow `next` from `m`,
/// clockwise (Delaunator) layouts follow `prev`. The twin `d ^ 1` is stored beside `d`, so its
/// face and slot are local too. No lookup table, no hash map, no random reads of spade's arrays:
/// the conversion costs a small fraction of the triangulation.
fn flat_arrays(dt: &DelaunayTriangulation<Point2<f64>>, ids: &[u32], orientation: Orientation) -> (Vec<u32>, Vec<i32>) {
    let len = 3 * dt.num_inner_faces();
    let mut triangles = vec![0u32; len];
    let mut halfedges = vec![EMPTY; len];
    let ccw = orientation == Orientation::CounterClockwise;
    // Slot of directed edge `d` (with neighbours `next`, `prev` in its face) in its triangle.
    let slot = |d: usize, next: usize, prev: usize| -> usize {
        let m = d.min(next).min(prev);
        let (ahead, behind) = if ccw { (prev, next) } else { (next, prev) };
        if d == m {
            0
        } else if ahead == m {
            1
        } else {
            debug_assert_eq!(behind, m);
            2
        }
    };
    for edge in dt.directed_edges() {
        let face = edge.face().fix().index();
        if face == 0 {
            continue; // the outer face: its edges are the hull's
        }
        let d = edge.fix().index();
        let (next, prev) = (edge.next(), edge.prev());
        let h = 3 * (face - 1) + slot(d, next.fix().index(), prev.fix().index());
        let twin = edge.rev();
        // Counter-clockwise, slot h holds d's origin; clockwise, the halfedge at h runs the other
        // way along the same edge, so it starts at d's destination (the twin's origin).
        let from = if ccw { edge.from() } else { twin.from() };
        triangles[h] = ids[from.fix().index()];
        let twin_face = twin.face().fix().index();
        if twin_face != 0 {
            let t = twin.fix().index();
            halfedges[h] = (3 * (twin_face - 1) + slot(t, twin.next().fix().index(), twin.prev().fix().index())) as i32;
        }
    }
    (triangles, halfedges)
}

/// The hull counter-clockwise: the outer face's boundary walked backwards.
fn hull_ccw(dt: &DelaunayTriangulation<Point2<f64>>, ids: &[u32]) -> Vec<u32> {
    let mut hull = Vec::new();
    let Some(start) = dt.outer_face().adjacent_edge() else {
        return hull;
    };
    let mut edge = start;
    loop {
        hull.push(ids[edge.from().fix().index()]);
        edge = edge.prev();
        if edge == start {
            break;
        }
    }
    // Walking `prev` from `start` visits start.from, then the vertex before it on the outer face
    // boundary (which runs clockwise): that is counter-clockwise order already.
    hull
}

/// Replaces each merged vertex's id by the smallest input index at its position, so the result
/// does not depend on the order in which spade met the copies. Runs only when duplicates exist.
fn smallest_duplicate_ids(coords: &[f64], ids: &mut [u32]) {
    let n = coords.len() / 2;
    // `+ 0.0` turns -0 into 0: total_cmp orders -0 before 0, so copies (0, y) and (-0, y) could be
    // sorted apart, with (0, y') for y' < y between them, and the grouping by `==` below then split
    // them into two groups (fuzzing found the merged vertex mapped to neither copy's group).
    let key = |i: u32| (coords[2 * i as usize] + 0.0, coords[2 * i as usize + 1] + 0.0);
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by(|&a, &b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1)).then(a.cmp(&b))
    });
    // smallest[i] = smallest index with the same position as i
    let mut smallest = vec![0u32; n];
    let mut group_min = order[0];
    for w in 0..n {
        let i = order[w];
        if w > 0 && key(order[w - 1]) != key(i) {
            group_min = i;
        }
        smallest[i as usize] = group_min;
    }
    for id in ids.iter_mut() {
        *id = smallest[*id as usize];
    }
}

/// Delaunator's answer for input without triangles: the distinct points sorted along the line,
/// smallest index first among equal points.
///
/// Delaunator sorts by the x offset from the first point (the y offset where x is constant); that
/// offset is rounded, so distinct points can get the same key and one of them was dropped (fuzzing
/// found x = 0 and x = 3.9e-34 both at offset 8 from x = -8). Along a line that is not vertical
/// the x coordinates increase, along a vertical one the y coordinates: the same order is the
/// lexicographic order of the exact coordinates (-0 and 0 are one point), with no rounding.
fn collinear_hull(coords: &[f64]) -> Vec<u32> {
    let n = coords.len() / 2;
    // `+ 0.0` turns -0 into 0; the coordinates are finite (checked), so total_cmp is the usual order.
    let key = |i: u32| (coords[2 * i as usize] + 0.0, coords[2 * i as usize + 1] + 0.0);
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_by(|&a, &b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1)).then(a.cmp(&b))
    });
    order.dedup_by(|later, earlier| key(*later) == key(*earlier));
    order
}

impl Triangulation {
    /// Rebuilds a triangulation of `n` points from its arrays (for example, arrays that went to
    /// JavaScript and came back). The structure is validated, so that nothing built on it can index
    /// out of bounds: shapes, ids below `n`, halfedges in range and symmetric, hull ids below `n`.
    /// Geometry (orientation, the Delaunay property) is not checked here: see [`crate::delaunay::check`].
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the array and the first bad index.
    pub fn from_parts(
        n: usize,
        triangles: Vec<u32>,
        halfedges: Vec<i32>,
        hull: Vec<u32>,
        orientation: Orientation,
    ) -> Result<Self> {
        let bad = |argument: &'static str, message: String| Error::InvalidArgument { argument, message };
        if triangles.len() % 3 != 0 {
            return Err(bad("triangles", format!("length {} is not a multiple of 3", triangles.len())));
        }
        if halfedges.len() != triangles.len() {
            return Err(bad(
                "halfedges",
                format!("length {} differs from triangles' length {}", halfedges.len(), triangles.len()),
            ));
        }
        if let Some(i) = triangles.iter().position(|&v| v as usize >= n) {
            return Err(bad("triangles", format!("triangles[{i}] = {} is not a point id (n = {n})", triangles[i])));
        }
        if let Some(i) = hull.iter().position(|&v| v as usize >= n) {
            return Err(bad("hull", format!("hull[{i}] = {} is not a point id (n = {n})", hull[i])));
        }
        for (e, &o) in halfedges.iter().enumerate() {
            if o == EMPTY {
                continue;
            }
            if o < 0 || o as usize >= halfedges.len() || halfedges[o as usize] != e as i32 {
                return Err(bad("halfedges", format!("halfedges[{e}] = {o} has no matching twin")));
            }
            let o = o as usize;
            if triangles[e] != triangles[next_halfedge(o)] || triangles[o] != triangles[next_halfedge(e)] {
                return Err(bad("halfedges", format!("halfedges {e} and {o} do not join the same points")));
            }
        }
        Ok(Triangulation { triangles, halfedges, hull, orientation })
    }

    /// Builds the halfedges and the hull of a triangle list (for example one read from a Triangle
    /// `.ele` file), with the triangles in the given `orientation`. Halfedges are paired by sorting
    /// the edges, so this costs O(m log m) for m triangles.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when an id is not below `n`, an edge has more than two triangles or
    /// two triangles on the same side, or the boundary is not one closed loop.
    pub fn from_triangles(n: usize, triangles: Vec<u32>, orientation: Orientation) -> Result<Self> {
        let bad = |message: String| Error::InvalidArgument { argument: "triangles", message };
        if triangles.len() % 3 != 0 {
            return Err(bad(format!("length {} is not a multiple of 3", triangles.len())));
        }
        if let Some(i) = triangles.iter().position(|&v| v as usize >= n) {
            return Err(bad(format!("triangles[{i}] = {} is not a point id (n = {n})", triangles[i])));
        }
        let m = triangles.len();
        // (smaller id, larger id, halfedge) for every halfedge, sorted: twins become neighbours.
        let mut edges: Vec<(u32, u32, u32)> = (0..m)
            .map(|e| {
                let (a, b) = (triangles[e], triangles[next_halfedge(e)]);
                (a.min(b), a.max(b), e as u32)
            })
            .collect();
        edges.sort_unstable();
        let mut halfedges = vec![EMPTY; m];
        let mut k = 0;
        while k < edges.len() {
            let mut j = k + 1;
            while j < edges.len() && (edges[j].0, edges[j].1) == (edges[k].0, edges[k].1) {
                j += 1;
            }
            let (a, b) = (edges[k].0, edges[k].1);
            match j - k {
                1 => {}
                2 => {
                    let (e, o) = (edges[k].2 as usize, edges[k + 1].2 as usize);
                    if triangles[e] == triangles[o] {
                        return Err(bad(format!(
                            "edge {a}-{b} is used twice in the same direction (inconsistent orientation)"
                        )));
                    }
                    halfedges[e] = o as i32;
                    halfedges[o] = e as i32;
                }
                c => return Err(bad(format!("edge {a}-{b} belongs to {c} triangles"))),
            }
            k = j;
        }
        // The hull: follow boundary halfedges from vertex to vertex.
        let mut outgoing = vec![u32::MAX; n];
        let mut boundary = 0usize;
        let mut start = None;
        for e in 0..m {
            if halfedges[e] == EMPTY {
                let from = triangles[e] as usize;
                if outgoing[from] != u32::MAX {
                    return Err(bad(format!("point {from} is on the boundary twice (the boundary is not one loop)")));
                }
                outgoing[from] = triangles[next_halfedge(e)];
                boundary += 1;
                start.get_or_insert(triangles[e]);
            }
        }
        let mut hull = Vec::with_capacity(boundary);
        if let Some(start) = start {
            let mut v = start;
            loop {
                hull.push(v);
                v = outgoing[v as usize];
                if v == start || v == u32::MAX || hull.len() > boundary {
                    break;
                }
            }
            if hull.len() != boundary || v != start {
                return Err(bad("the boundary is not one closed loop".into()));
            }
        }
        Ok(Triangulation { triangles, halfedges, hull, orientation })
    }

    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.triangles.len() / 3
    }

    /// True when there are no triangles (fewer than three distinct points, or all collinear).
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The rotational sense of the triangles.
    pub fn orientation(&self) -> Orientation {
        self.orientation
    }

    /// The triangulation in `orientation`: itself, or [`Triangulation::reverse_orientation`]'s
    /// layout.
    pub fn into_orientation(mut self, orientation: Orientation) -> Triangulation {
        if self.orientation != orientation {
            self.reverse_orientation();
        }
        self
    }

    /// Flips the rotational sense of every triangle and of the hull, in place, in one pass:
    /// triangle `[a, b, c]` becomes `[b, a, c]`, and halfedge `3t + k` moves to `3t + [0, 2, 1][k]`
    /// (the edge a-b stays first). This is exactly the layout [`triangulate_oriented`] builds for
    /// the other orientation, so both routes give identical arrays. For collinear input the hull
    /// stays in order along the line.
    pub fn reverse_orientation(&mut self) {
        const MOVE: [i32; 3] = [0, 2, 1];
        let flip = |e: i32| if e < 0 { e } else { e - e % 3 + MOVE[(e % 3) as usize] };
        for t in 0..self.len() {
            self.triangles.swap(3 * t, 3 * t + 1);
            let h = &mut self.halfedges[3 * t..3 * t + 3];
            let (h0, h1, h2) = (flip(h[0]), flip(h[1]), flip(h[2]));
            h[0] = h0;
            h[1] = h2;
            h[2] = h1;
        }
        if !self.triangles.is_empty() {
            self.hull.reverse();
        }
        self.orientation = match self.orientation {
            Orientation::CounterClockwise => Orientation::Clockwise,
            Orientation::Clockwise => Orientation::CounterClockwise,
        };
    }

    /// For each of `n` points, one halfedge that ends at it (or [`EMPTY`] if the point is in no
    /// triangle: a merged duplicate, or any point of triangle-free input). A hull vertex gets the
    /// hull halfedge that ends at it, so walking around it starts at the hull (d3-delaunay's
    /// `inedges`).
    pub fn inedges(&self, n: usize) -> Vec<i32> {
        let mut inedges = vec![EMPTY; n];
        for e in 0..self.triangles.len() {
            let p = self.triangles[next_halfedge(e)] as usize;
            if self.halfedges[e] == EMPTY || inedges[p] == EMPTY {
                inedges[p] = e as i32;
            }
        }
        inedges
    }

    /// The Delaunay neighbours of every point, as a compressed list: the neighbours of point `i`
    /// are `list[offsets[i]..offsets[i + 1]]`, in the rotational sense of the triangles. For
    /// triangle-free input the neighbours are the adjacent points along the line.
    pub fn neighbors(&self, n: usize) -> (Vec<u32>, Vec<u32>) {
        let mut offsets = vec![0u32; n + 1];
        let mut list = Vec::new();
        if self.triangles.is_empty() {
            let mut adjacent = vec![[u32::MAX; 2]; n];
            for w in self.hull.windows(2) {
                adjacent[w[0] as usize][1] = w[1];
                adjacent[w[1] as usize][0] = w[0];
            }
            for (i, pair) in adjacent.iter().enumerate() {
                list.extend(pair.iter().copied().filter(|&j| j != u32::MAX));
                offsets[i + 1] = list.len() as u32;
            }
            return (offsets, list);
        }
        let inedges = self.inedges(n);
        list.reserve(self.triangles.len());
        for i in 0..n {
            let e0 = inedges[i];
            if e0 != EMPTY {
                self.for_each_neighbor(e0 as usize, |j| list.push(j));
            }
            offsets[i + 1] = list.len() as u32;
        }
        (offsets, list)
    }

    /// Calls `f` on every triangle around the vertex that halfedge `incoming` ends at (`incoming`
    /// must be the vertex's inedge, the hull halfedge for a hull vertex).
    pub fn for_each_triangle_around(&self, incoming: usize, mut f: impl FnMut(usize)) {
        let mut e = incoming;
        for _ in 0..self.halfedges.len() {
            f(e / 3);
            let back = self.halfedges[next_halfedge(e)];
            if back == EMPTY {
                return;
            }
            e = back as usize;
            if e == incoming {
                return;
            }
        }
    }

    /// Walks around the vertex that halfedge `incoming` ends at, calling `f` on each neighbour.
    /// `incoming` must be the vertex's inedge (the hull halfedge for a hull vertex).
    fn for_each_neighbor(&self, incoming: usize, mut f: impl FnMut(u32)) {
        let mut e = incoming;
        // A valid fan closes or reaches the hull; the bound only guards hand-made arrays.
        for _ in 0..self.halfedges.len() {
            f(self.triangles[e]);
            let out = next_halfedge(e);
            let back = self.halfedges[out];
            if back == EMPTY {
                // Hull vertex: the last neighbour is the far end of the outgoing hull edge.
                f(self.triangles[next_halfedge(out)]);
                return;
            }
            e = back as usize;
            if e == incoming {
                return;
            }
        }
    }

    /// The input point nearest to `(x, y)`, found by a greedy walk over Delaunay neighbours from
    /// `start` (which makes repeated queries near each other fast). Returns `None` for empty input
    /// or a non-finite query. Ties go to the point found first.
    pub fn find(&self, coords: &[f64], x: f64, y: f64, start: usize) -> Option<usize> {
        self.find_with(coords, &self.inedges(coords.len() / 2), x, y, start)
    }

    /// [`find`](Self::find) with the [`inedges`](Self::inedges) computed once by the caller, for
    /// many queries (each then costs a short walk, not a pass over the triangulation).
    pub fn find_with(&self, coords: &[f64], inedges: &[i32], x: f64, y: f64, start: usize) -> Option<usize> {
        let n = coords.len() / 2;
        if inedges.len() != n {
            return None;
        }
        if n == 0 || !x.is_finite() || !y.is_finite() {
            return None;
        }
        let dist = |i: usize| {
            let (dx, dy) = (coords[2 * i] - x, coords[2 * i + 1] - y);
            dx * dx + dy * dy
        };
        if self.triangles.is_empty() {
            // Line or lone points: the candidates are the hull's points.
            return self.hull.iter().map(|&i| i as usize).min_by(|&a, &b| dist(a).total_cmp(&dist(b)));
        }
        let mut current = start.min(n - 1);
        // A merged duplicate is in no triangle: start from a vertex instead.
        if inedges[current] == EMPTY {
            current = self.triangles[0] as usize;
        }
        loop {
            let mut best = current;
            let mut best_d = dist(current);
            self.for_each_neighbor(inedges[current] as usize, |j| {
                let d = dist(j as usize);
                if d < best_d {
                    best_d = d;
                    best = j as usize;
                }
            });
            if best == current {
                return Some(current);
            }
            current = best;
        }
    }
}
