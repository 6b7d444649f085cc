//! Manifold extraction: from a set of candidate triangles over samples (the crust's or the
//! cocone's, which contain the surface plus a few extra triangles around slivers) to a
//! consistently oriented surface with no non-manifold edge (Amenta, Bern and Kamvysselis 1998;
//! Amenta, Choi, Dey and Leekha 2000).
//!
//! Two stages, as in the papers:
//!
//! 1. **Pruning sharp edges.** Around an edge, sort its triangles by angle. The edge is *sharp*
//!    when two consecutive triangles leave a gap larger than [`SHARP_ANGLE`] (`3 pi / 2`: the
//!    surface would fold by more than a right angle there), or when it has a single triangle (a
//!    gap of `2 pi`). Triangles at sharp edges are removed, repeatedly, until no edge is sharp. On a
//!    dense sample of a smooth closed surface this removes the dangling triangles ("fins") and
//!    keeps the surface.
//! 2. **Walking the outer surface.** Start from a seed triangle at the sample with the largest `x`
//!    (a convex-hull vertex of its component), oriented so its normal points to `+x`. At each edge
//!    of an oriented triangle, rotate around the edge from the triangle through the outside (the
//!    side its normal points to); the first candidate met is the neighbour, oriented to match.
//!    The angular order is decided by exact `orient3d` signs. A neighbour is added only when every
//!    edge keeps at most two triangles traversing it in opposite directions, so the result has no
//!    non-manifold edge and one orientation, by construction.
//!
//! The walk prefers the triangles that survived pruning and falls back on the pruned ones only
//! where none is left at an edge. That keeps what pruning alone would destroy on a scan with
//! holes: single-triangle edges at a hole make pruning eat into the surface from its boundary, and
//! the walk puts that band back. When samples remain outside the surface, a new walk starts at the
//! one with the largest `x` among them (another component).
//!
//! # Guarantees
//!
//! - Every edge of the output has one or two triangles, traversing it in opposite directions (a
//!   consistently oriented surface, possibly with boundary).
//! - On a component sampled densely enough that the walk closes it, the normals point outward
//!   (right-hand rule, README.md), starting from the seed at the component's largest `x`.
//!
//! Two repairs follow in [`crate::reconstruction3d::crust3d`] and [`crate::reconstruction3d::cocone`]: [`remove_pinches`] (where two
//! fans touch at a vertex, all but the largest are removed) and [`close_holes`] (loops of a few
//! edges are triangulated).
//!
//! # Limitations
//!
//! - [`extract`] alone does not guarantee manifold vertices: two fans may touch at a vertex where
//!   the candidates do ([`check`] reports them; [`remove_pinches`] removes them).
//! - The order of the walk is a breadth-first search; where candidates conflict, the first
//!   feasible one in angular order wins, which on undersampled regions may leave a hole.
//! - Nested components (a surface inside another) are oriented as seen from outside the outer one.
//!
//! # References
//!
//! - N. Amenta, M. Bern and M. Kamvysselis, *A New Voronoi-Based Surface Reconstruction
//!   Algorithm*, SIGGRAPH 1998 (section 5, manifold extraction).
//! - N. Amenta, S. Choi, T. K. Dey and N. Leekha, *A simple algorithm for homeomorphic surface
//!   reconstruction*, SoCG 2000.
//! - T. K. Dey, *Curve and Surface Reconstruction: Algorithms with Mathematical Analysis*,
//!   Cambridge University Press, 2006 (chapter 4).
//!
//! ```
//! // The eight triangles of an octahedron, given in scrambled orientations.
//! let coords = [1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0];
//! let candidates = [0, 2, 4, 2, 1, 4, 1, 3, 4, 0, 4, 3, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5];
//! let surface = crustmesh::manifold::extract(&coords, &candidates, crustmesh::manifold::SHARP_ANGLE);
//! let report = crustmesh::manifold::check(6, &surface.triangles);
//! assert!(report.is_closed_manifold());
//! assert_eq!(report.euler_characteristic(), 2);
//! assert!(crustmesh::manifold::signed_volume(&coords, &surface.triangles) > 0.0); // outward
//! ```

use crate::kernel::geometry::{cross3 as cross, dot3 as dot, sub3 as sub};
use crate::kernel::predicates::orient3d;
use std::collections::VecDeque;

/// The default gap (radians) above which an edge is sharp: `3 pi / 2`.
pub const SHARP_ANGLE: f64 = 1.5 * std::f64::consts::PI;

/// The output of [`extract`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Extraction {
    /// The surface: three sample ids per triangle, consistently oriented.
    pub triangles: Vec<u32>,
    /// The candidates left after pruning (three ids each, as given), for the lessons.
    pub pruned: Vec<u32>,
}

type P3 = [f64; 3];

/// Candidate triangles with their edges, in sorted, flat arrays.
struct Complex {
    tris: Vec<[u32; 3]>,
    /// The three edge ids of each triangle: edge `k` joins corners `k` and `k + 1`.
    tri_edges: Vec<[u32; 3]>,
    /// Endpoints of each edge, the smaller id first.
    edges: Vec<[u32; 2]>,
    /// CSR of the triangles at each edge.
    edge_start: Vec<u32>,
    edge_tris: Vec<u32>,
    /// CSR of the triangles at each vertex.
    vertex_start: Vec<u32>,
    vertex_tris: Vec<u32>,
}

impl Complex {
    fn new(n: usize, candidates: &[u32]) -> Complex {
        let mut tris: Vec<[u32; 3]> = candidates
            .chunks_exact(3)
            .filter(|t| t.iter().all(|&v| (v as usize) < n) && t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
            .map(|t| {
                let mut s = [t[0], t[1], t[2]];
                s.sort_unstable();
                s
            })
            .collect();
        tris.sort_unstable();
        tris.dedup();
        // (edge key, triangle, side) sorted by key.
        let mut entries: Vec<(u64, u32, u8)> = Vec::with_capacity(3 * tris.len());
        for (t, tri) in tris.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                let (a, b) = if a < b { (a, b) } else { (b, a) };
                entries.push((((a as u64) << 32) | b as u64, t as u32, k as u8));
            }
        }
        entries.sort_unstable();
        let mut tri_edges = vec![[0u32; 3]; tris.len()];
        let mut edges = Vec::new();
        let mut edge_start = vec![0u32];
        let mut edge_tris = Vec::with_capacity(entries.len());
        for (i, &(key, t, k)) in entries.iter().enumerate() {
            if i > 0 && entries[i - 1].0 != key {
                edge_start.push(edge_tris.len() as u32);
            }
            if i == 0 || entries[i - 1].0 != key {
                edges.push([(key >> 32) as u32, key as u32]);
            }
            tri_edges[t as usize][k as usize] = edges.len() as u32 - 1;
            edge_tris.push(t);
        }
        edge_start.push(edge_tris.len() as u32);
        if edges.is_empty() {
            edge_start = vec![0];
        }
        let mut count = vec![0u32; n + 1];
        for tri in &tris {
            for &v in tri {
                count[v as usize + 1] += 1;
            }
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let vertex_start = count.clone();
        let mut vertex_tris = vec![0u32; 3 * tris.len()];
        for (t, tri) in tris.iter().enumerate() {
            for &v in tri {
                vertex_tris[count[v as usize] as usize] = t as u32;
                count[v as usize] += 1;
            }
        }
        Complex { tris, tri_edges, edges, edge_start, edge_tris, vertex_start, vertex_tris }
    }

    fn at_edge(&self, e: u32) -> &[u32] {
        &self.edge_tris[self.edge_start[e as usize] as usize..self.edge_start[e as usize + 1] as usize]
    }

    fn at_vertex(&self, v: u32) -> &[u32] {
        &self.vertex_tris[self.vertex_start[v as usize] as usize..self.vertex_start[v as usize + 1] as usize]
    }

    /// The vertex of triangle `t` not on edge `e`.
    fn apex(&self, t: u32, e: u32) -> u32 {
        let [a, b] = self.edges[e as usize];
        *self.tris[t as usize].iter().find(|&&v| v != a && v != b).expect("a triangle has a vertex off each edge")
    }
}

/// Whether edge `e` is sharp among the `alive` triangles at it: one triangle, or a gap between
/// consecutive triangles around it larger than `sharp_angle`. Angles in floating point: a
/// threshold, not a combinatorial decision.
fn is_sharp(cx: &Complex, pts: &[P3], alive: &[bool], e: u32, sharp_angle: f64, angles: &mut Vec<f64>) -> bool {
    let [a, b] = cx.edges[e as usize];
    let (pa, pb) = (pts[a as usize], pts[b as usize]);
    let u = sub(pb, pa);
    let uu = dot(u, u);
    let perp = |p: P3| {
        let w = sub(p, pa);
        let s = dot(w, u) / uu;
        [w[0] - s * u[0], w[1] - s * u[1], w[2] - s * u[2]]
    };
    angles.clear();
    let mut frame: Option<(P3, P3)> = None;
    for &t in cx.at_edge(e) {
        if !alive[t as usize] {
            continue;
        }
        let w = perp(pts[cx.apex(t, e) as usize]);
        let (x, y) = *frame.get_or_insert_with(|| (w, cross(u, w)));
        angles.push(dot(w, y).atan2(dot(w, x) * uu.sqrt()));
    }
    match angles.len() {
        0 => false,
        1 => true,
        _ => {
            angles.sort_unstable_by(f64::total_cmp);
            let mut gap = angles[0] + std::f64::consts::TAU - angles[angles.len() - 1];
            for w in angles.windows(2) {
                gap = gap.max(w[1] - w[0]);
            }
            gap > sharp_angle
        }
    }
}

/// Removes the triangles at sharp edges until no edge is sharp; returns which survive.
fn prune(cx: &Complex, pts: &[P3], sharp_angle: f64) -> Vec<bool> {
    let mut alive = vec![true; cx.tris.len()];
    let mut queued = vec![true; cx.edges.len()];
    let mut queue: VecDeque<u32> = (0..cx.edges.len() as u32).collect();
    let mut angles = Vec::new();
    while let Some(e) = queue.pop_front() {
        queued[e as usize] = false;
        if !is_sharp(cx, pts, &alive, e, sharp_angle, &mut angles) {
            continue;
        }
        for &t in cx.at_edge(e) {
            if !std::mem::replace(&mut alive[t as usize], false) {
                continue;
            }
            for &f in &cx.tri_edges[t as usize] {
                if !queued[f as usize] {
                    queued[f as usize] = true;
                    queue.push_back(f);
                }
            }
        }
    }
    alive
}

/// Angular position of `d` around the directed edge `a -> b`, measured from the triangle
/// `a, b, c` rotating towards its normal (right-hand rule): the half (`0`: the normal's side,
/// `1`: straight on, flat, `2`: the other side, `3`: folded back onto `a, b, c`).
fn half(a: P3, b: P3, c: P3, d: P3) -> u8 {
    let s = orient3d(a, b, c, d);
    if s > 0.0 {
        0
    } else if s < 0.0 {
        2
    } else {
        // Coplanar: straight on, or folded back onto the side of c. The plane through a, b and a
        // point off the triangle's plane separates the two exactly.
        let n = cross(sub(b, a), sub(c, a));
        let off = [a[0] + n[0], a[1] + n[1], a[2] + n[2]];
        let sc = orient3d(a, b, off, c);
        let sd = orient3d(a, b, off, d);
        if sc != 0.0 && sd != 0.0 && (sc > 0.0) == (sd > 0.0) {
            3
        } else {
            1
        }
    }
}

/// Whether `d1` comes strictly before `d2` rotating around `a -> b` from the triangle `a, b, c`
/// through its normal's side (exact).
fn before(a: P3, b: P3, c: P3, d1: P3, d2: P3) -> bool {
    let (h1, h2) = (half(a, b, c, d1), half(a, b, c, d2));
    if h1 != h2 {
        return h1 < h2;
    }
    match h1 {
        0 | 2 => orient3d(a, b, d1, d2) > 0.0,
        _ => false,
    }
}

/// The surface being grown: oriented triangles and, per edge, how many of them use it and in
/// which direction the first one traverses it.
struct Growth {
    triangles: Vec<[u32; 3]>,
    used: Vec<bool>,
    edge_count: Vec<u8>,
    /// Whether the first output triangle at the edge traverses it from its smaller id.
    edge_forward: Vec<bool>,
    covered: Vec<bool>,
}

impl Growth {
    /// Whether the oriented triangle `o` (a candidate `t`) can join.
    fn fits(&self, cx: &Complex, t: u32, o: [u32; 3]) -> bool {
        (0..3).all(|k| {
            let (p, q) = (o[k], o[(k + 1) % 3]);
            let e = edge_of(cx, t, p, q) as usize;
            match self.edge_count[e] {
                0 => true,
                1 => self.edge_forward[e] != (p < q),
                _ => false,
            }
        })
    }

    fn add(&mut self, cx: &Complex, t: u32, o: [u32; 3]) {
        self.used[t as usize] = true;
        for k in 0..3 {
            let (p, q) = (o[k], o[(k + 1) % 3]);
            let e = edge_of(cx, t, p, q) as usize;
            if self.edge_count[e] == 0 {
                self.edge_forward[e] = p < q;
            }
            self.edge_count[e] += 1;
            self.covered[p as usize] = true;
        }
        self.triangles.push(o);
    }
}

/// The edge id of triangle `t` joining `p` and `q`.
fn edge_of(cx: &Complex, t: u32, p: u32, q: u32) -> u32 {
    let key = if p < q { [p, q] } else { [q, p] };
    *cx.tri_edges[t as usize].iter().find(|&&e| cx.edges[e as usize] == key).expect("the edge is the triangle's")
}

/// Extracts a consistently oriented surface from `candidates` (three sample ids per triangle, in
/// any orientation; repeats and triangles with repeated or out-of-range ids are ignored) over the
/// samples `coords` (x, y, z each). `sharp_angle` (radians, [`SHARP_ANGLE`] by default) is the
/// gap above which an edge is sharp. See the [module documentation](self).
pub fn extract(coords: &[f64], candidates: &[u32], sharp_angle: f64) -> Extraction {
    let n = coords.len() / 3;
    let pts: Vec<P3> = coords.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    let cx = Complex::new(n, candidates);
    let alive = prune(&cx, &pts, sharp_angle);
    let pruned = cx.tris.iter().zip(&alive).filter(|(_, &a)| a).flat_map(|(t, _)| *t).collect();

    let mut g = Growth {
        triangles: Vec::new(),
        used: vec![false; cx.tris.len()],
        edge_count: vec![0; cx.edges.len()],
        edge_forward: vec![false; cx.edges.len()],
        covered: vec![false; n],
    };
    // Seeds in decreasing x (then decreasing id, for determinism).
    let mut order: Vec<u32> = (0..n as u32).filter(|&v| !cx.at_vertex(v).is_empty()).collect();
    order.sort_unstable_by(|&i, &j| pts[j as usize][0].total_cmp(&pts[i as usize][0]).then(j.cmp(&i)));
    let mut queue: VecDeque<usize> = VecDeque::new();
    for &v in &order {
        if g.covered[v as usize] {
            continue;
        }
        let Some(seed) = seed_at(&cx, &pts, &alive, &g, v) else { continue };
        queue.push_back(g.triangles.len());
        g.add(&cx, seed.0, seed.1);
        while let Some(i) = queue.pop_front() {
            let o = g.triangles[i];
            for k in 0..3 {
                let (p, q, r) = (o[k], o[(k + 1) % 3], o[(k + 2) % 3]);
                let t = edge_owner(&cx, &g, o, p, q);
                let e = edge_of(&cx, t, p, q);
                if g.edge_count[e as usize] >= 2 {
                    continue;
                }
                if let Some((next, oriented)) = neighbour(&cx, &pts, &alive, &g, e, [p, q, r]) {
                    queue.push_back(g.triangles.len());
                    g.add(&cx, next, oriented);
                }
            }
        }
    }
    Extraction { triangles: g.triangles.iter().flatten().copied().collect(), pruned }
}

/// The candidate index of an output triangle (found through one of its edges).
fn edge_owner(cx: &Complex, g: &Growth, o: [u32; 3], p: u32, q: u32) -> u32 {
    let mut s = o;
    s.sort_unstable();
    let key = if p < q { [p, q] } else { [q, p] };
    // The candidates at the vertex p contain the triangle.
    *cx.at_vertex(key[0])
        .iter()
        .find(|&&t| cx.tris[t as usize] == s && g.used[t as usize])
        .expect("an output triangle is a used candidate")
}

/// The first feasible candidate rotating around the directed edge `p -> q` of the output triangle
/// `p, q, r` through its outside, oriented `q, p, d`; the pruning survivors first.
fn neighbour(cx: &Complex, pts: &[P3], alive: &[bool], g: &Growth, e: u32, o: [u32; 3]) -> Option<(u32, [u32; 3])> {
    let (a, b, c) = (pts[o[0] as usize], pts[o[1] as usize], pts[o[2] as usize]);
    for tier in [true, false] {
        let mut options: Vec<(u32, u32)> = cx
            .at_edge(e)
            .iter()
            .filter(|&&t| !g.used[t as usize] && alive[t as usize] == tier)
            .map(|&t| (t, cx.apex(t, e)))
            .collect();
        // Insertion sort by the exact angular order (few candidates per edge).
        for i in 1..options.len() {
            let mut j = i;
            while j > 0 && before(a, b, c, pts[options[j].1 as usize], pts[options[j - 1].1 as usize]) {
                options.swap(j, j - 1);
                j -= 1;
            }
        }
        for (t, d) in options {
            let oriented = [o[1], o[0], d];
            if g.fits(cx, t, oriented) {
                return Some((t, oriented));
            }
        }
    }
    None
}

/// A seed at vertex `v`: a candidate whose three vertices are not yet covered, the pruning
/// survivors first, with the unit normal closest to the x axis, oriented towards `+x`.
fn seed_at(cx: &Complex, pts: &[P3], alive: &[bool], g: &Growth, v: u32) -> Option<(u32, [u32; 3])> {
    let mut best: Option<(bool, f64, u32)> = None;
    for &t in cx.at_vertex(v) {
        let tri = cx.tris[t as usize];
        if g.used[t as usize] || tri.iter().any(|&w| g.covered[w as usize]) {
            continue;
        }
        let (a, b, c) = (pts[tri[0] as usize], pts[tri[1] as usize], pts[tri[2] as usize]);
        let m = cross(sub(b, a), sub(c, a));
        let len = dot(m, m).sqrt();
        if len.is_nan() || len <= 0.0 {
            continue;
        }
        let score = (m[0] / len).abs();
        let key = (alive[t as usize], score, t);
        let better = match best {
            None => true,
            Some((ba, bs, _)) => (key.0, key.1) > (ba, bs),
        };
        if better {
            best = Some(key);
        }
    }
    let (_, _, t) = best?;
    let tri = cx.tris[t as usize];
    let (a, b, c) = (pts[tri[0] as usize], pts[tri[1] as usize], pts[tri[2] as usize]);
    let m = cross(sub(b, a), sub(c, a));
    Some((t, if m[0] >= 0.0 { tri } else { [tri[0], tri[2], tri[1]] }))
}

/// Union-find root with path halving.
fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        parent[x as usize] = parent[parent[x as usize] as usize];
        x = parent[x as usize];
    }
    x
}

/// The vertices whose triangles form more than one fan (joined through shared edges at the
/// vertex): per such vertex, its fans as lists of triangle indices, the largest first.
fn pinched_fans(tris: &[[u32; 3]]) -> Vec<Vec<Vec<u32>>> {
    // (vertex, previous corner, next corner, triangle), sorted by vertex.
    let mut corners: Vec<(u32, u32, u32, u32)> = Vec::with_capacity(3 * tris.len());
    for (t, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            corners.push((tri[k], tri[(k + 2) % 3], tri[(k + 1) % 3], t as u32));
        }
    }
    corners.sort_unstable();
    let mut out = Vec::new();
    let mut local: Vec<u32> = Vec::new();
    let mut links: Vec<(u32, u32)> = Vec::new();
    let mut i = 0;
    while i < corners.len() {
        let mut j = i;
        while j < corners.len() && corners[j].0 == corners[i].0 {
            j += 1;
        }
        let fan = &corners[i..j];
        local.clear();
        local.extend(0..fan.len() as u32);
        links.clear();
        for (c, &(_, p, q, _)) in fan.iter().enumerate() {
            links.push((p, c as u32));
            links.push((q, c as u32));
        }
        links.sort_unstable();
        for w in links.windows(2) {
            if w[0].0 == w[1].0 {
                let (a, b) = (find(&mut local, w[0].1), find(&mut local, w[1].1));
                local[a as usize] = b;
            }
        }
        let roots: Vec<u32> = (0..fan.len() as u32).map(|c| find(&mut local, c)).collect();
        let mut distinct = roots.clone();
        distinct.sort_unstable();
        distinct.dedup();
        if distinct.len() > 1 {
            let mut fans: Vec<Vec<u32>> = distinct
                .iter()
                .map(|&r| fan.iter().zip(&roots).filter(|(_, &x)| x == r).map(|(c, _)| c.3).collect())
                .collect();
            fans.sort_by(|a: &Vec<u32>, b: &Vec<u32>| b.len().cmp(&a.len()).then(a.cmp(b)));
            out.push(fans);
        }
        i = j;
    }
    out
}

/// Makes every vertex manifold: where the triangles at a vertex form several fans (two sheets
/// touching at a point), the triangles of all but the largest fan are removed, repeatedly (a
/// removal can pinch another vertex), at most `n` rounds. Returns the number of triangles removed.
/// Removing fans opens holes; run [`close_holes`] after it.
pub fn remove_pinches(n: usize, triangles: &mut Vec<u32>) -> usize {
    let before = triangles.len() / 3;
    for _ in 0..n.max(1) {
        let tris: Vec<[u32; 3]> = triangles.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        let pinched = pinched_fans(&tris);
        if pinched.is_empty() {
            break;
        }
        let mut drop = vec![false; tris.len()];
        for fans in &pinched {
            for fan in &fans[1..] {
                fan.iter().for_each(|&t| drop[t as usize] = true);
            }
        }
        *triangles = tris.iter().zip(&drop).filter(|(_, &d)| !d).flat_map(|(t, _)| *t).collect();
    }
    before - triangles.len() / 3
}

/// Closes the holes of an oriented surface whose boundary loop has at most `max_edges` edges (3
/// or more; smaller values close nothing): each such loop, visiting no vertex twice, is
/// triangulated by cutting, one after the other, the ear with the shortest new edge among those
/// whose new edge is not already an edge of the surface. The new triangles are oriented with the
/// surface, so the result stays an oriented surface with no non-manifold edge. Returns the number
/// of holes closed. Loops this rule cannot triangulate are left open.
pub fn close_holes(coords: &[f64], triangles: &mut Vec<u32>, max_edges: usize) -> usize {
    if max_edges < 3 {
        return 0;
    }
    let n = coords.len() / 3;
    let report = check(n, triangles);
    let key = |a: u32, b: u32| ((a.min(b) as u64) << 32) | a.max(b) as u64;
    let mut edges: Vec<u64> =
        triangles.chunks_exact(3).flat_map(|t| [key(t[0], t[1]), key(t[1], t[2]), key(t[2], t[0])]).collect();
    edges.sort_unstable();
    edges.dedup();
    let p = |i: u32| [coords[3 * i as usize], coords[3 * i as usize + 1], coords[3 * i as usize + 2]];
    let mut added: Vec<u64> = Vec::new();
    let mut closed = 0;
    for lp in report.boundary_loops.iter().filter(|l| l.len() <= max_edges) {
        let mut sorted = lp.clone();
        sorted.sort_unstable();
        if sorted.windows(2).any(|w| w[0] == w[1]) {
            continue;
        }
        let mut ring = lp.clone();
        let mut fill: Vec<[u32; 3]> = Vec::new();
        let mut fresh: Vec<u64> = Vec::new();
        let exists =
            |k: u64, fresh: &[u64]| edges.binary_search(&k).is_ok() || added.contains(&k) || fresh.contains(&k);
        let mut ok = true;
        while ring.len() > 3 {
            let m = ring.len();
            let best =
                (0..m).filter(|&i| !exists(key(ring[(i + m - 1) % m], ring[(i + 1) % m]), &fresh)).min_by(|&i, &j| {
                    let d = |i: usize| dist2(p(ring[(i + m - 1) % m]), p(ring[(i + 1) % m]));
                    d(i).total_cmp(&d(j)).then(i.cmp(&j))
                });
            let Some(i) = best else {
                ok = false;
                break;
            };
            let (a, b, c) = (ring[(i + m - 1) % m], ring[i], ring[(i + 1) % m]);
            fill.push([c, b, a]);
            fresh.push(key(a, c));
            ring.remove(i);
        }
        if !ok {
            continue;
        }
        fill.push([ring[2], ring[1], ring[0]]);
        added.extend(fresh);
        triangles.extend(fill.iter().flatten());
        closed += 1;
    }
    closed
}

#[inline]
fn dist2(a: P3, b: P3) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

/// What [`check`] finds in a triangle set.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ManifoldReport {
    /// Vertices used by at least one triangle.
    pub vertices: usize,
    /// Distinct undirected edges.
    pub edges: usize,
    /// Triangles.
    pub faces: usize,
    /// Edges with three or more triangles.
    pub non_manifold_edges: usize,
    /// Edges with two triangles traversing them in the same direction (inconsistent orientation).
    pub misoriented_edges: usize,
    /// Vertices whose triangles form more than one fan.
    pub non_manifold_vertices: usize,
    /// Edges with one triangle, as closed loops of vertex ids (each loop once; the boundary
    /// walked along its triangles' orientation).
    pub boundary_loops: Vec<Vec<u32>>,
    /// Connected components (through shared edges).
    pub components: usize,
    /// Triangles with a repeated or out-of-range vertex id.
    pub degenerate_faces: usize,
}

impl ManifoldReport {
    /// `V - E + F`.
    pub fn euler_characteristic(&self) -> i64 {
        self.vertices as i64 - self.edges as i64 + self.faces as i64
    }

    /// Whether the triangles form a consistently oriented 2-manifold, possibly with boundary.
    pub fn is_oriented_manifold(&self) -> bool {
        self.non_manifold_edges == 0
            && self.misoriented_edges == 0
            && self.non_manifold_vertices == 0
            && self.degenerate_faces == 0
    }

    /// Whether they form a closed, consistently oriented 2-manifold.
    pub fn is_closed_manifold(&self) -> bool {
        self.is_oriented_manifold() && self.boundary_loops.is_empty() && self.faces > 0
    }

    /// The genus of a closed, connected, orientable surface, from `V - E + F = 2 - 2 g`; `None`
    /// when the surface is not one.
    pub fn genus(&self) -> Option<i64> {
        let chi = self.euler_characteristic();
        (self.is_closed_manifold() && self.components == 1 && chi <= 2 && chi % 2 == 0).then_some((2 - chi) / 2)
    }
}

/// The invariant checker of an oriented surface (three vertex ids per triangle, `n` vertices):
/// edge and vertex manifoldness, orientation, boundary loops, components. Sorted arrays, no
/// hashing; `O(F log F)`.
pub fn check(n: usize, triangles: &[u32]) -> ManifoldReport {
    let mut report = ManifoldReport::default();
    let tris: Vec<[u32; 3]> = triangles
        .chunks_exact(3)
        .filter(|t| {
            let ok = t.iter().all(|&v| (v as usize) < n) && t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
            if !ok {
                report.degenerate_faces += 1;
            }
            ok
        })
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    report.faces = tris.len();
    let mut used = vec![false; n];
    tris.iter().flatten().for_each(|&v| used[v as usize] = true);
    report.vertices = used.iter().filter(|&&u| u).count();

    // Directed edges (from, to, triangle), sorted by their undirected key.
    let mut directed: Vec<(u32, u32, u32)> = Vec::with_capacity(3 * tris.len());
    for (t, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            directed.push((tri[k], tri[(k + 1) % 3], t as u32));
        }
    }
    let key = |e: &(u32, u32, u32)| (e.0.min(e.1), e.0.max(e.1));
    directed.sort_unstable_by_key(|e| (key(e), e.0, e.2));
    let mut parent: Vec<u32> = (0..tris.len() as u32).collect();
    let mut boundary: Vec<(u32, u32)> = Vec::new();
    let mut i = 0;
    while i < directed.len() {
        let mut j = i;
        while j < directed.len() && key(&directed[j]) == key(&directed[i]) {
            j += 1;
        }
        report.edges += 1;
        let group = &directed[i..j];
        match group.len() {
            1 => boundary.push((group[0].0, group[0].1)),
            2 => {
                if group[0].0 == group[1].0 {
                    report.misoriented_edges += 1;
                }
            }
            _ => report.non_manifold_edges += 1,
        }
        for w in group.windows(2) {
            let (a, b) = (find(&mut parent, w[0].2), find(&mut parent, w[1].2));
            parent[a as usize] = b;
        }
        i = j;
    }
    report.components = (0..tris.len() as u32).filter(|&t| find(&mut parent, t) == t).count();

    report.non_manifold_vertices = pinched_fans(&tris).len();

    // Boundary loops, following each boundary edge's end to the next unvisited boundary edge.
    boundary.sort_unstable();
    let mut visited = vec![false; boundary.len()];
    for start in 0..boundary.len() {
        if visited[start] {
            continue;
        }
        let mut lp = Vec::new();
        let mut at = start;
        loop {
            visited[at] = true;
            lp.push(boundary[at].0);
            let to = boundary[at].1;
            let from = boundary.partition_point(|e| e.0 < to);
            match (from..boundary.len()).take_while(|&k| boundary[k].0 == to).find(|&k| !visited[k]) {
                Some(k) => at = k,
                None => break,
            }
        }
        report.boundary_loops.push(lp);
    }
    report
}

/// The signed volume enclosed by an oriented surface (positive for outward normals), by the
/// divergence theorem; meaningful for a closed surface.
pub fn signed_volume(coords: &[f64], triangles: &[u32]) -> f64 {
    let p = |i: u32| {
        let i = i as usize * 3;
        [coords[i], coords[i + 1], coords[i + 2]]
    };
    triangles.chunks_exact(3).map(|t| dot(p(t[0]), cross(p(t[1]), p(t[2])))).sum::<f64>() / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> (Vec<f64>, Vec<u32>) {
        let mut coords = Vec::new();
        for i in 0..8 {
            coords.extend([(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]);
        }
        // Two triangles per face, arbitrary orientation, plus a diagonal "fin" through the inside.
        let faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]];
        let mut tris = Vec::new();
        for f in faces {
            tris.extend([f[0], f[1], f[2], f[0], f[2], f[3]]);
        }
        (coords, tris)
    }

    #[test]
    fn cube_with_inner_triangles_gives_the_outer_surface() {
        let (coords, mut tris) = cube();
        // Interior diagonal triangles: they share edges with the faces but lie inside.
        tris.extend([0, 3, 7, 0, 7, 4, 1, 2, 6]);
        let out = extract(&coords, &tris, SHARP_ANGLE);
        let report = check(8, &out.triangles);
        assert!(report.is_closed_manifold(), "{report:?}");
        assert_eq!(report.faces, 12);
        assert_eq!(report.genus(), Some(0));
        assert!((signed_volume(&coords, &out.triangles) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn open_sheet_is_kept_despite_pruning() {
        // A flat 4x4 grid of squares: pruning alone removes everything (boundary edges are
        // sharp), the walk restores it.
        let mut coords = Vec::new();
        for j in 0..5 {
            for i in 0..5 {
                coords.extend([0.0, i as f64, j as f64]);
            }
        }
        let mut tris = Vec::new();
        for j in 0..4u32 {
            for i in 0..4u32 {
                let v = j * 5 + i;
                tris.extend([v, v + 1, v + 6, v, v + 6, v + 5]);
            }
        }
        let out = extract(&coords, &tris, SHARP_ANGLE);
        assert!(out.pruned.is_empty());
        let report = check(25, &out.triangles);
        assert!(report.is_oriented_manifold(), "{report:?}");
        assert_eq!(report.faces, 32);
        assert_eq!(report.boundary_loops.len(), 1);
        assert_eq!(report.boundary_loops[0].len(), 16);
        // The seed faces +x.
        let t = &out.triangles[0..3];
        let p = |i: u32| [coords[3 * i as usize], coords[3 * i as usize + 1], coords[3 * i as usize + 2]];
        assert!(cross(sub(p(t[1]), p(t[0])), sub(p(t[2]), p(t[0])))[0] > 0.0);
    }

    #[test]
    fn checker_finds_each_defect() {
        let (coords, tris) = cube();
        let n = coords.len() / 3;
        let report = check(n, &tris);
        assert!(report.misoriented_edges > 0);
        let oriented = extract(&coords, &tris, SHARP_ANGLE).triangles;
        let mut fin = oriented.clone();
        fin.extend([0, 3, 7]);
        assert_eq!(check(n, &fin).non_manifold_edges, 2);
        let open = &oriented[3..];
        let r = check(n, open);
        assert_eq!(r.boundary_loops.len(), 1);
        assert_eq!(r.boundary_loops[0].len(), 3);
        // Two tetrahedra's surfaces touching at one vertex.
        let two = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 4, 5, 0, 5, 6, 0, 6, 4, 4, 6, 5];
        let r = check(7, &two);
        assert_eq!(r.non_manifold_vertices, 1);
        assert_eq!(r.components, 2);
        assert_eq!(check(7, &[0, 0, 1]).degenerate_faces, 1);
        let mut fixed = two.to_vec();
        assert_eq!(remove_pinches(7, &mut fixed), 3, "one fan of three triangles at the shared vertex goes");
        let r = check(7, &fixed);
        assert_eq!(r.non_manifold_vertices, 0, "{r:?}");
        assert!(r.is_oriented_manifold());
        assert_eq!(r.faces, 5);
    }

    #[test]
    fn small_holes_close_and_large_ones_stay() {
        let (coords, tris) = cube();
        let mut surface = extract(&coords, &tris, SHARP_ANGLE).triangles;
        // Remove one square face (two triangles sharing an edge): a hole of four edges.
        let face =
            surface.chunks_exact(3).position(|t| t.iter().all(|&v| v & 1 == 1)).expect("a triangle on the face x = 1");
        let square: Vec<u32> = surface.chunks_exact(3).flatten().copied().collect();
        let keep: Vec<u32> = square
            .chunks_exact(3)
            .enumerate()
            .filter(|(i, t)| *i != face && !t.iter().all(|&v| v & 1 == 1))
            .flat_map(|(_, t)| t.to_vec())
            .collect();
        surface = keep;
        assert_eq!(check(8, &surface).boundary_loops[0].len(), 4);
        let mut open = surface.clone();
        assert_eq!(close_holes(&coords, &mut open, 3), 0);
        assert_eq!(open, surface);
        assert_eq!(close_holes(&coords, &mut surface, 4), 1);
        let r = check(8, &surface);
        assert!(r.is_closed_manifold(), "{r:?}");
        assert!((signed_volume(&coords, &surface) - 1.0).abs() < 1e-12);
    }
}
