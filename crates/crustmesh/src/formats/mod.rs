//! File formats read and written by the CLI and the course page.
//!
//! Every reader reports errors with the 1-based line number and what was expected there.

pub mod points3d;
pub mod tetmesh;
pub mod triangle;

use crate::error::{Error, Result};

/// Checks the arrays of a mesh about to be written: `vertices` (`dim` finite numbers each,
/// `vertices_name` in errors) and each `(ids, per, name)`: `per` ids each, every id a vertex.
pub(crate) fn check_mesh_arrays(
    vertices: &[f64],
    dim: usize,
    vertices_name: &'static str,
    ids: &[(&[u32], usize, &'static str)],
) -> Result<()> {
    if vertices.len() % dim != 0 {
        return Err(Error::OddLength { argument: vertices_name, len: vertices.len(), dim });
    }
    if let Some(index) = vertices.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite { argument: vertices_name, index, value: vertices[index] });
    }
    let n = vertices.len() / dim;
    for &(ids, per, argument) in ids {
        if ids.len() % per != 0 {
            return Err(Error::InvalidArgument {
                argument,
                message: format!("length {} is not a multiple of {per}", ids.len()),
            });
        }
        if let Some(k) = ids.iter().position(|&v| v as usize >= n) {
            return Err(Error::InvalidArgument {
                argument,
                message: format!("vertex id {} at index {k} is out of range, there are {n} vertices", ids[k]),
            });
        }
    }
    Ok(())
}
