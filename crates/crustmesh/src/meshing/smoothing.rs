//! What the mesh smoothers share ([`crate::meshing::lloyd`], [`crate::meshing::odt`]): which vertices may move and how,
//! the constrained re-triangulation after each move, the minimum-angle guard, budgets and the
//! per-iteration history.
//!
//! A smoother moves every **free** vertex (one on no segment) to a target its rule computes from
//! the current mesh (Jacobi style: every target from the same mesh), slides the vertices inside an
//! input segment along it (or keeps them, [`Boundary::Fixed`]), keeps input corners where they
//! are, and re-triangulates: the constrained Delaunay triangulation of the moved vertices with the
//! same segment edges (spade's CDT), carved as before (each segment edge remembers on which side
//! the domain was, and with which region attribute).
//!
//! # Guarantees
//! - The segments are the same edges (same vertex pairs) before and after; corners never move; a
//!   sliding vertex stays on the line of its input segment, between its neighbours on it; a free
//!   vertex moves only inside its own star (the union of its triangles), so it crosses no segment.
//! - With the guard on ([`SmoothOptions::keep_angle_range`], the default), no iteration returns a mesh
//!   whose smallest angle is below the input's: the moves that spoil it are taken back.
//! - Every run stops: after `iterations`, when the relative energy change falls below `tolerance`,
//!   or when `time_limit_ms` has passed (then [`History::complete`] is false).

use crate::delaunay::cdt;
use crate::error::Result;
use crate::kernel::predicates::{incircle, orient2d};
use crate::meshing::mesh::Mesh2D;
use spade::Triangulation as _;
use std::collections::HashMap;
use std::rc::Rc;

/// A smoother's rule: the targets of the current state, and its energy.
pub(crate) type Rule = dyn Fn(&Smoother) -> (Vec<[f64; 2]>, f64);

/// No neighbour (outside the convex hull).
pub(crate) const NONE: u32 = u32::MAX;

/// What the vertices on segments do (`"slide"`, `"fixed"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub enum Boundary {
    /// Vertices inside an input segment slide along it (input corners stay).
    Slide,
    /// Every vertex on a segment stays where it is (the default, as CGAL's Mesh_2 optimisers do:
    /// smoothing cannot add boundary vertices, and sliding the few there are rarely helps).
    #[default]
    Fixed,
}

/// The density of Lloyd's centroids (`"uniform"`, `"meshSize"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub enum Density {
    /// rho = 1: the cells become equal, and a graded mesh loses its grading.
    Uniform,
    /// rho = h^-4, with h each input vertex's mean edge length, carried by the vertex and
    /// interpolated linearly over the triangles: the cells keep the input's sizes (CVT cells of
    /// a density rho have diameters about rho^(-1/4) in 2D).
    #[default]
    MeshSize,
}

/// Options of [`crate::meshing::lloyd::lloyd`] and [`crate::meshing::odt::odt`].
#[derive(Clone)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct SmoothOptions {
    /// At most this many iterations (default 100).
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::count"))]
    pub iterations: usize,
    /// Stop when the energy changes by less than this fraction in one iteration (default 1e-7;
    /// 0: run every iteration).
    pub tolerance: f64,
    /// What vertices on segments do (default [`Boundary::Fixed`]).
    pub boundary: Boundary,
    /// Take back the moves that would bring an angle below the input's smallest or above its
    /// largest (default true): smoothing then never worsens the angle range.
    pub keep_angle_range: bool,
    /// A vertex on two segment edges without a known input segment (a mesh given as arrays) slides
    /// when its two neighbours and itself are collinear up to this: |orient2d| at most this times
    /// the squared distance between the neighbours (default 1e-12, far above rounding, far below
    /// any real corner).
    pub collinear_tolerance: f64,
    /// Lloyd's density (default [`Density::MeshSize`]; ODT ignores it).
    pub density: Density,
    /// Stop after this many milliseconds (0: no limit), measured by `clock` (`timeLimit` in
    /// options objects).
    #[cfg_attr(feature = "serde", serde(rename = "timeLimit"))]
    pub time_limit_ms: f64,
    /// Milliseconds from any origin. Natively `None` uses the system clock; in wasm the binding
    /// passes `Date.now`.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub clock: Option<Rc<dyn Fn() -> f64>>,
}

impl Default for SmoothOptions {
    fn default() -> Self {
        SmoothOptions {
            iterations: 100,
            tolerance: 1e-7,
            boundary: Boundary::Fixed,
            keep_angle_range: true,
            collinear_tolerance: 1e-12,
            density: Density::MeshSize,
            time_limit_ms: 0.0,
            clock: None,
        }
    }
}

impl std::fmt::Debug for SmoothOptions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SmoothOptions")
            .field("iterations", &self.iterations)
            .field("tolerance", &self.tolerance)
            .field("boundary", &self.boundary)
            .field("keep_angle_range", &self.keep_angle_range)
            .field("collinear_tolerance", &self.collinear_tolerance)
            .field("density", &self.density)
            .field("time_limit_ms", &self.time_limit_ms)
            .finish()
    }
}

impl SmoothOptions {
    /// Checks the values: `tolerance` finite and at least 0, `collinearTolerance` in [0, 1),
    /// `timeLimit` at least 0.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`](crate::Error::InvalidArgument) naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        let bad = |argument: &'static str, v: f64, expected: &str| Err(crate::options::invalid(argument, v, expected));
        if !(self.tolerance >= 0.0 && self.tolerance.is_finite()) {
            return bad("tolerance", self.tolerance, "a finite number >= 0");
        }
        if !(self.collinear_tolerance >= 0.0 && self.collinear_tolerance < 1.0) {
            return bad("collinearTolerance", self.collinear_tolerance, "a number in [0, 1)");
        }
        if self.time_limit_ms.is_nan() || self.time_limit_ms < 0.0 {
            return bad("timeLimit", self.time_limit_ms, "a number of milliseconds >= 0");
        }
        Ok(())
    }
}

/// What a smoothing run did, one entry per iteration and one before the first.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct History {
    /// The smoother's energy (CVT for Lloyd, ODT for ODT) of the input, then after each iteration.
    pub energy: Vec<f64>,
    /// Smallest angle (degrees) of the input, then after each iteration.
    pub min_angle: Vec<f64>,
    /// Largest angle (degrees) of the input, then after each iteration.
    pub max_angle: Vec<f64>,
    /// Iterations run.
    pub iterations: usize,
    /// Moves taken back by the minimum-angle guard, over all iterations.
    pub reverted: usize,
    /// True when the energy change fell below `tolerance`.
    pub converged: bool,
    /// False when the time limit stopped the run.
    pub complete: bool,
}

/// How a vertex may move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Kind {
    /// In no triangle: left out of the re-triangulation.
    Unused,
    /// An input corner, or any segment vertex with [`Boundary::Fixed`].
    Fixed,
    /// Inside an input segment: on the line from `a` to `b`, between its chain neighbours.
    Slide { a: [f64; 2], b: [f64; 2], prev: u32, next: u32 },
    /// On no segment.
    Free,
}

/// The current triangulation, as flat arrays: triangle `t` has corners `v[3t..3t+3]`
/// (counter-clockwise) and, across its edge k (from corner k to corner k+1), the neighbour
/// `n[3t + k]` (NONE outside the hull).
pub(crate) struct Tris {
    pub v: Vec<u32>,
    pub n: Vec<u32>,
    /// Whether the triangle is in the domain.
    pub inside: Vec<bool>,
    /// Its region attribute.
    pub attribute: Vec<f64>,
    /// Whether edge k of triangle t is a segment edge (index 3t + k).
    pub constrained: Vec<bool>,
    /// A triangle at each vertex (NONE when unused).
    pub at: Vec<u32>,
}

impl Tris {
    pub(crate) fn len(&self) -> usize {
        self.v.len() / 3
    }

    /// The triangles around vertex `x` (every one, in the domain or not), with `x`'s corner slot.
    pub(crate) fn star(&self, x: u32, out: &mut Vec<(u32, usize)>) {
        out.clear();
        let start = self.at[x as usize];
        if start == NONE {
            return;
        }
        let slot = |t: u32| (0..3).find(|&k| self.v[3 * t as usize + k] == x).unwrap_or(0);
        // Counter-clockwise: across the edge entering x (corner k+2 to corner k).
        let mut t = start;
        loop {
            let k = slot(t);
            out.push((t, k));
            let next = self.n[3 * t as usize + (k + 2) % 3];
            if next == NONE || next == start || out.len() > 4096 {
                if next == start {
                    return;
                }
                break;
            }
            t = next;
        }
        // Clockwise from the start, when the counter-clockwise walk met the hull.
        let mut t = self.n[3 * start as usize + slot(start)];
        while t != NONE && out.len() <= 4096 {
            let k = slot(t);
            out.push((t, k));
            t = self.n[3 * t as usize + k];
        }
    }
}

/// The state every smoother works on.
pub(crate) struct Smoother {
    pub mesh: Mesh2D,
    pub pos: Vec<[f64; 2]>,
    pub kind: Vec<Kind>,
    pub tris: Tris,
    /// Lloyd's density at each vertex (1 for [`Density::Uniform`]).
    pub rho: Vec<f64>,
    /// Directed segment edge (a, b) -> the region attribute of the domain on its left.
    side: HashMap<(u32, u32), f64>,
    /// Segment edges, as vertex pairs.
    constraints: Vec<[u32; 2]>,
    /// The used vertices in insertion order (BRIO of the input positions).
    order: Vec<u32>,
    pub options: SmoothOptions,
    /// The guard's range: the input's smallest and largest angle (radians), measured the way the
    /// guard tests them.
    floor: f64,
    ceiling: f64,
    start_ms: f64,
}

impl Smoother {
    pub(crate) fn new(mesh: &Mesh2D, options: &SmoothOptions) -> Result<Smoother> {
        options.check()?;
        let n = mesh.vertices.len() / 2;
        let checked = Mesh2D::from_parts(mesh.vertices.clone(), mesh.triangles.clone(), mesh.segments.clone())?;
        let pos: Vec<[f64; 2]> = (0..n).map(|i| checked.vertex(i as u32)).collect();
        // Neighbours across each edge, by sorting the edges (no hashing over the whole mesh).
        let attribute = |t: usize| mesh.triangle_attributes.get(t).copied().unwrap_or(0.0);
        let nt = mesh.triangles.len() / 3;
        let mut neighbour = vec![NONE; 3 * nt];
        let mut keyed: Vec<(u64, u32)> = (0..3 * nt as u32)
            .map(|i| {
                let t = i as usize / 3;
                let (a, b) = (mesh.triangles[i as usize], mesh.triangles[3 * t + (i as usize % 3 + 1) % 3]);
                (((a.min(b) as u64) << 32) | a.max(b) as u64, i)
            })
            .collect();
        keyed.sort_unstable();
        let mut boundary = Vec::new();
        let mut k = 0;
        while k < keyed.len() {
            if k + 1 < keyed.len() && keyed[k + 1].0 == keyed[k].0 {
                let (i, j) = (keyed[k].1, keyed[k + 1].1);
                neighbour[i as usize] = j / 3;
                neighbour[j as usize] = i / 3;
                k += 2;
            } else {
                boundary.push(keyed[k].0);
                k += 1;
            }
        }
        // The constraints: the mesh's segments and its boundary edges (an edge of one triangle).
        let mut source: HashMap<(u32, u32), u32> = HashMap::new();
        for (s, e) in mesh.segments.chunks_exact(2).enumerate() {
            let src = mesh.segment_sources.get(s).copied().unwrap_or(u32::MAX);
            source.insert((e[0].min(e[1]), e[0].max(e[1])), src);
        }
        for key in boundary {
            source.entry(((key >> 32) as u32, key as u32)).or_insert(u32::MAX);
        }
        let mut side = HashMap::new();
        let mut constrained = vec![false; 3 * nt];
        for (t, c) in mesh.triangles.chunks_exact(3).enumerate() {
            for k in 0..3 {
                let (a, b) = (c[k], c[(k + 1) % 3]);
                if source.contains_key(&(a.min(b), a.max(b))) {
                    side.insert((a, b), attribute(t));
                    constrained[3 * t + k] = true;
                }
            }
        }
        let mut constraints: Vec<[u32; 2]> = source.keys().map(|&(a, b)| [a, b]).collect();
        constraints.sort_unstable();
        // Kinds.
        let mut used = vec![false; n];
        for &v in &mesh.triangles {
            used[v as usize] = true;
        }
        let mut around: Vec<Vec<(u32, u32)>> = vec![Vec::new(); n];
        for e in &constraints {
            let src = source[&(e[0], e[1])];
            around[e[0] as usize].push((e[1], src));
            around[e[1] as usize].push((e[0], src));
        }
        let slides = |x: usize| -> bool {
            let r = &around[x];
            if r.len() != 2 {
                return false;
            }
            if r[0].1 != u32::MAX && r[0].1 == r[1].1 {
                return true;
            }
            if r[0].1 != u32::MAX || r[1].1 != u32::MAX {
                return false;
            }
            let (p, q) = (pos[r[0].0 as usize], pos[r[1].0 as usize]);
            let d2 = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
            orient2d(p, pos[x], q).abs() <= options.collinear_tolerance * d2
                && (pos[x][0] - p[0]) * (q[0] - pos[x][0]) + (pos[x][1] - p[1]) * (q[1] - pos[x][1]) > 0.0
        };
        let mut kind = vec![Kind::Free; n];
        for x in 0..n {
            kind[x] = if !used[x] {
                Kind::Unused
            } else if around[x].is_empty() {
                Kind::Free
            } else if options.boundary == Boundary::Fixed || !slides(x) {
                Kind::Fixed
            } else {
                // The ends of the chain of sliding vertices through x: the line to slide on.
                let end = |mut from: u32, mut at: u32| {
                    for _ in 0..n {
                        if !slides(at as usize) {
                            break;
                        }
                        let r = &around[at as usize];
                        let next = if r[0].0 == from { r[1].0 } else { r[0].0 };
                        from = at;
                        at = next;
                    }
                    at
                };
                let (prev, next) = (around[x][0].0, around[x][1].0);
                let (a, b) = (end(x as u32, prev), end(x as u32, next));
                if a == b || !slides(x) {
                    Kind::Fixed
                } else {
                    Kind::Slide { a: pos[a as usize], b: pos[b as usize], prev, next }
                }
            };
        }
        let mut rho = vec![1.0; n];
        if options.density == Density::MeshSize {
            let mut sum = vec![(0.0, 0u32); n];
            for c in mesh.triangles.chunks_exact(3) {
                for k in 0..3 {
                    let (a, b) = (c[k] as usize, c[(k + 1) % 3] as usize);
                    let l = ((pos[a][0] - pos[b][0]).powi(2) + (pos[a][1] - pos[b][1]).powi(2)).sqrt();
                    for v in [a, b] {
                        sum[v].0 += l;
                        sum[v].1 += 1;
                    }
                }
            }
            let h: Vec<f64> = sum.iter().map(|&(l, c)| if c > 0 { l / c as f64 } else { 0.0 }).collect();
            let smallest = h.iter().copied().filter(|&x| x > 0.0).fold(f64::INFINITY, f64::min);
            for (r, &x) in rho.iter_mut().zip(&h) {
                if x > 0.0 {
                    *r = (smallest / x).powi(4);
                }
            }
        }
        let used_ids: Vec<u32> = (0..n as u32).filter(|&x| used[x as usize]).collect();
        let flat: Vec<f64> = used_ids.iter().flat_map(|&x| pos[x as usize]).collect();
        let order: Vec<u32> =
            crate::kernel::order::brio_order(&flat).into_iter().map(|k| used_ids[k as usize]).collect();
        let start_ms = match (&options.clock, options.time_limit_ms > 0.0) {
            (Some(c), true) => c(),
            _ => 0.0,
        };
        let mut s = Smoother {
            mesh: checked,
            pos,
            kind,
            rho,
            tris: Tris { v: vec![], n: vec![], inside: vec![], attribute: vec![], constrained: vec![], at: vec![] },
            side,
            constraints,
            order,
            options: options.clone(),
            floor: 0.0,
            ceiling: std::f64::consts::PI,
            start_ms,
        };
        s.mesh.triangle_attributes = mesh.triangle_attributes.clone();
        s.mesh.segment_sources = mesh.segment_sources.clone();
        s.mesh.stats = mesh.stats.clone();
        // The input's own triangles, as they are: the first re-triangulation flips them to
        // constrained Delaunay.
        let mut at = vec![NONE; n];
        for (t, c) in mesh.triangles.chunks_exact(3).enumerate() {
            for &x in c {
                at[x as usize] = t as u32;
            }
        }
        s.tris = Tris {
            v: mesh.triangles.clone(),
            n: neighbour,
            inside: vec![true; nt],
            attribute: (0..nt).map(attribute).collect(),
            constrained,
            at,
        };
        // The guard's range, measured the way it will test it.
        (s.floor, s.ceiling) = range(&s.tris, &s.pos).unwrap_or((0.0, std::f64::consts::PI));
        Ok(s)
    }

    /// The constrained Delaunay triangulation of `pos` from the current connectivity, by Lawson's
    /// flips (exact `incircle`), when every current triangle is still counter-clockwise at `pos`
    /// (a valid constrained triangulation, which flips turn into the constrained Delaunay one);
    /// otherwise a rebuild ([`Smoother::triangulate`]).
    pub(crate) fn retriangulate(&self, pos: &[[f64; 2]]) -> Result<Option<Tris>> {
        let t0 = &self.tris;
        let valid = (0..t0.len()).all(|f| {
            let [a, b, c] = [0, 1, 2].map(|k| pos[t0.v[3 * f + k] as usize]);
            orient2d(a, b, c) > 0.0
        });
        if !valid {
            return self.triangulate(pos);
        }
        let mut t = Tris {
            v: t0.v.clone(),
            n: t0.n.clone(),
            inside: t0.inside.clone(),
            attribute: t0.attribute.clone(),
            constrained: t0.constrained.clone(),
            at: t0.at.clone(),
        };
        let mut stack: Vec<(u32, usize)> = (0..t.len() as u32).flat_map(|f| (0..3).map(move |k| (f, k))).collect();
        let mut flips = 0usize;
        let limit = 64 * t.v.len() + 1024;
        while let Some((f, k)) = stack.pop() {
            let (f, i) = (f as usize, 3 * f as usize + k);
            let g = t.n[i];
            if g == NONE || t.constrained[i] {
                continue;
            }
            let g = g as usize;
            let (a, b, c) = (t.v[i], t.v[3 * f + (k + 1) % 3], t.v[3 * f + (k + 2) % 3]);
            let Some(j) = (0..3).find(|&j| t.v[3 * g + j] == b && t.v[3 * g + (j + 1) % 3] == a) else {
                continue;
            };
            let d = t.v[3 * g + (j + 2) % 3];
            if incircle(pos[a as usize], pos[b as usize], pos[c as usize], pos[d as usize]) <= 0.0 {
                continue;
            }
            flips += 1;
            if flips > limit {
                return self.triangulate(pos);
            }
            // (a, b, c) and (b, a, d) become (c, a, d) in f and (d, b, c) in g.
            let (n_ca, n_bc) = (t.n[3 * f + (k + 2) % 3], t.n[3 * f + (k + 1) % 3]);
            let (c_ca, c_bc) = (t.constrained[3 * f + (k + 2) % 3], t.constrained[3 * f + (k + 1) % 3]);
            let (n_ad, n_db) = (t.n[3 * g + (j + 1) % 3], t.n[3 * g + (j + 2) % 3]);
            let (c_ad, c_db) = (t.constrained[3 * g + (j + 1) % 3], t.constrained[3 * g + (j + 2) % 3]);
            t.v[3 * f..3 * f + 3].copy_from_slice(&[c, a, d]);
            t.n[3 * f..3 * f + 3].copy_from_slice(&[n_ca, n_ad, g as u32]);
            t.constrained[3 * f..3 * f + 3].copy_from_slice(&[c_ca, c_ad, false]);
            t.v[3 * g..3 * g + 3].copy_from_slice(&[d, b, c]);
            t.n[3 * g..3 * g + 3].copy_from_slice(&[n_db, n_bc, f as u32]);
            t.constrained[3 * g..3 * g + 3].copy_from_slice(&[c_db, c_bc, false]);
            for (outer, from, to) in [(n_ad, g, f), (n_bc, f, g)] {
                if outer != NONE {
                    let o = 3 * outer as usize;
                    for m in 0..3 {
                        if t.n[o + m] == from as u32 {
                            let (p, q) = (t.v[o + m], t.v[o + (m + 1) % 3]);
                            // The edge shared with the new triangle: (d, a) for f, (c, b) for g.
                            let shared = if to == f { (d, a) } else { (c, b) };
                            if (p, q) == shared {
                                t.n[o + m] = to as u32;
                            }
                        }
                    }
                }
            }
            t.at[a as usize] = f as u32;
            t.at[c as usize] = f as u32;
            t.at[d as usize] = f as u32;
            t.at[b as usize] = g as u32;
            stack.extend([(f as u32, 0), (f as u32, 1), (g as u32, 0), (g as u32, 1)]);
        }
        Ok(Some(t))
    }

    /// The constrained Delaunay triangulation of `pos` with the segment edges, carved; None when
    /// the positions are not valid (vertices merged, segments crossing).
    pub(crate) fn triangulate(&self, pos: &[[f64; 2]]) -> Result<Option<Tris>> {
        let n = pos.len();
        let mut spade_of = vec![NONE; n];
        for (k, &x) in self.order.iter().enumerate() {
            spade_of[x as usize] = k as u32;
        }
        let points = self.order.iter().map(|&x| pos[x as usize]);
        let edges =
            self.constraints.iter().map(|e| [spade_of[e[0] as usize] as usize, spade_of[e[1] as usize] as usize]);
        let Some((mut cdt, constraints)) = cdt::build(points, edges)? else {
            return Ok(None);
        };
        if !constraints.all_single() {
            return Ok(None);
        }
        let faces = cdt.num_inner_faces();
        let mut t = Tris {
            v: Vec::with_capacity(3 * faces),
            n: Vec::with_capacity(3 * faces),
            inside: vec![false; faces],
            attribute: vec![0.0; faces],
            constrained: Vec::with_capacity(3 * faces),
            at: vec![NONE; n],
        };
        // spade's inner faces are 1..=faces; triangle f - 1 here.
        for f in cdt.inner_faces() {
            let vs = f.vertices().map(|v| self.order[v.fix().index()]);
            let edges = f.adjacent_edges();
            for k in 0..3 {
                let e = edges.iter().find(|e| self.order[e.from().fix().index()] == vs[k]).unwrap_or(&edges[k]);
                t.v.push(vs[k]);
                t.n.push(e.rev().face().as_inner().map_or(NONE, |g| g.fix().index() as u32 - 1));
                t.constrained.push(e.as_undirected().is_constraint_edge());
            }
            for &x in &vs {
                t.at[x as usize] = f.fix().index() as u32 - 1;
            }
        }
        // Carving: components between segment edges, inside when a segment edge with the domain
        // on its left bounds them.
        let all: Vec<cdt::Face> = cdt.fixed_inner_faces().collect();
        for start in all {
            if *cdt.face(start).data() != cdt::UNSET {
                continue;
            }
            let members = cdt::flood(&mut cdt, vec![start], cdt::DOMAIN, cdt::UNSET);
            let region = members.iter().find_map(|g| {
                let f = g.index() - 1;
                (0..3).find_map(|k| {
                    let i = 3 * f + k;
                    if t.constrained[i] {
                        self.side.get(&(t.v[i], t.v[3 * f + (k + 1) % 3])).copied()
                    } else {
                        None
                    }
                })
            });
            if let Some(a) = region {
                for g in members {
                    t.inside[g.index() - 1] = true;
                    t.attribute[g.index() - 1] = a;
                }
            }
        }
        Ok(Some(t))
    }

    /// Smallest and largest angle of the domain triangles (degrees).
    pub(crate) fn angle_range(&self, t: &Tris, pos: &[[f64; 2]]) -> (f64, f64) {
        range(t, pos).map_or((0.0, 0.0), |(lo, hi)| (lo.to_degrees(), hi.to_degrees()))
    }

    fn now(&self) -> f64 {
        match &self.options.clock {
            Some(c) => c(),
            None => system_ms(),
        }
    }

    fn out_of_time(&self) -> bool {
        self.options.time_limit_ms > 0.0 && self.now() - self.start_ms > self.options.time_limit_ms
    }

    /// The position a vertex takes when asked to go to `target`: free vertices go as far towards
    /// it as their star allows (halving the step up to 8 times), sliding vertices to the target's
    /// projection on their line, clamped between the midpoints to their chain neighbours.
    pub(crate) fn allowed(&self, x: u32, target: [f64; 2], star: &mut Vec<(u32, usize)>) -> [f64; 2] {
        let p = self.pos[x as usize];
        if !(target[0].is_finite() && target[1].is_finite()) {
            return p;
        }
        match self.kind[x as usize] {
            Kind::Free => {
                self.tris.star(x, star);
                let mut d = [target[0] - p[0], target[1] - p[1]];
                for _ in 0..8 {
                    let q = [p[0] + d[0], p[1] + d[1]];
                    let ok = star.iter().all(|&(t, k)| {
                        let t = t as usize;
                        let (b, c) = (
                            self.pos[self.tris.v[3 * t + (k + 1) % 3] as usize],
                            self.pos[self.tris.v[3 * t + (k + 2) % 3] as usize],
                        );
                        orient2d(q, b, c) > 0.0
                    });
                    if ok {
                        return q;
                    }
                    d = [d[0] * 0.5, d[1] * 0.5];
                }
                p
            }
            Kind::Slide { a, b, prev, next } => {
                let ab = [b[0] - a[0], b[1] - a[1]];
                let len2 = ab[0] * ab[0] + ab[1] * ab[1];
                let param = |q: [f64; 2]| ((q[0] - a[0]) * ab[0] + (q[1] - a[1]) * ab[1]) / len2;
                let (s, sp, sn) = (param(p), param(self.pos[prev as usize]), param(self.pos[next as usize]));
                let (lo, hi) =
                    if sp < sn { ((s + sp) / 2.0, (s + sn) / 2.0) } else { ((s + sn) / 2.0, (s + sp) / 2.0) };
                let u = param(target).clamp(lo, hi);
                if lo >= hi || lo.is_nan() || hi.is_nan() || !u.is_finite() {
                    return p;
                }
                [a[0] + u * ab[0], a[1] + u * ab[1]]
            }
            Kind::Fixed | Kind::Unused => p,
        }
    }

    /// Takes back moves until no triangle of the current connectivity, at the new positions, has
    /// an angle outside the input's range [floor, ceiling] or is inverted. The constrained Delaunay
    /// triangulation of the new positions then keeps the floor too: among the triangulations of a
    /// point set with the same segments it maximises the smallest angle, and the current
    /// connectivity is one of them. (The ceiling is checked again after re-triangulating.)
    /// Returns the number of moves taken back.
    fn guard(&self, next: &mut [[f64; 2]]) -> usize {
        let t = &self.tris;
        let ok = |f: usize, next: &[[f64; 2]]| {
            let [a, b, c] = [0, 1, 2].map(|k| next[t.v[3 * f + k] as usize]);
            if orient2d(a, b, c) <= 0.0 {
                return false;
            }
            angles(a, b, c).iter().all(|&x| x >= self.floor && x <= self.ceiling)
        };
        let mut suspects: Vec<usize> = (0..t.len()).filter(|&f| t.inside[f]).collect();
        let mut reverted = 0;
        let mut star = Vec::new();
        // Each round takes back at least one move, so this ends.
        loop {
            let mut back = Vec::new();
            for &f in &suspects {
                if !ok(f, next) {
                    back.extend((0..3).map(|k| t.v[3 * f + k]).filter(|&x| next[x as usize] != self.pos[x as usize]));
                }
            }
            if back.is_empty() {
                return reverted;
            }
            suspects.clear();
            for x in back {
                if next[x as usize] != self.pos[x as usize] {
                    next[x as usize] = self.pos[x as usize];
                    reverted += 1;
                    t.star(x, &mut star);
                    suspects.extend(star.iter().filter(|&&(f, _)| t.inside[f as usize]).map(|&(f, _)| f as usize));
                }
            }
            suspects.sort_unstable();
            suspects.dedup();
        }
    }

    /// Runs at most `iterations` of `rule`, which gives the targets of the current state and its
    /// energy (one pass computes both).
    pub(crate) fn run(&mut self, rule: &Rule) -> Result<History> {
        let mut h = History { complete: true, ..Default::default() };
        loop {
            let (goal, e) = rule(self);
            let (lo, hi) = self.angle_range(&self.tris, &self.pos);
            let before = h.energy.last().copied();
            h.energy.push(e);
            h.min_angle.push(lo);
            h.max_angle.push(hi);
            if let Some(before) = before {
                if (before - e).abs() <= self.options.tolerance * before.abs() {
                    h.converged = true;
                    break;
                }
            }
            if h.iterations == self.options.iterations {
                break;
            }
            if self.out_of_time() {
                h.complete = false;
                break;
            }
            let mut star = Vec::new();
            let mut next: Vec<[f64; 2]> =
                (0..self.pos.len() as u32).map(|x| self.allowed(x, goal[x as usize], &mut star)).collect();
            if self.options.keep_angle_range {
                h.reverted += self.guard(&mut next);
            }
            let mut tris = None;
            for round in 0..4 {
                let t = if round == 3 { None } else { self.retriangulate(&next)? };
                let Some(t) = t else {
                    // Invalid positions (merged vertices, crossing segments), or still too large an
                    // angle after three rounds: no move this iteration.
                    next.clone_from(&self.pos);
                    break;
                };
                let widest = (0..t.len()).filter(|&f| t.inside[f]).all(|f| {
                    let [a, b, d] = [0, 1, 2].map(|k| next[t.v[3 * f + k] as usize]);
                    angles(a, b, d).iter().all(|&x| x <= self.ceiling)
                });
                if !self.options.keep_angle_range || widest {
                    tris = Some(t);
                    break;
                }
                // Delaunay keeps the smallest angle, not the largest: take back the moved corners
                // of the triangles above the ceiling, and check again.
                for f in (0..t.len()).filter(|&f| t.inside[f]) {
                    let c = [0, 1, 2].map(|k| t.v[3 * f + k]);
                    let [a, b, d] = c.map(|x| next[x as usize]);
                    if angles(a, b, d).iter().any(|&x| x > self.ceiling) {
                        for x in c {
                            if next[x as usize] != self.pos[x as usize] {
                                next[x as usize] = self.pos[x as usize];
                                h.reverted += 1;
                            }
                        }
                    }
                }
                h.reverted += self.guard(&mut next);
            }
            match tris {
                Some(t) if next != self.pos => {
                    h.iterations += 1;
                    self.pos = next;
                    self.tris = t;
                }
                _ => {
                    // Nothing moved: a fixed point.
                    h.converged = true;
                    break;
                }
            }
        }
        Ok(h)
    }

    /// The mesh of the current state: the input's vertex ids, segments and sources, the new
    /// triangles (the domain's, counter-clockwise) with their region attributes.
    pub(crate) fn into_mesh(self) -> Mesh2D {
        let mut mesh = self.mesh;
        for (x, p) in self.pos.iter().enumerate() {
            mesh.vertices[2 * x] = p[0];
            mesh.vertices[2 * x + 1] = p[1];
        }
        mesh.triangles.clear();
        mesh.triangle_attributes.clear();
        for f in 0..self.tris.len() {
            if self.tris.inside[f] {
                mesh.triangles.extend_from_slice(&self.tris.v[3 * f..3 * f + 3]);
                mesh.triangle_attributes.push(self.tris.attribute[f]);
            }
        }
        mesh.stats.unfixed.clear();
        mesh.measure();
        mesh
    }
}

/// A triangle's three angles (radians; 0 at a corner with a zero-length edge), each as the atan2
/// of the cross and dot products of its edges: accurate to a few ulps from angles of 1e-300 to
/// angles next to pi, where arc cosines round to 0 below about 1e-8 radians and arc sines lose
/// digits near a right angle.
fn angles(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> [f64; 3] {
    let corner = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        let (u, v) = ([q[0] - p[0], q[1] - p[1]], [r[0] - p[0], r[1] - p[1]]);
        (u[0] * v[1] - u[1] * v[0]).abs().atan2(u[0] * v[0] + u[1] * v[1])
    };
    [corner(a, b, c), corner(b, c, a), corner(c, a, b)]
}

/// The smallest and largest angle (radians) of the domain triangles, None without any.
fn range(t: &Tris, pos: &[[f64; 2]]) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for f in (0..t.len()).filter(|&f| t.inside[f]) {
        let [a, b, c] = [0, 1, 2].map(|k| pos[t.v[3 * f + k] as usize]);
        for x in angles(a, b, c) {
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

#[cfg(not(target_arch = "wasm32"))]
fn system_ms() -> f64 {
    use std::time::{SystemTime, UNIX_EPOCH};
    SystemTime::now().duration_since(UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64() * 1e3)
}

#[cfg(target_arch = "wasm32")]
fn system_ms() -> f64 {
    // No clock without the host's: a time limit needs `clock` (the binding passes Date.now).
    0.0
}

#[cfg(test)]
mod tests {
    use super::angles;

    #[test]
    fn the_guard_resolves_angles_that_cosines_cannot() {
        // Two triangles with corners at a of 1e-9 and 1.1e-9 radians: their cosines both round to
        // 1, their angles as the guard measures them keep their order and their values.
        let (a, b) = ([0.0, 0.0], [1.0, 0.0]);
        let (thin, less_thin) = ([1.0, 1e-9], [1.0, 1.1e-9]);
        let cos = |c: [f64; 2]| (b[0] * c[0] + b[1] * c[1]) / (c[0] * c[0] + c[1] * c[1]).sqrt();
        assert_eq!(cos(thin), cos(less_thin), "the case needs angles whose cosines round equal");
        let (x, y) = (angles(a, b, thin)[0], angles(a, b, less_thin)[0]);
        assert!(x < y);
        assert!((x - 1e-9).abs() <= 1e-24 && (y - 1.1e-9).abs() <= 1e-24, "{x} {y}");
        // Next to pi: the three angles of a flat triangle sum to pi, its widest just below.
        let flat = angles([0.0, 0.0], [2.0, 0.0], [1.0, 1e-9]);
        assert!((flat.iter().sum::<f64>() - std::f64::consts::PI).abs() <= 1e-15);
        assert!(flat[2] < std::f64::consts::PI && flat[2] > std::f64::consts::PI - 3e-9);
    }
}
