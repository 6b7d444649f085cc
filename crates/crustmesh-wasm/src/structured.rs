//! Bindings of the structured meshes (the course's gallery): a grid, a deformed grid, the advancing
//! front (with its steps, for the lesson's replay) and a quadtree (with its cells). A shape crosses
//! as a PSLG's flat arrays; meshes leave as [`RawMesh`] (triangles in Delaunator's order).

use crate::js_error;
use crate::meshing::RawMesh;
use crate::reconstruct::options;
use crustmesh::pslg::Pslg;
use crustmesh::structured::{Apex, StructuredKind, StructuredOptions, DEFAULT_MAX_TRIANGLES};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

const FIELDS: &[&str] = &["size", "maxTriangles"];

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase", default)]
struct JsStructuredOptions {
    size: f64,
    max_triangles: f64,
}

impl Default for JsStructuredOptions {
    fn default() -> Self {
        JsStructuredOptions { size: 0.0, max_triangles: DEFAULT_MAX_TRIANGLES as f64 }
    }
}

fn structured_options(value: JsValue) -> Result<StructuredOptions, JsError> {
    let o: JsStructuredOptions = options(value, "options", FIELDS)?;
    if o.max_triangles.is_nan() || o.max_triangles < 1.0 {
        return Err(JsError::new(&format!(
            "options.maxTriangles: {}: expected a positive number",
            js_number(o.max_triangles)
        )));
    }
    if !o.size.is_finite() {
        return Err(JsError::new(&format!(
            "options.size: {}: expected a finite number (0: automatic)",
            js_number(o.size)
        )));
    }
    Ok(StructuredOptions { size: o.size, max_triangles: o.max_triangles.min(u32::MAX as f64) as usize })
}

/// A number as JS prints it (Rust prints infinity as `inf`).
fn js_number(v: f64) -> String {
    match v {
        f64::INFINITY => "Infinity".into(),
        f64::NEG_INFINITY => "-Infinity".into(),
        _ => v.to_string(),
    }
}

fn shape(vertices: &[f64], segments: &[u32], holes: &[f64]) -> Pslg {
    Pslg::new(vertices.to_vec(), segments.to_vec()).with_holes(holes.to_vec())
}

fn kind(name: &str) -> Result<StructuredKind, JsError> {
    match name {
        "grid" => Ok(StructuredKind::Grid),
        "deformed" => Ok(StructuredKind::DeformedGrid),
        "advancingFront" => Ok(StructuredKind::AdvancingFront),
        "quadtree" => Ok(StructuredKind::Quadtree),
        other => Err(JsError::new(&format!(
            "kind: {other:?}: expected \"grid\", \"deformed\", \"advancingFront\" or \"quadtree\""
        ))),
    }
}

/// A structured mesh of a polygon with holes given as a PSLG (`kind`: "grid", "deformed",
/// "advancingFront" or "quadtree"; options `{ size?, maxTriangles? }`).
#[wasm_bindgen(js_name = structuredMesh)]
pub fn structured_mesh(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    kind_name: &str,
    options_value: JsValue,
) -> Result<RawMesh, JsError> {
    let k = kind(kind_name)?;
    let o = structured_options(options_value)?;
    let mesh = crustmesh::structured::structured_mesh(&shape(vertices, segments, holes), k, &o).map_err(js_error)?;
    Ok(RawMesh::new(mesh))
}

/// The advancing front's mesh and its steps, for JS.
#[wasm_bindgen]
pub struct RawFront {
    mesh: Option<RawMesh>,
    triangles: Vec<u32>,
    apex: Vec<u8>,
}

#[wasm_bindgen]
impl RawFront {
    /// The mesh (taken once; triangle k is step k).
    #[wasm_bindgen(js_name = takeMesh)]
    pub fn take_mesh(&mut self) -> Result<RawMesh, JsError> {
        self.mesh.take().ok_or_else(|| JsError::new("RawFront: the mesh was already taken"))
    }
    /// Three vertex ids per step, in step order, Delaunator's order.
    #[wasm_bindgen(js_name = takeTriangles)]
    pub fn take_triangles(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.triangles)
    }
    /// One flag per step: 0 existing front vertex, 1 new vertex, 2 closing triangulation.
    #[wasm_bindgen(js_name = takeApex)]
    pub fn take_apex(&mut self) -> Vec<u8> {
        std::mem::take(&mut self.apex)
    }
}

/// The advancing front step by step.
#[wasm_bindgen(js_name = advancingFrontSteps)]
pub fn advancing_front_steps(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    options_value: JsValue,
) -> Result<RawFront, JsError> {
    let o = structured_options(options_value)?;
    let (mesh, steps) =
        crustmesh::structured::advancing_front_steps(&shape(vertices, segments, holes), &o).map_err(js_error)?;
    let mesh = RawMesh::new(mesh);
    // The same flip as RawMesh: the second and third vertex swapped.
    let triangles = steps.iter().flat_map(|s| [s.triangle[0], s.triangle[2], s.triangle[1]]).collect();
    let apex = steps
        .iter()
        .map(|s| match s.apex {
            Apex::Existing => 0,
            Apex::New => 1,
            Apex::Closure => 2,
        })
        .collect();
    Ok(RawFront { mesh: Some(mesh), triangles, apex })
}

/// The quadtree's leaves, x0, y0, x1, y1 each.
#[wasm_bindgen(js_name = quadtreeCells)]
pub fn quadtree_cells(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    options_value: JsValue,
) -> Result<Vec<f64>, JsError> {
    let o = structured_options(options_value)?;
    let cells = crustmesh::structured::quadtree_cells(&shape(vertices, segments, holes), &o).map_err(js_error)?;
    Ok(cells.into_iter().flatten().collect())
}
