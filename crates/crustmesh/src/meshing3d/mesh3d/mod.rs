//! 3D meshing of polyhedral domains: Delaunay refinement with sliver removal.
//!
//! [`mesh3d`] takes a [`Polyhedron`] (a closed, oriented, non-self-intersecting triangle surface,
//! checked by [`Polyhedron::validated`]) and returns tetrahedra filling it, in three stages, as in
//! the course:
//!
//! 1. **Boundary recovery** ([`conforming`]): Steiner points on the input edges (diametral
//!    spheres, concentric shells) and triangles (equatorial spheres) until every input edge and
//!    triangle is a union of Delaunay edges and faces.
//! 2. **Quality refinement** ([`refine`]): circumcentres of tetrahedra whose radius-edge ratio
//!    exceeds [`Mesh3dOptions::radius_edge`] or whose volume exceeds
//!    [`Mesh3dOptions::max_volume`], yielding to the boundary when they encroach it.
//! 3. **Sliver removal** ([`slivers`], [`exudation`]): Delaunay refinement bounds the radius-edge
//!    ratio, not the dihedral angles, so slivers (flat tetrahedra with four well-spread vertices)
//!    survive; they are removed by ODT smoothing, sliver perturbation and sliver exudation, in
//!    CGAL's order. Exudation gives vertices weights ([`Mesh3d::weights`]): the final tetrahedra
//!    are then the regular (weighted Delaunay) tetrahedralization of the weighted vertices.
//!
//! The report gives the quality ([`quality::TetQuality`]: dihedral angles, radius-edge ratio,
//! histogram) after each stage.
//!
//! # Guarantees
//!
//! - The tetrahedra are positively oriented and fill the domain: their boundary is exactly the
//!   union of the input triangles (each input triangle a union of boundary faces), and their
//!   volume is the polyhedron's up to rounding.
//! - [`Mesh3dReport::complete`] is `true` when the boundary conformed and every tetrahedron met
//!   the refinement bounds before sliver removal (sliver removal keeps the boundary and reports
//!   its result in [`Mesh3dReport::stages`]).
//! - Never more than [`Mesh3dOptions::max_steiner`] Steiner points; deterministic.
//!
//! # Limitations
//!
//! - Conforming, not constrained: the boundary is recovered by Steiner points only.
//! - Input edges with small dihedral angles are protected from the encroachment cascade
//!   ([`ConformOptions::protect_below_degrees`]): tetrahedra touching them that are bad by shape
//!   alone, and those whose split would cut the boundary there finer than themselves, are left
//!   (counted in [`RefineReport::protected_left`], not in [`RefineReport::bad_left`]).
//! - Encroachment tests are in floating point with the named margin
//!   ([`ConformOptions::encroachment_margin`]); Delaunay decisions are exact.
//!
//! # References
//!
//! - J. R. Shewchuk, *Tetrahedral mesh generation by Delaunay refinement*, SoCG 1998.
//! - S.-W. Cheng, T. K. Dey, H. Edelsbrunner, M. A. Facello and S.-H. Teng, *Sliver exudation*,
//!   J. ACM 47, 2000.
//! - S.-W. Cheng, T. K. Dey and J. R. Shewchuk, *Delaunay Mesh Generation*, CRC Press 2012.
//! - L. Chen, *Mesh smoothing schemes based on optimal Delaunay triangulations*, IMR 2004.
//! - J. Tournois, R. Srinivasan and P. Alliez, *Perturbing slivers in 3D Delaunay meshes*, IMR 2009.
//!
//! ```
//! use crustmesh::mesh3d::{mesh3d, Mesh3dOptions};
//! let cube = crustmesh::polyhedron::cube(1.0);
//! let m = mesh3d(&cube, &Mesh3dOptions::default())?;
//! assert!(m.report.complete);
//! let volume: f64 = crustmesh::mesh3d::quality::tet_quality(&m.vertices, &m.tetrahedra, 10.0).total_volume;
//! assert!((volume - 1.0).abs() < 1e-9);
//! # Ok::<(), crustmesh::Error>(())
//! ```

pub mod conforming;
pub mod exudation;
pub mod quality;
pub mod refine;
pub mod slivers;

pub use conforming::{conforming, ConformOptions, ConformReport, ConformingMesh, Feature};
pub use exudation::ExudationReport;
pub use quality::TetQuality;
pub use refine::RefineReport;
pub use slivers::SliverOptions;

use crate::error::{Error, Result};
use crate::kernel::geometry::{cross3, dot3, sub3};
use crate::meshing3d::polyhedron::Polyhedron;
use conforming::State;

/// Options of [`mesh3d`] (checked by [`Mesh3dOptions::check`]). Options objects name them flat
/// (`radiusEdge`, `odtIterations`, `protectBelowDegrees`, ...: the fields of this struct and of its
/// `conform` and `slivers` that a user sets).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(from = "FlatMesh3dOptions"))]
pub struct Mesh3dOptions {
    /// Largest radius-edge ratio of a tetrahedron (default 2; at least 1; below about 1.2
    /// refinement may not finish within the budget). `f64::INFINITY`: no quality bound.
    pub radius_edge: f64,
    /// Largest volume of a tetrahedron (default `f64::INFINITY`: no size bound).
    pub max_volume: f64,
    /// The most Steiner points in all (default 200 000).
    pub max_steiner: usize,
    /// Most quality passes (default 200).
    pub max_passes: usize,
    /// Boundary recovery options (their `max_steiner` is replaced by this one's).
    pub conform: ConformOptions,
    /// Sliver removal options.
    pub slivers: SliverOptions,
    /// Dihedral angle (degrees) below which a tetrahedron counts as a sliver in the reports
    /// (default 15).
    pub sliver_angle: f64,
    /// Refinement also splits tetrahedra whose four vertices are all on the boundary and whose
    /// smallest dihedral angle is below this many degrees (default 10; 0: off): sliver removal
    /// moves interior vertices only, so it cannot remove those.
    pub boundary_sliver_angle: f64,
}

impl Default for Mesh3dOptions {
    fn default() -> Self {
        Mesh3dOptions {
            radius_edge: 2.0,
            max_volume: f64::INFINITY,
            max_steiner: 200_000,
            max_passes: 200,
            conform: ConformOptions::default(),
            slivers: SliverOptions::default(),
            sliver_angle: 15.0,
            boundary_sliver_angle: 10.0,
        }
    }
}

/// [`Mesh3dOptions`] as options objects write them: one flat list of names.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase", default)]
struct FlatMesh3dOptions {
    radius_edge: f64,
    max_volume: f64,
    #[serde(deserialize_with = "crate::options::count")]
    max_steiner: usize,
    #[serde(deserialize_with = "crate::options::count")]
    max_passes: usize,
    #[serde(deserialize_with = "crate::options::count")]
    odt_iterations: usize,
    #[serde(deserialize_with = "crate::options::count")]
    perturbation_rounds: usize,
    #[serde(deserialize_with = "crate::options::count")]
    exudation_rounds: usize,
    exudation_weight_ratio: f64,
    target_angle: f64,
    sliver_angle: f64,
    protect_below_degrees: f64,
    encroachment_margin: f64,
    split_encroached_subfaces: bool,
    merge_coplanar: bool,
    boundary_sliver_angle: f64,
}

#[cfg(feature = "serde")]
impl Default for FlatMesh3dOptions {
    fn default() -> Self {
        let d = Mesh3dOptions::default();
        FlatMesh3dOptions {
            radius_edge: d.radius_edge,
            max_volume: d.max_volume,
            max_steiner: d.max_steiner,
            max_passes: d.max_passes,
            odt_iterations: d.slivers.odt_iterations,
            perturbation_rounds: d.slivers.perturbation_rounds,
            exudation_rounds: d.slivers.exudation_rounds,
            exudation_weight_ratio: d.slivers.exudation_weight_ratio,
            target_angle: d.slivers.target_angle,
            sliver_angle: d.sliver_angle,
            protect_below_degrees: d.conform.protect_below_degrees,
            encroachment_margin: d.conform.encroachment_margin,
            split_encroached_subfaces: d.conform.split_encroached_subfaces,
            merge_coplanar: d.conform.merge_coplanar,
            boundary_sliver_angle: d.boundary_sliver_angle,
        }
    }
}

#[cfg(feature = "serde")]
impl From<FlatMesh3dOptions> for Mesh3dOptions {
    fn from(o: FlatMesh3dOptions) -> Self {
        let d = Mesh3dOptions::default();
        Mesh3dOptions {
            radius_edge: o.radius_edge,
            max_volume: o.max_volume,
            max_steiner: o.max_steiner,
            max_passes: o.max_passes,
            conform: ConformOptions {
                protect_below_degrees: o.protect_below_degrees,
                encroachment_margin: o.encroachment_margin,
                split_encroached_subfaces: o.split_encroached_subfaces,
                merge_coplanar: o.merge_coplanar,
                ..d.conform
            },
            slivers: SliverOptions {
                odt_iterations: o.odt_iterations,
                perturbation_rounds: o.perturbation_rounds,
                exudation_rounds: o.exudation_rounds,
                exudation_weight_ratio: o.exudation_weight_ratio,
                target_angle: o.target_angle,
                ..d.slivers
            },
            sliver_angle: o.sliver_angle,
            boundary_sliver_angle: o.boundary_sliver_angle,
        }
    }
}

impl Mesh3dOptions {
    /// Checks the values: `radiusEdge` at least 1, `maxVolume` positive, `sliverAngle` in
    /// [0, 70] and `boundarySliverAngle` in [0, 30] degrees, and those of [`ConformOptions::check`]
    /// and [`SliverOptions::check`].
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        let bad = |argument: &'static str, message: String| Err(Error::InvalidArgument { argument, message });
        if self.radius_edge.is_nan() || self.radius_edge < 1.0 {
            return bad("radiusEdge", format!("must be at least 1, got {}", self.radius_edge));
        }
        if self.max_volume.is_nan() || self.max_volume <= 0.0 {
            return bad("maxVolume", format!("must be positive, got {}", self.max_volume));
        }
        if !(self.sliver_angle.is_finite() && (0.0..=70.0).contains(&self.sliver_angle)) {
            return bad("sliverAngle", format!("must be in [0, 70] degrees, got {}", self.sliver_angle));
        }
        if !(self.boundary_sliver_angle.is_finite() && (0.0..=30.0).contains(&self.boundary_sliver_angle)) {
            return bad(
                "boundarySliverAngle",
                format!("must be in [0, 30] degrees, got {}", self.boundary_sliver_angle),
            );
        }
        self.conform.check()?;
        self.slivers.check()
    }
}

/// The quality after one stage of [`mesh3d`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct StageQuality {
    /// `"delaunay refinement"`, `"odt"`, `"perturbation"` or `"exudation"`.
    pub stage: &'static str,
    /// The quality of the tetrahedra after it (serialized beside `stage`).
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub quality: TetQuality,
}

/// What [`mesh3d`] did.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct Mesh3dReport {
    /// The boundary conformed and every tetrahedron met the bounds after refinement.
    pub complete: bool,
    /// Boundary recovery counts (over the whole run, the quality stage's boundary splits
    /// included).
    pub conform: ConformReport,
    /// The quality stage.
    pub refine: RefineReport,
    /// The exudation stage (all zero when it did not run).
    pub exudation: ExudationReport,
    /// The quality after each stage, in order.
    pub stages: Vec<StageQuality>,
    /// The final quality.
    pub quality: TetQuality,
}

/// A tetrahedral mesh of a polyhedral domain: of [`mesh3d`] (with its [`Mesh3dReport`]), or of
/// its boundary recovery stage alone ([`conforming()`], a [`ConformingMesh`] with its
/// [`ConformReport`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh3d<R = Mesh3dReport> {
    /// x, y, z per vertex: the polyhedron's vertices (same ids), then the Steiner points, each a
    /// vertex of some tetrahedron (so is every polyhedron vertex when the mesh is complete).
    pub vertices: Vec<f64>,
    /// Per vertex, the input feature it lies on.
    pub features: Vec<Feature>,
    /// The input edges (vertex ids, smaller first), in order of first appearance in the
    /// triangles, indexed by [`Feature::Edge`].
    pub edges: Vec<[u32; 2]>,
    /// Four vertex ids per tetrahedron (those inside the domain), positively oriented.
    pub tetrahedra: Vec<u32>,
    /// The boundary faces of the tetrahedra: three vertex ids each, counter-clockwise seen from
    /// outside.
    pub boundary: Vec<u32>,
    /// Per boundary face, the facet it lies in (an index into [`Mesh3d::facets`]; `u32::MAX`:
    /// none, an inconsistency of an incomplete boundary recovery).
    pub boundary_faces: Vec<u32>,
    /// The facets: the input triangles (indices into [`Polyhedron::triangles`]) of each (groups
    /// of exactly coplanar neighbours, see [`ConformOptions::merge_coplanar`]). Every facet is a
    /// union of boundary faces.
    pub facets: Vec<Vec<u32>>,
    /// Per vertex, its weight: the tetrahedra are the regular (weighted Delaunay)
    /// tetrahedralization of the weighted vertices inside the boundary (all zero, so Delaunay,
    /// unless exudation gave some vertices weights; see [`exudation`]).
    pub weights: Vec<f64>,
    /// What was done.
    pub report: R,
}

impl<R> Mesh3d<R> {
    /// The volume of each tetrahedron (floating point).
    pub fn volumes(&self) -> Vec<f64> {
        let p = |i: u32| conforming::point(&self.vertices, i);
        self.tetrahedra
            .chunks_exact(4)
            .map(|t| {
                let (a, b, c, d) = (p(t[0]), p(t[1]), p(t[2]), p(t[3]));
                dot3(sub3(b, a), cross3(sub3(c, a), sub3(d, a))) / 6.0
            })
            .collect()
    }

    /// The same mesh with another report.
    fn with_report<S>(self, report: S) -> Mesh3d<S> {
        Mesh3d {
            vertices: self.vertices,
            features: self.features,
            edges: self.edges,
            tetrahedra: self.tetrahedra,
            boundary: self.boundary,
            boundary_faces: self.boundary_faces,
            facets: self.facets,
            weights: self.weights,
            report,
        }
    }
}

impl Mesh3d {
    /// The subsegments: the boundary edges lying on an input edge ([`Mesh3d::edges`]), each
    /// `[from, to]`, grouped by input edge in its order and each group walked from the edge's
    /// first vertex to its second (a group whose chain is broken, in an incomplete mesh, lists its
    /// remaining pieces after the walk). Decided by the vertices' [`Mesh3d::features`], not by
    /// coordinates: a vertex lies on input edge `e` when it is one of its corners or has the
    /// feature `Edge(e)`.
    ///
    /// ```
    /// use crustmesh::mesh3d::{mesh3d, Mesh3dOptions};
    /// let m = mesh3d(&crustmesh::polyhedron::cube(1.0), &Mesh3dOptions::default())?;
    /// assert_eq!(m.edges.len(), 12); // the face diagonals are inside facets, not input edges
    /// assert!(m.subsegments().len() >= 12);
    /// # Ok::<(), crustmesh::Error>(())
    /// ```
    pub fn subsegments(&self) -> Vec<[u32; 2]> {
        let on = |v: u32, e: usize| match self.features.get(v as usize) {
            Some(Feature::Corner(c)) => self.edges[e].contains(c),
            Some(Feature::Edge(f)) => *f as usize == e,
            _ => false,
        };
        // Per input edge, its boundary edges (each once, smaller id first).
        let mut pieces: Vec<Vec<[u32; 2]>> = vec![Vec::new(); self.edges.len()];
        let index: std::collections::HashMap<[u32; 2], usize> =
            self.edges.iter().enumerate().map(|(e, &key)| (key, e)).collect();
        let mut seen = std::collections::HashSet::new();
        for f in self.boundary.chunks_exact(3) {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                let key = [a.min(b), a.max(b)];
                if !seen.insert(key) {
                    continue;
                }
                let edge = match (self.features.get(a as usize), self.features.get(b as usize)) {
                    (Some(Feature::Edge(e)), _) | (_, Some(Feature::Edge(e))) => Some(*e as usize),
                    (Some(Feature::Corner(_)), Some(Feature::Corner(_))) => {
                        // Both corners: the unsplit input edge itself, if it is one.
                        index.get(&key).copied()
                    }
                    _ => None,
                };
                if let Some(e) = edge.filter(|&e| e < self.edges.len() && on(a, e) && on(b, e)) {
                    pieces[e].push(key);
                }
            }
        }
        let mut out = Vec::new();
        for (e, mut list) in pieces.into_iter().enumerate() {
            let mut at = self.edges[e][0];
            while let Some(i) = list.iter().position(|p| p.contains(&at)) {
                let [a, b] = list.swap_remove(i);
                let next = if a == at { b } else { a };
                out.push([at, next]);
                at = next;
            }
            list.sort_unstable();
            out.extend(list);
        }
        out
    }
}

/// Drops the Steiner points no tetrahedron uses (points that fell outside the domain) and
/// renumbers the other Steiner points in order; the polyhedron's `nv` vertices keep their ids.
fn compact(m: &mut ConformingMesh, nv: usize) {
    let n = m.features.len();
    let mut used = vec![false; n];
    for &v in &m.tetrahedra {
        used[v as usize] = true;
    }
    if used[nv.min(n)..].iter().all(|&u| u) {
        return;
    }
    let mut new_id = vec![u32::MAX; n];
    let mut vertices = Vec::new();
    let mut features = Vec::new();
    let mut weights = Vec::new();
    for i in 0..n {
        if i < nv || used[i] {
            new_id[i] = features.len() as u32;
            features.push(m.features[i]);
            weights.push(m.weights[i]);
            vertices.extend_from_slice(&m.vertices[3 * i..3 * i + 3]);
        }
    }
    for v in m.tetrahedra.iter_mut().chain(m.boundary.iter_mut()) {
        *v = new_id[*v as usize];
    }
    m.vertices = vertices;
    m.features = features;
    m.weights = weights;
}

/// Where [`mesh3d_with_progress`] is: step `done` of at most `total` of `stage` (a stage can end
/// early: refinement when no tetrahedron is bad, smoothing when nothing moves).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mesh3dProgress {
    /// `"boundary recovery"`, `"delaunay refinement"` (a step is a pass), `"odt"` (a sweep),
    /// `"perturbation"` or `"exudation"` (a round).
    pub stage: &'static str,
    /// Steps of the stage done.
    pub done: usize,
    /// The stage's budget of steps (its option: `max_passes`, `odt_iterations`, ...).
    pub total: usize,
}

/// Tetrahedral mesh of the polyhedron `poly` (see the [module documentation](self)).
///
/// Errors: the polyhedron's problem ([`Polyhedron::validated`]) or a bad option (named).
pub fn mesh3d(poly: &Polyhedron, options: &Mesh3dOptions) -> Result<Mesh3d> {
    mesh3d_with_progress(poly, options, &mut |_| {})
}

/// [`mesh3d`], calling `progress` before each step of each stage (for a progress bar; the mesh is
/// the same).
///
/// ```
/// use crustmesh::mesh3d::{mesh3d, mesh3d_with_progress, Mesh3dOptions};
/// let cube = crustmesh::polyhedron::cube(1.0);
/// let options = Mesh3dOptions { max_volume: 0.01, ..Mesh3dOptions::default() };
/// let mut seen = Vec::new();
/// let m = mesh3d_with_progress(&cube, &options, &mut |p| seen.push(p))?;
/// assert_eq!(m, mesh3d(&cube, &options)?);
/// assert_eq!(seen[0].stage, "boundary recovery");
/// assert!(seen.iter().any(|p| p.stage == "delaunay refinement" && p.done > 0));
/// assert!(seen.iter().all(|p| p.done < p.total.max(1)));
/// # Ok::<(), crustmesh::Error>(())
/// ```
pub fn mesh3d_with_progress(
    poly: &Polyhedron,
    options: &Mesh3dOptions,
    progress: &mut dyn FnMut(Mesh3dProgress),
) -> Result<Mesh3d> {
    options.check()?;
    let mut conform = options.conform;
    conform.max_steiner = options.max_steiner;
    let polyhedron = Polyhedron::validated(&poly.vertices, &poly.triangles)?;
    progress(Mesh3dProgress { stage: "boundary recovery", done: 0, total: 1 });
    let mut s = State::start(&polyhedron, &conform)?;
    s.recover()?;
    let mut refine = RefineReport::default();
    let bounded = options.radius_edge.is_finite() || options.max_volume.is_finite();
    let mut bad = usize::from(bounded);
    let mut left_in_pass = 0;
    let mut stalled = false;
    while bounded && !s.stuck && refine.passes < options.max_passes {
        progress(Mesh3dProgress { stage: "delaunay refinement", done: refine.passes, total: options.max_passes });
        let before = s.steiner;
        let first = s.features.len();
        (bad, left_in_pass) =
            s.quality_pass(options.radius_edge, options.max_volume, options.boundary_sliver_angle, &mut refine)?;
        if bad == 0 {
            break;
        }
        s.recover_since(first)?;
        if s.steiner == before {
            // Nothing more can be done: this pass saw every tetrahedron left.
            stalled = true;
            break;
        }
    }
    if bounded && bad > 0 {
        if stalled {
            refine.bad_left = bad.saturating_sub(left_in_pass);
        } else {
            (refine.bad_left, refine.protected_left) = count_bad(&s, options)?;
        }
    }
    if !bounded {
        refine.protected_left = 0;
    }
    refine.complete = refine.bad_left == 0;
    let mut m = s.finish()?;
    compact(&mut m, polyhedron.vertex_count());
    let mut stages = vec![StageQuality {
        stage: "delaunay refinement",
        quality: quality::tet_quality(&m.vertices, &m.tetrahedra, options.sliver_angle),
    }];
    let mut exudation = ExudationReport::default();
    if m.report.complete {
        stages.extend(slivers::remove_slivers(&mut m, &polyhedron, &options.slivers, options.sliver_angle, progress)?);
        if options.slivers.exudation_rounds > 0 {
            let stage;
            (exudation, stage) = slivers::exude_slivers(&mut m, &options.slivers, options.sliver_angle, progress)?;
            stages.push(stage);
        }
    }
    let quality = quality::tet_quality(&m.vertices, &m.tetrahedra, options.sliver_angle);
    let report = Mesh3dReport {
        complete: m.report.complete && refine.complete,
        conform: m.report,
        refine,
        exudation,
        stages,
        quality,
    };
    Ok(m.with_report(report))
}

/// Inside tetrahedra over the bounds (a classification of the current state): those away from
/// protected edges and those near them (a vertex on one; the others' circumcentres may encroach
/// the boundary near one, which only a pass can tell, so they count as away).
fn count_bad(s: &State, options: &Mesh3dOptions) -> Result<(usize, usize)> {
    let cls = s.classify()?;
    let mesh = &cls.mesh;
    let (mut away, mut near) = (0, 0);
    for t in 0..mesh.len() {
        if cls.inside[t] != Some(true) {
            continue;
        }
        let c = quality::corners(&mesh.vertices, &mesh.tetrahedra, t);
        if quality::radius_edge(c) > options.radius_edge || quality::volume(c) > options.max_volume {
            if mesh.tetrahedra[4 * t..4 * t + 4].iter().any(|&v| s.near_protected(v)) {
                near += 1;
            } else {
                away += 1;
            }
        }
    }
    Ok((away, near))
}

/// The adjacency of tetrahedra (four vertex ids each): entry `4 t + k` is the tetrahedron across
/// the face opposite vertex `k` of `t`, `-1` on the boundary (as [`crate::delaunay3d::TetMesh`]).
/// Error: a face shared by more than two tetrahedra (not a mesh), naming it.
///
/// ```
/// // 0 1 2 3 and 1 2 3 4 share the face 1 2 3, opposite vertex 0 of the first and 4 of the second.
/// let n = crustmesh::mesh3d::tetrahedron_neighbors(&[0, 1, 2, 3, 1, 2, 3, 4])?;
/// assert_eq!(n, vec![1, -1, -1, -1, -1, -1, -1, 0]);
/// # Ok::<(), crustmesh::Error>(())
/// ```
pub fn tetrahedron_neighbors(tetrahedra: &[u32]) -> Result<Vec<i32>> {
    let n = tetrahedra.len() / 4;
    let mut faces: Vec<([u32; 3], u32)> = Vec::with_capacity(4 * n);
    for (t, tet) in tetrahedra.chunks_exact(4).enumerate() {
        for k in 0..4 {
            let mut f = [tet[(k + 1) % 4], tet[(k + 2) % 4], tet[(k + 3) % 4]];
            f.sort_unstable();
            faces.push((f, (4 * t + k) as u32));
        }
    }
    faces.sort_unstable();
    let mut out = vec![-1i32; 4 * n];
    let mut i = 0;
    while i < faces.len() {
        let mut j = i + 1;
        while j < faces.len() && faces[j].0 == faces[i].0 {
            j += 1;
        }
        match j - i {
            1 => {}
            2 => {
                let (a, b) = (faces[i].1 as usize, faces[i + 1].1 as usize);
                out[a] = (b / 4) as i32;
                out[b] = (a / 4) as i32;
            }
            m => {
                let f = faces[i].0;
                return Err(Error::InvalidArgument {
                    argument: "tetrahedra",
                    message: format!("face ({} {} {}) is in {m} tetrahedra", f[0], f[1], f[2]),
                });
            }
        }
        i = j;
    }
    Ok(out)
}
