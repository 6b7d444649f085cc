//! Measures of the cells of meshes given as flat arrays (x, y or x, y, z per vertex; three ids per
//! triangle, four per tetrahedron), each array checked first: per-triangle angles in 2D, dihedral
//! angles, radius-edge ratios and quality of tetrahedra, circumcentres in 3D. The measures
//! themselves are [`crate::mesh`]'s and [`crate::mesh3d::quality`]'s; these functions add the
//! checks a mesh from outside needs. Any orientation.
//!
//! ```
//! use crustmesh::meshing::cells;
//! let angles = cells::triangle_angles(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], &[0, 1, 2])?;
//! assert!((angles[0] - 90.0).abs() < 1e-12);
//! assert!(cells::min_angles(&[0.0, 0.0], &[0, 1, 2]).is_err()); // ids past the vertices
//! # Ok::<(), crustmesh::Error>(())
//! ```

use crate::error::{Error, Result};
use crate::kernel::geometry::{circumcenter_3d, triangle_circumcenter_3d};
use crate::kernel::predicates::check_coords;
use crate::meshing::mesh::{angles, min_angle};
use crate::meshing3d::mesh3d::quality::{self, TetQuality};

/// Checks `vertices` (`dim` finite coordinates each, in the exact predicates' range) and `cells`
/// (`k` vertex ids each, every id a vertex); errors name `vertices` or `argument` and the first bad
/// index.
pub fn check_cells(vertices: &[f64], dim: usize, cells: &[u32], k: usize, argument: &'static str) -> Result<()> {
    check_coords("vertices", vertices, dim)?;
    if cells.len() % k != 0 {
        return Err(Error::InvalidArgument {
            argument,
            message: format!("length {} is not a multiple of {k} (expected {k} vertex ids each)", cells.len()),
        });
    }
    let n = vertices.len() / dim;
    match cells.iter().position(|&v| v as usize >= n) {
        Some(i) => Err(Error::InvalidArgument {
            argument,
            message: format!("vertex id {} at index {i} is out of range, there are {n} vertices", cells[i]),
        }),
        None => Ok(()),
    }
}

fn corners2(vertices: &[f64], t: &[u32]) -> [[f64; 2]; 3] {
    [0, 1, 2].map(|k| [vertices[2 * t[k] as usize], vertices[2 * t[k] as usize + 1]])
}

/// The three angles (degrees) of each triangle, at its corners in the order given.
pub fn triangle_angles(vertices: &[f64], triangles: &[u32]) -> Result<Vec<f64>> {
    check_cells(vertices, 2, triangles, 3, "triangles")?;
    Ok(triangles
        .chunks_exact(3)
        .flat_map(|t| {
            let [a, b, c] = corners2(vertices, t);
            angles(a, b, c)
        })
        .collect())
}

/// The smallest angle (degrees) of each triangle.
pub fn min_angles(vertices: &[f64], triangles: &[u32]) -> Result<Vec<f64>> {
    check_cells(vertices, 2, triangles, 3, "triangles")?;
    Ok(triangles
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = corners2(vertices, t);
            min_angle(a, b, c)
        })
        .collect())
}

/// The six dihedral angles (degrees) of each tetrahedron, along its edges 01, 02, 03, 12, 13, 23.
pub fn dihedral_angles(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>> {
    check_cells(vertices, 3, tetrahedra, 4, "tetrahedra")?;
    Ok((0..tetrahedra.len() / 4)
        .flat_map(|t| quality::dihedral_angles(quality::corners(vertices, tetrahedra, t)))
        .collect())
}

/// The smallest dihedral angle (degrees) of each tetrahedron.
pub fn min_dihedrals(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>> {
    check_cells(vertices, 3, tetrahedra, 4, "tetrahedra")?;
    Ok(quality::min_dihedrals(vertices, tetrahedra))
}

/// The radius-edge ratio of each tetrahedron (infinite for a flat one).
pub fn radius_edge_ratios(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>> {
    check_cells(vertices, 3, tetrahedra, 4, "tetrahedra")?;
    Ok((0..tetrahedra.len() / 4).map(|t| quality::radius_edge(quality::corners(vertices, tetrahedra, t))).collect())
}

/// The quality statistics of the tetrahedra (as `mesh3d`'s report gives them), slivers counted
/// below `sliver_angle` degrees (in [0, 180]).
pub fn tet_quality(vertices: &[f64], tetrahedra: &[u32], sliver_angle: f64) -> Result<TetQuality> {
    check_cells(vertices, 3, tetrahedra, 4, "tetrahedra")?;
    if !(sliver_angle.is_finite() && (0.0..=180.0).contains(&sliver_angle)) {
        return Err(Error::InvalidArgument {
            argument: "sliverAngle",
            message: format!("{sliver_angle}: expected degrees in [0, 180]"),
        });
    }
    Ok(quality::tet_quality(vertices, tetrahedra, sliver_angle))
}

/// The circumcentre (x, y, z) of each cell of `corners` vertex ids: 3, a triangle (the centre of
/// its circumcircle, in its plane), or 4, a tetrahedron (of its circumsphere). Not finite for a
/// degenerate cell.
pub fn circumcenters_3d(vertices: &[f64], cells: &[u32], corners: u32) -> Result<Vec<f64>> {
    let p = |i: u32| [vertices[3 * i as usize], vertices[3 * i as usize + 1], vertices[3 * i as usize + 2]];
    match corners {
        3 => {
            check_cells(vertices, 3, cells, 3, "cells")?;
            Ok(cells.chunks_exact(3).flat_map(|t| triangle_circumcenter_3d(p(t[0]), p(t[1]), p(t[2]))).collect())
        }
        4 => {
            check_cells(vertices, 3, cells, 4, "cells")?;
            Ok(cells.chunks_exact(4).flat_map(|t| circumcenter_3d(p(t[0]), p(t[1]), p(t[2]), p(t[3]))).collect())
        }
        other => Err(Error::InvalidArgument {
            argument: "corners",
            message: format!("{other}: expected 3 (triangles) or 4 (tetrahedra)"),
        }),
    }
}
