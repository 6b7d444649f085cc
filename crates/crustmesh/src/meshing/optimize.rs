//! Alternating Delaunay refinement and smoothing: refine, smooth k steps (Lloyd or ODT), refine
//! again where a bound broke (a smoothed triangle too large, or skinny with the guard off), and so
//! on until a round needs no new point or the rounds run out. Returns the quality after every
//! phase, for the course's live histogram.
//!
//! ```
//! use crustmesh::optimize::{optimize, OptimizeOptions, Smoothing};
//! use crustmesh::{pslg::Pslg, ruppert::RefineOptions};
//! let square = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
//! let options = OptimizeOptions {
//!     refine: RefineOptions { min_angle: 30.0, max_area: 0.005, ..Default::default() },
//!     smoothing: Smoothing::Lloyd,
//!     ..Default::default()
//! };
//! let (mesh, phases) = optimize(&square, &options)?;
//! assert!(mesh.stats.min_angle >= 30.0);
//! assert!(phases.last().unwrap().max_angle < phases[0].max_angle);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! Each round's refinement starts from the smoothed mesh as a PSLG (its vertices, its segment
//! edges, the input's hole and region seeds), so the vertex ids of the input stay first and the
//! domain stays the same.

use crate::error::Result;
use crate::meshing::lloyd::lloyd;
use crate::meshing::mesh::Mesh2D;
use crate::meshing::odt::odt;
use crate::meshing::pslg::Pslg;
use crate::meshing::ruppert::{refine, RefineOptions};
use crate::meshing::smoothing::SmoothOptions;

/// Which smoother the rounds use (`"lloyd"`, `"odt"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub enum Smoothing {
    /// Lloyd's centroidal Voronoi iteration ([`crate::meshing::lloyd`]).
    #[default]
    Lloyd,
    /// Chen and Xu's optimal Delaunay triangulation ([`crate::meshing::odt`]).
    Odt,
}

/// Options of [`optimize`] (checked by [`OptimizeOptions::check`]).
#[derive(Clone)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct OptimizeOptions {
    /// The refinement's bounds and budget.
    pub refine: RefineOptions,
    /// The smoother.
    pub smoothing: Smoothing,
    /// Smoothing iterations per round (default 10; at most [`MAX_PHASES`] are run).
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::count"))]
    pub steps: usize,
    /// At most this many refine-smooth rounds (default 5; at most [`MAX_PHASES`] are run).
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::count"))]
    pub rounds: usize,
    /// The smoother's options (`iterations` is replaced by `steps`).
    pub smooth: SmoothOptions,
}

/// The most rounds, and the most smoothing steps per round, that [`optimize`] runs whatever the
/// options ask (`Infinity` in an options object reads as a count this large or larger).
pub const MAX_PHASES: usize = 1_000_000;

impl OptimizeOptions {
    /// Checks the refinement's and the smoother's options.
    ///
    /// # Errors
    /// Those of [`RefineOptions::check`] and [`SmoothOptions::check`].
    pub fn check(&self) -> Result<()> {
        self.refine.check()?;
        self.smooth.check()
    }
}

impl Default for OptimizeOptions {
    fn default() -> Self {
        OptimizeOptions {
            refine: RefineOptions::default(),
            smoothing: Smoothing::Lloyd,
            steps: 10,
            rounds: 5,
            smooth: SmoothOptions::default(),
        }
    }
}

/// What a phase produced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// A refinement.
    Refine,
    /// A smoothing step.
    Smooth,
}

/// The mesh's quality after one phase.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseQuality {
    /// Refinement or one smoothing iteration.
    pub phase: Phase,
    /// The round (0 for the first refinement).
    pub round: usize,
    /// Smallest and largest angle, degrees.
    pub min_angle: f64,
    /// Largest angle, degrees.
    pub max_angle: f64,
    /// Vertices of the mesh (used by a triangle).
    pub vertices: usize,
    /// Triangles.
    pub triangles: usize,
    /// The angle histogram (180 one-degree bins).
    pub angle_histogram: Vec<u32>,
}

fn snapshot(mesh: &Mesh2D, phase: Phase, round: usize) -> PhaseQuality {
    let mut used = vec![false; mesh.vertices.len() / 2];
    for &v in &mesh.triangles {
        used[v as usize] = true;
    }
    PhaseQuality {
        phase,
        round,
        min_angle: mesh.stats.min_angle,
        max_angle: mesh.stats.max_angle,
        vertices: used.iter().filter(|&&u| u).count(),
        triangles: mesh.len(),
        angle_histogram: mesh.stats.angle_histogram.clone(),
    }
}

/// Refines `pslg`, then alternates smoothing and refinement; returns the final mesh and the quality
/// after each phase. `mesh.stats.complete` is false when a budget (Steiner points, time) ended it.
pub fn optimize(pslg: &Pslg, options: &OptimizeOptions) -> Result<(Mesh2D, Vec<PhaseQuality>)> {
    options.check()?;
    let mut mesh = refine(pslg, &options.refine)?;
    let first_input = mesh.vertices.len() / 2 - mesh.stats.steiner_points;
    let mut phases = vec![snapshot(&mesh, Phase::Refine, 0)];
    let smooth = SmoothOptions { iterations: 1, ..options.smooth.clone() };
    for round in 1..=options.rounds.min(MAX_PHASES) {
        if !mesh.stats.complete {
            break;
        }
        for _ in 0..options.steps.min(MAX_PHASES) {
            let (next, history) = match options.smoothing {
                Smoothing::Lloyd => lloyd(&mesh, &smooth)?,
                Smoothing::Odt => odt(&mesh, &smooth)?,
            };
            mesh = next;
            phases.push(snapshot(&mesh, Phase::Smooth, round));
            if history.converged
                && history.iterations <= 1
                && history.energy.len() >= 2
                && history.energy[0] == history.energy[1]
            {
                break;
            }
        }
        // Refine again: the smoothed mesh's vertices and segment edges as the input.
        let sources = mesh.segment_sources.clone();
        let again = Pslg::new(mesh.vertices.clone(), mesh.segments.clone())
            .with_holes(pslg.holes.clone())
            .with_regions(pslg.regions.clone());
        let before = mesh.vertices.len();
        let mut refined = refine(&again, &options.refine)?;
        refined.segment_sources =
            refined.segment_sources.iter().map(|&s| sources.get(s as usize).copied().unwrap_or(u32::MAX)).collect();
        refined.stats.steiner_points = refined.vertices.len() / 2 - first_input;
        let added = refined.vertices.len() != before;
        mesh = refined;
        phases.push(snapshot(&mesh, Phase::Refine, round));
        if !added {
            break;
        }
    }
    Ok((mesh, phases))
}
