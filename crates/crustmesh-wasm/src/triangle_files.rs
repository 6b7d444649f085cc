//! Bindings of Triangle's file formats (`.node`, `.ele`, `.poly`) and plain `x y` point files: the
//! core's readers and writers (`crustmesh::formats::triangle`), converted to flat arrays. Errors keep
//! the core's line numbers (`line 5: ...`). And the writers of tetrahedral meshes
//! (`crustmesh::formats::tetmesh`: Medit `.mesh`, TetGen `.node` / `.ele`).

use crate::js_error;
use crustmesh::formats::tetmesh;
use crustmesh::formats::triangle;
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
    triangle::write(format, vertices, triangles, segments, holes).map_err(js_error)
}

/// Writes a tetrahedral mesh as `format`: "mesh" (Medit: vertices, boundary triangles,
/// tetrahedra), "node" or "ele" (TetGen's vertices or tetrahedra), numbered from 1.
#[wasm_bindgen(js_name = writeTetMesh)]
pub fn write_tet_mesh(format: &str, vertices: &[f64], tetrahedra: &[u32], boundary: &[u32]) -> Result<String, JsError> {
    tetmesh::write(format, vertices, tetrahedra, boundary).map_err(js_error)
}
