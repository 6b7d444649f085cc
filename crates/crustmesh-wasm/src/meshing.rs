//! Bindings of the meshing chapter: Ruppert refinement (all at once, or step by step), constrained
//! and conforming Delaunay triangulations of a PSLG, and polygons in earcut's input style. A PSLG
//! crosses as its four flat arrays; a mesh leaves as flat arrays with its triangles in Delaunator's
//! order (README.md), taken once each.

use crate::js_error;
use crate::reconstruct::{check_fields, options};
use crustmesh::mesh::{Mesh2D, Unfixed};
use crustmesh::pslg::Pslg;
use crustmesh::ruppert::{Encroachment, Event, Order, RefineOptions, Refiner};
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
    complete: bool,
    min_angle: f64,
    max_angle: f64,
    steiner_points: u32,
    segment_splits: u32,
    rejected: u32,
}

impl RawMesh {
    pub(crate) fn new(mut m: Mesh2D) -> RawMesh {
        for t in m.triangles.chunks_exact_mut(3) {
            t.swap(1, 2);
        }
        let s = m.stats;
        RawMesh {
            vertices: m.vertices,
            triangles: m.triangles,
            segments: m.segments,
            segment_sources: m.segment_sources,
            attributes: m.triangle_attributes,
            histogram: s.angle_histogram,
            unfixed: s.unfixed.iter().map(|u| u.0).collect(),
            unfixed_reasons: s.unfixed.iter().map(|u| reason_code(u.1)).collect(),
            complete: s.complete,
            min_angle: s.min_angle,
            max_angle: s.max_angle,
            steiner_points: s.steiner_points as u32,
            segment_splits: s.segment_splits as u32,
            rejected: s.rejected as u32,
        }
    }
}

/// 0: small input angle, 1: budget, 2: no place for the Steiner point.
fn reason_code(u: Unfixed) -> u8 {
    match u {
        Unfixed::SmallInputAngle => 0,
        Unfixed::Budget => 1,
        Unfixed::NoPlace => 2,
    }
}

fn reason_name(u: Unfixed) -> &'static str {
    match u {
        Unfixed::SmallInputAngle => "smallInputAngle",
        Unfixed::Budget => "budget",
        Unfixed::NoPlace => "noPlace",
    }
}

#[wasm_bindgen]
impl RawMesh {
    /// x, y per vertex: the input's, then the Steiner points.
    #[wasm_bindgen(js_name = takeVertices)]
    pub fn take_vertices(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.vertices)
    }
    /// Three vertex ids per triangle, Delaunator's order.
    #[wasm_bindgen(js_name = takeTriangles)]
    pub fn take_triangles(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.triangles)
    }
    /// Mesh edges on input segments, pairs of vertex ids.
    #[wasm_bindgen(js_name = takeSegments)]
    pub fn take_segments(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.segments)
    }
    /// For each segment edge, the input segment it lies on (2^32 - 1: unknown).
    #[wasm_bindgen(js_name = takeSegmentSources)]
    pub fn take_segment_sources(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.segment_sources)
    }
    /// Region attribute per triangle.
    #[wasm_bindgen(js_name = takeAttributes)]
    pub fn take_attributes(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.attributes)
    }
    /// Angles per one-degree bin.
    #[wasm_bindgen(js_name = takeHistogram)]
    pub fn take_histogram(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.histogram)
    }
    /// Triangles that miss the angle bound.
    #[wasm_bindgen(js_name = takeUnfixed)]
    pub fn take_unfixed(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.unfixed)
    }
    /// Why, per unfixed triangle (0 small input angle, 1 budget, 2 no place).
    #[wasm_bindgen(js_name = takeUnfixedReasons)]
    pub fn take_unfixed_reasons(&mut self) -> Vec<u8> {
        std::mem::take(&mut self.unfixed_reasons)
    }
    /// False when the budget ended the work.
    pub fn complete(&self) -> bool {
        self.complete
    }
    /// Smallest angle, degrees.
    #[wasm_bindgen(js_name = minAngle)]
    pub fn min_angle(&self) -> f64 {
        self.min_angle
    }
    /// Largest angle, degrees.
    #[wasm_bindgen(js_name = maxAngle)]
    pub fn max_angle(&self) -> f64 {
        self.max_angle
    }
    /// Vertices added.
    #[wasm_bindgen(js_name = steinerPoints)]
    pub fn steiner_points(&self) -> u32 {
        self.steiner_points
    }
    /// Segment splits among them.
    #[wasm_bindgen(js_name = segmentSplits)]
    pub fn segment_splits(&self) -> u32 {
        self.segment_splits
    }
    /// Candidates rejected for encroaching.
    pub fn rejected(&self) -> u32 {
        self.rejected
    }
}

pub(crate) fn pslg(vertices: &[f64], segments: &[u32], holes: &[f64], regions: &[f64]) -> Pslg {
    Pslg { vertices: vertices.to_vec(), segments: segments.to_vec(), holes: holes.to_vec(), regions: regions.to_vec() }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase", default)]
struct JsRefineOptions {
    min_angle: f64,
    max_area: f64,
    off_centers: bool,
    max_steiner: f64,
    encroachment: JsEncroachment,
    order: JsOrder,
}

#[derive(Deserialize, Default)]
#[serde(rename_all = "camelCase")]
enum JsOrder {
    #[default]
    ShortestEdge,
    WorstFirst,
}

#[derive(Deserialize, Default)]
#[serde(rename_all = "camelCase")]
enum JsEncroachment {
    #[default]
    Lens,
    Circle,
}

impl Default for JsRefineOptions {
    fn default() -> Self {
        let d = RefineOptions::default();
        JsRefineOptions {
            min_angle: d.min_angle,
            max_area: d.max_area,
            off_centers: d.off_centers,
            max_steiner: d.max_steiner as f64,
            encroachment: JsEncroachment::Lens,
            order: JsOrder::ShortestEdge,
        }
    }
}

const REFINE_FIELDS: &[&str] = &["minAngle", "maxArea", "offCenters", "maxSteiner", "size", "encroachment", "order"];

/// Reads refinement options; `size` (a function (x, y) -> largest area) is taken apart from serde.
/// A size function that throws or returns a non-number records the error in `failure`.
pub(crate) fn refine_options(value: JsValue, failure: Rc<RefCell<Option<String>>>) -> Result<RefineOptions, JsError> {
    let mut size = None;
    let value = if value.is_object() && !js_sys::Array::is_array(&value) {
        check_fields(&value, "options", REFINE_FIELDS)?;
        let s = js_sys::Reflect::get(&value, &JsValue::from_str("size")).unwrap_or(JsValue::UNDEFINED);
        if !s.is_undefined() && !s.is_null() {
            let f: js_sys::Function =
                s.dyn_into().map_err(|_| JsError::new("options.size: expected a function (x, y) => largest area"))?;
            size = Some(f);
        }
        // A copy without `size`, for serde.
        let copy = js_sys::Object::assign(&js_sys::Object::new(), &js_sys::Object::from(value));
        let _ = js_sys::Reflect::delete_property(&copy, &JsValue::from_str("size"));
        JsValue::from(copy)
    } else {
        value
    };
    let o: JsRefineOptions = options(value, "options", REFINE_FIELDS)?;
    let max_steiner = budget(o.max_steiner)?;
    let size: Option<Rc<dyn Fn([f64; 2]) -> f64>> = size.map(|f| {
        Rc::new(move |p: [f64; 2]| match f.call2(&JsValue::NULL, &JsValue::from_f64(p[0]), &JsValue::from_f64(p[1])) {
            Ok(v) => match v.as_f64() {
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
            },
            Err(e) => {
                failure.borrow_mut().get_or_insert_with(|| {
                    let message = e
                        .dyn_ref::<js_sys::Error>()
                        .map(|x| String::from(x.message()))
                        .or_else(|| e.as_string())
                        .unwrap_or_else(|| "a value that is not an Error".into());
                    format!("options.size threw: {message}")
                });
                f64::INFINITY
            }
        }) as Rc<dyn Fn([f64; 2]) -> f64>
    });
    let encroachment = match o.encroachment {
        JsEncroachment::Lens => Encroachment::Lens,
        JsEncroachment::Circle => Encroachment::Circle,
    };
    let order = match o.order {
        JsOrder::ShortestEdge => Order::ShortestEdgeFirst,
        JsOrder::WorstFirst => Order::WorstFirst,
    };
    Ok(RefineOptions {
        min_angle: o.min_angle,
        max_area: o.max_area,
        off_centers: o.off_centers,
        max_steiner,
        size,
        encroachment,
        order,
    })
}

/// A Steiner budget from JS: a non-negative number (Infinity: none).
fn budget(v: f64) -> Result<usize, JsError> {
    // A fraction would be truncated silently; Infinity means no budget.
    if v.is_nan() || v < 0.0 || (v.is_finite() && v.fract() != 0.0) {
        return Err(JsError::new(&format!("options.maxSteiner: {v}: expected a non-negative integer")));
    }
    Ok(v.min(u32::MAX as f64) as usize)
}

/// Ruppert refinement of a PSLG.
#[wasm_bindgen]
pub fn refine(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    regions: &[f64],
    options_value: JsValue,
) -> Result<RawMesh, JsError> {
    let failure = Rc::new(RefCell::new(None));
    let o = refine_options(options_value, failure.clone())?;
    let mut r = Refiner::new(&pslg(vertices, segments, holes, regions), o).map_err(js_error)?;
    r.run();
    if let Some(message) = failure.borrow_mut().take() {
        return Err(JsError::new(&message));
    }
    Ok(RawMesh::new(r.mesh()))
}

/// The constrained Delaunay triangulation of a PSLG's domain, no new points.
#[wasm_bindgen]
pub fn constrained(vertices: &[f64], segments: &[u32], holes: &[f64], regions: &[f64]) -> Result<RawMesh, JsError> {
    Ok(RawMesh::new(crustmesh::ruppert::constrained(&pslg(vertices, segments, holes, regions)).map_err(js_error)?))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase", default)]
struct ConformingOptions {
    max_steiner: f64,
}

impl Default for ConformingOptions {
    fn default() -> Self {
        ConformingOptions { max_steiner: RefineOptions::default().max_steiner as f64 }
    }
}

/// A conforming Delaunay triangulation: segments split until every triangle is Delaunay.
#[wasm_bindgen]
pub fn conforming(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    regions: &[f64],
    options_value: JsValue,
) -> Result<RawMesh, JsError> {
    let o: ConformingOptions = options(options_value, "options", &["maxSteiner"])?;
    let max_steiner = budget(o.max_steiner)?;
    let m = crustmesh::ruppert::conforming(&pslg(vertices, segments, holes, regions), max_steiner).map_err(js_error)?;
    Ok(RawMesh::new(m))
}

/// Triangles of a polygon with holes in earcut's input style (flat coordinates, hole start
/// indices), constrained Delaunay, Delaunator's order.
#[wasm_bindgen(js_name = triangulatePolygon)]
pub fn triangulate_polygon(coords: &[f64], hole_indices: &[u32]) -> Result<RawMesh, JsError> {
    Ok(RawMesh::new(crustmesh::ruppert::triangulate_polygon(coords, hole_indices).map_err(js_error)?))
}

/// One refinement step, for JS.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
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
    reason: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    complete: Option<bool>,
}

impl JsEvent {
    fn new(kind: &'static str) -> JsEvent {
        JsEvent {
            kind,
            segment: None,
            triangle: None,
            point: None,
            shell: None,
            encroached: None,
            reason: None,
            complete: None,
        }
    }
}

/// Triangles in Delaunator's order: the second and third vertex swapped.
fn js_triangle(t: [u32; 3]) -> [u32; 3] {
    [t[0], t[2], t[1]]
}

fn js_event(e: Event) -> JsEvent {
    match e {
        Event::SplitSegment { segment, point, shell } => {
            JsEvent { segment: Some(segment), point: Some(point), shell: Some(shell), ..JsEvent::new("splitSegment") }
        }
        Event::InsertCircumcenter { triangle, point } => {
            JsEvent { triangle: Some(js_triangle(triangle)), point: Some(point), ..JsEvent::new("insertCircumcenter") }
        }
        Event::InsertOffCenter { triangle, point } => {
            JsEvent { triangle: Some(js_triangle(triangle)), point: Some(point), ..JsEvent::new("insertOffCenter") }
        }
        Event::RejectCandidate { triangle, candidate, encroached } => JsEvent {
            triangle: Some(js_triangle(triangle)),
            point: Some(candidate),
            encroached: Some(encroached.into_iter().flatten().collect()),
            ..JsEvent::new("rejectCandidate")
        },
        Event::SkipTriangle { triangle, reason } => JsEvent {
            triangle: Some(js_triangle(triangle)),
            reason: Some(reason_name(reason)),
            ..JsEvent::new("skipTriangle")
        },
        Event::Done { complete } => JsEvent { complete: Some(complete), ..JsEvent::new("done") },
    }
}

/// Ruppert refinement one operation at a time.
#[wasm_bindgen]
pub struct RawRefiner {
    refiner: Refiner,
    failure: Rc<RefCell<Option<String>>>,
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
        options_value: JsValue,
    ) -> Result<RawRefiner, JsError> {
        let failure = Rc::new(RefCell::new(None));
        let o = refine_options(options_value, failure.clone())?;
        let refiner = Refiner::new(&pslg(vertices, segments, holes, regions), o).map_err(js_error)?;
        // The initial queue already asked the size function.
        if let Some(message) = failure.borrow().clone() {
            return Err(JsError::new(&message));
        }
        Ok(RawRefiner { refiner, failure })
    }

    /// One operation; the event as an object `{ type, ... }`. Once the size function has failed,
    /// every later step throws the same error (the mesh is no longer refined to the bound asked).
    pub fn step(&mut self) -> Result<JsValue, JsError> {
        if let Some(message) = self.failure.borrow().clone() {
            return Err(JsError::new(&message));
        }
        let e = self.refiner.step();
        if let Some(message) = self.failure.borrow().clone() {
            return Err(JsError::new(&message));
        }
        serde_wasm_bindgen::to_value(&js_event(e)).map_err(|e| JsError::new(&e.to_string()))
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
