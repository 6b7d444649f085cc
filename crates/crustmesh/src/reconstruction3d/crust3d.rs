//! The 3D crust (Amenta, Bern and Kamvysselis 1998): a surface through the samples, from the
//! Delaunay tetrahedralization of the samples and their poles.
//!
//! 1. **Poles.** Tetrahedralize the samples `S`; the poles `P` (see [`crate::reconstruction3d::poles`]) of each
//!    sample are the far ends of its Voronoi cell, near the medial axis on both sides.
//! 2. **Voronoi filtering.** Tetrahedralize `S u P` and keep its triangles whose three vertices are
//!    samples: a triangle of `Del(S u P)` spanned by samples has an empty circumsphere free of
//!    poles, so it hugs the surface (the 3D analogue of the 2D crust, whose Voronoi vertices play
//!    the poles' part).
//! 3. **Normal filtering.** Drop a triangle whose normal makes an angle above
//!    [`Crust3dOptions::normal_angle`] with the pole vector (a normal line, either sign) of any of
//!    its vertices.
//! 4. **Manifold extraction** ([`crate::reconstruction3d::manifold`]): prune sharp edges, walk the outer surface,
//!    orient it outward; remove the smaller fans where two touch at a vertex; then close the holes
//!    of at most [`Crust3dOptions::close_holes`] edges (where one or two surface triangles did not
//!    pass the filters).
//!
//! Slivers (four samples near a small circle) make several triangles of one flat tetrahedron pass
//! the filters; the manifold extraction chooses among them, it does not kill slivers.
//!
//! # Guarantees and limitations
//!
//! - The output triangles index the input samples and form an oriented 2-manifold, possibly with
//!   boundary: no non-manifold edge and one orientation (outward on closed components) by the
//!   construction of [`crate::reconstruction3d::manifold::extract`], no non-manifold vertex after
//!   [`crate::reconstruction3d::manifold::remove_pinches`]. [`Reconstruction3d::report`] is [`manifold::check`]'s.
//! - For an epsilon-sample of a smooth closed surface with small epsilon (the papers prove it for
//!   `eps <= 0.06`; dense uniform samples work in practice well above), the output is a closed
//!   manifold homeomorphic to the surface, close to it (the tests check sphere, ellipsoid and
//!   torus samples). Undersampled regions, sharp features and noise leave holes or folds.
//! - Duplicate samples (merged by [`delaunay3d`]) appear in no triangle; fewer than four affinely
//!   independent samples give no triangles.
//! - Poles are floating-point circumcentres: poles outside the exact range of the predicates
//!   (far circumcentres of nearly flat tetrahedra) are left out of `Del(S u P)`, coordinates below
//!   its lower limit are rounded to zero.
//!
//! # References
//!
//! - N. Amenta, M. Bern and M. Kamvysselis, *A New Voronoi-Based Surface Reconstruction
//!   Algorithm*, SIGGRAPH 1998.
//! - N. Amenta and M. Bern, *Surface Reconstruction by Voronoi Filtering*, Discrete &
//!   Computational Geometry 22, 1999.
//!
//! ```
//! use crustmesh::crust3d::{crust3d, Crust3dOptions};
//! // Samples of a sphere along a Fibonacci spiral.
//! let n = 400;
//! let mut coords = Vec::new();
//! for i in 0..n {
//!     let z = 1.0 - (2.0 * i as f64 + 1.0) / n as f64;
//!     let r = (1.0 - z * z).sqrt();
//!     let phi = i as f64 * std::f64::consts::PI * (3.0 - 5f64.sqrt());
//!     coords.extend([r * phi.cos(), r * phi.sin(), z]);
//! }
//! let out = crust3d(&coords, &Crust3dOptions::default())?;
//! let report = crustmesh::manifold::check(n, &out.surface.triangles);
//! assert!(report.is_closed_manifold());
//! assert_eq!(report.genus(), Some(0));
//! assert_eq!(report.vertices, n); // every sample
//! # Ok::<(), crustmesh::Error>(())
//! ```

use crate::delaunay3d::{delaunay3d, TetMesh, FACES};
use crate::error::{Error, Result};
use crate::formats::points3d::Surface;
use crate::kernel::geometry::{cross3, dot3, sub3};
use crate::reconstruction3d::manifold::{self, ManifoldReport, SHARP_ANGLE};
use crate::reconstruction3d::poles::{poles_from_mesh, Poles};

/// Options of [`crust3d`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct Crust3dOptions {
    /// Largest angle (radians) between a triangle's normal and the pole vector of each of its
    /// vertices; `pi / 2` or more turns normal filtering off. Default `3 pi / 8` (67.5 degrees).
    pub normal_angle: f64,
    /// Gap around an edge above which it is sharp in the manifold extraction (radians, in
    /// `(pi, 2 pi]`). Default [`SHARP_ANGLE`], `3 pi / 2`.
    pub sharp_angle: f64,
    /// Close the holes whose boundary has at most this many edges ([`manifold::close_holes`]):
    /// the small gaps the filters leave where a triangle of the surface did not pass. 0 or 1 or 2:
    /// none. Default [`CLOSE_HOLES`].
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::finite_count"))]
    pub close_holes: usize,
    /// Keep the intermediate stages in [`Reconstruction3d::stages`].
    pub stages: bool,
}

/// The default largest hole closed after the manifold extraction: loops of 4 edges.
pub const CLOSE_HOLES: usize = 4;

impl Crust3dOptions {
    /// Checks the values: `normalAngle` positive, `sharpAngle` in (pi, 2 pi] radians.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        if !(self.normal_angle > 0.0 && self.normal_angle.is_finite()) {
            return Err(Error::InvalidArgument {
                argument: "normalAngle",
                message: format!("{} is not a positive angle in radians", self.normal_angle),
            });
        }
        check_sharp_angle(self.sharp_angle)
    }
}

impl Default for Crust3dOptions {
    fn default() -> Self {
        Crust3dOptions {
            normal_angle: 3.0 * std::f64::consts::FRAC_PI_8,
            sharp_angle: SHARP_ANGLE,
            close_holes: CLOSE_HOLES,
            stages: false,
        }
    }
}

/// The stages of a 3D reconstruction, for the lessons.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Stages3d {
    /// The poles of the samples.
    pub poles: Poles,
    /// The candidate triangles (three sample ids each): for the crust, the triangles of
    /// `Del(S u P)` spanned by samples; for the cocone, the Delaunay triangles whose dual Voronoi
    /// edge meets the cocones of its three vertices.
    pub candidates: Vec<u32>,
    /// The candidates that pass the normal filter (the crust; equal to `candidates` for the cocone).
    pub filtered: Vec<u32>,
    /// What pruning sharp edges leaves.
    pub pruned: Vec<u32>,
}

/// A reconstructed surface and what was measured on it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Reconstruction3d {
    /// The samples (a copy of the input) and the triangles, oriented (outward on closed parts).
    pub surface: Surface,
    /// Manifoldness, boundary loops (holes of the scan), components, Euler characteristic.
    pub report: ManifoldReport,
    /// Sample ids in no triangle (duplicates, and samples where the reconstruction left a gap).
    pub unused: Vec<u32>,
    /// Intermediate stages, when requested.
    pub stages: Option<Stages3d>,
}

/// Checks the options shared by the crust and the cocone.
pub(crate) fn check_sharp_angle(sharp_angle: f64) -> Result<()> {
    if !(sharp_angle > std::f64::consts::PI && sharp_angle <= std::f64::consts::TAU) {
        return Err(Error::InvalidArgument {
            argument: "sharpAngle",
            message: format!("{sharp_angle} is not an angle in (pi, 2 pi] radians"),
        });
    }
    Ok(())
}

/// Each triangle of a tetrahedralization once, as `(tetrahedron, face)`: the face opposite vertex
/// `k`, seen from outside `t` counter-clockwise ([`FACES`]), with `t` the smaller of the two
/// tetrahedra sharing it (or the only one, on the hull).
pub(crate) fn faces(mesh: &TetMesh) -> impl Iterator<Item = (usize, usize)> + '_ {
    (0..mesh.len()).flat_map(move |t| {
        (0..4).filter_map(move |k| {
            let nb = mesh.neighbors[4 * t + k];
            (nb < 0 || nb as usize > t).then_some((t, k))
        })
    })
}

/// The vertex ids of face `k` of tetrahedron `t`.
pub(crate) fn face_vertices(mesh: &TetMesh, t: usize, k: usize) -> [u32; 3] {
    let tet = &mesh.tetrahedra[4 * t..4 * t + 4];
    FACES[k].map(|j| tet[j])
}

/// Whether the line of the unit vector `n` and the triangle `a, b, c`'s normal make an angle of at
/// most `acos(cos_max)`.
fn normal_agrees(coords: &[f64], tri: [u32; 3], normals: &[f64], cos_max: f64) -> bool {
    let p = |i: u32| [coords[3 * i as usize], coords[3 * i as usize + 1], coords[3 * i as usize + 2]];
    let (a, b, c) = (p(tri[0]), p(tri[1]), p(tri[2]));
    let m = cross3(sub3(b, a), sub3(c, a));
    let len = dot3(m, m).sqrt();
    if !(len > 0.0 && len.is_finite()) {
        return false;
    }
    tri.iter().all(|&v| {
        let n = &normals[3 * v as usize..3 * v as usize + 3];
        if n == [0.0; 3] {
            return true;
        }
        (dot3(m, [n[0], n[1], n[2]]) / len).abs() >= cos_max
    })
}

/// Runs the manifold extraction on `filtered` and assembles the result.
pub(crate) fn finish(
    coords: &[f64],
    poles: Poles,
    candidates: Vec<u32>,
    filtered: Vec<u32>,
    sharp_angle: f64,
    close_holes: usize,
    stages: bool,
) -> Reconstruction3d {
    let n = coords.len() / 3;
    let mut extraction = manifold::extract(coords, &filtered, sharp_angle);
    manifold::remove_pinches(n, &mut extraction.triangles);
    manifold::close_holes(coords, &mut extraction.triangles, close_holes);
    let report = manifold::check(n, &extraction.triangles);
    let mut used = vec![false; n];
    extraction.triangles.iter().for_each(|&v| used[v as usize] = true);
    let unused = (0..n as u32).filter(|&v| !used[v as usize]).collect();
    Reconstruction3d {
        surface: Surface { vertices: coords.to_vec(), triangles: extraction.triangles },
        report,
        unused,
        stages: stages.then_some(Stages3d { poles, candidates, filtered, pruned: extraction.pruned }),
    }
}

/// The pole set of `poles`, with every coordinate brought into the exact predicates' range (poles
/// beyond the upper limit are left out, coordinates below the lower limit rounded to zero).
fn usable_poles(poles: &Poles, coords: &[f64]) -> Vec<f64> {
    let set = poles.pole_set(coords);
    let mut out = Vec::with_capacity(set.len());
    for p in set.chunks_exact(3) {
        if p.iter().all(|v| v.is_finite() && v.abs() <= crate::kernel::predicates::MAX_COORDINATE) {
            out.extend(p.iter().map(|&v| if v.abs() < crate::kernel::predicates::MIN_COORDINATE { 0.0 } else { v }));
        }
    }
    out
}

/// The 3D crust of the samples `coords` (x, y, z per sample). Errors as [`delaunay3d`] for the
/// samples (length, non-finite or out-of-range coordinates, too many points), and for options
/// out of range. See the [module documentation](self).
pub fn crust3d(coords: &[f64], options: &Crust3dOptions) -> Result<Reconstruction3d> {
    options.check()?;
    let mesh = delaunay3d(coords)?;
    let poles = poles_from_mesh(&mesh)?;
    let n = coords.len() / 3;
    if mesh.is_empty() {
        return Ok(finish(
            coords,
            poles,
            Vec::new(),
            Vec::new(),
            options.sharp_angle,
            options.close_holes,
            options.stages,
        ));
    }
    let mut union = coords.to_vec();
    union.extend(usable_poles(&poles, coords));
    if union.len() / 3 > crate::delaunay::MAX_POINTS {
        return Err(Error::TooManyPoints { count: union.len() / 3, limit: crate::delaunay::MAX_POINTS });
    }
    let all = delaunay3d(&union)?;
    let mut candidates = Vec::new();
    for (t, k) in faces(&all) {
        let tri = face_vertices(&all, t, k);
        if tri.iter().all(|&v| (v as usize) < n) {
            candidates.extend(tri);
        }
    }
    let cos_max = if options.normal_angle >= std::f64::consts::FRAC_PI_2 { -1.0 } else { options.normal_angle.cos() };
    let filtered: Vec<u32> = candidates
        .chunks_exact(3)
        .filter(|t| normal_agrees(coords, [t[0], t[1], t[2]], &poles.normals, cos_max))
        .flatten()
        .copied()
        .collect();
    Ok(finish(coords, poles, candidates, filtered, options.sharp_angle, options.close_holes, options.stages))
}
