//! Bindings of the structured meshes (the course's gallery): a grid, a deformed grid, the advancing
//! front (with its steps, for the lesson's replay) and a quadtree (with its cells). A shape crosses
//! as a PSLG's flat arrays; meshes leave as [`RawMesh`] (triangles in Delaunator's order).

use crate::meshing::RawMesh;
use crate::{option_error, options};
use crustmesh::pslg::Pslg;
use crustmesh::structured::{Apex, StructuredKind, StructuredOptions};
use crustmesh::Orientation;
use wasm_bindgen::prelude::*;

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
    let o: StructuredOptions = options(options_value, "options", &[])?;
    let mesh = crustmesh::structured::structured_mesh(&shape(vertices, segments, holes), k, &o)
        .map_err(option_error::<StructuredOptions>("options"))?;
    Ok(RawMesh::new(mesh))
}

/// The advancing front's mesh and its steps, for JS.
#[wasm_bindgen]
pub struct RawFront {
    mesh: Option<RawMesh>,
    triangles: Vec<u32>,
    apex: Vec<u8>,
}

takes!(RawFront {
    /// Three vertex ids per step, in step order, Delaunator's order.
    takeTriangles triangles: Vec<u32>;
    /// One flag per step: 0 existing front vertex, 1 new vertex, 2 closing triangulation.
    takeApex apex: Vec<u8>;
});

#[wasm_bindgen]
impl RawFront {
    /// The mesh (taken once; triangle k is step k).
    #[wasm_bindgen(js_name = takeMesh)]
    pub fn take_mesh(&mut self) -> Result<RawMesh, JsError> {
        self.mesh.take().ok_or_else(|| JsError::new("RawFront: the mesh was already taken"))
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
    let o: StructuredOptions = options(options_value, "options", &[])?;
    let (mesh, steps) = crustmesh::structured::advancing_front_steps(&shape(vertices, segments, holes), &o)
        .map_err(option_error::<StructuredOptions>("options"))?;
    let mesh = RawMesh::new(mesh);
    let triangles = steps.iter().flat_map(|s| Orientation::Clockwise.triangle(s.triangle)).collect();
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
    let o: StructuredOptions = options(options_value, "options", &[])?;
    let cells = crustmesh::structured::quadtree_cells(&shape(vertices, segments, holes), &o)
        .map_err(option_error::<StructuredOptions>("options"))?;
    Ok(cells.into_iter().flatten().collect())
}
