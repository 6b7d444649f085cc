//! The wasm-bindgen layer of the npm package `crustmesh`: typed arrays in, typed arrays out, every
//! error a JS `Error` with a message. No algorithm lives here, and no option: each function converts
//! its arguments, reads its options object straight into the core's options struct (serde, the
//! names, defaults and checks all the core's), calls `crustmesh`, and converts the result (triangles
//! in Delaunator's order asked of the core: `Orientation::Clockwise`).
//!
//! The hand-written TypeScript API in `web/src` wraps these raw bindings; users never see them.

/// Methods that move each array out of a raw result once: `takes!(RawX { /// doc
/// takeVertices vertices: Vec<f64>; ... })`.
macro_rules! takes {
    ($raw:ident { $($(#[$doc:meta])* $js:ident $field:ident: $ty:ty;)* }) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $raw {
            $($(#[$doc])* #[wasm_bindgen(js_name = $js)] pub fn $field(&mut self) -> $ty { std::mem::take(&mut self.$field) })*
        }
    };
}

/// Methods that return a copy of each field of a raw result: `gets!(RawX { /// doc
/// minAngle min_angle: f64; ... })`; `gets!(getter RawX { ... })` makes them JS getters,
/// `gets!(RawX.inner { ... })` reads the fields of `self.inner` (converted with `as`).
macro_rules! gets {
    ($raw:ident . $inner:ident { $($(#[$doc:meta])* $js:ident $field:ident: $ty:ty;)* }) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $raw {
            $($(#[$doc])* #[wasm_bindgen(js_name = $js)] pub fn $field(&self) -> $ty { self.$inner.$field as $ty })*
        }
    };
    ($raw:ident { $($(#[$doc:meta])* $js:ident $field:ident: $ty:ty;)* }) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $raw {
            $($(#[$doc])* #[wasm_bindgen(js_name = $js)] pub fn $field(&self) -> $ty { self.$field.clone() })*
        }
    };
    (getter $raw:ident { $($(#[$doc:meta])* $js:ident $field:ident: $ty:ty;)* }) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $raw {
            $($(#[$doc])* #[wasm_bindgen(getter, js_name = $js)] pub fn $field(&self) -> $ty { self.$field.clone() })*
        }
    };
}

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
pub use measures::{
    circumcenters_3d, colormap, dihedral_angles, min_angles, min_dihedrals, radius_edge_ratios, tet_quality,
    triangle_angles,
};
pub use mesh3d::{mesh3d, RawMesh3d};
pub use meshing::{conforming, constrained, refine, triangulate_polygon, RawMesh, RawRefiner};
pub use optimize::{cvt_cells_js, lloyd, odt, optimize, quality, RawCells, RawOptimized, RawSmoothed};
pub use polyhedra::{polyhedron, sharp_edges, RawPolyhedron};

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
use crustmesh::options::field_names;
use crustmesh::{Error, Orientation};
use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;

/// The crate version, to check that the JS wrapper and the module match.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

pub(crate) fn js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// A core error with the options of `T` named as the JS caller wrote them: `what.radiusEdge`.
pub(crate) fn option_error<T: DeserializeOwned>(what: &str) -> impl Fn(Error) -> JsError + '_ {
    move |e| match &e {
        Error::InvalidArgument { argument, .. } if field_names::<T>().contains(argument) => {
            JsError::new(&format!("{what}.{e}"))
        }
        _ => js_error(e),
    }
}

/// A core error naming a surface's `vertices` or `triangles`, as the JS caller wrote them
/// (`surface.vertices[4]`); `None` for other errors.
pub(crate) fn surface_error(e: &Error) -> Option<JsError> {
    match e {
        Error::OddLength { argument, .. }
        | Error::NonFinite { argument, .. }
        | Error::OutOfRange { argument, .. }
        | Error::InvalidArgument { argument, .. } => {
            matches!(*argument, "vertices" | "triangles").then(|| JsError::new(&format!("surface.{e}")))
        }
        _ => None,
    }
}

/// Reads an options object strictly into the core's options struct: `undefined` and `null` give
/// the defaults, a field set to `undefined` is left out, a name the struct does not read (nor one
/// of `extra`, which the caller takes apart) is an error naming it, a wrong type or value an
/// error naming the field.
pub(crate) fn options<T: DeserializeOwned + Default>(value: JsValue, what: &str, extra: &[&str]) -> Result<T, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(T::default());
    }
    check_fields(&value, what, &[field_names::<T>(), extra].concat())?;
    let clean = js_sys::Object::new();
    for key in js_sys::Object::keys(&js_sys::Object::from(value.clone())).iter() {
        let field = js_sys::Reflect::get(&value, &key).unwrap_or(JsValue::UNDEFINED);
        if !field.is_undefined() && !extra.contains(&key.as_string().unwrap_or_default().as_str()) {
            js_sys::Reflect::set(&clean, &key, &field).map_err(|_| JsError::new(&format!("{what}: unreadable")))?;
        }
    }
    let value: JsValue = clean.into();
    serde_wasm_bindgen::from_value(value.clone()).map_err(|e| {
        // Name the field: read each one alone until one fails.
        for key in js_sys::Object::keys(&js_sys::Object::from(value.clone())).iter() {
            let single = js_sys::Object::new();
            let field = js_sys::Reflect::get(&value, &key).unwrap_or(JsValue::UNDEFINED);
            if js_sys::Reflect::set(&single, &key, &field).is_ok() {
                if let Err(e) = serde_wasm_bindgen::from_value::<T>(single.into()) {
                    return serde_error(&format!("{what}.{}", key.as_string().unwrap_or_default()), e);
                }
            }
        }
        serde_error(what, e)
    })
}

/// Reads `shape`, an object `{ kind, ...fields }`, into the core's enum tagged by `kind`: `kinds`
/// lists each kind with its fields (an unknown kind is named as such, not by its first field).
pub(crate) fn tagged<T: DeserializeOwned>(shape: JsValue, kinds: &[(&str, &[&str])]) -> Result<T, JsError> {
    let kind = if shape.is_object() {
        js_sys::Reflect::get(&shape, &JsValue::from_str("kind")).ok().and_then(|k| k.as_string())
    } else {
        None
    };
    let fields = match kind.as_deref() {
        None => Vec::new(),
        Some(k) => match kinds.iter().find(|(name, _)| *name == k) {
            Some((_, fields)) => fields.to_vec(),
            None => {
                let names: Vec<String> = kinds.iter().map(|(name, _)| format!("{name:?}")).collect();
                return Err(JsError::new(&format!("shape.kind: {k:?}: expected one of {}", names.join(", "))));
            }
        },
    };
    check_fields(&shape, "shape", &[&["kind"], fields.as_slice()].concat())?;
    // Every field of a shape is a number: name the first that is not.
    let field = |f: &&str| js_sys::Reflect::get(&shape, &JsValue::from_str(f)).unwrap_or(JsValue::UNDEFINED);
    if let Some(f) = fields.iter().find(|f| !field(f).is_undefined() && field(f).as_f64().is_none()) {
        return Err(JsError::new(&format!("shape.{f}: expected a number")));
    }
    serde_wasm_bindgen::from_value(shape).map_err(|e| serde_error("shape", e))
}

/// Rejects a value that is not an object, or an object with a field outside `allowed`.
pub(crate) fn check_fields(value: &JsValue, what: &str, allowed: &[&str]) -> Result<(), JsError> {
    if !value.is_object() || js_sys::Array::is_array(value) {
        return Err(JsError::new(&format!("{what}: expected an object")));
    }
    for key in js_sys::Object::keys(&js_sys::Object::from(value.clone())).iter() {
        let key = key.as_string().unwrap_or_default();
        if !allowed.contains(&key.as_str()) {
            let expected = if allowed.is_empty() {
                "this function takes no options".to_string()
            } else {
                format!("expected one of {}", allowed.join(", "))
            };
            return Err(JsError::new(&format!("{what}: unknown field `{key}`, {expected}")));
        }
    }
    Ok(())
}

pub(crate) fn serde_error(what: &str, e: serde_wasm_bindgen::Error) -> JsError {
    JsError::new(&format!("{what}: {}", e.to_string().trim_start_matches("Error: ")))
}

/// A result converted to a plain JS object (camelCase fields).
pub(crate) fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsError> {
    serde_wasm_bindgen::to_value(value).map_err(|e| JsError::new(&e.to_string()))
}

// ---- Panics: recorded, so the package can say what went wrong after the trap ----
//
// A panic is a bug (bad input is an `Error`), but it must not leave the page with a dead module.
// With panic = abort a panic traps the instance (`WebAssembly.RuntimeError: unreachable`), and the
// trap tells JS nothing. The hook below, installed when the module starts, keeps the first panic's
// message; the package's call guard (web/src/raw.ts) reads it with `__crustmesh_take_panic`, throws
// a plain `Error` with it, and re-instantiates the module (its memory may be inconsistent: a
// `RefCell` left borrowed, the shadow stack pointer not restored).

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

takes!(RawTriangulation {
    /// Three point ids per triangle, Delaunator's order.
    takeTriangles triangles: Vec<u32>;
    /// Opposite halfedge per halfedge, -1 on the hull.
    takeHalfedges halfedges: Vec<i32>;
    /// Hull point ids, Delaunator's order.
    takeHull hull: Vec<u32>;
});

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

takes!(RawVoronoi {
    /// x, y of the circumcentre of each triangle.
    takeCircumcenters circumcenters: Vec<f64>;
    /// Corners of all cells, flat.
    takeCellCoords cell_coords: Vec<f64>;
    /// Corner offsets per cell (n + 1).
    takeOffsets offsets: Vec<u32>;
});

/// Exact orientation in the JS convention (npm `robust-predicates`): positive when a, b, c are
/// counter-clockwise on a y-down screen (clockwise with y up).
#[wasm_bindgen]
pub fn orient2d(ax: f64, ay: f64, bx: f64, by: f64, cx: f64, cy: f64) -> f64 {
    Orientation::Clockwise.orient2d([ax, ay], [bx, by], [cx, cy])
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
