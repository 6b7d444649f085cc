//! The advancing front: triangles grown inward from the boundary, one front edge at a time.
//!
//! The front starts as the rings resampled at about `h` ([`Shape::resample`]), directed with the
//! unmeshed region on the left. Repeatedly the shortest front edge `ab` (length `l`) is taken, and
//! with `d = h` clamped to `[MIN_GROWTH l, MAX_GROWTH l]`, the ideal apex is placed at height
//! `d sqrt(3) / 2` over the edge's midpoint, inward. The candidates, in order:
//! 1. existing front vertices within [`NEAR_VERTEX_FACTOR`] `d` of the ideal apex, nearest first;
//! 2. the ideal apex as a new vertex, then the same at [`LOWER_APEX`] of the height, each at least
//!    [`VERTEX_CLEARANCE`] `d` from other front vertices and [`EDGE_CLEARANCE`] `d` from front edges
//!    not at `a` or `b`;
//! 3. other front vertices within [`SEARCH_FACTOR`] `d`, best triangle first, if its smallest angle is
//!    at least [`FALLBACK_MIN_ANGLE`].
//!
//! A candidate `c` is valid when `abc` is counter-clockwise, its new edges `ac` and `cb` meet no front
//! edge except at shared ends, and no other front vertex lies in the closed triangle (all exact
//! `orient2d`; the front's edges and vertices are found through uniform grids of cell `h`). The
//! triangle then replaces `ab` in the front by `ac` and `cb`, an edge cancelling its reverse.
//! An edge with no valid candidate waits; waiting edges are retried after the others, up to
//! [`MAX_PASSES`] times while something changes. What remains (at most `MAX_STEPS_FACTOR` times the
//! estimated count of triangles are grown) is closed by the constrained Delaunay triangulation of the
//! remaining loops ([`crate::meshing::ruppert::constrained`], no new points), so the method always ends with a
//! mesh of the whole domain.

use super::{distance, finish, lerp, over_budget, ring_segments, segment_distance, SegmentGrid, Shape};
use super::{triangulate_loops, StructuredOptions};
use crate::error::Result;
use crate::kernel::predicates::{dot_sign, orient2d};
use crate::meshing::mesh::{min_angle, Mesh2D};
use crate::meshing::pslg::Pslg;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

/// An existing front vertex this close to the ideal apex (times the local size `d`) is preferred to a
/// new vertex.
pub const NEAR_VERTEX_FACTOR: f64 = 0.7;
/// A new apex keeps at least this distance (times `d`) from the other front vertices.
pub const VERTEX_CLEARANCE: f64 = 0.5;
/// A new apex keeps at least this distance (times `d`) from the front edges other than its base.
pub const EDGE_CLEARANCE: f64 = 0.35;
/// Other front vertices keep at least this distance (times `d`) from a new triangle's new edges.
pub const NEW_EDGE_CLEARANCE: f64 = 0.3;
/// The second new-apex try, at this fraction of the ideal height.
pub const LOWER_APEX: f64 = 0.6;
/// Fallback candidates: front vertices within this distance (times `d`) of the ideal apex.
pub const SEARCH_FACTOR: f64 = 1.6;
/// The smallest angle (degrees) a fallback triangle may have.
pub const FALLBACK_MIN_ANGLE: f64 = 15.0;
/// The local size `d` is `h`, but at least this times the base's length...
pub const MIN_GROWTH: f64 = 0.6;
/// ... and at most this times it (a front of short edges grows by about this factor per layer).
pub const MAX_GROWTH: f64 = 2.0;
/// How many times edges that found no valid apex are retried.
pub const MAX_PASSES: usize = 8;
/// The bound on grown triangles, times the estimated count (plus the boundary's size).
pub const MAX_STEPS_FACTOR: f64 = 4.0;

/// How a step's apex was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Apex {
    /// An existing front vertex.
    Existing,
    /// A new vertex (the ideal apex or the lowered one).
    New,
    /// No apex: the triangle belongs to the final constrained triangulation of the remaining front.
    Closure,
}

/// One triangle of the advancing front, in the order they were made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrontStep {
    /// Vertex ids, counter-clockwise: for a grown triangle, the front edge `a, b` then the apex.
    pub triangle: [u32; 3],
    /// How the apex was found.
    pub apex: Apex,
}

/// The advancing-front mesh and its steps: triangle `k` of the mesh is `steps[k].triangle`. The
/// mesh's `segments` are the resampled boundary, directed with the domain on the left: the initial
/// front ([`front_after`] derives the others).
///
/// # Errors
/// As [`super::structured_mesh`].
pub fn advancing_front_steps(shape: &Pslg, options: &StructuredOptions) -> Result<(Mesh2D, Vec<FrontStep>)> {
    match Shape::prepare(shape, options)? {
        Some(prepared) => advancing_front(&prepared, options),
        None => Ok((Mesh2D::default(), Vec::new())),
    }
}

/// The front after the first `k` steps (all of them if `k` is larger), as directed edges (pairs of
/// vertex ids, the unmeshed region on the left): it starts as `mesh.segments`, and each triangle
/// removes its edges that are on the front and adds the reverses of the others.
pub fn front_after(mesh: &Mesh2D, steps: &[FrontStep], k: usize) -> Vec<u32> {
    let mut edges: Vec<(u32, u32)> = mesh.segments.chunks_exact(2).map(|s| (s[0], s[1])).collect();
    let mut alive = vec![true; edges.len()];
    let mut index: HashMap<(u32, u32), usize> = edges.iter().enumerate().map(|(i, &e)| (e, i)).collect();
    for step in &steps[..k.min(steps.len())] {
        let t = step.triangle;
        for j in 0..3 {
            let (u, v) = (t[j], t[(j + 1) % 3]);
            match index.remove(&(u, v)) {
                Some(i) => alive[i] = false,
                None => {
                    index.insert((v, u), edges.len());
                    edges.push((v, u));
                    alive.push(true);
                }
            }
        }
    }
    edges.iter().zip(&alive).filter(|(_, &a)| a).flat_map(|(e, _)| [e.0, e.1]).collect()
}

/// No vertex (a new apex has no id yet).
const NONE: u32 = u32::MAX;

struct Front {
    points: Vec<[f64; 2]>,
    edges: Vec<[u32; 2]>,
    alive: Vec<bool>,
    by_direction: HashMap<(u32, u32), u32>,
    /// Alive front edges at each vertex.
    degree: Vec<u32>,
    /// Front edges (alive or not) leaving each vertex.
    outgoing: Vec<Vec<u32>>,
    edge_grid: SegmentGrid,
    point_grid: HashMap<(i64, i64), Vec<u32>>,
    queue: BinaryHeap<Reverse<(u64, u32)>>,
    scratch: Vec<u32>,
}

impl Front {
    fn add_point(&mut self, p: [f64; 2]) -> u32 {
        let id = self.points.len() as u32;
        self.points.push(p);
        self.degree.push(0);
        self.outgoing.push(Vec::new());
        let key = self.edge_grid.key(p);
        self.point_grid.entry(key).or_default().push(id);
        id
    }

    fn add_edge(&mut self, a: u32, b: u32) {
        let (pa, pb) = (self.points[a as usize], self.points[b as usize]);
        let id = self.edge_grid.insert([pa, pb]);
        self.edges.push([a, b]);
        self.alive.push(true);
        self.outgoing[a as usize].push(id);
        self.by_direction.insert((a, b), id);
        self.degree[a as usize] += 1;
        self.degree[b as usize] += 1;
        self.queue.push(Reverse((distance(pa, pb).to_bits(), id)));
    }

    fn kill(&mut self, e: u32) {
        let [a, b] = self.edges[e as usize];
        self.alive[e as usize] = false;
        self.by_direction.remove(&(a, b));
        self.degree[a as usize] -= 1;
        self.degree[b as usize] -= 1;
    }

    fn p(&self, v: u32) -> [f64; 2] {
        self.points[v as usize]
    }

    /// Front vertices in the box, except `skip`.
    fn vertices_near(&self, lo: [f64; 2], hi: [f64; 2], skip: [u32; 3]) -> Vec<u32> {
        let (a, b) = (self.edge_grid.key(lo), self.edge_grid.key(hi));
        let mut out = Vec::new();
        for i in a.0..=b.0.min(a.0.saturating_add(SPAN)) {
            for j in a.1..=b.1.min(a.1.saturating_add(SPAN)) {
                if let Some(list) = self.point_grid.get(&(i, j)) {
                    out.extend(list.iter().copied().filter(|&v| self.degree[v as usize] > 0 && !skip.contains(&v)));
                }
            }
        }
        out
    }

    /// Alive front edges whose grid cells meet the box.
    fn edges_near(&mut self, lo: [f64; 2], hi: [f64; 2]) -> Vec<u32> {
        let mut scratch = std::mem::take(&mut self.scratch);
        self.edge_grid.near(lo, hi, &mut scratch);
        scratch.retain(|&e| self.alive[e as usize]);
        let out = scratch.clone();
        self.scratch = scratch;
        out
    }

    /// Whether triangle `a b c` (c's id `NONE` for a new point at `pc`) can be added on front edge `e`.
    fn valid(&mut self, e: u32, c: u32, pc: [f64; 2], d: f64) -> bool {
        let [a, b] = self.edges[e as usize];
        let (pa, pb) = (self.p(a), self.p(b));
        if orient2d(pa, pb, pc) <= 0.0 {
            return false;
        }
        let lo = [pa[0].min(pb[0]).min(pc[0]), pa[1].min(pb[1]).min(pc[1])];
        let hi = [pa[0].max(pb[0]).max(pc[0]), pa[1].max(pb[1]).max(pc[1])];
        for f in self.edges_near(lo, hi) {
            if f == e {
                continue;
            }
            let [r, s] = self.edges[f as usize];
            let (pr, ps) = (self.p(r), self.p(s));
            // The new front edges a -> c and c -> b; a front edge c -> a or b -> c is closed by them.
            if (r, s) != (c, a) && segments_meet(pa, pc, pr, ps, [a, c, r, s]) {
                return false;
            }
            if (r, s) != (b, c) && segments_meet(pc, pb, pr, ps, [c, b, r, s]) {
                return false;
            }
        }
        let r = NEW_EDGE_CLEARANCE * d;
        for v in self.vertices_near([lo[0] - r, lo[1] - r], [hi[0] + r, hi[1] + r], [a, b, c]) {
            let q = self.p(v);
            if orient2d(pa, pb, q) >= 0.0 && orient2d(pb, pc, q) >= 0.0 && orient2d(pc, pa, q) >= 0.0 {
                return false;
            }
            // A vertex next to a new edge would leave a sliver for later.
            if segment_distance(q, pa, pc) < r || segment_distance(q, pc, pb) < r {
                return false;
            }
        }
        // A new front edge that closes a loop of three leaves a triangle with no choice: it must be
        // acceptable too.
        if c != NONE {
            let closes = |from: u32, to: u32| {
                // Vertices x with front edges from -> x and x -> to, alive.
                self.outgoing[from as usize]
                    .iter()
                    .filter(|&&f| self.alive[f as usize])
                    .map(|&f| self.edges[f as usize][1])
                    .filter(|&x| self.by_direction.contains_key(&(x, to)))
                    .collect::<Vec<u32>>()
            };
            let mut rest = Vec::new();
            if !self.by_direction.contains_key(&(c, a)) {
                // New edge a -> c: a loop a -> c -> x -> a.
                rest.extend(closes(c, a).into_iter().filter(|&x| x != b).map(|x| [a, c, x]));
            }
            if !self.by_direction.contains_key(&(b, c)) {
                // New edge c -> b: a loop c -> b -> x -> c.
                rest.extend(closes(b, c).into_iter().filter(|&x| x != a).map(|x| [c, b, x]));
            }
            let bound = FALLBACK_MIN_ANGLE;
            if rest.iter().any(|t| min_angle(self.p(t[0]), self.p(t[1]), self.p(t[2])) < bound) {
                return false;
            }
        }
        true
    }

    /// A new apex keeps clear of the front (distances, constructions).
    fn clear(&mut self, e: u32, p: [f64; 2], d: f64) -> bool {
        let [a, b] = self.edges[e as usize];
        let r = VERTEX_CLEARANCE.max(EDGE_CLEARANCE) * d;
        let (lo, hi) = ([p[0] - r, p[1] - r], [p[0] + r, p[1] + r]);
        if self.vertices_near(lo, hi, [a, b, NONE]).iter().any(|&v| distance(self.p(v), p) < VERTEX_CLEARANCE * d) {
            return false;
        }
        for f in self.edges_near(lo, hi) {
            let [r, s] = self.edges[f as usize];
            if f == e {
                continue;
            }
            if segment_distance(p, self.p(r), self.p(s)) < EDGE_CLEARANCE * d {
                return false;
            }
        }
        true
    }

    /// The apex for front edge `e`, if a valid one is found.
    fn apex(&mut self, e: u32, h: f64, fallback: bool) -> Option<(u32, [f64; 2], Apex)> {
        let [a, b] = self.edges[e as usize];
        let (pa, pb) = (self.p(a), self.p(b));
        let l = distance(pa, pb);
        if l.is_nan() || l <= 0.0 {
            return None;
        }
        let d = h.clamp(MIN_GROWTH * l, MAX_GROWTH * l);
        let normal = [-(pb[1] - pa[1]) / l, (pb[0] - pa[0]) / l];
        let mid = lerp(pa, pb, 0.5);
        let height = d * 3f64.sqrt() / 2.0;
        let at = |s: f64| [mid[0] + normal[0] * height * s, mid[1] + normal[1] * height * s];
        let ideal = at(1.0);
        let r = SEARCH_FACTOR * d;
        let mut candidates: Vec<u32> = self
            .vertices_near([ideal[0] - r, ideal[1] - r], [ideal[0] + r, ideal[1] + r], [a, b, NONE])
            .into_iter()
            .filter(|&v| orient2d(pa, pb, self.p(v)) > 0.0 && distance(self.p(v), ideal) <= r)
            .collect();
        candidates.sort_by(|&x, &y| distance(self.p(x), ideal).total_cmp(&distance(self.p(y), ideal)).then(x.cmp(&y)));
        candidates.dedup();
        let near: Vec<u32> =
            candidates.iter().copied().take_while(|&v| distance(self.p(v), ideal) < NEAR_VERTEX_FACTOR * d).collect();
        for c in near {
            if self.valid(e, c, self.p(c), d) {
                return Some((c, self.p(c), Apex::Existing));
            }
        }
        for s in [1.0, LOWER_APEX] {
            let p = at(s);
            if self.clear(e, p, d) && self.valid(e, NONE, p, d) {
                return Some((NONE, p, Apex::New));
            }
        }
        if !fallback {
            return None;
        }
        let mut far: Vec<(f64, u32)> = candidates
            .iter()
            .map(|&c| (min_angle(pa, pb, self.p(c)), c))
            .filter(|&(angle, _)| angle >= FALLBACK_MIN_ANGLE)
            .collect();
        far.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)));
        for (_, c) in far {
            if self.valid(e, c, self.p(c), d) {
                return Some((c, self.p(c), Apex::Existing));
            }
        }
        None
    }
}

/// The widest run of grid cells a query covers (queries are a few `h` wide; this only bounds loops).
const SPAN: i64 = 4096;

/// The closed segments `pq` and `rs` (vertex ids in `ids`, `NONE` for a new point) meet somewhere
/// other than at an endpoint they share. Exact.
fn segments_meet(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2], ids: [u32; 4]) -> bool {
    let same = |x: u32, y: u32| x != NONE && x == y;
    let shared = [(0, 2), (0, 3), (1, 2), (1, 3)].iter().filter(|&&(i, j)| same(ids[i], ids[j])).count();
    if shared >= 2 {
        return true; // the same edge
    }
    if shared == 1 {
        // Shared end o, other ends x (of pq) and y (of rs): they overlap when collinear and on the
        // same side of o.
        let (o, x, y) = if same(ids[0], ids[2]) {
            (p, q, s)
        } else if same(ids[0], ids[3]) {
            (p, q, r)
        } else if same(ids[1], ids[2]) {
            (q, p, s)
        } else {
            (q, p, r)
        };
        return orient2d(o, x, y) == 0.0 && dot_sign(x, y, o) > 0;
    }
    let (o1, o2, o3, o4) = (orient2d(p, q, r), orient2d(p, q, s), orient2d(r, s, p), orient2d(r, s, q));
    let opposite = |x: f64, y: f64| (x > 0.0 && y < 0.0) || (x < 0.0 && y > 0.0);
    if opposite(o1, o2) && opposite(o3, o4) {
        return true;
    }
    (o1 == 0.0 && super::on_segment(p, q, r))
        || (o2 == 0.0 && super::on_segment(p, q, s))
        || (o3 == 0.0 && super::on_segment(r, s, p))
        || (o4 == 0.0 && super::on_segment(r, s, q))
}

pub(crate) fn advancing_front(shape: &Shape, options: &StructuredOptions) -> Result<(Mesh2D, Vec<FrontStep>)> {
    let h = shape.h;
    let estimate = shape.area() / (3f64.sqrt() / 4.0 * h * h) + shape.perimeter() / h;
    if estimate > options.max_triangles as f64 {
        return Err(over_budget(h, estimate, options));
    }
    let mut points = shape.vertices.clone();
    let rings = shape.resample(&mut points, options)?;
    let (segments, sources) = ring_segments(&rings);
    let mut front = Front {
        degree: Vec::new(),
        outgoing: Vec::new(),
        points: Vec::new(),
        edges: Vec::new(),
        alive: Vec::new(),
        by_direction: HashMap::new(),
        edge_grid: SegmentGrid::new(Vec::new(), h, [shape.bbox[0], shape.bbox[1]]),
        point_grid: HashMap::new(),
        queue: BinaryHeap::new(),
        scratch: Vec::new(),
    };
    for &p in &points {
        front.add_point(p);
    }
    for s in segments.chunks_exact(2) {
        front.add_edge(s[0], s[1]);
    }
    let max_steps = (MAX_STEPS_FACTOR * estimate) as usize + 2 * front.edges.len() + 16;
    let mut steps: Vec<FrontStep> = Vec::new();
    let (mut waiting, mut passes, mut progress) = (Vec::new(), 0usize, false);
    while steps.len() < max_steps {
        let Some(Reverse((_, e))) = front.queue.pop() else {
            if waiting.is_empty() || (!progress && passes > 0) || passes >= MAX_PASSES {
                break;
            }
            passes += 1;
            progress = false;
            for e in std::mem::take(&mut waiting) {
                if front.alive[e as usize] {
                    let [a, b] = front.edges[e as usize];
                    front.queue.push(Reverse((distance(front.p(a), front.p(b)).to_bits(), e)));
                }
            }
            continue;
        };
        if !front.alive[e as usize] {
            continue;
        }
        // The first pass only takes near vertices and new apexes; fallbacks wait for the rest.
        let Some((c, pc, apex)) = front.apex(e, h, passes > 0) else {
            waiting.push(e);
            continue;
        };
        let [a, b] = front.edges[e as usize];
        let c = if c == NONE { front.add_point(pc) } else { c };
        front.kill(e);
        for (u, v) in [(a, c), (c, b)] {
            match front.by_direction.get(&(v, u)).copied() {
                Some(f) => front.kill(f),
                None => front.add_edge(u, v),
            }
        }
        steps.push(FrontStep { triangle: [a, b, c], apex });
        progress = true;
    }
    // Close what is left.
    let remaining: Vec<[u32; 2]> =
        front.edges.iter().zip(&front.alive).filter(|(_, &alive)| alive).map(|(e, _)| *e).collect();
    let closure = triangulate_loops(&front.points, &remaining, &[])?;
    for t in closure.chunks_exact(3) {
        steps.push(FrontStep { triangle: [t[0], t[1], t[2]], apex: Apex::Closure });
    }
    let triangles: Vec<u32> = steps.iter().flat_map(|s| s.triangle).collect();
    let mesh = finish(&front.points, triangles, segments, sources, shape.vertices.len());
    Ok((mesh, steps))
}
