//! The carved constrained Delaunay triangulation (the `cdt` feature): `constrained` of a PSLG and
//! `triangulatePolygon` in earcut's input style, the same conversions as crustmesh-wasm's
//! meshing bindings, so the mesh (and its statistics) is the full module's bit for bit.

use crate::js_error;
use crustmesh::mesh::{Mesh2D, MeshStats};
use crustmesh::pslg::Pslg;
use crustmesh::Orientation;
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
    fn new(m: Mesh2D) -> RawMesh {
        let triangles = m.oriented_triangles(Orientation::Clockwise);
        let mut s = m.stats;
        RawMesh {
            vertices: m.vertices,
            triangles,
            segments: m.segments,
            segment_sources: m.segment_sources,
            attributes: m.triangle_attributes,
            histogram: std::mem::take(&mut s.angle_histogram),
            unfixed: s.unfixed.iter().map(|u| u.0).collect(),
            unfixed_reasons: s.unfixed.iter().map(|u| u.1 as u8).collect(),
            stats: s,
        }
    }
}

macro_rules! takes {
    ($($(#[$doc:meta])* $js:ident $field:ident: $ty:ty;)*) => {
        #[wasm_bindgen]
        impl RawMesh {
            $($(#[$doc])* #[wasm_bindgen(js_name = $js)] pub fn $field(&mut self) -> $ty { std::mem::take(&mut self.$field) })*
        }
    };
}

macro_rules! gets {
    ($($(#[$doc:meta])* $js:ident $field:ident: $ty:ty;)*) => {
        #[wasm_bindgen]
        impl RawMesh {
            $($(#[$doc])* #[wasm_bindgen(js_name = $js)] pub fn $field(&self) -> $ty { self.stats.$field as $ty })*
        }
    };
}

takes! {
    /// x, y per vertex.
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
    /// Triangles that miss the angle bound (none here).
    takeUnfixed unfixed: Vec<u32>;
    /// Why, per unfixed triangle.
    takeUnfixedReasons unfixed_reasons: Vec<u8>;
}

gets! {
    /// True: no budget ends this work.
    complete complete: bool;
    /// Smallest angle, degrees.
    minAngle min_angle: f64;
    /// Largest angle, degrees.
    maxAngle max_angle: f64;
    /// Vertices added (none here).
    steinerPoints steiner_points: u32;
    /// Segment splits (none here).
    segmentSplits segment_splits: u32;
    /// Candidates rejected (none here).
    rejected rejected: u32;
}

/// The constrained Delaunay triangulation of a PSLG's domain, no new points.
#[wasm_bindgen]
pub fn constrained(vertices: &[f64], segments: &[u32], holes: &[f64], regions: &[f64]) -> Result<RawMesh, JsError> {
    let pslg = Pslg {
        vertices: vertices.to_vec(),
        segments: segments.to_vec(),
        holes: holes.to_vec(),
        regions: regions.to_vec(),
    };
    Ok(RawMesh::new(crustmesh::ruppert::constrained(&pslg).map_err(js_error)?))
}

/// Triangles of a polygon with holes in earcut's input style (flat coordinates, hole start
/// indices), constrained Delaunay, Delaunator's order.
#[wasm_bindgen(js_name = triangulatePolygon)]
pub fn triangulate_polygon(coords: &[f64], hole_indices: &[u32]) -> Result<RawMesh, JsError> {
    Ok(RawMesh::new(crustmesh::ruppert::triangulate_polygon(coords, hole_indices).map_err(js_error)?))
}
