//! Sliver removal, the last stage of 3D meshing: ODT smoothing, then sliver perturbation (CGAL's
//! order), moving only the interior Steiner points ([`Feature::Volume`]) of a conforming Delaunay
//! mesh and re-triangulating.
//!
//! 1. **ODT smoothing** (Chen): each interior vertex moves to the volume-weighted average of the
//!    circumcentres of its tetrahedra, `x* = sum |T| c_T / sum |T|` (Jacobi sweeps: all moves of
//!    a sweep are computed from the same mesh, then the mesh is rebuilt once). A move must stay
//!    strictly inside the vertex's star (so inside the domain) and outside the equatorial sphere of
//!    every boundary face and the diametral sphere of every boundary subsegment (inflated by
//!    [`SliverOptions::guard_margin`]), else it is halved (twice) or dropped.
//! 2. **Sliver perturbation** (Tournois, Srinivasan and Alliez; CGAL's `perturb_mesh_3`): for each
//!    tetrahedron whose smallest dihedral angle is below [`SliverOptions::target_angle`], worst
//!    first, each of its interior vertices is tried at candidate positions (towards and away from
//!    the plane of its opposite face, and deterministic pseudo-random directions, at steps of
//!    [`SliverOptions::step`], a half and a sixth of it times the shortest edge at the vertex). A
//!    candidate is scored on the *Delaunay* star it would get, computed exactly in a local
//!    tetrahedralization of the vertex's two-ring (the cavity of the new position, and the
//!    re-triangulated hole of the old one). The best candidate is kept if it raises the smallest
//!    dihedral angle of the tetrahedra it replaces. Moves of non-adjacent vertices are applied
//!    together and the mesh is rebuilt once per round.
//!
//! After every sweep or round the whole mesh is re-triangulated ([`Delaunay3d::new`], exact, ids
//! kept) and the inside classified by the flood fill of [`mod@super::conforming`] (inside flips across
//! boundary faces, the outside of the hull is outside). The moves are **accepted** only if the fill
//! is consistent, the boundary of the inside is exactly the old set of boundary faces and every
//! vertex is in an inside tetrahedron; otherwise the moved vertices near the problem are put back
//! and the round is rebuilt again. Then every new tetrahedron is charged to the moved vertices it
//! contains (or, for the re-triangulated hole a vertex left, to its moved neighbours), and a moved
//! vertex is put back when a tetrahedron charged to it is worse than its threshold: for
//! perturbation, not strictly better than the worst tetrahedron of its old star; for ODT, below the
//! smaller of its old star's worst and the target angle, or below the mesh's smallest angle.
//!
//! # Guarantees
//!
//! - The boundary faces ([`Mesh3d::boundary`](super::Mesh3d::boundary), [`Mesh3d::boundary_faces`](super::Mesh3d::boundary_faces)), the
//!   boundary vertices (bit for bit) and so the domain and its volume are unchanged.
//! - The tetrahedra are exactly the inside tetrahedra of the Delaunay tetrahedralization of the
//!   vertices (exact predicates, the kernel's symbolic perturbation), positively oriented.
//! - The smallest dihedral angle of the mesh never decreases (every new tetrahedron is at least
//!   the old smallest angle); a perturbation move is kept only if it strictly improved its region.
//! - Deterministic (a fixed xorshift sequence, no randomness from outside).
//! - When the input is not the inside of the Delaunay tetrahedralization of its vertices with this
//!   boundary (checked first), nothing moves and the stages report the input's quality.
//!
//! # Limitations
//!
//! - Slivers whose four vertices are on the boundary cannot be moved here (only interior vertices
//!   move); neither can slivers whose interior vertices have no improving candidate.
//! - Encroachment guards and scores are in floating point; acceptance is decided by the exact
//!   re-triangulation. The candidate scores come from a local (two-ring) tetrahedralization, which
//!   the global rebuild confirms or rejects.
//! - Every sweep or round costs a full re-triangulation (about 180 000 points per second), a few
//!   more when moves are put back.
//! - No boundary vertex moves. Sliver exudation, the stage after these two, is
//!   [`super::exudation`] (weights, not moves).
//! - The radius-edge bound of refinement is not kept: moves are judged by dihedral angles only
//!   (the largest radius-edge ratio can grow, e.g. from 2.0 to about 3 on the torus).
//!
//! # References
//!
//! - L. Chen, *Mesh smoothing schemes based on optimal Delaunay triangulations*, IMR 2004.
//! - J. Tournois, R. Srinivasan and P. Alliez, *Perturbing slivers in 3D Delaunay meshes*, IMR 2009.
//! - J. Tournois, C. Wormser, P. Alliez and M. Desbrun, *Interleaving Delaunay refinement and
//!   optimization for practical isotropic tetrahedron mesh generation*, SIGGRAPH 2009.
//! - CGAL, *3D Mesh Generation*: `odt_optimize_mesh_3`, `perturb_mesh_3`.
//!
//! ```
//! use crustmesh::mesh3d::{mesh3d, Mesh3dOptions};
//! let sphere = crustmesh::polyhedron::icosphere(1.0, 2);
//! let options = Mesh3dOptions { max_volume: 0.01, ..Mesh3dOptions::default() };
//! let m = mesh3d(&sphere, &options)?;
//! let names: Vec<&str> = m.report.stages.iter().map(|s| s.stage).collect();
//! assert_eq!(names, ["delaunay refinement", "odt", "perturbation", "exudation"]);
//! let (before, after) = (&m.report.stages[0].quality, &m.report.stages[2].quality);
//! assert!(after.min_dihedral >= before.min_dihedral);
//! # Ok::<(), crustmesh::Error>(())
//! ```

use std::collections::{HashMap, HashSet};

use super::conforming::{circumcenter3, point, ConformingMesh, Feature};
use super::quality::{dihedral_angles, tet_quality, volume};
use super::StageQuality;
use crate::delaunay3d::{Delaunay3d, FACES};
use crate::error::{Error, Result};
use crate::kernel::geometry::circumcenter_3d as circumcenter;
use crate::kernel::geometry::norm2_3 as norm2;
use crate::kernel::geometry::{cross3, sub3};
use crate::kernel::predicates::orient3d;
use crate::meshing3d::polyhedron::Polyhedron;

/// Options of sliver removal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliverOptions {
    /// ODT smoothing sweeps (default 10; 0: none). Stops early when no vertex moves.
    pub odt_iterations: usize,
    /// Sliver perturbation rounds (default 20; 0: none). Stops early when no sliver is left or
    /// nothing could be moved.
    pub perturbation_rounds: usize,
    /// The dihedral angle (degrees) perturbation aims for (default 15; in `[0, 70]`): tetrahedra
    /// below it are perturbed; ODT may lower a vertex's worst angle only while it stays above it.
    pub target_angle: f64,
    /// ODT moves shorter than this fraction of the shortest edge at the vertex are not made
    /// (default `1e-3`; at least 0).
    pub odt_tolerance: f64,
    /// The largest perturbation step, as a fraction of the shortest edge at the vertex (default
    /// 0.3; in `(0, 1]`). Steps of a half and a sixth of it are tried too.
    pub step: f64,
    /// Relative inflation of the equatorial spheres of the boundary faces and the diametral spheres
    /// of the boundary subsegments that moved vertices must stay out of (default `1e-6`; in
    /// `[0, 0.5)`): a point `p` is kept out of the ball of centre `c`, radius `r` when
    /// `|p - c|^2 < (1 + guard_margin) r^2`.
    pub guard_margin: f64,
    /// Sliver exudation rounds (default 10; 0: none), after perturbation: see
    /// [`super::exudation`]. Stops early when no sliver is left or no weight helps.
    pub exudation_rounds: usize,
    /// The largest weight of a vertex in exudation, as a fraction of the distance to its nearest
    /// neighbour: weights stay at most `(ratio N(v))^2` (default 0.45; in `(0, 0.5)`, below a half
    /// so that no vertex is hidden).
    pub exudation_weight_ratio: f64,
}

impl Default for SliverOptions {
    fn default() -> Self {
        SliverOptions {
            odt_iterations: 10,
            perturbation_rounds: 20,
            target_angle: 15.0,
            odt_tolerance: 1e-3,
            step: 0.3,
            guard_margin: 1e-6,
            exudation_rounds: 10,
            exudation_weight_ratio: 0.45,
        }
    }
}

impl SliverOptions {
    /// Checks the values: `targetAngle` in [0, 70] degrees, `odtTolerance` at least 0, `step` in
    /// (0, 1], `guardMargin` in [0, 0.5), `exudationWeightRatio` in (0, 0.5).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        let bad = |argument: &'static str, message: String| Err(Error::InvalidArgument { argument, message });
        if !(self.target_angle.is_finite() && (0.0..=70.0).contains(&self.target_angle)) {
            return bad("targetAngle", format!("must be in [0, 70] degrees, got {}", self.target_angle));
        }
        if !(self.odt_tolerance.is_finite() && self.odt_tolerance >= 0.0) {
            return bad("odtTolerance", format!("must be finite and at least 0, got {}", self.odt_tolerance));
        }
        if !(self.step.is_finite() && self.step > 0.0 && self.step <= 1.0) {
            return bad("step", format!("must be in (0, 1], got {}", self.step));
        }
        if !(self.guard_margin.is_finite() && (0.0..0.5).contains(&self.guard_margin)) {
            return bad("guardMargin", format!("must be in [0, 0.5), got {}", self.guard_margin));
        }
        if !(self.exudation_weight_ratio.is_finite()
            && self.exudation_weight_ratio > 0.0
            && self.exudation_weight_ratio < 0.5)
        {
            return bad("exudationWeightRatio", format!("must be in (0, 0.5), got {}", self.exudation_weight_ratio));
        }
        Ok(())
    }
}

/// Removes slivers from `mesh` in place (see the [module documentation](self)); one
/// [`StageQuality`] per stage run (`"odt"`, `"perturbation"`), `sliver_angle` being the reports'
/// threshold.
pub(super) fn remove_slivers(
    mesh: &mut ConformingMesh,
    _poly: &Polyhedron,
    options: &SliverOptions,
    sliver_angle: f64,
    progress: &mut dyn FnMut(super::Mesh3dProgress),
) -> Result<Vec<StageQuality>> {
    options.check()?;
    let mut stages = Vec::new();
    if options.odt_iterations == 0 && options.perturbation_rounds == 0 {
        return Ok(stages);
    }
    let mut s = Smoother::new(mesh, options)?;
    let report = |s: &Smoother| quality_of(s, sliver_angle);
    if options.odt_iterations > 0 {
        if let Some(s) = s.as_mut() {
            for k in 0..options.odt_iterations {
                progress(super::Mesh3dProgress { stage: "odt", done: k, total: options.odt_iterations });
                if s.odt_sweep()? == 0 {
                    break;
                }
            }
        }
        stages.push(StageQuality {
            stage: "odt",
            quality: s.as_ref().map_or_else(|| unchanged(mesh, sliver_angle), report),
        });
    }
    if options.perturbation_rounds > 0 {
        if let Some(s) = s.as_mut() {
            let mut idle = 0;
            for round in 0..options.perturbation_rounds {
                progress(super::Mesh3dProgress {
                    stage: "perturbation",
                    done: round,
                    total: options.perturbation_rounds,
                });
                match s.perturbation_round(round as u64)? {
                    Round::NoSlivers => break,
                    Round::Moved(0) => {
                        // New random directions next round; give up after three idle rounds.
                        idle += 1;
                        if idle == 3 {
                            break;
                        }
                    }
                    Round::Moved(_) => idle = 0,
                }
            }
        }
        stages.push(StageQuality {
            stage: "perturbation",
            quality: s.as_ref().map_or_else(|| unchanged(mesh, sliver_angle), report),
        });
    }
    if let Some(s) = s {
        if s.changed {
            mesh.vertices = s.coords;
            mesh.tetrahedra = s.tets.iter().flatten().copied().collect();
        }
    }
    Ok(stages)
}

/// The exudation stage (see [`super::exudation`]) on `mesh` in place (its tetrahedra and weights):
/// the stage's report and quality.
pub(super) fn exude_slivers(
    mesh: &mut ConformingMesh,
    options: &SliverOptions,
    sliver_angle: f64,
    progress: &mut dyn FnMut(super::Mesh3dProgress),
) -> Result<(super::exudation::ExudationReport, StageQuality)> {
    let (weights, report) = super::exudation::exude(&mesh.vertices, &mut mesh.tetrahedra, options, progress)?;
    mesh.weights = weights;
    Ok((report, StageQuality { stage: "exudation", quality: unchanged(mesh, sliver_angle) }))
}

fn unchanged(mesh: &ConformingMesh, sliver_angle: f64) -> super::quality::TetQuality {
    tet_quality(&mesh.vertices, &mesh.tetrahedra, sliver_angle)
}

fn quality_of(s: &Smoother, sliver_angle: f64) -> super::quality::TetQuality {
    let flat: Vec<u32> = s.tets.iter().flatten().copied().collect();
    tet_quality(&s.coords, &flat, sliver_angle)
}

fn sorted3(mut f: [u32; 3]) -> [u32; 3] {
    f.sort_unstable();
    f
}

fn sorted4(mut t: [u32; 4]) -> [u32; 4] {
    t.sort_unstable();
    t
}

fn min_angle(c: [[f64; 3]; 4]) -> f64 {
    dihedral_angles(c).into_iter().fold(f64::INFINITY, f64::min)
}

/// The equatorial balls of the boundary faces and the diametral balls of the boundary
/// subsegments, in a uniform grid.
struct Guard {
    balls: Vec<([f64; 3], f64)>,
    cell: f64,
    grid: HashMap<[i64; 3], Vec<u32>>,
    /// Balls spanning more than [`Guard::SPAN`] cells per axis, tested on every query (a few
    /// large subfaces next to many small ones would otherwise fill millions of cells).
    large: Vec<u32>,
    inflate: f64,
}

impl Guard {
    const SPAN: i64 = 8;

    fn new(balls: Vec<([f64; 3], f64)>, inflate: f64) -> Guard {
        let mut radii: Vec<f64> = balls.iter().map(|b| b.1.sqrt()).filter(|r| r.is_finite() && *r > 0.0).collect();
        radii.sort_by(f64::total_cmp);
        let cell = radii.get(radii.len() / 2).map_or(1.0, |r| 2.0 * r);
        let mut g = Guard { balls: Vec::new(), cell, grid: HashMap::new(), large: Vec::new(), inflate };
        for (i, &(c, r2)) in balls.iter().enumerate() {
            let r = (r2 * (1.0 + inflate)).sqrt();
            let lo = g.key([c[0] - r, c[1] - r, c[2] - r]);
            let hi = g.key([c[0] + r, c[1] + r, c[2] + r]);
            if (0..3).any(|k| hi[k].saturating_sub(lo[k]) > Self::SPAN) || !r.is_finite() {
                g.large.push(i as u32);
                continue;
            }
            for x in lo[0]..=hi[0] {
                for y in lo[1]..=hi[1] {
                    for z in lo[2]..=hi[2] {
                        g.grid.entry([x, y, z]).or_default().push(i as u32);
                    }
                }
            }
        }
        g.balls = balls;
        g
    }

    fn key(&self, p: [f64; 3]) -> [i64; 3] {
        p.map(|x| (x / self.cell).floor() as i64)
    }

    /// Whether `p` is inside some (inflated) ball.
    fn encroaches(&self, p: [f64; 3]) -> bool {
        let hit = |i: &u32| {
            let (c, r2) = self.balls[*i as usize];
            norm2(sub3(p, c)) < (1.0 + self.inflate) * r2
        };
        self.large.iter().any(hit) || self.grid.get(&self.key(p)).is_some_and(|ids| ids.iter().any(hit))
    }
}

/// The inside of a re-triangulation.
struct Inside {
    tets: Vec<[u32; 4]>,
    /// Vertices near a problem (inconsistent fill, boundary face missing or extra, unused vertex);
    /// empty when the inside is valid.
    suspects: Vec<u32>,
}

/// The Delaunay tetrahedralization of `coords`, its inside by the flood fill across `boundary`
/// (sorted triples), and the vertices near what makes it invalid.
fn classify(coords: &[f64], boundary: &HashSet<[u32; 3]>) -> Result<Inside> {
    let mesh = Delaunay3d::new(coords)?.to_mesh();
    let n = coords.len() / 3;
    let m = mesh.len();
    let tet = |t: usize| [0, 1, 2, 3].map(|j| mesh.tetrahedra[4 * t + j]);
    let key_of = |t: usize, k: usize| sorted3(FACES[k].map(|j| mesh.tetrahedra[4 * t + j]));
    let mut problems: Vec<u32> = Vec::new();
    let inside = super::conforming::flood_fill(&mesh, |f| boundary.contains(&f), |t| problems.extend(tet(t)));
    let mut tets = Vec::new();
    let mut used = vec![false; n];
    let mut found = HashSet::new();
    for t in 0..m {
        if inside[t] != Some(true) {
            continue;
        }
        let q = tet(t);
        tets.push(q);
        for v in q {
            used[v as usize] = true;
        }
        for k in 0..4 {
            let nb = mesh.neighbors[4 * t + k];
            if nb < 0 || inside[nb as usize] != Some(true) {
                let f = key_of(t, k);
                if boundary.contains(&f) {
                    found.insert(f);
                } else {
                    problems.extend(f);
                }
            }
        }
    }
    if found.len() != boundary.len() {
        problems.extend(boundary.iter().filter(|f| !found.contains(*f)).flatten());
    }
    problems.extend((0..n as u32).filter(|&v| !used[v as usize]));
    let mut suspects = Vec::new();
    if !problems.is_empty() {
        let set: HashSet<u32> = problems.iter().copied().collect();
        let mut out: HashSet<u32> = set.clone();
        for t in 0..m {
            let q = tet(t);
            if q.iter().any(|v| set.contains(v)) {
                out.extend(q);
            }
        }
        suspects = out.into_iter().collect();
        suspects.sort_unstable();
    }
    Ok(Inside { tets, suspects })
}

/// What a perturbation round did.
enum Round {
    NoSlivers,
    Moved(usize),
}

/// A deterministic xorshift64 sequence.
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A unit vector (rejection sampling in the cube).
    fn direction(&mut self) -> [f64; 3] {
        loop {
            let d = [0, 1, 2].map(|_| 2.0 * self.next() - 1.0);
            let l = norm2(d);
            if l > 1e-4 && l <= 1.0 {
                let l = l.sqrt();
                return d.map(|x| x / l);
            }
        }
    }
}

struct Smoother {
    coords: Vec<f64>,
    movable: Vec<bool>,
    boundary: HashSet<[u32; 3]>,
    guard: Guard,
    options: SliverOptions,
    tets: Vec<[u32; 4]>,
    /// The smallest dihedral angle of each tetrahedron.
    angle: Vec<f64>,
    /// The tetrahedra (indices into `tets`) around each vertex.
    star: Vec<Vec<u32>>,
    /// Whether a move was accepted.
    changed: bool,
}

impl Smoother {
    /// `None` when the mesh is not the inside of the Delaunay tetrahedralization of its vertices.
    fn new(mesh: &ConformingMesh, options: &SliverOptions) -> Result<Option<Smoother>> {
        let n = mesh.features.len();
        let boundary: HashSet<[u32; 3]> = mesh.boundary.chunks_exact(3).map(|f| sorted3([f[0], f[1], f[2]])).collect();
        if mesh.vertices.len() != 3 * n || boundary.len() * 3 != mesh.boundary.len() {
            return Ok(None);
        }
        let ins = classify(&mesh.vertices, &boundary)?;
        let given: HashSet<[u32; 4]> =
            mesh.tetrahedra.chunks_exact(4).map(|t| sorted4([t[0], t[1], t[2], t[3]])).collect();
        if !ins.suspects.is_empty()
            || ins.tets.len() != given.len()
            || ins.tets.iter().any(|&t| !given.contains(&sorted4(t)))
        {
            return Ok(None);
        }
        let p = |i: u32| point(&mesh.vertices, i);
        let mut balls = Vec::new();
        // Subsegments: boundary edges between faces of different input triangles.
        let mut edge_faces: HashMap<[u32; 2], Vec<u32>> = HashMap::new();
        for (f, tri) in mesh.boundary.chunks_exact(3).enumerate() {
            let (a, b, c) = (p(tri[0]), p(tri[1]), p(tri[2]));
            if let Some(cc) = circumcenter3(a, b, c) {
                balls.push((cc, norm2(sub3(a, cc))));
            }
            for k in 0..3 {
                let (u, v) = (tri[k], tri[(k + 1) % 3]);
                edge_faces.entry([u.min(v), u.max(v)]).or_default().push(mesh.boundary_faces[f]);
            }
        }
        let mut segments: Vec<&[u32; 2]> =
            edge_faces.iter().filter(|(_, fs)| fs.iter().any(|&g| g != fs[0])).map(|(e, _)| e).collect();
        segments.sort_unstable();
        for &[u, v] in segments {
            let (a, b) = (p(u), p(v));
            let m = [0, 1, 2].map(|k| 0.5 * (a[k] + b[k]));
            balls.push((m, 0.25 * norm2(sub3(a, b))));
        }
        let mut s = Smoother {
            coords: mesh.vertices.clone(),
            movable: mesh.features.iter().map(|f| *f == Feature::Volume).collect(),
            boundary,
            guard: Guard::new(balls, options.guard_margin),
            options: *options,
            tets: Vec::new(),
            angle: Vec::new(),
            star: Vec::new(),
            changed: false,
        };
        s.set_tets(mesh.tetrahedra.chunks_exact(4).map(|t| [t[0], t[1], t[2], t[3]]).collect());
        Ok(Some(s))
    }

    fn p(&self, i: u32) -> [f64; 3] {
        point(&self.coords, i)
    }

    fn corners(&self, t: [u32; 4]) -> [[f64; 3]; 4] {
        t.map(|i| self.p(i))
    }

    fn set_tets(&mut self, tets: Vec<[u32; 4]>) {
        self.angle = tets.iter().map(|&t| min_angle(self.corners(t))).collect();
        let mut star = vec![Vec::new(); self.coords.len() / 3];
        for (i, t) in tets.iter().enumerate() {
            for &v in t {
                star[v as usize].push(i as u32);
            }
        }
        self.star = star;
        self.tets = tets;
    }

    /// The neighbours of `v` (sorted).
    fn link(&self, v: u32) -> Vec<u32> {
        let mut out: Vec<u32> =
            self.star[v as usize].iter().flat_map(|&t| self.tets[t as usize]).filter(|&w| w != v).collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    fn shortest_edge(&self, v: u32) -> f64 {
        let x = self.p(v);
        self.link(v).iter().map(|&w| norm2(sub3(self.p(w), x))).fold(f64::INFINITY, f64::min).sqrt()
    }

    /// The smallest angle of the star of `v`.
    fn star_angle(&self, v: u32) -> f64 {
        self.star[v as usize].iter().map(|&t| self.angle[t as usize]).fold(f64::INFINITY, f64::min)
    }

    /// Whether `v` may move to `q`: strictly inside its star's union (exact: in a closed star
    /// tetrahedron, strictly on the inner side of its face opposite `v`) and out of the guard
    /// balls.
    fn allowed(&self, v: u32, q: [f64; 3]) -> bool {
        if !q.iter().all(|x| x.is_finite()) || self.guard.encroaches(q) {
            return false;
        }
        self.star[v as usize].iter().any(|&t| {
            let t = self.tets[t as usize];
            let c = self.corners(t);
            (0..4).all(|k| {
                let mut w = c;
                w[k] = q;
                let o = orient3d(w[0], w[1], w[2], w[3]);
                if t[k] == v {
                    o > 0.0
                } else {
                    o >= 0.0
                }
            })
        })
    }

    /// Applies `moves`, re-triangulates, puts back the moves that break the mesh or make a new
    /// tetrahedron worse than `threshold[v]` for a moved vertex `v` it is charged to; returns how
    /// many moves were kept.
    fn commit(&mut self, moves: Vec<(u32, [f64; 3])>, threshold: &HashMap<u32, f64>) -> Result<usize> {
        let mut active: HashMap<u32, [f64; 3]> = moves.into_iter().collect();
        let old: HashSet<[u32; 4]> = self.tets.iter().map(|&t| sorted4(t)).collect();
        let links: Vec<Vec<u32>> = (0..self.star.len() as u32).map(|v| self.link(v)).collect();
        // Each attempt puts back at least one move; a bounded number, then all.
        for _ in 0..12 {
            if active.is_empty() {
                return Ok(0);
            }
            let mut coords = self.coords.clone();
            for (&v, q) in &active {
                coords[3 * v as usize..3 * v as usize + 3].copy_from_slice(q);
            }
            let ins = classify(&coords, &self.boundary)?;
            let mut back: HashSet<u32> = HashSet::new();
            if !ins.suspects.is_empty() {
                for &s in &ins.suspects {
                    if active.contains_key(&s) {
                        back.insert(s);
                    }
                    back.extend(links[s as usize].iter().copied().filter(|w| active.contains_key(w)));
                }
                if back.is_empty() {
                    break;
                }
            } else {
                for &t in &ins.tets {
                    let mut charged: Vec<u32> = t.iter().copied().filter(|v| active.contains_key(v)).collect();
                    if charged.is_empty() && old.contains(&sorted4(t)) {
                        continue; // the same tetrahedron, its vertices in place
                    }
                    let a = min_angle(t.map(|i| point(&coords, i)));
                    if charged.is_empty() {
                        charged = t
                            .iter()
                            .flat_map(|&w| links[w as usize].iter().copied())
                            .filter(|v| active.contains_key(v))
                            .collect();
                    }
                    if charged.is_empty() {
                        back.extend(active.keys().copied());
                    }
                    back.extend(charged.into_iter().filter(|v| threshold.get(v).map_or(true, |&b| a < b)));
                }
                if back.is_empty() {
                    let kept = active.len();
                    self.coords = coords;
                    self.set_tets(ins.tets);
                    self.changed = true;
                    return Ok(kept);
                }
            }
            active.retain(|v, _| !back.contains(v));
        }
        Ok(0)
    }

    /// One ODT sweep; returns how many vertices moved.
    fn odt_sweep(&mut self) -> Result<usize> {
        let global = self.angle.iter().copied().fold(f64::INFINITY, f64::min);
        let mut moves = Vec::new();
        let mut threshold = HashMap::new();
        for v in 0..self.movable.len() as u32 {
            if !self.movable[v as usize] || self.star[v as usize].is_empty() {
                continue;
            }
            let (mut sum, mut acc) = (0.0, [0.0; 3]);
            for &t in &self.star[v as usize] {
                let c = self.corners(self.tets[t as usize]);
                let w = volume(c);
                let cc = circumcenter(c[0], c[1], c[2], c[3]);
                if w > 0.0 && cc.iter().all(|x| x.is_finite()) {
                    sum += w;
                    for k in 0..3 {
                        acc[k] += w * cc[k];
                    }
                }
            }
            if sum.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                continue;
            }
            let x = self.p(v);
            let target = acc.map(|a| a / sum);
            let d = sub3(target, x);
            let tol = self.options.odt_tolerance * self.shortest_edge(v);
            let mut scale = 1.0;
            for _ in 0..3 {
                let q = [0, 1, 2].map(|k| x[k] + scale * d[k]);
                if norm2(sub3(q, x)).sqrt() <= tol {
                    break;
                }
                if self.allowed(v, q) {
                    moves.push((v, q));
                    let own = self.star_angle(v);
                    threshold.insert(v, global.max(own.min(self.options.target_angle)));
                    break;
                }
                scale *= 0.5;
            }
        }
        self.commit(moves, &threshold)
    }

    /// One perturbation round (`round` seeds the directions).
    fn perturbation_round(&mut self, round: u64) -> Result<Round> {
        let target = self.options.target_angle;
        let mut slivers: Vec<usize> = (0..self.tets.len()).filter(|&t| self.angle[t] < target).collect();
        if slivers.is_empty() {
            return Ok(Round::NoSlivers);
        }
        slivers.sort_by(|&a, &b| self.angle[a].total_cmp(&self.angle[b]).then(a.cmp(&b)));
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15 ^ round.wrapping_mul(0xD1B5_4A32_D192_ED03).wrapping_add(1));
        let mut locked = vec![false; self.movable.len()];
        let mut moves = Vec::new();
        let mut threshold = HashMap::new();
        for t in slivers {
            let tet = self.tets[t];
            let mut best: Option<(f64, f64, u32, [f64; 3])> = None; // (gain, before, v, q)
            for (i, &v) in tet.iter().enumerate() {
                if !self.movable[v as usize] || locked[v as usize] {
                    continue;
                }
                let c = self.corners(tet);
                let face = FACES[i].map(|j| c[j]);
                let normal = cross3(sub3(face[1], face[0]), sub3(face[2], face[0]));
                if let Some((before, score, q)) = self.best_candidate(v, normal, &mut rng)? {
                    if score > before && best.map_or(true, |b| score - before > b.0) {
                        best = Some((score - before, before, v, q));
                    }
                }
            }
            if let Some((_, before, v, q)) = best {
                locked[v as usize] = true;
                for w in self.link(v) {
                    locked[w as usize] = true;
                }
                moves.push((v, q));
                threshold.insert(v, before);
            }
        }
        // Strict improvement: a tetrahedron equal to the old worst puts the move back too.
        let threshold = threshold.into_iter().map(|(v, b): (u32, f64)| (v, b + 1e-12 * b.abs().max(1.0))).collect();
        Ok(Round::Moved(self.commit(moves, &threshold)?))
    }

    /// The best candidate position of `v`: `(before, score, q)`, the smallest angle of the
    /// tetrahedra the move replaces and of those replacing them (in the Delaunay tetrahedralization
    /// of the two-ring of `v`).
    fn best_candidate(&self, v: u32, normal: [f64; 3], rng: &mut XorShift) -> Result<Option<(f64, f64, [f64; 3])>> {
        let link = self.link(v);
        let mut ring: Vec<u32> = link.iter().flat_map(|&w| self.link(w)).filter(|&w| w != v).collect();
        ring.extend(&link);
        ring.sort_unstable();
        ring.dedup();
        let local: Vec<f64> = ring.iter().flat_map(|&w| self.p(w)).collect();
        let dt = Delaunay3d::new(&local)?;
        let global = |t: [u32; 4]| t.map(|i| ring[i as usize]);
        // Local faces, counted: hull faces are seen once.
        let mut faces: HashMap<[u32; 3], u8> = HashMap::new();
        for t in dt.tetrahedra() {
            for f in FACES {
                *faces.entry(sorted3(f.map(|j| t[j]))).or_default() += 1;
            }
        }
        let x = self.p(v);
        let hole: Vec<[u32; 4]> = dt.conflicts(x);
        let hole_set: HashSet<[u32; 4]> = hole.iter().map(|&t| sorted4(t)).collect();
        let star_before = self.star_angle(v);
        let edge = self.shortest_edge(v);
        let ln = norm2(normal).sqrt();
        let mut dirs = Vec::new();
        if ln > 0.0 && ln.is_finite() {
            let n = normal.map(|a| a / ln);
            dirs.push(n);
            dirs.push(n.map(|a| -a));
        }
        for _ in 0..10 {
            dirs.push(rng.direction());
        }
        let mut best: Option<(f64, f64, [f64; 3])> = None;
        for d in dirs {
            for frac in [1.0, 0.5, 1.0 / 6.0] {
                let h = self.options.step * frac * edge;
                let q = [0, 1, 2].map(|k| x[k] + h * d[k]);
                if !self.allowed(v, q) {
                    continue;
                }
                let cavity = dt.conflicts(q);
                if cavity.is_empty() {
                    continue;
                }
                let mut count: HashMap<[u32; 3], (u8, [u32; 3])> = HashMap::new();
                for &t in &cavity {
                    for f in FACES {
                        let face = f.map(|j| t[j]);
                        count.entry(sorted3(face)).or_insert((0, face)).0 += 1;
                    }
                }
                let mut ok = true;
                let mut score = f64::INFINITY;
                let mut before = star_before;
                for (key, &(c, face)) in &count {
                    let g = sorted3(key.map(|i| ring[i as usize]));
                    if c == 1 {
                        if faces.get(key) == Some(&1) && !self.boundary.contains(&g) {
                            ok = false; // the cavity reaches the local hull
                            break;
                        }
                        let t = [face[0], face[1], face[2]].map(|i| self.p(ring[i as usize]));
                        score = score.min(min_angle([t[0], t[1], t[2], q]));
                    } else if self.boundary.contains(&g) {
                        ok = false; // the cavity crosses the boundary
                        break;
                    }
                }
                if !ok {
                    continue;
                }
                let cavity_set: HashSet<[u32; 4]> = cavity.iter().map(|&t| sorted4(t)).collect();
                for &t in &hole {
                    if !cavity_set.contains(&sorted4(t)) {
                        score = score.min(min_angle(self.corners(global(t))));
                    }
                }
                for &t in &cavity {
                    if !hole_set.contains(&sorted4(t)) {
                        before = before.min(min_angle(self.corners(global(t))));
                    }
                }
                if best.map_or(true, |b| score - before > b.1 - b.0) {
                    best = Some((before, score, q));
                }
            }
        }
        Ok(best)
    }
}
