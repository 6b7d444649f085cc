//! Structured meshes, the course's gallery of alternatives to Delaunay refinement: a regular grid
//! over the shape, a grid deformed onto it, the advancing front, and a quadtree triangulated.
//!
//! ```
//! use crustmesh::pslg::Pslg;
//! use crustmesh::structured::{structured_mesh, StructuredKind, StructuredOptions};
//! // A 2 x 1 rectangle meshed four ways with edges of about 0.1.
//! let rectangle = Pslg::polygon(&[0.0, 0.0, 2.0, 0.0, 2.0, 1.0, 0.0, 1.0], &[])?;
//! let options = StructuredOptions { size: 0.1, ..Default::default() };
//! for kind in [StructuredKind::DeformedGrid, StructuredKind::AdvancingFront, StructuredKind::Quadtree] {
//!     let mesh = structured_mesh(&rectangle, kind, &options)?;
//!     assert!((mesh.area() - 2.0).abs() < 1e-9); // these three fit the shape exactly
//! }
//! // The plain grid keeps the squares' halves whose centroid is inside: a staircase.
//! let grid = structured_mesh(&rectangle, StructuredKind::Grid, &options)?;
//! assert!(grid.area() <= 2.0 + 1e-9);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # The shape
//! A [`Pslg`] whose segments form disjoint simple closed rings: a polygon with holes, possibly
//! several (as [`Pslg::polygon`] builds). The domain is what lies inside an odd number of rings
//! (the even-odd rule, decided with exact [`orient2d`]), so no hole seeds are needed; seeds that are
//! given must lie outside the domain (they are checked, not used). Segments meeting at a vertex of
//! degree other than two (dangling or interior segments, rings touching at a vertex) are rejected
//! naming `shape`. Duplicate vertices are merged as [`Pslg::validated`] does.
//!
//! # The four kinds ([`StructuredKind`])
//! - [`Grid`](StructuredKind::Grid): squares of side `h` over the bounding box, each split into two
//!   right triangles, kept when their centroid is strictly inside the domain. The boundary is a
//!   staircase: the lesson's point that a plain grid does not fit a shape.
//! - [`DeformedGrid`](StructuredKind::DeformedGrid): an `n x m` grid mapped onto a polygon without
//!   holes by transfinite (Coons) interpolation of its four sides.
//! - [`AdvancingFront`](StructuredKind::AdvancingFront): triangles grown inward from the boundary,
//!   near-equilateral with edges about `h`; [`advancing_front_steps`] replays it.
//! - [`Quadtree`](StructuredKind::Quadtree): a 2:1 balanced quadtree, fine (`h`) at the boundary and
//!   coarse (up to [`QUADTREE_MAX_CELL_FACTOR`] `h`) inside, whose corners and the resampled boundary
//!   are triangulated (constrained Delaunay); [`quadtree_cells`] gives the leaves.
//!
//! # Output conventions (every kind)
//! A [`Mesh2D`]: triangles counter-clockwise (y up, exact `orient2d > 0`), `triangle_attributes`
//! 0, the angle statistics measured, `steiner_points` the vertices beyond the input's. Except for
//! the grid, the vertices are the input's first (with their ids; merged duplicates stay, unused),
//! then the new ones; every input vertex on a ring is a mesh vertex; `segments` are the mesh edges on
//! the input rings, directed with the domain on their left, and `segment_sources` the input segment
//! each lies on. The grid's vertices are its own nodes only, its `segments` the staircase boundary
//! (domain on the left), with source `u32::MAX` for edges not lying on an input segment.
//!
//! # Guarantees
//! - Never panics; every loop is bounded; bad input is an [`Error::InvalidArgument`] naming
//!   `shape`, `size`, `maxTriangles` or `holes` (or the validation's `vertices`/`segments` errors).
//! - Deformed grid, advancing front and quadtree cover the domain exactly (their triangles' areas sum
//!   to its area up to rounding), recover every input segment as a chain of mesh segments, and form an
//!   oriented manifold; the quadtree's mesh is moreover constrained Delaunay.
//! - The size budget: a size that would need more than `max_triangles` triangles (estimated before the
//!   work starts) is an error naming `size`.
//!
//! # Limitations
//! - The deformed grid needs a shape close to a quadrilateral: a strongly non-convex polygon folds the
//!   map, and the error says so (after Laplacian smoothing failed to unfold it).
//! - The advancing front's quality is a property of the method measured on the tests (see
//!   `tests/structured.rs`), not a proven bound; where the front gets stuck (narrow gaps, small input
//!   angles) the remaining loops are closed by a constrained Delaunay triangulation without new
//!   points, whose triangles can be worse.
//! - Input segments much shorter than `h` stay as they are: the mesh is finer there.

mod deformed;
mod front;
mod grid;
mod quadtree;

pub use front::{advancing_front_steps, front_after, Apex, FrontStep};
pub use quadtree::{quadtree_cells, QUADTREE_CLEARANCE, QUADTREE_MAX_CELL_FACTOR};

pub use deformed::MAX_SMOOTHING_SWEEPS;
pub use front::{
    EDGE_CLEARANCE, FALLBACK_MIN_ANGLE, LOWER_APEX, MAX_GROWTH, MAX_PASSES, MAX_STEPS_FACTOR, MIN_GROWTH,
    NEAR_VERTEX_FACTOR, NEW_EDGE_CLEARANCE, SEARCH_FACTOR, VERTEX_CLEARANCE,
};

use crate::error::{Error, Result};
use crate::kernel::predicates::orient2d;
use crate::meshing::mesh::Mesh2D;
use crate::meshing::pslg::Pslg;
use std::collections::HashMap;

/// Which structured mesh ([module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StructuredKind {
    /// A regular grid over the bounding box, triangles kept by their centroid (a staircase).
    Grid,
    /// A grid mapped onto a polygon without holes (transfinite interpolation).
    DeformedGrid,
    /// The advancing front.
    AdvancingFront,
    /// A balanced quadtree, triangulated.
    Quadtree,
}

/// Options of [`structured_mesh`], [`advancing_front_steps`] and [`quadtree_cells`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct StructuredOptions {
    /// Target edge length `h`. Zero or negative: chosen from the shape, the bounding box's diagonal
    /// over [`AUTO_SIZE_DIVISIONS`]. NaN or infinite: an error naming `size`.
    pub size: f64,
    /// The largest number of triangles the size may ask for (estimated before the work): more is an
    /// error naming `size`. Zero is an error naming `maxTriangles`.
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::count"))]
    pub max_triangles: usize,
}

impl StructuredOptions {
    /// Checks the values: `size` finite, `maxTriangles` positive.
    ///
    /// # Errors
    /// [`crate::Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        if !self.size.is_finite() {
            let size = crate::options::js_number(self.size);
            return Err(invalid("size", format!("{size}: expected a finite number (0 or less: automatic)")));
        }
        if self.max_triangles == 0 {
            return Err(invalid("maxTriangles", "0: expected a positive number of triangles".into()));
        }
        Ok(())
    }
}

/// The default triangle budget.
pub const DEFAULT_MAX_TRIANGLES: usize = 1_000_000;

/// With no size given, `h` is the bounding box's diagonal over this.
pub const AUTO_SIZE_DIVISIONS: f64 = 30.0;

impl Default for StructuredOptions {
    fn default() -> Self {
        StructuredOptions { size: 0.0, max_triangles: DEFAULT_MAX_TRIANGLES }
    }
}

/// A structured mesh of `shape` ([module docs](self)).
///
/// # Errors
/// The shape's validation errors ([`Pslg::validated`]); `shape` when the segments are not disjoint
/// closed rings, or (deformed grid) when there are holes, several rings, or the map folds; `holes`
/// for a hole seed inside the domain; `size` for a NaN or infinite size or one exceeding the budget;
/// `maxTriangles` for a zero budget.
pub fn structured_mesh(shape: &Pslg, kind: StructuredKind, options: &StructuredOptions) -> Result<Mesh2D> {
    let Some(prepared) = Shape::prepare(shape, options)? else {
        return Ok(Mesh2D::default());
    };
    match kind {
        StructuredKind::Grid => grid::grid(&prepared, options),
        StructuredKind::DeformedGrid => deformed::deformed_grid(&prepared, options),
        StructuredKind::AdvancingFront => Ok(front::advancing_front(&prepared, options)?.0),
        StructuredKind::Quadtree => quadtree::quadtree_mesh(&prepared, options),
    }
}

pub(crate) fn invalid(argument: &'static str, message: String) -> Error {
    Error::InvalidArgument { argument, message }
}

/// The error for a size beyond the budget.
pub(crate) fn over_budget(h: f64, estimate: f64, options: &StructuredOptions) -> Error {
    invalid(
        "size",
        format!(
            "h = {h} asks for about {estimate:.0} triangles, more than maxTriangles = {}: choose a larger size",
            options.max_triangles
        ),
    )
}

/// One closed ring of the shape, with the domain on its left.
#[derive(Debug, Clone)]
pub(crate) struct Ring {
    /// Vertex ids (input ids, merged duplicates by their first copy), the ring closing implicitly.
    pub ids: Vec<u32>,
    /// `sources[k]`: the input segment joining `ids[k]` and `ids[k + 1]`.
    pub sources: Vec<u32>,
    /// Bounds a hole (or an outer region) rather than a piece of the domain from outside.
    pub hole: bool,
}

/// A validated shape: its rings oriented with the domain on the left, its bounding box and size.
pub(crate) struct Shape {
    /// Every input vertex, with its input id.
    pub vertices: Vec<[f64; 2]>,
    pub rings: Vec<Ring>,
    /// The even-odd membership test against the rings (edges listed ring by ring).
    pub domain: Domain,
    /// The input segment of each of the domain's edges.
    pub edge_sources: Vec<u32>,
    /// xmin, ymin, xmax, ymax of the ring vertices.
    pub bbox: [f64; 4],
    /// The target edge length.
    pub h: f64,
}

impl Shape {
    /// Validates `shape` and `options`; `None` for an empty shape (no vertices, no segments).
    pub fn prepare(shape: &Pslg, options: &StructuredOptions) -> Result<Option<Shape>> {
        options.check()?;
        let (pslg, sources) = shape.validated_with_sources()?;
        if pslg.vertices.is_empty() && pslg.segments.is_empty() {
            return Ok(None);
        }
        if pslg.segments.is_empty() {
            return Err(invalid("shape", "no segments: expected a polygon (closed rings of segments)".into()));
        }
        let vertices: Vec<[f64; 2]> = pslg.vertices.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
        let n = vertices.len();
        // Each used vertex: its two (neighbour, validated segment index) pairs.
        let mut adjacency: Vec<Vec<(u32, usize)>> = vec![Vec::new(); n];
        for (k, s) in pslg.segments.chunks_exact(2).enumerate() {
            adjacency[s[0] as usize].push((s[1], k));
            adjacency[s[1] as usize].push((s[0], k));
        }
        if let Some(v) = adjacency.iter().position(|a| !a.is_empty() && a.len() != 2) {
            return Err(invalid(
                "shape",
                format!(
                    "vertex {v} is on {} segments: the segments must form disjoint closed rings (a polygon with holes)",
                    adjacency[v].len()
                ),
            ));
        }
        let mut visited = vec![false; n];
        let mut rings = Vec::new();
        for start in 0..n {
            if visited[start] || adjacency[start].is_empty() {
                continue;
            }
            let (mut ids, mut ring_sources) = (Vec::new(), Vec::new());
            let (mut cur, mut via) = (start, usize::MAX);
            // A ring visits each vertex once: at most n steps.
            for _ in 0..n {
                visited[cur] = true;
                ids.push(cur as u32);
                let Some(&(next, k)) = adjacency[cur].iter().find(|&&(_, k)| k != via) else { break };
                ring_sources.push(sources[k]);
                via = k;
                cur = next as usize;
                if cur == start {
                    break;
                }
            }
            if cur != start {
                return Err(invalid("shape", format!("the segments from vertex {start} do not close into a ring")));
            }
            rings.push(Ring { ids, sources: ring_sources, hole: false });
        }
        // Orientation (exact, at the lowest-leftmost vertex, a strictly convex corner) and depth.
        let ring_points = |r: &Ring| r.ids.iter().map(|&i| vertices[i as usize]).collect::<Vec<_>>();
        let depth: Vec<usize> = (0..rings.len())
            .map(|r| {
                let q = vertices[rings[r].ids[0] as usize];
                (0..rings.len()).filter(|&s| s != r && ring_contains(&ring_points(&rings[s]), q)).count()
            })
            .collect();
        for (ring, depth) in rings.iter_mut().zip(depth) {
            let pts = ring_points(ring);
            let m = pts.len();
            let low = (0..m).min_by(|&a, &b| pts[a][1].total_cmp(&pts[b][1]).then(pts[a][0].total_cmp(&pts[b][0])));
            let low = low.unwrap_or(0);
            let ccw = orient2d(pts[(low + m - 1) % m], pts[low], pts[(low + 1) % m]) > 0.0;
            ring.hole = depth % 2 == 1;
            // Outer boundaries counter-clockwise, holes clockwise: the domain on the left.
            if ccw == ring.hole {
                ring.ids[1..].reverse();
                ring.sources.reverse();
            }
        }
        let edges: Vec<[[f64; 2]; 2]> = rings
            .iter()
            .flat_map(|r| {
                let m = r.ids.len();
                (0..m).map(move |k| [r.ids[k], r.ids[(k + 1) % m]])
            })
            .map(|[a, b]| [vertices[a as usize], vertices[b as usize]])
            .collect();
        let domain = Domain::new(edges);
        let edge_sources = rings.iter().flat_map(|r| r.sources.iter().copied()).collect();
        for (k, seed) in pslg.holes.chunks_exact(2).enumerate() {
            if domain.classify([seed[0], seed[1]]) != Side::Outside {
                return Err(invalid(
                    "holes",
                    format!(
                        "hole seed {k} ({}, {}) is not outside the domain: the domain is found by the even-odd \
                         rule, hole seeds can only confirm a hole",
                        seed[0], seed[1]
                    ),
                ));
            }
        }
        let mut bbox = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        for r in &rings {
            for &i in &r.ids {
                let p = vertices[i as usize];
                bbox = [bbox[0].min(p[0]), bbox[1].min(p[1]), bbox[2].max(p[0]), bbox[3].max(p[1])];
            }
        }
        let diagonal = (bbox[2] - bbox[0]).hypot(bbox[3] - bbox[1]);
        let h = if options.size > 0.0 { options.size } else { diagonal / AUTO_SIZE_DIVISIONS };
        if !(h > 0.0 && h.is_finite()) {
            return Err(invalid("size", format!("the size chosen from the shape ({h}) is not a positive number")));
        }
        Ok(Some(Shape { vertices, rings, domain, edge_sources, bbox, h }))
    }

    /// The polygon's area (sum over rings, the holes' negative).
    pub fn area(&self) -> f64 {
        self.rings
            .iter()
            .map(|r| {
                // Relative to the box's corner: far from the origin the shoelace would cancel.
                let o = [self.bbox[0], self.bbox[1]];
                let pts: Vec<[f64; 2]> =
                    r.ids.iter().map(|&i| self.vertices[i as usize]).map(|p| [p[0] - o[0], p[1] - o[1]]).collect();
                crate::kernel::geometry::polygon_area(&pts)
            })
            .sum()
    }

    /// The total length of the rings.
    pub fn perimeter(&self) -> f64 {
        self.domain.edges.iter().map(|e| distance(e[0], e[1])).sum()
    }

    /// The rings resampled at about `h`: each ring edge split into `max(1, round(length / h))` equal
    /// pieces, the new points appended to `points` (which starts with the input vertices). Every input
    /// vertex on a ring stays. Errors naming `size` when the count exceeds the budget.
    pub fn resample(&self, points: &mut Vec<[f64; 2]>, options: &StructuredOptions) -> Result<Vec<Ring>> {
        let pieces = |a: [f64; 2], b: [f64; 2]| (distance(a, b) / self.h).round().max(1.0);
        let total: f64 = self.domain.edges.iter().map(|e| pieces(e[0], e[1])).sum();
        if total > options.max_triangles as f64 {
            return Err(over_budget(self.h, total, options));
        }
        let mut out = Vec::with_capacity(self.rings.len());
        for r in &self.rings {
            let m = r.ids.len();
            let mut ring = Ring { ids: Vec::new(), sources: Vec::new(), hole: r.hole };
            for k in 0..m {
                let (a, b) = (r.ids[k], r.ids[(k + 1) % m]);
                let (pa, pb) = (self.vertices[a as usize], self.vertices[b as usize]);
                let count = pieces(pa, pb) as usize;
                ring.ids.push(a);
                ring.sources.push(r.sources[k]);
                for j in 1..count {
                    let t = j as f64 / count as f64;
                    ring.ids.push(points.len() as u32);
                    ring.sources.push(r.sources[k]);
                    points.push(lerp(pa, pb, t));
                }
            }
            out.push(ring);
        }
        Ok(out)
    }
}

/// Segments (domain on the left) and their sources, from rings.
pub(crate) fn ring_segments(rings: &[Ring]) -> (Vec<u32>, Vec<u32>) {
    let (mut segments, mut sources) = (Vec::new(), Vec::new());
    for r in rings {
        let m = r.ids.len();
        for k in 0..m {
            segments.extend_from_slice(&[r.ids[k], r.ids[(k + 1) % m]]);
            sources.push(r.sources[k]);
        }
    }
    (segments, sources)
}

/// Assembles the mesh and measures it.
pub(crate) fn finish(
    points: &[[f64; 2]],
    triangles: Vec<u32>,
    segments: Vec<u32>,
    segment_sources: Vec<u32>,
    input_count: usize,
) -> Mesh2D {
    let mut mesh = Mesh2D {
        vertices: points.iter().flat_map(|p| [p[0], p[1]]).collect(),
        triangle_attributes: vec![0.0; triangles.len() / 3],
        triangles,
        segments,
        segment_sources,
        stats: Default::default(),
    };
    mesh.stats.steiner_points = points.len().saturating_sub(input_count);
    mesh.measure();
    mesh
}

pub(crate) fn distance(p: [f64; 2], q: [f64; 2]) -> f64 {
    (p[0] - q[0]).hypot(p[1] - q[1])
}

pub(crate) fn lerp(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}

/// Distance from `q` to the segment `ab` (a construction, not a decision).
pub(crate) fn segment_distance(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 { (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
    distance(q, [a[0] + t * dx, a[1] + t * dy])
}

/// `r` lies on the closed segment `pq` (exact: collinear and within its box).
pub(crate) fn on_segment(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> bool {
    orient2d(p, q, r) == 0.0
        && r[0] >= p[0].min(q[0])
        && r[0] <= p[0].max(q[0])
        && r[1] >= p[1].min(q[1])
        && r[1] <= p[1].max(q[1])
}

/// Whether `q` is strictly inside the closed polygon `ring` by the even-odd rule (exact; a point on
/// the ring counts as outside).
fn ring_contains(ring: &[[f64; 2]], q: [f64; 2]) -> bool {
    let mut inside = false;
    for k in 0..ring.len() {
        let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
        if on_segment(a, b, q) {
            return false;
        }
        inside ^= crosses(a, b, q);
    }
    inside
}

/// The horizontal ray from `q` towards +x crosses the segment `ab` (half-open in y, exact).
fn crosses(a: [f64; 2], b: [f64; 2], q: [f64; 2]) -> bool {
    let (lo, hi) = if a[1] <= b[1] { (a, b) } else { (b, a) };
    lo[1] <= q[1] && q[1] < hi[1] && orient2d(lo, hi, q) > 0.0
}

/// Where a point lies relative to a domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Side {
    Inside,
    Outside,
    Boundary,
}

/// Number of horizontal strips per segment in [`Domain`]'s index (about one segment per strip).
const SEGMENTS_PER_STRIP: usize = 1;

/// The even-odd membership test against a set of closed loops, exact, with the segments binned into
/// horizontal strips so that a query reads only the segments near its height.
pub(crate) struct Domain {
    pub edges: Vec<[[f64; 2]; 2]>,
    strips: Vec<Vec<u32>>,
    y0: f64,
    y1: f64,
    dy: f64,
}

impl Domain {
    pub fn new(edges: Vec<[[f64; 2]; 2]>) -> Domain {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for e in &edges {
            lo = lo.min(e[0][1]).min(e[1][1]);
            hi = hi.max(e[0][1]).max(e[1][1]);
        }
        let count = (edges.len() / SEGMENTS_PER_STRIP).clamp(1, 1 << 16);
        let dy = if hi > lo { (hi - lo) / count as f64 } else { 1.0 };
        let mut domain = Domain { edges, strips: vec![Vec::new(); count], y0: lo, y1: hi, dy };
        for (k, e) in domain.edges.iter().enumerate() {
            let (a, b) = (e[0][1].min(e[1][1]), e[0][1].max(e[1][1]));
            // One strip of slack each way: rounding in the strip index never loses a segment.
            let (s0, s1) = (domain.strip(a).saturating_sub(1), (domain.strip(b) + 1).min(count - 1));
            for s in s0..=s1 {
                domain.strips[s].push(k as u32);
            }
        }
        domain
    }

    fn strip(&self, y: f64) -> usize {
        let s = ((y - self.y0) / self.dy).floor();
        if s.is_nan() || s < 0.0 {
            0
        } else {
            (s as usize).min(self.strips.len() - 1)
        }
    }

    /// Inside, outside or on the boundary, by the even-odd rule (exact).
    pub fn classify(&self, q: [f64; 2]) -> Side {
        if !(q[1] >= self.y0 && q[1] <= self.y1) {
            // Above or below every segment: no ray crossing, no segment touched.
            return Side::Outside;
        }
        let mut inside = false;
        for &k in &self.strips[self.strip(q[1])] {
            let [a, b] = self.edges[k as usize];
            if on_segment(a, b, q) {
                return Side::Boundary;
            }
            inside ^= crosses(a, b, q);
        }
        if inside {
            Side::Inside
        } else {
            Side::Outside
        }
    }

    /// The index of an edge containing both `p` and `q` (exact), if any.
    pub fn edge_with(&self, p: [f64; 2], q: [f64; 2]) -> Option<usize> {
        if !(p[1] >= self.y0 && p[1] <= self.y1) {
            return None;
        }
        self.strips[self.strip(p[1])].iter().map(|&k| k as usize).find(|&k| {
            let [a, b] = self.edges[k];
            on_segment(a, b, p) && on_segment(a, b, q)
        })
    }
}

/// A uniform grid of segments, for "is anything within r of this point" queries.
pub(crate) struct SegmentGrid {
    cell: f64,
    origin: [f64; 2],
    cells: HashMap<(i64, i64), Vec<u32>>,
    segments: Vec<[[f64; 2]; 2]>,
}

impl SegmentGrid {
    pub fn new(segments: Vec<[[f64; 2]; 2]>, cell: f64, origin: [f64; 2]) -> SegmentGrid {
        let mut grid = SegmentGrid { cell, origin, cells: HashMap::new(), segments: Vec::new() };
        for s in segments {
            grid.insert(s);
        }
        grid
    }

    pub fn key(&self, p: [f64; 2]) -> (i64, i64) {
        // `as` saturates: far-away or NaN coordinates cannot overflow.
        (((p[0] - self.origin[0]) / self.cell).floor() as i64, ((p[1] - self.origin[1]) / self.cell).floor() as i64)
    }

    pub fn insert(&mut self, s: [[f64; 2]; 2]) -> u32 {
        let id = self.segments.len() as u32;
        let (lo, hi) = (
            self.key([s[0][0].min(s[1][0]), s[0][1].min(s[1][1])]),
            self.key([s[0][0].max(s[1][0]), s[0][1].max(s[1][1])]),
        );
        for i in lo.0..=hi.0.min(lo.0.saturating_add(MAX_CELL_SPAN)) {
            for j in lo.1..=hi.1.min(lo.1.saturating_add(MAX_CELL_SPAN)) {
                self.cells.entry((i, j)).or_default().push(id);
            }
        }
        self.segments.push(s);
        id
    }

    /// Ids of the segments in the cells meeting the box (possibly repeated).
    pub fn near(&self, lo: [f64; 2], hi: [f64; 2], out: &mut Vec<u32>) {
        out.clear();
        let (a, b) = (self.key(lo), self.key(hi));
        for i in a.0..=b.0.min(a.0.saturating_add(MAX_CELL_SPAN)) {
            for j in a.1..=b.1.min(a.1.saturating_add(MAX_CELL_SPAN)) {
                if let Some(list) = self.cells.get(&(i, j)) {
                    out.extend_from_slice(list);
                }
            }
        }
        out.sort_unstable();
        out.dedup();
    }

    /// Distance from `q` to the nearest segment, or `r` if none is closer than `r`.
    pub fn distance_within(&self, q: [f64; 2], r: f64, scratch: &mut Vec<u32>) -> f64 {
        self.near([q[0] - r, q[1] - r], [q[0] + r, q[1] + r], scratch);
        scratch.iter().map(|&k| self.segments[k as usize]).fold(r, |d, s| d.min(segment_distance(q, s[0], s[1])))
    }
}

/// The widest run of grid cells one segment or query box covers (segments are about `h` long and
/// cells `h` wide, so this never binds on sane input; it only bounds the loops).
const MAX_CELL_SPAN: i64 = 4096;

/// Triangulates the region bounded by closed loops of `edges` (a planar set of segments between
/// `points`, the region on the even-odd rule), with the `isolated` points inside as extra vertices:
/// the constrained Delaunay triangulation ([`crate::meshing::ruppert::constrained`]) of the loops' vertices and
/// the isolated points, restricted to the triangles inside (decided per group of triangles connected
/// across non-loop edges, by the centroid of the group's largest triangle). Triangles are returned
/// with ids into `points`, counter-clockwise.
pub(crate) fn triangulate_loops(points: &[[f64; 2]], edges: &[[u32; 2]], isolated: &[u32]) -> Result<Vec<u32>> {
    if edges.is_empty() {
        return Ok(Vec::new());
    }
    let mut local: HashMap<u32, u32> = HashMap::new();
    let mut global: Vec<u32> = Vec::new();
    let mut id = |v: u32, global: &mut Vec<u32>| {
        *local.entry(v).or_insert_with(|| {
            global.push(v);
            (global.len() - 1) as u32
        })
    };
    let mut segments = Vec::with_capacity(2 * edges.len());
    for e in edges {
        let (a, b) = (id(e[0], &mut global), id(e[1], &mut global));
        segments.extend_from_slice(&[a, b]);
    }
    for &v in isolated {
        id(v, &mut global);
    }
    let vertices: Vec<f64> = global.iter().flat_map(|&g| points[g as usize]).collect();
    let mesh = crate::meshing::ruppert::constrained(&Pslg::new(vertices, segments))?;
    let domain = Domain::new(edges.iter().map(|e| [points[e[0] as usize], points[e[1] as usize]]).collect());
    // Triangles connected across edges that are not loop edges lie on the same side of every loop:
    // each such group is classified once, by the centroid of its largest triangle. (Classifying
    // each triangle by its own rounded centroid misjudged slivers a few ulps wide, whose centroid
    // can fall outside them: the advancing front's closure then re-covered a triangle the front had
    // grown; fuzzing found it.)
    let nt = mesh.triangles.len() / 3;
    let mut group: Vec<usize> = (0..nt).collect();
    fn root(group: &mut [usize], mut t: usize) -> usize {
        while group[t] != t {
            group[t] = group[group[t]];
            t = group[t];
        }
        t
    }
    let walls: std::collections::HashSet<(u32, u32)> =
        mesh.segments.chunks_exact(2).map(|s| (s[0].min(s[1]), s[0].max(s[1]))).collect();
    let mut by_edge: HashMap<(u32, u32), usize> = HashMap::new();
    for (f, t) in mesh.triangles.chunks_exact(3).enumerate() {
        for k in 0..3 {
            let (u, v) = (t[k], t[(k + 1) % 3]);
            if walls.contains(&(u.min(v), u.max(v))) {
                continue;
            }
            if let Some(g) = by_edge.remove(&(v, u)) {
                let (x, y) = (root(&mut group, f), root(&mut group, g));
                group[x] = y;
            } else {
                by_edge.insert((u, v), f);
            }
        }
    }
    let area = |f: usize| {
        let t = &mesh.triangles[3 * f..3 * f + 3];
        crate::meshing::mesh::area(mesh.vertex(t[0]), mesh.vertex(t[1]), mesh.vertex(t[2]))
    };
    let mut largest: HashMap<usize, usize> = HashMap::new();
    for f in 0..nt {
        let r = root(&mut group, f);
        let best = largest.entry(r).or_insert(f);
        if area(f) > area(*best) {
            *best = f;
        }
    }
    let mut inside: HashMap<usize, bool> = HashMap::new();
    for (&r, &f) in &largest {
        let t = &mesh.triangles[3 * f..3 * f + 3];
        let [a, b, c] = [t[0], t[1], t[2]].map(|v| mesh.vertex(v));
        let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        inside.insert(r, domain.classify(centroid) == Side::Inside);
    }
    let mut out = Vec::with_capacity(mesh.triangles.len());
    for (f, t) in mesh.triangles.chunks_exact(3).enumerate() {
        let r = root(&mut group, f);
        if inside[&r] {
            for &v in t {
                let g = global.get(v as usize).copied().ok_or_else(|| {
                    invalid("shape", "the constrained triangulation returned an unknown vertex".into())
                })?;
                out.push(g);
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square_with_hole() -> Pslg {
        Pslg::polygon(&[0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0, 1.0, 1.0, 3.0, 1.0, 3.0, 3.0, 1.0, 3.0], &[4]).unwrap()
    }

    #[test]
    fn rings_are_oriented_and_classified() {
        let shape = Shape::prepare(&square_with_hole(), &StructuredOptions::default()).unwrap().unwrap();
        assert_eq!(shape.rings.len(), 2);
        assert!(!shape.rings[0].hole && shape.rings[1].hole);
        assert!((shape.area() - 12.0).abs() < 1e-12);
        assert_eq!(shape.domain.classify([0.5, 0.5]), Side::Inside);
        assert_eq!(shape.domain.classify([2.0, 2.0]), Side::Outside);
        assert_eq!(shape.domain.classify([1.0, 2.0]), Side::Boundary);
        assert_eq!(shape.domain.classify([5.0, 2.0]), Side::Outside);
        assert_eq!(shape.domain.classify([0.0, 4.0]), Side::Boundary);
    }

    #[test]
    fn bad_shapes_are_named() {
        let open = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0], vec![0, 1, 1, 2]);
        let e = Shape::prepare(&open, &StructuredOptions::default()).err().unwrap();
        assert!(e.to_string().starts_with("shape:"), "{e}");
        let seeded = square_with_hole().with_holes(vec![0.5, 0.5]);
        let e = Shape::prepare(&seeded, &StructuredOptions::default()).err().unwrap();
        assert!(e.to_string().starts_with("holes:"), "{e}");
        assert!(Shape::prepare(&square_with_hole().with_holes(vec![2.0, 2.0]), &StructuredOptions::default()).is_ok());
        let nan = StructuredOptions { size: f64::NAN, ..Default::default() };
        assert!(Shape::prepare(&square_with_hole(), &nan).err().unwrap().to_string().starts_with("size:"));
        assert!(Shape::prepare(&Pslg::default(), &StructuredOptions::default()).unwrap().is_none());
    }
}
