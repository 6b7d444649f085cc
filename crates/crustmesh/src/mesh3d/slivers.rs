//! Sliver removal: ODT smoothing and sliver perturbation (placeholder while being written).

use super::conforming::ConformingMesh;
use super::StageQuality;
use crate::error::Result;
use crate::polyhedron::Polyhedron;

/// Options of sliver removal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliverOptions {
    /// ODT smoothing iterations (default 10; 0: none).
    pub odt_iterations: usize,
    /// Sliver perturbation rounds (default 20; 0: none).
    pub perturbation_rounds: usize,
    /// The dihedral angle (degrees) perturbation aims for (default 15).
    pub target_angle: f64,
}

impl Default for SliverOptions {
    fn default() -> Self {
        SliverOptions { odt_iterations: 10, perturbation_rounds: 20, target_angle: 15.0 }
    }
}

impl SliverOptions {
    pub(super) fn check(&self) -> Result<()> {
        Ok(())
    }
}

/// Removes slivers from `mesh` in place.
pub(super) fn remove_slivers(
    _mesh: &mut ConformingMesh,
    _poly: &Polyhedron,
    _options: &SliverOptions,
    _sliver_angle: f64,
) -> Result<Vec<StageQuality>> {
    Ok(Vec::new())
}
