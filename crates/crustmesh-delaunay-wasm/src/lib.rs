//! The small wasm module of the npm entry `crustmesh/delaunay`: the 2D Delaunay triangulation,
//! the clipped Voronoi cells and the exact predicates, and with the `cdt` feature the carved
//! constrained Delaunay triangulation (`constrained`, `triangulatePolygon`). Nothing else of the
//! core is reachable from its exports, so the linker keeps only these algorithms (BENCHMARKS.md,
//! "The small entry").
//!
//! Each function is the same conversion around the same core call as its namesake in
//! `crustmesh-wasm` (the full module), so both modules give the same results bit for bit
//! (tests/delaunay-entry.test.mjs). No js-sys, no serde: none of these functions takes an options
//! object. The panic hook and `__crustmesh_take_panic` are the full module's, so the package's
//! call guard (web/src/guard.ts) restarts this module after a panic too.

use crustmesh::delaunay::Triangulation;
use crustmesh::{Error, Orientation};
use wasm_bindgen::prelude::*;

fn js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// The crate version, to check that the JS wrapper and the module match.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

// ---- Panics: recorded, so the package can say what went wrong after the trap (as crustmesh-wasm) ----

/// Runs once when the module is instantiated (and again for each re-instantiation).
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| crustmesh::error::record_panic(info.payload(), info.location())));
}

/// Internal (the package's call guard): the first panic message since the last call, then forgotten.
#[wasm_bindgen(js_name = __crustmesh_take_panic)]
pub fn take_panic() -> Option<String> {
    crustmesh::error::take_panic_message()
}

/// TESTING ONLY, not part of the package's API: panics on purpose, so that the tests can check
/// that the package turns the trap into a plain `Error` and restarts this module.
#[wasm_bindgen(js_name = __crustmesh_test_panic)]
pub fn test_panic(message: &str) {
    panic!("deliberate test panic: {message}");
}

// ---- The Delaunay triangulation and the Voronoi cells ----

/// A triangulation whose arrays JS takes one by one (each take moves the array out once).
#[wasm_bindgen]
pub struct RawTriangulation {
    triangles: Vec<u32>,
    halfedges: Vec<i32>,
    hull: Vec<u32>,
}

#[wasm_bindgen]
impl RawTriangulation {
    /// Three point ids per triangle, Delaunator's order.
    #[wasm_bindgen(js_name = takeTriangles)]
    pub fn triangles(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.triangles)
    }
    /// Opposite halfedge per halfedge, -1 on the hull.
    #[wasm_bindgen(js_name = takeHalfedges)]
    pub fn halfedges(&mut self) -> Vec<i32> {
        std::mem::take(&mut self.halfedges)
    }
    /// Hull point ids, Delaunator's order.
    #[wasm_bindgen(js_name = takeHull)]
    pub fn hull(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.hull)
    }
}

/// Delaunay triangulation of `coords` (x0, y0, x1, y1, ...), in Delaunator's order.
#[wasm_bindgen]
pub fn triangulate(coords: &[f64]) -> Result<RawTriangulation, JsError> {
    let t = crustmesh::delaunay::triangulate_oriented(coords, Orientation::Clockwise).map_err(js_error)?;
    let Triangulation { triangles, halfedges, hull, .. } = t;
    Ok(RawTriangulation { triangles, halfedges, hull })
}

/// Voronoi cells clipped to `bounds` (xmin, ymin, xmax, ymax) for a triangulation in Delaunator's
/// order, given by its arrays (validated before use).
#[wasm_bindgen]
pub fn voronoi(
    coords: &[f64],
    triangles: Vec<u32>,
    halfedges: Vec<i32>,
    hull: Vec<u32>,
    bounds: &[f64],
) -> Result<RawVoronoi, JsError> {
    let bounds: [f64; 4] = bounds.try_into().map_err(|_| JsError::new("bounds: expected [xmin, ymin, xmax, ymax]"))?;
    let t = Triangulation::from_parts(coords.len() / 2, triangles, halfedges, hull, Orientation::Clockwise)
        .map_err(js_error)?;
    let v = crustmesh::voronoi(coords, &t, bounds).map_err(js_error)?;
    Ok(RawVoronoi { circumcenters: v.circumcenters, cell_coords: v.cell_coords, offsets: v.offsets })
}

/// Voronoi arrays for JS.
#[wasm_bindgen]
pub struct RawVoronoi {
    circumcenters: Vec<f64>,
    cell_coords: Vec<f64>,
    offsets: Vec<u32>,
}

#[wasm_bindgen]
impl RawVoronoi {
    /// x, y of the circumcentre of each triangle.
    #[wasm_bindgen(js_name = takeCircumcenters)]
    pub fn circumcenters(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.circumcenters)
    }
    /// Corners of all cells, flat.
    #[wasm_bindgen(js_name = takeCellCoords)]
    pub fn cell_coords(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.cell_coords)
    }
    /// Corner offsets per cell (n + 1).
    #[wasm_bindgen(js_name = takeOffsets)]
    pub fn offsets(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.offsets)
    }
}

// ---- The exact predicates, in the JS convention (npm `robust-predicates`) ----

/// Exact orientation: positive when a, b, c are counter-clockwise on a y-down screen.
#[wasm_bindgen]
pub fn orient2d(ax: f64, ay: f64, bx: f64, by: f64, cx: f64, cy: f64) -> f64 {
    Orientation::Clockwise.orient2d([ax, ay], [bx, by], [cx, cy])
}

/// Exact in-circle test: for a, b, c in the JS triangles' order, negative when d is inside.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)] // the flat signature robust-predicates users know
pub fn incircle(ax: f64, ay: f64, bx: f64, by: f64, cx: f64, cy: f64, dx: f64, dy: f64) -> f64 {
    crustmesh::predicates::incircle([ax, ay], [bx, by], [cx, cy], [dx, dy])
}

/// Exact sign of `(a - p) . (b - p)`; NaN when a coordinate is not finite.
#[wasm_bindgen(js_name = dotSign)]
pub fn dot_sign(ax: f64, ay: f64, bx: f64, by: f64, px: f64, py: f64) -> f64 {
    if ![ax, ay, bx, by, px, py].iter().all(|v| v.is_finite()) {
        return f64::NAN;
    }
    crustmesh::predicates::dot_sign([ax, ay], [bx, by], [px, py]) as f64
}

/// Circumcircle of a triangle: [cx, cy, r].
#[wasm_bindgen]
pub fn circumcircle(ax: f64, ay: f64, bx: f64, by: f64, cx: f64, cy: f64) -> Vec<f64> {
    let c = crustmesh::geometry::circumcircle([ax, ay], [bx, by], [cx, cy]);
    vec![c.center[0], c.center[1], c.radius]
}

#[cfg(feature = "cdt")]
mod cdt;
#[cfg(feature = "cdt")]
pub use cdt::{constrained, triangulate_polygon, RawMesh};
