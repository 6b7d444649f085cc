//! Bindings of mesh optimisation: Lloyd, ODT, alternation with refinement, quality statistics and
//! the clipped Voronoi cells (for the course's Lloyd lesson). Meshes arrive as flat arrays with
//! triangles in Delaunator's order and are flipped back here, once, before the core checks them.

use crate::meshing::{failed, pslg, refine_options, Failure, RawMesh};
use crate::{js_error, option_error, options};
use crustmesh::lloyd::cvt_cells;
use crustmesh::optimize::{OptimizeOptions, Phase};
use crustmesh::options::field_names;
use crustmesh::quality::Spread;
use crustmesh::smoothing::{Density, History, SmoothOptions};
use crustmesh::{Error, Mesh2D, Orientation, RefineOptions};
use serde::Serialize;
use std::rc::Rc;
use wasm_bindgen::prelude::*;

/// A mesh from JS arrays (triangles in Delaunator's order), sources and attributes kept when given.
fn mesh_from_js(
    vertices: &[f64],
    triangles: &[u32],
    segments: &[u32],
    sources: &[u32],
    attributes: &[f64],
) -> Result<Mesh2D, JsError> {
    let mut m = Mesh2D::from_parts_in(vertices.to_vec(), triangles.to_vec(), segments.to_vec(), Orientation::Clockwise)
        .map_err(js_error)?;
    if sources.len() == m.segments.len() / 2 {
        m.segment_sources = sources.to_vec();
    }
    if attributes.len() == m.len() {
        m.triangle_attributes = attributes.to_vec();
    }
    Ok(m)
}

fn smooth_options(value: JsValue, what: &str) -> Result<SmoothOptions, JsError> {
    let o: SmoothOptions = options(value, what, &[])?;
    Ok(SmoothOptions { clock: Some(Rc::new(js_sys::Date::now)), ..o })
}

/// A smoothed mesh and its history.
#[wasm_bindgen]
pub struct RawSmoothed {
    mesh: Option<RawMesh>,
    history: History,
}

takes!(RawSmoothed {
    /// The mesh (once).
    takeMesh mesh: Option<RawMesh>;
});

#[wasm_bindgen]
impl RawSmoothed {
    /// The energy of the input, then after each iteration.
    #[wasm_bindgen(js_name = takeEnergy)]
    pub fn take_energy(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.history.energy)
    }
    /// Smallest angle of the input, then after each iteration.
    #[wasm_bindgen(js_name = takeMinAngles)]
    pub fn take_min_angles(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.history.min_angle)
    }
    /// Largest angle of the input, then after each iteration.
    #[wasm_bindgen(js_name = takeMaxAngles)]
    pub fn take_max_angles(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.history.max_angle)
    }
}

gets!(RawSmoothed.history {
    /// Iterations run.
    iterations iterations: u32;
    /// Moves taken back by the angle guard.
    reverted reverted: u32;
    /// Whether the energy change fell below the tolerance (or nothing moved).
    converged converged: bool;
    /// False when the time limit stopped the run.
    complete complete: bool;
});

type Smoother = fn(&Mesh2D, &SmoothOptions) -> crustmesh::Result<(Mesh2D, History)>;

fn smooth(
    f: Smoother,
    vertices: &[f64],
    triangles: &[u32],
    segments: &[u32],
    sources: &[u32],
    attributes: &[f64],
    options_value: JsValue,
) -> Result<RawSmoothed, JsError> {
    let o = smooth_options(options_value, "options")?;
    let mesh = mesh_from_js(vertices, triangles, segments, sources, attributes)?;
    let (m, history) = f(&mesh, &o).map_err(option_error::<SmoothOptions>("options"))?;
    Ok(RawSmoothed { mesh: Some(RawMesh::new(m)), history })
}

/// Lloyd iterations on a mesh.
#[wasm_bindgen]
pub fn lloyd(
    vertices: &[f64],
    triangles: &[u32],
    segments: &[u32],
    sources: &[u32],
    attributes: &[f64],
    options: JsValue,
) -> Result<RawSmoothed, JsError> {
    smooth(crustmesh::lloyd::lloyd, vertices, triangles, segments, sources, attributes, options)
}

/// ODT iterations on a mesh.
#[wasm_bindgen]
pub fn odt(
    vertices: &[f64],
    triangles: &[u32],
    segments: &[u32],
    sources: &[u32],
    attributes: &[f64],
    options: JsValue,
) -> Result<RawSmoothed, JsError> {
    smooth(crustmesh::odt::odt, vertices, triangles, segments, sources, attributes, options)
}

/// The final mesh of an alternation and the quality after each phase.
#[wasm_bindgen]
pub struct RawOptimized {
    mesh: Option<RawMesh>,
    phases: Vec<crustmesh::optimize::PhaseQuality>,
}

takes!(RawOptimized {
    /// The mesh (once).
    takeMesh mesh: Option<RawMesh>;
});

#[wasm_bindgen]
impl RawOptimized {
    /// Per phase: 0 refinement, 1 smoothing step.
    pub fn kinds(&self) -> Vec<u8> {
        self.phases.iter().map(|p| u8::from(p.phase == Phase::Smooth)).collect()
    }
    /// Per phase: its round.
    pub fn rounds(&self) -> Vec<u32> {
        self.phases.iter().map(|p| p.round as u32).collect()
    }
    /// Per phase: smallest angle.
    #[wasm_bindgen(js_name = minAngles)]
    pub fn min_angles(&self) -> Vec<f64> {
        self.phases.iter().map(|p| p.min_angle).collect()
    }
    /// Per phase: largest angle.
    #[wasm_bindgen(js_name = maxAngles)]
    pub fn max_angles(&self) -> Vec<f64> {
        self.phases.iter().map(|p| p.max_angle).collect()
    }
    /// Per phase: vertices.
    pub fn vertices(&self) -> Vec<u32> {
        self.phases.iter().map(|p| p.vertices as u32).collect()
    }
    /// Per phase: triangles.
    pub fn triangles(&self) -> Vec<u32> {
        self.phases.iter().map(|p| p.triangles as u32).collect()
    }
    /// 180 bins per phase, concatenated.
    pub fn histograms(&self) -> Vec<u32> {
        self.phases.iter().flat_map(|p| p.angle_histogram.iter().copied()).collect()
    }
}

/// Refinement alternating with smoothing. `refine` and `smooth` are the two option objects.
#[wasm_bindgen]
pub fn optimize(
    vertices: &[f64],
    segments: &[u32],
    holes: &[f64],
    regions: &[f64],
    options_value: JsValue,
    refine_value: JsValue,
    smooth_value: JsValue,
) -> Result<RawOptimized, JsError> {
    let failure = Failure::default();
    let options = OptimizeOptions {
        refine: refine_options(refine_value, "options.refine", failure.clone())?,
        smooth: smooth_options(smooth_value, "options.smooth")?,
        ..options(options_value, "options", &[])?
    };
    let (mesh, phases) =
        crustmesh::optimize::optimize(&pslg(vertices, segments, holes, regions), &options).map_err(|e| match e {
            Error::InvalidArgument { argument, .. } if field_names::<SmoothOptions>().contains(&argument) => {
                option_error::<SmoothOptions>("options.smooth")(e)
            }
            e => option_error::<RefineOptions>("options.refine")(e),
        })?;
    failed(&failure)?;
    Ok(RawOptimized { mesh: Some(RawMesh::new(mesh)), phases })
}

#[derive(Serialize)]
struct JsSpread {
    min: f64,
    max: f64,
    mean: f64,
    std: f64,
}

impl From<Spread> for JsSpread {
    fn from(s: Spread) -> Self {
        JsSpread { min: s.min, max: s.max, mean: s.mean, std: s.std }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsQuality {
    triangles: usize,
    vertices: usize,
    min_angle: f64,
    max_angle: f64,
    triangle_min_angle: JsSpread,
    radius_edge: JsSpread,
    area: JsSpread,
    edge_length: JsSpread,
    size: Option<JsSpread>,
    below20: usize,
    above120: usize,
}

/// The quality report of a mesh (the histogram comes apart, as a typed array). `target` holds the
/// wanted area per triangle, or one value for all, or nothing.
#[wasm_bindgen]
pub fn quality(vertices: &[f64], triangles: &[u32], target: &[f64]) -> Result<js_sys::Array, JsError> {
    let mesh = mesh_from_js(vertices, triangles, &[], &[], &[])?;
    let n = mesh.len();
    if !(target.is_empty() || target.len() == 1 || target.len() == n) {
        return Err(JsError::new(&format!(
            "target: {} values for {n} triangles: expected one number, one per triangle, or none",
            target.len()
        )));
    }
    if let Some(i) = target.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
        return Err(JsError::new(&format!("target: value {} at index {i}: expected a positive area", target[i])));
    }
    let by_triangle = |t: usize, _: [f64; 2]| if target.len() == 1 { target[0] } else { target[t] };
    let q = crustmesh::quality::quality(&mesh, if target.is_empty() { None } else { Some(&by_triangle) });
    let report = JsQuality {
        triangles: q.triangles,
        vertices: q.vertices,
        min_angle: q.min_angle,
        max_angle: q.max_angle,
        triangle_min_angle: q.triangle_min_angle.into(),
        radius_edge: q.radius_edge.into(),
        area: q.area.into(),
        edge_length: q.edge_length.into(),
        size: q.size.map(Into::into),
        below20: q.below_20,
        above120: q.above_120,
    };
    let value = crate::to_js(&report)?;
    let out = js_sys::Array::new();
    out.push(&value);
    out.push(&js_sys::Uint32Array::from(q.angle_histogram.as_slice()));
    Ok(out)
}

/// The clipped Voronoi cells of a mesh's vertices, flat: piece k has its corners at
/// `coords[2 offsets[k] .. 2 offsets[k + 1]]` and belongs to vertex `owners[k]`.
#[wasm_bindgen]
pub struct RawCells {
    offsets: Vec<u32>,
    owners: Vec<u32>,
    coords: Vec<f64>,
    centroids: Vec<f64>,
    areas: Vec<f64>,
}

takes!(RawCells {
    /// Piece starts (in points), one more than the pieces.
    takeOffsets offsets: Vec<u32>;
    /// The vertex of each piece.
    takeOwners owners: Vec<u32>;
    /// x, y of the pieces' corners.
    takeCoords coords: Vec<f64>;
    /// x, y of each vertex's centroid.
    takeCentroids centroids: Vec<f64>;
    /// Each vertex's cell area.
    takeAreas areas: Vec<f64>;
});

/// Lloyd's cells of a mesh.
#[wasm_bindgen(js_name = cvtCells)]
pub fn cvt_cells_js(vertices: &[f64], triangles: &[u32], segments: &[u32], density: &str) -> Result<RawCells, JsError> {
    let density = match density {
        "meshSize" | "" => Density::MeshSize,
        "uniform" => Density::Uniform,
        other => return Err(JsError::new(&format!("density: `{other}`: expected \"meshSize\" or \"uniform\""))),
    };
    let mesh = mesh_from_js(vertices, triangles, segments, &[], &[])?;
    let cells = cvt_cells(&mesh, density).map_err(js_error)?;
    let mut out = RawCells { offsets: vec![0], owners: vec![], coords: vec![], centroids: vec![], areas: vec![] };
    for (v, c) in cells.iter().enumerate() {
        for piece in &c.pieces {
            out.coords.extend(piece.iter().flatten());
            out.offsets.push((out.coords.len() / 2) as u32);
            out.owners.push(v as u32);
        }
        out.centroids.extend_from_slice(&c.centroid);
        out.areas.push(c.area);
    }
    Ok(out)
}
