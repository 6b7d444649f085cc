//! Bindings of the reconstruction chapter: crust, NN-crust, medial axis, lfs, epsilon-samples,
//! the course's curves. Curves cross as three flat arrays (all vertices, vertex offsets per curve,
//! a closed flag per curve); options objects are parsed strictly (an unknown or mistyped field is
//! an error naming it).

use crate::{js_error, option_error, options};
use crustmesh::curve::{Curve, Shape};
use crustmesh::lfs::FeatureSize;
use crustmesh::sampling::{epsilon_sample_with, sampling_epsilon_with, SampleOptions};
use crustmesh::{Orientation, Reconstruction};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// Curves from the three flat arrays the JS side sends.
fn curves(points: &[f64], offsets: &[u32], closed: &[u8]) -> Result<Vec<Curve>, JsError> {
    if offsets.len() != closed.len() + 1 || offsets.first() != Some(&0) {
        return Err(JsError::new("curves: expected vertex offsets starting at 0, one more than the curves"));
    }
    let n = points.len() / 2;
    let mut out = Vec::with_capacity(closed.len());
    for (k, w) in offsets.windows(2).enumerate() {
        let (a, b) = (w[0] as usize, w[1] as usize);
        if a > b || b > n {
            return Err(JsError::new(&format!(
                "curves: the offsets of curve {k} are out of order or beyond the points"
            )));
        }
        let c = Curve::new(points[2 * a..2 * b].to_vec(), closed[k] != 0)
            .map_err(|e| JsError::new(&format!("curve {k}: {e}")))?;
        out.push(c);
    }
    if out.is_empty() {
        return Err(JsError::new("curves: no curve given"));
    }
    Ok(out)
}

/// A reconstruction's arrays.
#[wasm_bindgen]
#[derive(Default)]
pub struct RawReconstruction {
    edges: Vec<u32>,
    chain_ids: Vec<u32>,
    chain_offsets: Vec<u32>,
    closed: Vec<u8>,
    manifold: Vec<u8>,
    has_stages: bool,
    voronoi_vertices: Vec<f64>,
    combined_points: Vec<f64>,
    combined_triangles: Vec<u32>,
    combined_halfedges: Vec<i32>,
    combined_hull: Vec<u32>,
    discarded: Vec<u32>,
    has_delaunay: bool,
    delaunay_triangles: Vec<u32>,
    delaunay_halfedges: Vec<i32>,
    delaunay_hull: Vec<u32>,
    delaunay_voronoi_vertices: Vec<f64>,
}

impl RawReconstruction {
    fn new(r: Reconstruction) -> RawReconstruction {
        let mut chain_offsets = vec![0u32];
        let mut chain_ids = Vec::new();
        for c in &r.curves {
            chain_ids.extend_from_slice(c);
            chain_offsets.push(chain_ids.len() as u32);
        }
        RawReconstruction {
            edges: r.edges,
            chain_ids,
            chain_offsets,
            closed: r.closed.iter().map(|&b| b as u8).collect(),
            manifold: r.manifold.iter().map(|&b| b as u8).collect(),
            ..RawReconstruction::default()
        }
    }

    /// With Del(S) (in Delaunator's order) and its Voronoi vertices.
    fn with_delaunay(self, t: crustmesh::Triangulation, voronoi_vertices: Vec<f64>) -> RawReconstruction {
        let t = t.into_orientation(Orientation::Clockwise);
        RawReconstruction {
            has_delaunay: true,
            delaunay_triangles: t.triangles,
            delaunay_halfedges: t.halfedges,
            delaunay_hull: t.hull,
            delaunay_voronoi_vertices: voronoi_vertices,
            ..self
        }
    }
}

gets!(RawReconstruction {
    /// Pairs of sample ids.
    edges edges: Vec<u32>;
    /// All chains' sample ids, one after the other.
    chainIds chain_ids: Vec<u32>;
    /// Where each chain starts in `chainIds` (one more than the chains).
    chainOffsets chain_offsets: Vec<u32>;
    /// 1 per closed chain.
    closed closed: Vec<u8>;
    /// 1 per manifold chain.
    manifold manifold: Vec<u8>;
    /// Whether the stages were computed.
    hasStages has_stages: bool;
    /// The Voronoi vertices used (x, y per vertex).
    voronoiVertices voronoi_vertices: Vec<f64>;
    /// Samples then Voronoi vertices.
    combinedPoints combined_points: Vec<f64>;
    /// Triangles of Del(S u V), Delaunator's order.
    combinedTriangles combined_triangles: Vec<u32>;
    /// Halfedges of Del(S u V).
    combinedHalfedges combined_halfedges: Vec<i32>;
    /// Hull of Del(S u V).
    combinedHull combined_hull: Vec<u32>;
    /// Delaunay edges of the samples that the crust drops.
    discarded discarded: Vec<u32>;
    /// Whether Del(S) was kept.
    hasDelaunay has_delaunay: bool;
    /// Triangles of Del(S), Delaunator's order.
    delaunayTriangles delaunay_triangles: Vec<u32>;
    /// Halfedges of Del(S).
    delaunayHalfedges delaunay_halfedges: Vec<i32>;
    /// Hull of Del(S).
    delaunayHull delaunay_hull: Vec<u32>;
    /// The Voronoi vertices of Del(S) within the exact range.
    delaunayVoronoiVertices delaunay_voronoi_vertices: Vec<f64>;
});

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
struct CrustOptions {
    #[serde(default)]
    stages: bool,
    #[serde(default)]
    delaunay: bool,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct NoOptions {}

/// The crust of samples; with `{ stages: true }` the two-step stages as well.
#[wasm_bindgen]
pub fn crust(coords: &[f64], options_value: JsValue) -> Result<RawReconstruction, JsError> {
    let o: CrustOptions = options(options_value, "options", &[])?;
    if !o.stages {
        if o.delaunay {
            let c = crustmesh::crust_with_delaunay(coords).map_err(js_error)?;
            return Ok(RawReconstruction::new(c.result).with_delaunay(c.delaunay, c.voronoi_vertices));
        }
        return Ok(RawReconstruction::new(crustmesh::crust(coords).map_err(js_error)?));
    }
    let s = crustmesh::crust_stages(coords).map_err(js_error)?;
    let combined = s.combined.into_orientation(Orientation::Clockwise);
    let r = RawReconstruction {
        has_stages: true,
        voronoi_vertices: s.voronoi_vertices.clone(),
        combined_points: s.combined_points,
        combined_triangles: combined.triangles,
        combined_halfedges: combined.halfedges,
        combined_hull: combined.hull,
        discarded: s.discarded,
        ..RawReconstruction::new(s.result)
    };
    Ok(if o.delaunay { r.with_delaunay(s.delaunay, s.voronoi_vertices) } else { r })
}

/// NN-crust of samples.
#[wasm_bindgen(js_name = nnCrust)]
pub fn nn_crust(coords: &[f64], options_value: JsValue) -> Result<RawReconstruction, JsError> {
    let _: NoOptions = options(options_value, "options", &[])?;
    Ok(RawReconstruction::new(crustmesh::nn_crust(coords).map_err(js_error)?))
}

/// The lfs of curves, kept for many questions (sampling at several epsilons, lfs at points).
#[wasm_bindgen]
pub struct RawFeatureSize {
    curves: Vec<Curve>,
    f: FeatureSize,
}

/// An epsilon-sample's arrays.
#[wasm_bindgen]
pub struct RawSample {
    points: Vec<f64>,
    curve: Vec<u32>,
    vertex: Vec<u32>,
    complete: bool,
}

gets!(RawSample {
    /// x, y per sample.
    points points: Vec<f64>;
    /// The curve of each sample.
    curve curve: Vec<u32>;
    /// The curve vertex of each sample.
    vertex vertex: Vec<u32>;
    /// False when the minimum spacing kept the bound from holding somewhere.
    complete complete: bool;
});

/// A medial axis's arrays.
#[wasm_bindgen]
pub struct RawMedialAxis {
    vertices: Vec<f64>,
    edges: Vec<u32>,
    inner: Vec<u8>,
    radius: Vec<f64>,
}

gets!(RawMedialAxis {
    /// x, y per medial-axis point.
    vertices vertices: Vec<f64>;
    /// Pairs of vertex ids.
    edges edges: Vec<u32>;
    /// 1 per inner vertex.
    inner inner: Vec<u8>;
    /// Radius of each vertex's empty disk.
    radius radius: Vec<f64>;
});

#[wasm_bindgen]
impl RawFeatureSize {
    /// The lfs of the curves given as flat arrays.
    #[wasm_bindgen(constructor)]
    pub fn new(points: &[f64], offsets: &[u32], closed: &[u8]) -> Result<RawFeatureSize, JsError> {
        let curves = curves(points, offsets, closed)?;
        let f = FeatureSize::new(&curves).map_err(js_error)?;
        Ok(RawFeatureSize { curves, f })
    }

    /// lfs at each of the points (x, y pairs).
    pub fn at(&self, points: &[f64]) -> Result<Vec<f64>, JsError> {
        crustmesh::predicates::check_coords("points", points, 2).map_err(js_error)?;
        let mut start = 0;
        Ok(points
            .chunks_exact(2)
            .map(|p| {
                let (i, d) = self.f.nearest([p[0], p[1]], start);
                start = i;
                d
            })
            .collect())
    }

    /// lfs at every vertex of every curve, curve after curve.
    #[wasm_bindgen(js_name = atVertices)]
    pub fn at_vertices(&self) -> Vec<f64> {
        self.curves.iter().flat_map(|c| self.f.along(c)).collect()
    }

    /// An epsilon-sample of the curves.
    pub fn sample(&self, epsilon: f64, options_value: JsValue) -> Result<RawSample, JsError> {
        let o: SampleOptions = options(options_value, "options", &[])?;
        let s = epsilon_sample_with(&self.curves, epsilon, &o, &self.f)
            .map_err(option_error::<SampleOptions>("options"))?;
        Ok(RawSample { points: s.points, curve: s.curve, vertex: s.vertex, complete: s.complete })
    }

    /// The smallest epsilon for which `points` samples the curves.
    #[wasm_bindgen(js_name = samplingEpsilon)]
    pub fn sampling_epsilon(&self, points: &[f64]) -> Result<f64, JsError> {
        sampling_epsilon_with(points, &self.curves, &self.f).map_err(js_error)
    }

    /// The medial axis the lfs is measured to.
    #[wasm_bindgen(js_name = medialAxis)]
    pub fn medial_axis(&self) -> RawMedialAxis {
        let m = self.f.medial_axis();
        RawMedialAxis {
            vertices: m.vertices.clone(),
            edges: m.edges.clone(),
            inner: m.inner.iter().map(|&b| b as u8).collect(),
            radius: m.radius.clone(),
        }
    }
}

/// `n` vertices (evenly spaced) of one of the course's parametric curves, described by an object
/// such as `{ kind: 'ellipse', a: 2, b: 1 }`.
#[wasm_bindgen(js_name = parametricCurve)]
pub fn parametric_curve(shape: JsValue, n: u32) -> Result<Vec<f64>, JsError> {
    let s: Shape = crate::tagged(
        shape,
        &[
            ("ellipse", &["a", "b"]),
            ("superellipse", &["a", "b", "p"]),
            ("rose", &["a", "k"]),
            ("spiralBand", &["turns", "width"]),
            ("neck", &["neck"]),
        ],
    )?;
    Ok(Curve::parametric_checked(s, n as usize).map_err(js_error)?.points)
}

/// A freehand stroke smoothed (`passes` rounds) and resampled to `n` vertices.
#[wasm_bindgen(js_name = freehandCurve)]
pub fn freehand_curve(points: &[f64], closed: bool, passes: u32, n: u32) -> Result<Vec<f64>, JsError> {
    Ok(Curve::freehand(points, closed, passes as usize, n as usize).map_err(js_error)?.points)
}
