//! The wasm-bindgen layer of the npm package `crustmesh`: typed arrays in, typed arrays out, every
//! error a JS `Error` with a message. No algorithm lives here; each function converts its arguments,
//! calls `crustmesh`, and converts the result (including the orientation flip to Delaunator's order
//! that the package promises of every JS triangle array, README.md).
//!
//! The hand-written TypeScript API in `web/src` wraps these raw bindings; users never see them.

mod fem;
mod measures;
mod mesh3d;
mod meshing;
mod optimize;
mod polyhedra;
mod reconstruct;
mod render;
mod space;
mod structured;
mod triangle_files;
mod view3d;

pub use fem::{poisson_error_points, solve_poisson, RawPoisson};
pub use measures::{colormap, min_angles, triangle_angles};
pub use mesh3d::{mesh3d, RawMesh3d};
pub use meshing::{conforming, constrained, refine, triangulate_polygon, RawMesh, RawRefiner};
pub use optimize::{cvt_cells_js, lloyd, odt, optimize, quality, RawCells, RawOptimized, RawSmoothed};
pub use polyhedra::{
    circumcenters_3d, dihedral_angles, min_dihedrals, polyhedron, radius_edge_ratios, sharp_edges, tet_quality,
    RawPolyhedron,
};

pub use reconstruct::{
    crust, freehand_curve, nn_crust, parametric_curve, RawFeatureSize, RawMedialAxis, RawReconstruction, RawSample,
};
pub use render::{palette, RawScene};
pub use space::{
    cocone, crust3d, delaunay3d, poles, read_surface, surface_samples, write_surface, RawPoles, RawSurface,
    RawSurface3d, RawTetMesh,
};
pub use structured::{advancing_front_steps, quadtree_cells, structured_mesh, RawFront};
pub use triangle_files::{read_triangle, write_triangle, RawPslgFile};
pub use view3d::RawView3d;

use crustmesh::delaunay::Triangulation;
use crustmesh::Orientation;
use wasm_bindgen::prelude::*;

/// The crate version, to check that the JS wrapper and the module match.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

pub(crate) fn js_error(e: crustmesh::Error) -> JsError {
    JsError::new(&e.to_string())
}

// ---- Panics: recorded, so the package can say what went wrong after the trap ----
//
// A panic is a bug (bad input is an `Error`), but it must not leave the page with a dead module.
// With panic = abort a panic traps the instance (`WebAssembly.RuntimeError: unreachable`), and the
// trap tells JS nothing. The hook below, installed when the module starts, keeps the first panic's
// message; the package's call guard (web/src/raw.ts) reads it with `__crustmesh_take_panic`, throws
// a plain `Error` with it, and re-instantiates the module (its memory may be inconsistent: a
// `RefCell` left borrowed, the shadow stack pointer not restored).

/// The first panic message not yet taken (one module instance is single-threaded).
static PANIC_MESSAGE: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

fn record_panic(info: &std::panic::PanicHookInfo<'_>) {
    let payload = info
        .payload()
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| info.payload().downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_string());
    let message = match info.location() {
        Some(l) => format!("{payload} (at {}:{})", l.file(), l.line()),
        None => payload,
    };
    if let Ok(mut slot) = PANIC_MESSAGE.lock() {
        // Keep the first: a later trap while unwinding the JS side would only hide the cause.
        slot.get_or_insert(message);
    }
}

/// Runs once when the module is instantiated (and again for each re-instantiation).
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(record_panic));
}

/// Internal (the package's call guard): the first panic message since the last call, then forgotten.
#[wasm_bindgen(js_name = __crustmesh_take_panic)]
pub fn take_panic() -> Option<String> {
    PANIC_MESSAGE.lock().ok().and_then(|mut slot| slot.take())
}

/// Internal (the package's zero-copy pixel views and memory tests): this instance's memory.
#[wasm_bindgen(js_name = __crustmesh_memory)]
pub fn memory() -> JsValue {
    wasm_bindgen::memory()
}

/// TESTING ONLY, not part of the package's API (index.d.ts does not declare it): panics on purpose,
/// so that tests/panic.test.mjs can check that the package turns the trap into a plain `Error` with
/// this message and restarts the module with intact memory.
#[wasm_bindgen(js_name = __crustmesh_test_panic)]
pub fn test_panic(message: &str) {
    panic!("deliberate test panic: {message}");
}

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
    pub fn take_triangles(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.triangles)
    }
    /// Opposite halfedge per halfedge, -1 on the hull.
    #[wasm_bindgen(js_name = takeHalfedges)]
    pub fn take_halfedges(&mut self) -> Vec<i32> {
        std::mem::take(&mut self.halfedges)
    }
    /// Hull point ids, Delaunator's order.
    #[wasm_bindgen(js_name = takeHull)]
    pub fn take_hull(&mut self) -> Vec<u32> {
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
    pub fn take_circumcenters(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.circumcenters)
    }
    /// Corners of all cells, flat.
    #[wasm_bindgen(js_name = takeCellCoords)]
    pub fn take_cell_coords(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.cell_coords)
    }
    /// Corner offsets per cell (n + 1).
    #[wasm_bindgen(js_name = takeOffsets)]
    pub fn take_offsets(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.offsets)
    }
}

/// Exact orientation in the JS convention (npm `robust-predicates`): positive when a, b, c are
/// counter-clockwise on a y-down screen (clockwise with y up).
#[wasm_bindgen]
pub fn orient2d(ax: f64, ay: f64, bx: f64, by: f64, cx: f64, cy: f64) -> f64 {
    -crustmesh::predicates::orient2d([ax, ay], [bx, by], [cx, cy])
}

/// Exact in-circle test in the JS convention (npm `robust-predicates`): for a, b, c in the JS
/// triangles' order, negative when d is inside their circle, positive outside, zero on it.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)] // the flat signature robust-predicates users know
pub fn incircle(ax: f64, ay: f64, bx: f64, by: f64, cx: f64, cy: f64, dx: f64, dy: f64) -> f64 {
    crustmesh::predicates::incircle([ax, ay], [bx, by], [cx, cy], [dx, dy])
}

/// Exact sign of `(a - p) . (b - p)`: -1 when p is strictly inside the circle of diameter ab (p
/// encroaches the segment ab), 0 on it, 1 outside; NaN when a coordinate is not finite.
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
