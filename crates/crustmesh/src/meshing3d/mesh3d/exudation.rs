//! Sliver exudation, the third stage of sliver removal (after ODT smoothing and perturbation, in
//! CGAL's order): vertices get weights, and the mesh becomes the *regular* (weighted Delaunay)
//! tetrahedralization of the weighted vertices, whose weights are chosen so that slivers
//! disappear. No vertex moves.
//!
//! Raising the weight of a vertex `v` grows its power cell: tetrahedra next to its star whose
//! orthosphere `v` comes into conflict with (exact [`power_test`]) join the star, which is
//! re-made as the cone from `v` over the enlarged cavity's boundary (Edelsbrunner and Shah's
//! insertion in a regular triangulation; the star only grows as the weight rises). Pumping `v`
//! (Cheng, Dey, Edelsbrunner, Facello and Teng) walks its weight up through the critical weights at
//! which the next neighbour joins (its power distance to that neighbour's orthosphere, see
//! [`critical_weight`]), up to `(ratio N(v))^2` with `N(v)` the distance to the nearest vertex of
//! its star and `ratio` = [`SliverOptions::exudation_weight_ratio`] (below 1/2, so that no vertex
//! disappears). Each weight gives a candidate star; the one that makes the smallest dihedral
//! angle of the region largest is kept when it is larger than the region's before.
//!
//! Slivers (smallest dihedral angle below [`SliverOptions::target_angle`]) are taken worst first,
//! each of their four vertices is pumped, and the best of the four is applied. Rounds repeat until
//! none helps or [`SliverOptions::exudation_rounds`] is reached.
//!
//! # Guarantees
//!
//! - Every new star is checked exactly before it is applied: its tetrahedra are positive (exact
//!   [`orient3d`]), it has exactly the cavity's boundary (each face of the cavity's boundary in
//!   one new tetrahedron, the boundary faces of the domain through `v` kept, every other face in
//!   two), and it keeps every vertex. So the result is a tetrahedralization of the same domain
//!   with the same boundary faces and vertices.
//! - Cavities never cross a boundary face of the domain: the result is the regular
//!   tetrahedralization of the weighted vertices constrained by the boundary; every interior face
//!   is locally regular (checked by [`check_regular`] in the tests).
//! - The smallest dihedral angle never decreases; deterministic.
//!
//! # Limitations
//!
//! - Critical weights are found in floating point, then confirmed by the exact test (a weight
//!   just above each one is tried).
//! - The result is no longer the Delaunay tetrahedralization of the vertices, but the regular
//!   one of the vertices with [`super::Mesh3d::weights`].
//! - Stars are judged by dihedral angles only: the radius-edge bound of refinement is not kept.
//! - Only a sliver's own four vertices are pumped; slivers that no weight of theirs within the
//!   bound removes are left (after perturbation, the few that are left are usually such).
//!
//! # References
//!
//! - S.-W. Cheng, T. K. Dey, H. Edelsbrunner, M. A. Facello and S.-H. Teng, *Sliver exudation*,
//!   J. ACM 47, 2000.
//! - H. Edelsbrunner and N. R. Shah, *Incremental topological flipping works for regular
//!   triangulations*, Algorithmica 15, 1996.
//! - The CGAL project, *3D Mesh Generation*: `exude_mesh_3`.
//!
//! ```
//! use crustmesh::mesh3d::{exudation::check_regular, mesh3d, Mesh3dOptions, SliverOptions};
//! let sphere = crustmesh::polyhedron::icosphere(1.0, 2);
//! // Exudation alone, after refinement.
//! let slivers = SliverOptions { odt_iterations: 0, perturbation_rounds: 0, ..SliverOptions::default() };
//! let m = mesh3d(&sphere, &Mesh3dOptions { max_volume: 0.01, slivers, ..Mesh3dOptions::default() })?;
//! let (before, after) = (&m.report.stages[0].quality, &m.report.stages[1].quality);
//! assert!(after.min_dihedral > before.min_dihedral);
//! assert!(m.report.exudation.weighted > 0);
//! check_regular(&m.vertices, &m.tetrahedra, &m.weights).unwrap();
//! # Ok::<(), crustmesh::Error>(())
//! ```

use std::collections::HashMap;

use super::quality::dihedral_angles;
use super::slivers::SliverOptions;
use crate::error::Result;
use crate::kernel::power::{critical_weight, power_test};
use crate::kernel::predicates::orient3d;

const NONE: u32 = u32::MAX;
/// Weights tried per pumped vertex at most (each makes one more neighbour join the star).
const MAX_STEPS: usize = 24;

/// What exudation did.
#[derive(Debug, Clone, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct ExudationReport {
    /// Rounds run.
    pub rounds: usize,
    /// Weight changes applied (a vertex can be pumped more than once).
    pub pumped: usize,
    /// Vertices with a nonzero weight at the end.
    pub weighted: usize,
}

/// The mesh being exuded: tetrahedra with adjacency, dead ones left in place.
struct Exuder<'a> {
    vertices: &'a [f64],
    tets: Vec<[u32; 4]>,
    nbr: Vec<[u32; 4]>,
    alive: Vec<bool>,
    angle: Vec<f64>,
    vertex_tet: Vec<u32>,
    weight: Vec<f64>,
    max_weight: Vec<f64>,
    /// Scratch marks: `mark[t] == stamp` while `t` is in the cavity being built.
    mark: Vec<u32>,
    stamp: u32,
}

/// New tetrahedra of a star, each with its neighbour across the face opposite the pumped vertex.
type Cone = Vec<([u32; 4], u32)>;

/// A new star for a vertex: apply by removing `removed` and adding `added`.
struct Plan {
    weight: f64,
    score: f64,
    removed: Vec<u32>,
    added: Cone,
}

fn point(v: &[f64], i: u32) -> [f64; 3] {
    let i = 3 * i as usize;
    [v[i], v[i + 1], v[i + 2]]
}

fn min_angle(c: [[f64; 3]; 4]) -> f64 {
    dihedral_angles(c).into_iter().fold(f64::INFINITY, f64::min)
}

fn sorted(mut f: [u32; 3]) -> [u32; 3] {
    f.sort_unstable();
    f
}

/// The face of `t` opposite its position `k` (as a set).
fn face(t: [u32; 4], k: usize) -> [u32; 3] {
    sorted([t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]])
}

impl<'a> Exuder<'a> {
    fn new(vertices: &'a [f64], tetrahedra: &[u32], ratio: f64) -> Result<Self> {
        let n = tetrahedra.len() / 4;
        let neighbors = super::tetrahedron_neighbors(tetrahedra)?;
        let tets: Vec<[u32; 4]> = tetrahedra.chunks_exact(4).map(|t| [t[0], t[1], t[2], t[3]]).collect();
        let nbr =
            (0..n).map(|t| std::array::from_fn(|k| u32::try_from(neighbors[4 * t + k]).unwrap_or(NONE))).collect();
        let nv = vertices.len() / 3;
        let mut vertex_tet = vec![NONE; nv];
        let mut nearest = vec![f64::INFINITY; nv];
        for (i, t) in tets.iter().enumerate() {
            for (k, &a) in t.iter().enumerate() {
                vertex_tet[a as usize] = i as u32;
                for &b in &t[k + 1..] {
                    let (p, q) = (point(vertices, a), point(vertices, b));
                    let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
                    nearest[a as usize] = nearest[a as usize].min(d);
                    nearest[b as usize] = nearest[b as usize].min(d);
                }
            }
        }
        let angle = tets.iter().map(|&t| min_angle(t.map(|v| point(vertices, v)))).collect();
        Ok(Exuder {
            vertices,
            alive: vec![true; n],
            angle,
            tets,
            nbr,
            vertex_tet,
            weight: vec![0.0; nv],
            max_weight: nearest.iter().map(|&d| if d.is_finite() { (ratio * d).powi(2) } else { 0.0 }).collect(),
            mark: vec![0; n],
            stamp: 0,
        })
    }

    fn corners(&self, t: u32) -> [[f64; 3]; 4] {
        self.tets[t as usize].map(|v| point(self.vertices, v))
    }

    fn weights(&self, t: u32) -> [f64; 4] {
        self.tets[t as usize].map(|v| self.weight[v as usize])
    }

    /// The tetrahedra around `v` (its star), by adjacency across the faces through `v`.
    fn star(&self, v: u32) -> Vec<u32> {
        let start = self.vertex_tet[v as usize];
        if start == NONE || !self.alive[start as usize] {
            return Vec::new();
        }
        let mut out = vec![start];
        let mut i = 0;
        while i < out.len() {
            let t = out[i];
            i += 1;
            let tet = self.tets[t as usize];
            for (&a, &n) in tet.iter().zip(&self.nbr[t as usize]) {
                if a != v && n != NONE && !out.contains(&n) {
                    out.push(n);
                }
            }
        }
        out
    }

    fn new_stamp(&mut self) -> u32 {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.mark.iter_mut().for_each(|m| *m = 0);
            self.stamp = 1;
        }
        self.stamp
    }

    /// Is the weighted vertex `(v, w)` in conflict with tetrahedron `t`? (Exact.)
    fn conflicts(&self, t: u32, v: u32, w: f64) -> bool {
        let c = self.corners(t);
        let tw = self.weights(t);
        power_test([c[0], c[1], c[2], c[3], point(self.vertices, v)], [tw[0], tw[1], tw[2], tw[3], w]) > 0.0
    }

    /// The best new star for `v` (see the module documentation), or `None` when no weight up to
    /// its bound improves its region.
    fn pump(&mut self, v: u32) -> Option<Plan> {
        let mut cavity = self.star(v);
        if cavity.is_empty() {
            return None;
        }
        let stamp = self.new_stamp();
        for &t in &cavity {
            self.mark[t as usize] = stamp;
        }
        let p = point(self.vertices, v);
        let mut w = self.weight[v as usize];
        let limit = self.max_weight[v as usize];
        // Candidate stars: (weight, cavity prefix length, new tetrahedra, their smallest angle).
        let mut candidates: Vec<(f64, usize, Cone, f64)> = Vec::new();
        for _ in 0..MAX_STEPS {
            // The smallest critical weight above the current one, over the cavity's neighbours.
            let mut next = f64::INFINITY;
            for &t in &cavity {
                for &n in &self.nbr[t as usize] {
                    if n != NONE && self.mark[n as usize] != stamp {
                        let cw = critical_weight(self.corners(n), self.weights(n), p);
                        if cw > w && cw < next {
                            next = cw;
                        }
                    }
                }
            }
            if next.is_nan() || next > limit {
                break;
            }
            w = (next + next.abs() * 1e-9 + f64::MIN_POSITIVE).min(limit);
            // Grow the cavity: every neighbour in conflict joins, and so on.
            let before = cavity.len();
            let mut i = 0;
            while i < cavity.len() {
                let t = cavity[i];
                i += 1;
                for k in 0..4 {
                    let n = self.nbr[t as usize][k];
                    if n != NONE && self.mark[n as usize] != stamp && self.conflicts(n, v, w) {
                        self.mark[n as usize] = stamp;
                        cavity.push(n);
                    }
                }
            }
            if cavity.len() == before {
                continue;
            }
            if let Some((added, new_min)) = self.cone(v, &cavity, stamp) {
                candidates.push((w, cavity.len(), added, new_min));
            }
        }
        // Score of a candidate: the smallest angle of the whole final cavity region after it.
        let mut suffix_min = vec![f64::INFINITY; cavity.len() + 1];
        for i in (0..cavity.len()).rev() {
            suffix_min[i] = suffix_min[i + 1].min(self.angle[cavity[i] as usize]);
        }
        let base = suffix_min[0];
        let mut best: Option<Plan> = None;
        for (weight, len, added, new_min) in candidates {
            let score = new_min.min(suffix_min[len]);
            if score > base && best.as_ref().map_or(true, |b| score > b.score) {
                best = Some(Plan { weight, score, removed: cavity[..len].to_vec(), added });
            }
        }
        best
    }

    /// The cone from `v` over the boundary of `cavity` (all marked with `stamp`), checked exactly
    /// (see the module documentation); with its smallest dihedral angle.
    fn cone(&self, v: u32, cavity: &[u32], stamp: u32) -> Option<(Cone, f64)> {
        let mut added = Vec::new();
        let mut through_v: Vec<[u32; 3]> = Vec::new();
        for &t in cavity {
            let tet = self.tets[t as usize];
            for k in 0..4 {
                let n = self.nbr[t as usize][k];
                if n != NONE && self.mark[n as usize] == stamp {
                    continue;
                }
                match tet.iter().position(|&a| a == v) {
                    Some(j) if j == k => added.push((tet, n)),
                    Some(_) => {
                        if n != NONE {
                            return None; // a face through v is shared with a tetrahedron outside
                        }
                        through_v.push(face(tet, k));
                    }
                    None => {
                        let mut new = tet;
                        new[k] = v;
                        added.push((new, n));
                    }
                }
            }
        }
        // Positive, with the cavity's boundary exactly.
        let mut count: HashMap<[u32; 3], u32> = HashMap::with_capacity(3 * added.len());
        let mut new_min = f64::INFINITY;
        let mut kept = Vec::with_capacity(4 * added.len());
        for &(t, _) in &added {
            let c = t.map(|a| point(self.vertices, a));
            if orient3d(c[0], c[1], c[2], c[3]) <= 0.0 {
                return None;
            }
            new_min = new_min.min(min_angle(c));
            for k in 0..4 {
                if t[k] != v {
                    *count.entry(face(t, k)).or_insert(0) += 1;
                }
            }
            kept.extend_from_slice(&t);
        }
        for f in &through_v {
            if count.get(f) != Some(&1) {
                return None;
            }
        }
        if count.iter().any(|(f, &c)| c != 2 && !(c == 1 && through_v.contains(f))) {
            return None;
        }
        // Every vertex of the cavity is kept.
        for &t in cavity {
            if self.tets[t as usize].iter().any(|a| !kept.contains(a)) {
                return None;
            }
        }
        Some((added, new_min))
    }

    fn apply(&mut self, v: u32, plan: Plan) {
        for &t in &plan.removed {
            self.alive[t as usize] = false;
        }
        let first = self.tets.len() as u32;
        let mut open: HashMap<[u32; 3], (u32, usize)> = HashMap::new();
        for (i, &(t, outside)) in plan.added.iter().enumerate() {
            let id = first + i as u32;
            self.tets.push(t);
            self.alive.push(true);
            self.mark.push(0);
            self.angle.push(min_angle(t.map(|a| point(self.vertices, a))));
            let mut nb = [NONE; 4];
            for k in 0..4 {
                if t[k] == v {
                    nb[k] = outside;
                    if outside != NONE {
                        // The outside neighbour pointed at a removed tetrahedron across this face.
                        let f = face(t, k);
                        let o = outside as usize;
                        for j in 0..4 {
                            if face(self.tets[o], j) == f {
                                self.nbr[o][j] = id;
                            }
                        }
                    }
                } else if let Some((other, j)) = open.remove(&face(t, k)) {
                    nb[k] = other;
                    self.nbr[other as usize][j] = id;
                }
                if t[k] != v && nb[k] == NONE {
                    open.insert(face(t, k), (id, k));
                }
            }
            self.nbr.push(nb);
            for &a in &t {
                self.vertex_tet[a as usize] = id;
            }
        }
        self.weight[v as usize] = plan.weight;
    }
}

/// Exudes the slivers of the positively oriented tetrahedra `tetrahedra` (four vertex ids each)
/// over `vertices` in place (see the [module documentation](self)); returns the weights per
/// vertex and what was done.
pub(super) fn exude(
    vertices: &[f64],
    tetrahedra: &mut Vec<u32>,
    options: &SliverOptions,
    progress: &mut dyn FnMut(super::Mesh3dProgress),
) -> Result<(Vec<f64>, ExudationReport)> {
    let mut ex = Exuder::new(vertices, tetrahedra, options.exudation_weight_ratio)?;
    let mut report = ExudationReport::default();
    for round in 0..options.exudation_rounds {
        progress(super::Mesh3dProgress { stage: "exudation", done: round, total: options.exudation_rounds });
        let mut slivers: Vec<u32> = (0..ex.tets.len() as u32)
            .filter(|&t| ex.alive[t as usize] && ex.angle[t as usize] < options.target_angle)
            .collect();
        if slivers.is_empty() {
            break;
        }
        report.rounds += 1;
        slivers.sort_by(|&a, &b| ex.angle[a as usize].total_cmp(&ex.angle[b as usize]).then(a.cmp(&b)));
        let mut applied = 0;
        for t in slivers {
            if !ex.alive[t as usize] {
                continue;
            }
            let mut best: Option<(u32, Plan)> = None;
            for v in ex.tets[t as usize] {
                if let Some(plan) = ex.pump(v) {
                    if best.as_ref().map_or(true, |(_, b)| plan.score > b.score) {
                        best = Some((v, plan));
                    }
                }
            }
            if let Some((v, plan)) = best {
                ex.apply(v, plan);
                applied += 1;
            }
        }
        report.pumped += applied;
        if applied == 0 {
            break;
        }
    }
    tetrahedra.clear();
    for (t, tet) in ex.tets.iter().enumerate() {
        if ex.alive[t] {
            tetrahedra.extend_from_slice(tet);
        }
    }
    report.weighted = ex.weight.iter().filter(|&&w| w != 0.0).count();
    Ok((ex.weight, report))
}

/// Checks that the tetrahedra are a regular tetrahedralization of the weighted vertices, locally:
/// every face shared by two tetrahedra is locally regular (the apex of either is not in conflict
/// with the other, exact [`power_test`]; orthogonal allowed). Faces of one tetrahedron are the
/// domain's boundary and are not tested. The error names the first face that is not, or the array
/// that does not fit the others (weights one per vertex, ids of vertices).
pub fn check_regular(vertices: &[f64], tetrahedra: &[u32], weights: &[f64]) -> core::result::Result<(), String> {
    let n = vertices.len() / 3;
    if vertices.len() % 3 != 0 {
        return Err(format!("vertices: {} values, not x, y, z per vertex", vertices.len()));
    }
    if weights.len() != n {
        return Err(format!("weights: {} values for {n} vertices", weights.len()));
    }
    if let Some(k) = tetrahedra.iter().position(|&v| v as usize >= n) {
        return Err(format!("tetrahedra[{k}] = {} is not a vertex (there are {n})", tetrahedra[k]));
    }
    let neighbors = super::tetrahedron_neighbors(tetrahedra).map_err(|e| e.to_string())?;
    let tet = |t: usize| [tetrahedra[4 * t], tetrahedra[4 * t + 1], tetrahedra[4 * t + 2], tetrahedra[4 * t + 3]];
    for t in 0..tetrahedra.len() / 4 {
        let a = tet(t);
        for k in 0..4 {
            let Ok(n) = usize::try_from(neighbors[4 * t + k]) else { continue };
            let b = tet(n);
            let Some(apex) = b.iter().copied().find(|x| !a.contains(x)) else {
                return Err(format!("tetrahedra {t} and {n} have the same vertices"));
            };
            let c = a.map(|i| point(vertices, i));
            let w = a.map(|i| weights[i as usize]);
            let s = power_test(
                [c[0], c[1], c[2], c[3], point(vertices, apex)],
                [w[0], w[1], w[2], w[3], weights[apex as usize]],
            );
            if s > 0.0 {
                return Err(format!("vertex {apex} of tetrahedron {n} is in conflict with tetrahedron {t} {a:?}"));
            }
        }
    }
    Ok(())
}
