//! Bindings of the meshing chapter: Ruppert refinement (all at once, or step by step), constrained
//! and conforming Delaunay triangulations of a PSLG, and polygons in earcut's input style. A PSLG
//! crosses as its four flat arrays; a mesh leaves as flat arrays with its triangles in Delaunator's
//! order (README.md), taken once each.

use crate::{js_error, option_error, options};
use crustmesh::mesh::{Mesh2D, MeshStats, Unfixed};
use crustmesh::pslg::Pslg;
use crustmesh::ruppert::{Event, RefineOptions, Refiner};
use crustmesh::Orientation;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;

/// A 2D mesh for JS: triangles in Delaunator's order, and its statistics.
#[wasm_bindgen]
pub struct RawMesh {
    vertices: Vec<f64>,
    triangles: Vec<u32>,
    segments: Vec<u32>,
    segment_sources: Vec<u32>,
    attributes: Vec<f64>,
    histogram: Vec<u32>,
    unfixed: Vec<u32>,
    unfixed_reasons: Vec<u8>,
    stats: MeshStats,
}

impl RawMesh {
    pub(crate) fn new(m: Mesh2D) -> RawMesh {
        let triangles = m.oriented_triangles(Orientation::Clockwise);
        let mut s = m.stats;
        RawMesh {
            vertices: m.vertices,
            triangles,
            segments: m.segments,
            segment_sources: m.segment_sources,
            attributes: m.triangle_attributes,
            histogram: std::mem::take(&mut s.angle_histogram),
            unfixed: s.unfixed_flat(),
            unfixed_reasons: s.unfixed.iter().map(|u| u.1 as u8).collect(),
            stats: s,
        }
    }
}

takes!(RawMesh {
    /// x, y per vertex: the input's, then the Steiner points.
    takeVertices vertices: Vec<f64>;
    /// Three vertex ids per triangle, Delaunator's order.
    takeTriangles triangles: Vec<u32>;
    /// Mesh edges on input segments, pairs of vertex ids.
    takeSegments segments: Vec<u32>;
    /// For each segment edge, the input segment it lies on (2^32 - 1: unknown).
    takeSegmentSources segment_sources: Vec<u32>;
    /// Region attribute per triangle.
    takeAttributes attributes: Vec<f64>;
    /// Angles per one-degree bin.
    takeHistogram histogram: Vec<u32>;
    /// Per triangle that misses the angle bound: its id, its corner's apex and two segments.
    takeUnfixed unfixed: Vec<u32>;
    /// Why, per unfixed triangle (0 small input angle, 1 budget, 2 no place).
    takeUnfixedReasons unfixed_reasons: Vec<u8>;
});

gets!(RawMesh.stats {
    /// False when the budget ended the work.
    complete complete: bool;
    /// Smallest angle, degrees.
    minAngle min_angle: f64;
    /// Largest angle, degrees.
    maxAngle max_angle: f64;
    /// Vertices added.
    steinerPoints steiner_points: u32;
    /// Segment splits among them.
    segmentSplits segment_splits: u32;
    /// Candidates rejected for encroaching.
    rejected rejected: u32;
});

pub(crate) fn pslg(vertices: &[f64], segments: &[u32], holes: &[f64], regions: &[f64]) -> Pslg {
    Pslg { vertices: vertices.to_vec(), segments: segments.to_vec(), holes: holes.to_vec(), regions: regions.to_vec() }
}

/// A size function's first failure (it threw or returned a non-number).
pub(crate) type Failure = Rc<RefCell<Option<String>>>;

/// Reads refinement options into the core's struct; `size` (a function (x, y) -> largest area)
/// becomes the core's size function, a failure of which is recorded in `failure`.
pub(crate) fn refine_options(value: JsValue, what: &str, failure: Failure) -> Result<RefineOptions, JsError> {
    let mut size = None;
    if value.is_object() && !js_sys::Array::is_array(&value) {
        let s = js_sys::Reflect::get(&value, &JsValue::from_str("size")).unwrap_or(JsValue::UNDEFINED);
        if !s.is_undefined() && !s.is_null() {
            let f: js_sys::Function = s
                .dyn_into()
                .map_err(|_| JsError::new(&format!("{what}.size: expected a function (x, y) => largest area")))?;
            size = Some(f);
        }
    }
    let mut o: RefineOptions = options(value, what, &["size"])?;
    o.size = size.map(|f| Rc::new(move |p: [f64; 2]| call_size(&f, p, &failure)) as Rc<dyn Fn([f64; 2]) -> f64>);
    Ok(o)
}

/// The size function at `p`; on a failure, Infinity (no bound) and the failure recorded.
fn call_size(f: &js_sys::Function, p: [f64; 2], failure: &Failure) -> f64 {
    let v = match f.call2(&JsValue::NULL, &JsValue::from_f64(p[0]), &JsValue::from_f64(p[1])) {
        Ok(v) => v,
        Err(e) => {
            failure.borrow_mut().get_or_insert_with(|| {
                let message = e
                    .dyn_ref::<js_sys::Error>()
                    .map(|x| String::from(x.message()))
                    .or_else(|| e.as_string())
                    .unwrap_or_else(|| "a value that is not an Error".into());
                format!("options.size threw: {message}")
            });
            return f64::INFINITY;
        }
    };
    match v.as_f64() {
        Some(a) if !a.is_nan() => a,
        _ => {
            failure.borrow_mut().get_or_insert_with(|| {
                let shown = if v.as_f64().is_some() {
                    "NaN".to_string()
                } else {
                    js_sys::JSON::stringify(&v)
                        .ok()
                        .and_then(|s| s.as_string())
                        .unwrap_or_else(|| "a value that is not a number".into())
                };
                format!("options.size returned {shown}: expected a number")
            });
            f64::INFINITY
        }
    }
}

/// The recorded failure of the size function, as the error.
pub(crate) fn failed(failure: &Failure) -> Result<(), JsError> {
    failure.borrow().as_ref().map_or(Ok(()), |m| Err(JsError::new(m)))
}

/// Ruppert refinement of a PSLG.
#[wasm_bindgen]
pub fn refine(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    regions: &[f64],
    o: JsValue,
) -> Result<RawMesh, JsError> {
    let mut r = RawRefiner::new(vertices, segments, holes, regions, o)?;
    r.refiner.run();
    failed(&r.failure)?;
    Ok(RawMesh::new(r.refiner.mesh()))
}

/// The constrained Delaunay triangulation of a PSLG's domain, no new points.
#[wasm_bindgen]
pub fn constrained(vertices: &[f64], segments: &[u32], holes: &[f64], regions: &[f64]) -> Result<RawMesh, JsError> {
    Ok(RawMesh::new(crustmesh::ruppert::constrained(&pslg(vertices, segments, holes, regions)).map_err(js_error)?))
}

/// The options of `conforming`: the refinement's budget alone.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase", default)]
struct ConformingOptions {
    #[serde(deserialize_with = "crustmesh::options::count")]
    max_steiner: usize,
}

impl Default for ConformingOptions {
    fn default() -> Self {
        ConformingOptions { max_steiner: RefineOptions::default().max_steiner }
    }
}

/// A conforming Delaunay triangulation: segments split until every triangle is Delaunay.
#[wasm_bindgen]
pub fn conforming(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    regions: &[f64],
    o: JsValue,
) -> Result<RawMesh, JsError> {
    let o: ConformingOptions = options(o, "options", &[])?;
    let m =
        crustmesh::ruppert::conforming(&pslg(vertices, segments, holes, regions), o.max_steiner).map_err(js_error)?;
    Ok(RawMesh::new(m))
}

/// Triangles of a polygon with holes in earcut's input style (flat coordinates, hole start
/// indices), constrained Delaunay, Delaunator's order.
#[wasm_bindgen(js_name = triangulatePolygon)]
pub fn triangulate_polygon(coords: &[f64], hole_indices: &[u32]) -> Result<RawMesh, JsError> {
    Ok(RawMesh::new(crustmesh::ruppert::triangulate_polygon(coords, hole_indices).map_err(js_error)?))
}

/// One refinement step, for JS.
#[derive(Serialize, Default)]
struct JsEvent {
    #[serde(rename = "type")]
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    segment: Option<[u32; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    triangle: Option<[u32; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    point: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    shell: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    encroached: Option<Vec<u32>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reason: Option<Unfixed>,
    #[serde(skip_serializing_if = "Option::is_none")]
    complete: Option<bool>,
}

fn js_event(e: Event) -> JsEvent {
    let none = |kind| JsEvent { kind, ..JsEvent::default() };
    match e.in_orientation(Orientation::Clockwise) {
        Event::SplitSegment { segment, point, shell } => {
            JsEvent { segment: Some(segment), point: Some(point), shell: Some(shell), ..none("splitSegment") }
        }
        Event::InsertCircumcenter { triangle, point } => {
            JsEvent { triangle: Some(triangle), point: Some(point), ..none("insertCircumcenter") }
        }
        Event::InsertOffCenter { triangle, point } => {
            JsEvent { triangle: Some(triangle), point: Some(point), ..none("insertOffCenter") }
        }
        Event::RejectCandidate { triangle, candidate, encroached } => JsEvent {
            triangle: Some(triangle),
            point: Some(candidate),
            encroached: Some(encroached.into_iter().flatten().collect()),
            ..none("rejectCandidate")
        },
        Event::SkipTriangle { triangle, reason } => {
            JsEvent { triangle: Some(triangle), reason: Some(reason), ..none("skipTriangle") }
        }
        Event::Done { complete } => JsEvent { complete: Some(complete), ..none("done") },
    }
}

/// Ruppert refinement one operation at a time.
#[wasm_bindgen]
pub struct RawRefiner {
    refiner: Refiner,
    failure: Failure,
}

#[wasm_bindgen]
impl RawRefiner {
    /// Builds the carved constrained Delaunay triangulation and the queues.
    #[wasm_bindgen(constructor)]
    pub fn new(
        vertices: &[f64],
        segments: &[u32],
        holes: &[f64],
        regions: &[f64],
        o: JsValue,
    ) -> Result<RawRefiner, JsError> {
        let failure = Failure::default();
        let o = refine_options(o, "options", failure.clone())?;
        let refiner = Refiner::new(&pslg(vertices, segments, holes, regions), o)
            .map_err(option_error::<RefineOptions>("options"))?;
        // The initial queue already asked the size function.
        failed(&failure)?;
        Ok(RawRefiner { refiner, failure })
    }

    /// One operation; the event as an object `{ type, ... }`. Once the size function has failed,
    /// every later step throws the same error (the mesh is no longer refined to the bound asked).
    pub fn step(&mut self) -> Result<JsValue, JsError> {
        failed(&self.failure)?;
        let e = self.refiner.step();
        failed(&self.failure)?;
        crate::to_js(&js_event(e))
    }

    /// Whether the work is over.
    #[wasm_bindgen(js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.refiner.is_done()
    }

    /// Steiner points so far.
    #[wasm_bindgen(js_name = steinerPoints)]
    pub fn steiner_points(&self) -> u32 {
        self.refiner.stats().steiner_points as u32
    }

    /// The mesh as it is now.
    pub fn mesh(&self) -> RawMesh {
        RawMesh::new(self.refiner.mesh())
    }
}
