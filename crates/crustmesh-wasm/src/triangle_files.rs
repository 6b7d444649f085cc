//! Bindings of Triangle's file formats (`.node`, `.ele`, `.poly`) and plain `x y` point files: the
//! core's readers and writers (`crustmesh::formats::triangle`), converted to flat arrays. Errors keep
//! the core's line numbers (`line 5: ...`). And the writers of tetrahedral meshes
//! (`crustmesh::formats::tetmesh`: Medit `.mesh`, TetGen `.node` / `.ele`).

use crate::js_error;
use crustmesh::formats::tetmesh;
use crustmesh::formats::triangle::{self, NodeFile, PolyFile};
use wasm_bindgen::prelude::*;

/// A planar straight-line graph read from a file (a point file has no segments, holes or regions).
#[wasm_bindgen]
pub struct RawPslgFile {
    vertices: Vec<f64>,
    segments: Vec<u32>,
    holes: Vec<f64>,
    regions: Vec<f64>,
}

takes!(RawPslgFile {
    /// x, y per vertex.
    takeVertices vertices: Vec<f64>;
    /// Pairs of 0-based vertex ids.
    takeSegments segments: Vec<u32>;
    /// x, y per hole seed.
    takeHoles holes: Vec<f64>;
    /// x, y, attribute, maximum area per region.
    takeRegions regions: Vec<f64>;
});

/// Reads `text` as `format`: "node", "poly" (its own vertices) or "xy" (`x y` lines).
#[wasm_bindgen(js_name = readTriangle)]
pub fn read_triangle(text: &str, format: &str) -> Result<RawPslgFile, JsError> {
    let empty = || RawPslgFile { vertices: Vec::new(), segments: Vec::new(), holes: Vec::new(), regions: Vec::new() };
    match format {
        "node" => Ok(RawPslgFile { vertices: triangle::read_node(text).map_err(js_error)?.coords, ..empty() }),
        "xy" => Ok(RawPslgFile { vertices: triangle::read_xy(text).map_err(js_error)?, ..empty() }),
        "poly" => {
            let p = triangle::read_poly(text, None).map_err(js_error)?;
            Ok(RawPslgFile { vertices: p.nodes.coords, segments: p.segments, holes: p.holes, regions: p.regions })
        }
        other => Err(JsError::new(&format!("format: {other:?}: expected \"node\", \"poly\" or \"xy\""))),
    }
}

/// Checks a flat array's length and, for ids, that each names one of `n` vertices.
fn check_ids(ids: &[u32], per: usize, n: usize, argument: &str) -> Result<(), JsError> {
    if !ids.len().is_multiple_of(per) {
        return Err(JsError::new(&format!("{argument}: length {} is not a multiple of {per}", ids.len())));
    }
    if let Some(k) = ids.iter().position(|&v| v as usize >= n) {
        return Err(JsError::new(&format!("{argument}[{k}] = {}: out of range, there are {n} vertices", ids[k])));
    }
    Ok(())
}

/// Writes `format`: "node" (the vertices), "ele" (the triangles) or "poly" (vertices, segments and
/// holes), numbered from 1 as Triangle numbers its output by default.
#[wasm_bindgen(js_name = writeTriangle)]
pub fn write_triangle(
    format: &str,
    vertices: &[f64],
    triangles: &[u32],
    segments: &[u32],
    holes: &[f64],
) -> Result<String, JsError> {
    if !vertices.len().is_multiple_of(2) {
        return Err(JsError::new(&format!("mesh.vertices: length {} is not a multiple of 2", vertices.len())));
    }
    if let Some(i) = vertices.iter().position(|v| !v.is_finite()) {
        let shown = match vertices[i] {
            f64::INFINITY => "Infinity".to_string(),
            f64::NEG_INFINITY => "-Infinity".to_string(),
            v => v.to_string(),
        };
        return Err(JsError::new(&format!("mesh.vertices[{i}] is {shown}: every coordinate must be a finite number")));
    }
    let n = vertices.len() / 2;
    check_ids(triangles, 3, n, "mesh.triangles")?;
    check_ids(segments, 2, n, "mesh.segments")?;
    let nodes = NodeFile { coords: vertices.to_vec(), first_index: 1, ..Default::default() };
    match format {
        "node" => Ok(triangle::write_node(&nodes)),
        "ele" => Ok(triangle::write_ele(triangles, 1)),
        "poly" => Ok(triangle::write_poly(&PolyFile {
            nodes,
            segments: segments.to_vec(),
            holes: holes.to_vec(),
            ..Default::default()
        })),
        other => Err(JsError::new(&format!("format: {other:?}: expected \"node\", \"ele\" or \"poly\""))),
    }
}

/// Writes a tetrahedral mesh as `format`: "mesh" (Medit: vertices, boundary triangles,
/// tetrahedra), "node" or "ele" (TetGen's vertices or tetrahedra), numbered from 1.
#[wasm_bindgen(js_name = writeTetMesh)]
pub fn write_tet_mesh(format: &str, vertices: &[f64], tetrahedra: &[u32], boundary: &[u32]) -> Result<String, JsError> {
    if !vertices.len().is_multiple_of(3) {
        return Err(JsError::new(&format!("mesh.vertices: length {} is not a multiple of 3", vertices.len())));
    }
    if let Some(i) = vertices.iter().position(|v| !v.is_finite()) {
        return Err(JsError::new(&format!(
            "mesh.vertices[{i}] is {}: every coordinate must be a finite number",
            vertices[i]
        )));
    }
    let n = vertices.len() / 3;
    check_ids(tetrahedra, 4, n, "mesh.tetrahedra")?;
    check_ids(boundary, 3, n, "mesh.boundary")?;
    match format {
        "mesh" => Ok(tetmesh::write_medit(vertices, tetrahedra, boundary)),
        "node" => Ok(tetmesh::write_tetgen_node(vertices)),
        "ele" => Ok(tetmesh::write_tetgen_ele(tetrahedra)),
        other => Err(JsError::new(&format!("format: {other:?}: expected \"mesh\", \"node\" or \"ele\""))),
    }
}
