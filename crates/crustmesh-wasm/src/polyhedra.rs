//! Bindings of the 3D meshing inputs: the test polyhedra (`crustmesh::polyhedron::named`) and the
//! sharp edges of a closed surface. Arrays cross flat (x, y, z per vertex, three ids per triangle);
//! parameters as plain numbers (the TypeScript wrapper names and defaults them). The checks are
//! the core's.

use crate::{js_error, surface_error};
use crustmesh::polyhedron;
use wasm_bindgen::prelude::*;

/// A closed, outward-oriented polyhedron: its arrays, each taken once, and its volume.
#[wasm_bindgen]
pub struct RawPolyhedron {
    vertices: Vec<f64>,
    triangles: Vec<u32>,
    volume: f64,
}

takes!(RawPolyhedron {
    /// x, y, z per vertex.
    takeVertices vertices: Vec<f64>;
    /// Three vertex ids per triangle, counter-clockwise seen from outside.
    takeTriangles triangles: Vec<u32>;
});

gets!(RawPolyhedron {
    /// The enclosed volume (positive).
    volume volume: f64;
});

/// One of the test domains of 3D meshing, validated: `kind` "cube" (`params` [size]),
/// "octahedron" [radius], "icosphere" [radius, subdivisions], "torus" [majorRadius, minorRadius,
/// majorSegments, minorSegments] or "wedge" [angle in degrees].
#[wasm_bindgen]
pub fn polyhedron(kind: &str, params: &[f64]) -> Result<RawPolyhedron, JsError> {
    let p = polyhedron::named(kind, params).map_err(js_error)?;
    Ok(RawPolyhedron { volume: p.volume(), vertices: p.vertices, triangles: p.triangles })
}

/// The edges of the closed surface whose interior dihedral angle is below `angle_degrees` or above
/// `360 - angle_degrees` (pairs of ids, smaller first, sorted); the surface is validated first.
#[wasm_bindgen(js_name = sharpEdges)]
pub fn sharp_edges(vertices: &[f64], triangles: &[u32], angle_degrees: f64) -> Result<Vec<u32>, JsError> {
    polyhedron::surface_sharp_edges(vertices, triangles, angle_degrees)
        .map(|e| e.into_iter().flatten().collect())
        .map_err(|e| surface_error(&e).unwrap_or_else(|| js_error(e)))
}
