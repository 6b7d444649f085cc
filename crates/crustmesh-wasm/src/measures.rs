//! Bindings of the per-cell measures of meshes given as flat arrays (`crustmesh::meshing::cells`:
//! triangle angles, tetrahedron measures, circumcentres in 3D) and of the colour map that shows
//! them (`crustmesh_render::style::colormap`). The checks are the core's.

use crate::js_error;
use crustmesh::meshing::cells;
use wasm_bindgen::prelude::*;

/// The three angles (degrees) of each triangle, at its corners in the order given.
#[wasm_bindgen(js_name = triangleAngles)]
pub fn triangle_angles(vertices: &[f64], triangles: &[u32]) -> Result<Vec<f64>, JsError> {
    cells::triangle_angles(vertices, triangles).map_err(js_error)
}

/// The smallest angle (degrees) of each triangle.
#[wasm_bindgen(js_name = minAngles)]
pub fn min_angles(vertices: &[f64], triangles: &[u32]) -> Result<Vec<f64>, JsError> {
    cells::min_angles(vertices, triangles).map_err(js_error)
}

/// The six dihedral angles (degrees) of each tetrahedron, along its edges 01, 02, 03, 12, 13, 23.
#[wasm_bindgen(js_name = dihedralAngles)]
pub fn dihedral_angles(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>, JsError> {
    cells::dihedral_angles(vertices, tetrahedra).map_err(js_error)
}

/// The smallest dihedral angle (degrees) of each tetrahedron.
#[wasm_bindgen(js_name = minDihedrals)]
pub fn min_dihedrals(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>, JsError> {
    cells::min_dihedrals(vertices, tetrahedra).map_err(js_error)
}

/// The radius-edge ratio of each tetrahedron (Infinity for a flat one).
#[wasm_bindgen(js_name = radiusEdgeRatios)]
pub fn radius_edge_ratios(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>, JsError> {
    cells::radius_edge_ratios(vertices, tetrahedra).map_err(js_error)
}

/// The quality statistics of the tetrahedra (as `mesh3d`'s report gives them), slivers counted
/// below `sliver_angle` degrees.
#[wasm_bindgen(js_name = tetQuality)]
pub fn tet_quality(vertices: &[f64], tetrahedra: &[u32], sliver_angle: f64) -> Result<JsValue, JsError> {
    let q = cells::tet_quality(vertices, tetrahedra, sliver_angle).map_err(js_error)?;
    serde_wasm_bindgen::to_value(&q).map_err(|e| JsError::new(&format!("quality: {e}")))
}

/// The circumcentre (x, y, z) of each cell of `corners` (3 or 4) vertex ids.
#[wasm_bindgen(js_name = circumcenters3d)]
pub fn circumcenters_3d(vertices: &[f64], cells: &[u32], corners: u32) -> Result<Vec<f64>, JsError> {
    cells::circumcenters_3d(vertices, cells, corners).map_err(js_error)
}

/// The colour map `name` ("viridis") at each value (clamped to [0, 1], NaN as 0), as 0xRRGGBBAA
/// with the alpha `round(255 alpha)`, `alpha` in [0, 1].
#[wasm_bindgen]
pub fn colormap(name: &str, values: &[f64], alpha: f64) -> Result<Vec<u32>, JsError> {
    crustmesh_render::style::colormap(name, values, alpha).map_err(|e| JsError::new(&e))
}
