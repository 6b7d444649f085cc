//! Binding of 3D meshing: a closed oriented surface in, tetrahedra filling it out (Delaunay
//! refinement with sliver removal, `crustmesh::mesh3d`). Arrays cross flat (x, y, z per vertex,
//! three ids per triangle, four per tetrahedron) and are not reordered: 3D has no y-down
//! convention, tetrahedra are positively oriented, boundary faces counter-clockwise seen from
//! outside. The report crosses as a plain object (camelCase fields). Options are parsed strictly.

use crate::{js_error, option_error, options, surface_error};
use crustmesh::mesh3d::{Feature, Mesh3d, Mesh3dOptions, Mesh3dReport};
use crustmesh::polyhedron::Polyhedron;
use crustmesh::Error;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// A core error with the names the JS caller wrote: `options.radiusEdge`, `surface.vertices[4]`,
/// `surface.triangles`.
fn mesh3d_error(e: Error) -> JsError {
    surface_error(&e).unwrap_or_else(|| option_error::<Mesh3dOptions>("options")(e))
}

/// The report for JS: the Steiner points counted, then the core's report.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsMesh3dReport {
    steiner_points: usize,
    #[serde(flatten)]
    report: Mesh3dReport,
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

takes!(RawMesh3d {
    /// x, y, z per vertex: the surface's vertices (same ids), then the Steiner points.
    takeVertices vertices: Vec<f64>;
    /// Four vertex ids per tetrahedron, positively oriented.
    takeTetrahedra tetrahedra: Vec<u32>;
    /// Per vertex, its weight (exudation's; all zero without it).
    takeWeights weights: Vec<f64>;
    /// Entry 4 t + k: the tetrahedron across the face opposite vertex k of t, or -1 on the boundary.
    takeNeighbors neighbors: Vec<i32>;
    /// The boundary faces, three vertex ids each, counter-clockwise seen from outside.
    takeBoundary boundary: Vec<u32>;
    /// Per boundary face, the facet it lies in (0xffffffff: none, an incomplete mesh).
    takeBoundaryFaces boundary_faces: Vec<u32>;
    /// Per input triangle, its facet (exactly coplanar neighbours merged unless `mergeCoplanar`
    /// is false).
    takeTriangleFacets triangle_facets: Vec<u32>;
    /// The input edges (the edges between facets), two vertex ids each, smaller first.
    takeEdges edges: Vec<u32>;
    /// The boundary edges on input edges, two vertex ids each, chained along each input edge.
    takeSubsegments subsegments: Vec<u32>;
    /// Per vertex, the kind of input feature it lies on: 0 corner, 1 edge, 2 facet, 3 interior.
    takeFeatureKinds feature_kinds: Vec<u8>;
    /// Per vertex, the feature's index: the input vertex, the edge (into the edges), the facet, or
    /// 0xffffffff inside.
    takeFeatureIndices feature_indices: Vec<u32>;
});

#[wasm_bindgen]
impl RawMesh3d {
    /// The report as a plain object (camelCase fields; each stage's quality beside its name).
    pub fn report(&self) -> Result<JsValue, JsError> {
        // Maps as objects: each stage's quality is flattened beside its name.
        let serializer = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
        self.report.serialize(&serializer).map_err(|e| JsError::new(&format!("report: {e}")))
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
    let o: Mesh3dOptions = options(options_value, "options", &[])?;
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
    let report = JsMesh3dReport { steiner_points: steiner, report: m.report.clone() };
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
