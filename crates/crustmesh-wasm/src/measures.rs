//! Bindings of per-triangle measures of a 2D mesh (`crustmesh::mesh::angles`) and of the colour
//! map that shows measures (`crustmesh_render::style::viridis`). Any triangle, in any orientation.

use crate::js_error;
use crustmesh::mesh::{angles, min_angle};
use crustmesh::predicates::check_coords;
use wasm_bindgen::prelude::*;

/// Checks `vertices` (x, y each) and `triangles` (three ids each, in range).
fn check(vertices: &[f64], triangles: &[u32]) -> Result<(), JsError> {
    check_coords("vertices", vertices, 2).map_err(js_error)?;
    if !triangles.len().is_multiple_of(3) {
        return Err(JsError::new(&format!(
            "triangles: length {} is not a multiple of 3 (expected three vertex ids per triangle)",
            triangles.len()
        )));
    }
    let n = vertices.len() / 2;
    if let Some(i) = triangles.iter().position(|&v| v as usize >= n) {
        return Err(JsError::new(&format!("triangles[{i}] = {}: out of range, there are {n} vertices", triangles[i])));
    }
    Ok(())
}

fn corners(vertices: &[f64], t: &[u32]) -> [[f64; 2]; 3] {
    [0, 1, 2].map(|k| [vertices[2 * t[k] as usize], vertices[2 * t[k] as usize + 1]])
}

/// The three angles (degrees) of each triangle, at its corners in the order given.
#[wasm_bindgen(js_name = triangleAngles)]
pub fn triangle_angles(vertices: &[f64], triangles: &[u32]) -> Result<Vec<f64>, JsError> {
    check(vertices, triangles)?;
    Ok(triangles
        .chunks_exact(3)
        .flat_map(|t| {
            let [a, b, c] = corners(vertices, t);
            angles(a, b, c)
        })
        .collect())
}

/// The smallest angle (degrees) of each triangle.
#[wasm_bindgen(js_name = minAngles)]
pub fn min_angles(vertices: &[f64], triangles: &[u32]) -> Result<Vec<f64>, JsError> {
    check(vertices, triangles)?;
    Ok(triangles
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = corners(vertices, t);
            min_angle(a, b, c)
        })
        .collect())
}

/// The colour map `name` ("viridis") at each value (clamped to [0, 1], NaN as 0), as 0xRRGGBBAA
/// with the alpha `round(255 alpha)`, `alpha` in [0, 1].
#[wasm_bindgen]
pub fn colormap(name: &str, values: &[f64], alpha: f64) -> Result<Vec<u32>, JsError> {
    if name != "viridis" {
        return Err(JsError::new(&format!("name: {name:?}: expected \"viridis\"")));
    }
    if !(alpha.is_finite() && (0.0..=1.0).contains(&alpha)) {
        return Err(JsError::new(&format!("alpha: {alpha}: expected a number in [0, 1]")));
    }
    let a = (255.0 * alpha).round() as u32;
    Ok(values.iter().map(|&t| (crustmesh_render::style::viridis(t).to_u32() & 0xffff_ff00) | a).collect())
}
