//! Binding of 3D meshing: a closed oriented surface in, tetrahedra filling it out (Delaunay
//! refinement with sliver removal, `crustmesh::mesh3d`). Arrays cross flat (x, y, z per vertex,
//! three ids per triangle, four per tetrahedron) and are not reordered: 3D has no y-down
//! convention, tetrahedra are positively oriented, boundary faces counter-clockwise seen from
//! outside. The report crosses as a plain object (camelCase fields). Options are parsed strictly.

use crate::js_error;
use crate::reconstruct::options;
use crustmesh::mesh3d::{Feature, Mesh3d, Mesh3dOptions, Mesh3dReport, TetQuality};
use crustmesh::polyhedron::Polyhedron;
use crustmesh::Error;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

/// The option names, as JS writes them (also the names the core's errors are translated to).
const MESH3D_FIELDS: &[&str] = &[
    "radiusEdge",
    "maxVolume",
    "maxSteiner",
    "maxPasses",
    "odtIterations",
    "perturbationRounds",
    "exudationRounds",
    "exudationWeightRatio",
    "targetAngle",
    "sliverAngle",
    "protectBelowDegrees",
    "encroachmentMargin",
    "splitEncroachedSubfaces",
    "mergeCoplanar",
    "boundarySliverAngle",
];

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase", default)]
struct JsMesh3dOptions {
    radius_edge: f64,
    max_volume: f64,
    max_steiner: f64,
    max_passes: f64,
    odt_iterations: f64,
    perturbation_rounds: f64,
    exudation_rounds: f64,
    exudation_weight_ratio: f64,
    target_angle: f64,
    sliver_angle: f64,
    protect_below_degrees: f64,
    encroachment_margin: f64,
    split_encroached_subfaces: bool,
    merge_coplanar: bool,
    boundary_sliver_angle: f64,
}

impl Default for JsMesh3dOptions {
    fn default() -> Self {
        let d = Mesh3dOptions::default();
        JsMesh3dOptions {
            radius_edge: d.radius_edge,
            max_volume: d.max_volume,
            max_steiner: d.max_steiner as f64,
            max_passes: d.max_passes as f64,
            odt_iterations: d.slivers.odt_iterations as f64,
            perturbation_rounds: d.slivers.perturbation_rounds as f64,
            exudation_rounds: d.slivers.exudation_rounds as f64,
            exudation_weight_ratio: d.slivers.exudation_weight_ratio,
            target_angle: d.slivers.target_angle,
            sliver_angle: d.sliver_angle,
            protect_below_degrees: d.conform.protect_below_degrees,
            encroachment_margin: d.conform.encroachment_margin,
            split_encroached_subfaces: d.conform.split_encroached_subfaces,
            merge_coplanar: d.conform.merge_coplanar,
            boundary_sliver_angle: d.boundary_sliver_angle,
        }
    }
}

/// `options.<name>`: a non-negative integer, or Infinity for "no limit" (a fraction would be
/// truncated silently).
fn whole(v: f64, name: &str) -> Result<usize, JsError> {
    if v.is_nan() || v < 0.0 || (v.is_finite() && v.fract() != 0.0) {
        return Err(JsError::new(&format!("options.{name}: {v}: expected a non-negative integer")));
    }
    Ok(v.min(u32::MAX as f64) as usize)
}

fn mesh3d_options(value: JsValue) -> Result<Mesh3dOptions, JsError> {
    let o: JsMesh3dOptions = options(value, "options", MESH3D_FIELDS)?;
    let mut m = Mesh3dOptions {
        radius_edge: o.radius_edge,
        max_volume: o.max_volume,
        max_steiner: whole(o.max_steiner, "maxSteiner")?,
        max_passes: whole(o.max_passes, "maxPasses")?,
        sliver_angle: o.sliver_angle,
        boundary_sliver_angle: o.boundary_sliver_angle,
        ..Mesh3dOptions::default()
    };
    m.slivers.odt_iterations = whole(o.odt_iterations, "odtIterations")?;
    m.slivers.perturbation_rounds = whole(o.perturbation_rounds, "perturbationRounds")?;
    m.slivers.exudation_rounds = whole(o.exudation_rounds, "exudationRounds")?;
    m.slivers.exudation_weight_ratio = o.exudation_weight_ratio;
    m.slivers.target_angle = o.target_angle;
    m.conform.protect_below_degrees = o.protect_below_degrees;
    m.conform.encroachment_margin = o.encroachment_margin;
    m.conform.split_encroached_subfaces = o.split_encroached_subfaces;
    m.conform.merge_coplanar = o.merge_coplanar;
    Ok(m)
}

/// `radius_edge` -> `radiusEdge`.
fn camel(snake: &str) -> String {
    let mut out = String::with_capacity(snake.len());
    let mut upper = false;
    for c in snake.chars() {
        if c == '_' {
            upper = true;
        } else if upper {
            out.push(c.to_ascii_uppercase());
            upper = false;
        } else {
            out.push(c);
        }
    }
    out
}

/// A core error with the names the JS caller wrote: `options.radiusEdge`, `surface.vertices[4]`,
/// `surface.triangles`.
fn mesh3d_error(e: Error) -> JsError {
    let surface = match &e {
        Error::OddLength { argument, .. }
        | Error::NonFinite { argument, .. }
        | Error::OutOfRange { argument, .. }
        | Error::InvalidArgument { argument, .. } => matches!(*argument, "vertices" | "triangles"),
        _ => false,
    };
    if surface {
        return JsError::new(&format!("surface.{e}"));
    }
    if let Error::InvalidArgument { argument, message } = &e {
        let name = camel(argument);
        if MESH3D_FIELDS.contains(&name.as_str()) {
            return JsError::new(&format!("options.{name}: {message}"));
        }
    }
    js_error(e)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(crate) struct JsTetQuality {
    /// The stage's name, in `stages` (a field of its own rather than `serde(flatten)`, which
    /// would serialize a JS `Map`).
    #[serde(skip_serializing_if = "Option::is_none")]
    stage: Option<&'static str>,
    tetrahedra: usize,
    min_dihedral: f64,
    max_dihedral: f64,
    mean_min_dihedral: f64,
    max_radius_edge: f64,
    min_volume: f64,
    total_volume: f64,
    slivers: usize,
    histogram: Vec<usize>,
}

impl JsTetQuality {
    pub(crate) fn new(q: &TetQuality, stage: Option<&'static str>) -> Self {
        JsTetQuality {
            stage,
            tetrahedra: q.tetrahedra,
            min_dihedral: q.min_dihedral,
            max_dihedral: q.max_dihedral,
            mean_min_dihedral: q.mean_min_dihedral,
            max_radius_edge: q.max_radius_edge,
            min_volume: q.min_volume,
            total_volume: q.total_volume,
            slivers: q.slivers,
            histogram: q.histogram.to_vec(),
        }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsConformReport {
    complete: bool,
    edge_points: usize,
    face_points: usize,
    bad_subsegments: usize,
    bad_subfaces: usize,
    missing_subfaces: usize,
    inconsistent_faces: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsRefineReport {
    complete: bool,
    passes: usize,
    interior_points: usize,
    yielded: usize,
    bad_left: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsExudationReport {
    rounds: usize,
    pumped: usize,
    weighted: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsMesh3dReport {
    complete: bool,
    steiner_points: usize,
    conform: JsConformReport,
    refine: JsRefineReport,
    exudation: JsExudationReport,
    stages: Vec<JsTetQuality>,
    quality: JsTetQuality,
}

impl JsMesh3dReport {
    fn new(r: &Mesh3dReport, steiner_points: usize) -> Self {
        let c = &r.conform;
        let q = &r.refine;
        JsMesh3dReport {
            complete: r.complete,
            steiner_points,
            conform: JsConformReport {
                complete: c.complete,
                edge_points: c.edge_points,
                face_points: c.face_points,
                bad_subsegments: c.bad_subsegments,
                bad_subfaces: c.bad_subfaces,
                missing_subfaces: c.missing_subfaces,
                inconsistent_faces: c.inconsistent_faces,
            },
            refine: JsRefineReport {
                complete: q.complete,
                passes: q.passes,
                interior_points: q.interior_points,
                yielded: q.yielded,
                bad_left: q.bad_left,
            },
            exudation: JsExudationReport {
                rounds: r.exudation.rounds,
                pumped: r.exudation.pumped,
                weighted: r.exudation.weighted,
            },
            stages: r.stages.iter().map(|s| JsTetQuality::new(&s.quality, Some(s.stage))).collect(),
            quality: JsTetQuality::new(&r.quality, None),
        }
    }
}

/// A tetrahedral mesh of a polyhedron: its arrays, each taken once, and its report.
#[wasm_bindgen]
pub struct RawMesh3d {
    vertices: Vec<f64>,
    tetrahedra: Vec<u32>,
    weights: Vec<f64>,
    neighbors: Vec<i32>,
    boundary: Vec<u32>,
    boundary_faces: Vec<u32>,
    triangle_facets: Vec<u32>,
    edges: Vec<u32>,
    subsegments: Vec<u32>,
    feature_kinds: Vec<u8>,
    feature_indices: Vec<u32>,
    report: JsMesh3dReport,
}

#[wasm_bindgen]
impl RawMesh3d {
    /// x, y, z per vertex: the surface's vertices (same ids), then the Steiner points.
    #[wasm_bindgen(js_name = takeVertices)]
    pub fn take_vertices(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.vertices)
    }
    /// Four vertex ids per tetrahedron, positively oriented.
    #[wasm_bindgen(js_name = takeTetrahedra)]
    pub fn take_tetrahedra(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.tetrahedra)
    }
    /// Per vertex, its weight (exudation's; all zero without it).
    #[wasm_bindgen(js_name = takeWeights)]
    pub fn take_weights(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.weights)
    }
    /// Entry 4 t + k: the tetrahedron across the face opposite vertex k of t, or -1 on the boundary.
    #[wasm_bindgen(js_name = takeNeighbors)]
    pub fn take_neighbors(&mut self) -> Vec<i32> {
        std::mem::take(&mut self.neighbors)
    }
    /// The boundary faces, three vertex ids each, counter-clockwise seen from outside.
    #[wasm_bindgen(js_name = takeBoundary)]
    pub fn take_boundary(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.boundary)
    }
    /// Per boundary face, the facet it lies in (0xffffffff: none, an incomplete mesh).
    #[wasm_bindgen(js_name = takeBoundaryFaces)]
    pub fn take_boundary_faces(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.boundary_faces)
    }
    /// Per input triangle, its facet (exactly coplanar neighbours merged unless `mergeCoplanar`
    /// is false).
    #[wasm_bindgen(js_name = takeTriangleFacets)]
    pub fn take_triangle_facets(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.triangle_facets)
    }
    /// The input edges (the edges between facets), two vertex ids each, smaller first.
    #[wasm_bindgen(js_name = takeEdges)]
    pub fn take_edges(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.edges)
    }
    /// The boundary edges on input edges, two vertex ids each, chained along each input edge.
    #[wasm_bindgen(js_name = takeSubsegments)]
    pub fn take_subsegments(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.subsegments)
    }
    /// Per vertex, the kind of input feature it lies on: 0 corner, 1 edge, 2 facet, 3 interior.
    #[wasm_bindgen(js_name = takeFeatureKinds)]
    pub fn take_feature_kinds(&mut self) -> Vec<u8> {
        std::mem::take(&mut self.feature_kinds)
    }
    /// Per vertex, the feature's index: the input vertex, the edge (into the edges), the facet, or
    /// 0xffffffff inside.
    #[wasm_bindgen(js_name = takeFeatureIndices)]
    pub fn take_feature_indices(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.feature_indices)
    }
    /// The report as a plain object (camelCase fields; each stage's quality beside its name).
    pub fn report(&self) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.report).map_err(|e| JsError::new(&format!("report: {e}")))
    }
}

/// Tetrahedral mesh of the closed surface `vertices` (x, y, z each), `triangles` (three ids each,
/// counter-clockwise seen from outside); options `{ radiusEdge?, maxVolume?, maxSteiner?,
/// maxPasses?, odtIterations?, perturbationRounds?, exudationRounds?, exudationWeightRatio?,
/// targetAngle?, sliverAngle?,
/// protectBelowDegrees?, encroachmentMargin?, splitEncroachedSubfaces?, mergeCoplanar?,
/// boundarySliverAngle? }`.
/// `on_progress(stage, done, total)`, when given, is called before each step of each stage (see
/// `crustmesh::mesh3d::Mesh3dProgress`); if it throws, the first exception is returned after the
/// mesh is finished, and it is not called again.
#[wasm_bindgen]
pub fn mesh3d(
    vertices: &[f64],
    triangles: &[u32],
    options_value: JsValue,
    on_progress: Option<js_sys::Function>,
) -> Result<RawMesh3d, JsValue> {
    let o = mesh3d_options(options_value)?;
    // `mesh3d` validates the polyhedron itself (once).
    let poly = Polyhedron { vertices: vertices.to_vec(), triangles: triangles.to_vec() };
    let mut thrown: Option<JsValue> = None;
    let mut report = |p: crustmesh::mesh3d::Mesh3dProgress| {
        if let (Some(f), None) = (&on_progress, &thrown) {
            let args = [JsValue::from_str(p.stage), JsValue::from(p.done as f64), JsValue::from(p.total as f64)];
            if let Err(e) = f.call3(&JsValue::NULL, &args[0], &args[1], &args[2]) {
                thrown = Some(e);
            }
        }
    };
    let m = crustmesh::mesh3d::mesh3d_with_progress(&poly, &o, &mut report).map_err(mesh3d_error)?;
    if let Some(e) = thrown {
        return Err(e);
    }
    let steiner = (m.vertices.len() / 3).saturating_sub(poly.vertex_count());
    let report = JsMesh3dReport::new(&m.report, steiner);
    let neighbors = crustmesh::mesh3d::tetrahedron_neighbors(&m.tetrahedra).map_err(js_error)?;
    let mut triangle_facets = vec![u32::MAX; poly.triangle_count()];
    for (f, ts) in m.facets.iter().enumerate() {
        for &t in ts {
            triangle_facets[t as usize] = f as u32;
        }
    }
    let subsegments = m.subsegments().into_iter().flatten().collect();
    let (feature_kinds, feature_indices) = m
        .features
        .iter()
        .map(|f| match *f {
            Feature::Corner(v) => (0, v),
            Feature::Edge(e) => (1, e),
            Feature::Face(f) => (2, f),
            Feature::Volume => (3, u32::MAX),
        })
        .unzip();
    let Mesh3d { vertices, tetrahedra, weights, boundary, boundary_faces, edges, .. } = m;
    let edges = edges.into_iter().flatten().collect();
    Ok(RawMesh3d {
        vertices,
        tetrahedra,
        weights,
        neighbors,
        boundary,
        boundary_faces,
        triangle_facets,
        edges,
        subsegments,
        feature_kinds,
        feature_indices,
        report,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn option_names_in_camel_case() {
        assert_eq!(camel("radius_edge"), "radiusEdge");
        assert_eq!(camel("protect_below_degrees"), "protectBelowDegrees");
        assert_eq!(camel("slivers"), "slivers");
    }
}
