//! Bindings of the 3D chapter: the Delaunay tetrahedralization, poles, the 3D crust and the cocone,
//! evenly spread samples of the course's surfaces, and the point-cloud / surface files. Arrays
//! cross flat (x, y, z per point, three ids per triangle, four per tetrahedron); 3D triangles are
//! passed through as the core orients them (outward by the right-hand rule: 3D has no y-down
//! convention to convert to). Options objects are parsed strictly.

use crate::{js_error, option_error, options, surface_error};
use crustmesh::cocone::CoconeOptions;
use crustmesh::crust3d::{Crust3dOptions, Reconstruction3d};
use crustmesh::formats::points3d::{self, Surface};
use crustmesh::poles::Poles;
use crustmesh::sampling3d::Shape;
use crustmesh::Error;
use wasm_bindgen::prelude::*;

// ---- delaunay3d ----

/// A tetrahedralization's arrays, each taken once.
#[wasm_bindgen]
pub struct RawTetMesh {
    vertices: Vec<f64>,
    tetrahedra: Vec<u32>,
    neighbors: Vec<i32>,
    hull: Vec<u32>,
    circumcenters: Vec<f64>,
}

takes!(RawTetMesh {
    /// x, y, z per point (a copy of the input).
    takeVertices vertices: Vec<f64>;
    /// Four vertex ids per tetrahedron, positively oriented.
    takeTetrahedra tetrahedra: Vec<u32>;
    /// Entry 4 t + k: the tetrahedron across the face opposite vertex k of t, or -1 on the hull.
    takeNeighbors neighbors: Vec<i32>;
    /// Hull triangles, outward by the right-hand rule.
    takeHull hull: Vec<u32>;
    /// x, y, z of the circumcentre per tetrahedron.
    takeCircumcenters circumcenters: Vec<f64>;
});

/// The 3D Delaunay tetrahedralization of `coords` (x, y, z per point).
#[wasm_bindgen]
pub fn delaunay3d(coords: &[f64]) -> Result<RawTetMesh, JsError> {
    let mesh = crustmesh::delaunay3d::delaunay3d(coords).map_err(js_error)?;
    let hull = mesh.hull();
    let circumcenters = mesh.circumcenters();
    let crustmesh::delaunay3d::TetMesh { vertices, tetrahedra, neighbors } = mesh;
    Ok(RawTetMesh { vertices, tetrahedra, neighbors, hull, circumcenters })
}

// ---- poles ----

/// The poles' arrays, each taken once.
#[wasm_bindgen]
pub struct RawPoles {
    positive: Vec<f64>,
    negative: Vec<f64>,
    normals: Vec<f64>,
    at_infinity: Vec<u8>,
    pole_set: Vec<f64>,
}

impl RawPoles {
    fn new(p: Poles, coords: &[f64]) -> RawPoles {
        let pole_set = p.pole_set(coords);
        RawPoles {
            at_infinity: p.at_infinity.iter().map(|&b| b as u8).collect(),
            positive: p.positive,
            negative: p.negative,
            normals: p.normals,
            pole_set,
        }
    }
}

takes!(RawPoles {
    /// p+ per sample.
    takePositive positive: Vec<f64>;
    /// p- per sample.
    takeNegative negative: Vec<f64>;
    /// The unit pole vector per sample.
    takeNormals normals: Vec<f64>;
    /// 1 per sample on the convex hull.
    takeAtInfinity at_infinity: Vec<u8>;
    /// The pole set (the medial-axis approximation), x, y, z per pole.
    takePoleSet pole_set: Vec<f64>;
});

/// The poles of the samples `coords`.
#[wasm_bindgen]
pub fn poles(coords: &[f64]) -> Result<RawPoles, JsError> {
    let p = crustmesh::poles::poles(coords).map_err(js_error)?;
    Ok(RawPoles::new(p, coords))
}

// ---- crust3d, cocone ----

/// A 3D reconstruction: the surface, its report, the stages on request.
#[wasm_bindgen]
pub struct RawSurface3d {
    vertices: Vec<f64>,
    triangles: Vec<u32>,
    unused: Vec<u32>,
    closed: bool,
    oriented_manifold: bool,
    components: f64,
    euler_characteristic: f64,
    genus: Option<f64>,
    non_manifold_edges: f64,
    non_manifold_vertices: f64,
    loop_ids: Vec<u32>,
    loop_offsets: Vec<u32>,
    poles: Option<RawPoles>,
    candidates: Vec<u32>,
    filtered: Vec<u32>,
    pruned: Vec<u32>,
    has_stages: bool,
}

impl RawSurface3d {
    fn new(r: Reconstruction3d, coords: &[f64]) -> RawSurface3d {
        let report = &r.report;
        let mut loop_offsets = vec![0u32];
        let mut loop_ids = Vec::new();
        for l in &report.boundary_loops {
            loop_ids.extend_from_slice(l);
            loop_offsets.push(loop_ids.len() as u32);
        }
        let has_stages = r.stages.is_some();
        let (poles, candidates, filtered, pruned) = match r.stages {
            Some(s) => (Some(RawPoles::new(s.poles, coords)), s.candidates, s.filtered, s.pruned),
            None => (None, Vec::new(), Vec::new(), Vec::new()),
        };
        RawSurface3d {
            vertices: r.surface.vertices,
            triangles: r.surface.triangles,
            unused: r.unused,
            closed: report.is_closed_manifold(),
            oriented_manifold: report.is_oriented_manifold(),
            components: report.components as f64,
            euler_characteristic: report.euler_characteristic() as f64,
            genus: report.genus().map(|g| g as f64),
            non_manifold_edges: report.non_manifold_edges as f64,
            non_manifold_vertices: report.non_manifold_vertices as f64,
            loop_ids,
            loop_offsets,
            poles,
            candidates,
            filtered,
            pruned,
            has_stages,
        }
    }
}

takes!(RawSurface3d {
    /// x, y, z per sample (a copy of the input).
    takeVertices vertices: Vec<f64>;
    /// Three sample ids per triangle, outward by the right-hand rule on closed components.
    takeTriangles triangles: Vec<u32>;
    /// Sample ids in no triangle.
    takeUnused unused: Vec<u32>;
    /// All boundary loops' vertex ids, one loop after the other.
    takeLoopIds loop_ids: Vec<u32>;
    /// Where each loop starts in the loop ids (one more than the loops).
    takeLoopOffsets loop_offsets: Vec<u32>;
    /// Candidate triangles.
    takeCandidates candidates: Vec<u32>;
    /// Candidates past the normal filter.
    takeFiltered filtered: Vec<u32>;
    /// What pruning sharp edges left.
    takePruned pruned: Vec<u32>;
});

gets!(getter RawSurface3d {
    /// A closed, consistently oriented 2-manifold.
    closed closed: bool;
    /// A consistently oriented 2-manifold, possibly with boundary.
    orientedManifold oriented_manifold: bool;
    /// Whether the stages were kept.
    hasStages has_stages: bool;
    /// Connected components through shared edges.
    components components: f64;
    /// V - E + F.
    eulerCharacteristic euler_characteristic: f64;
    /// The genus of a closed connected surface, else undefined.
    genus genus: Option<f64>;
    /// Edges with three or more triangles.
    nonManifoldEdges non_manifold_edges: f64;
    /// Vertices whose triangles form more than one fan.
    nonManifoldVertices non_manifold_vertices: f64;
});

#[wasm_bindgen]
impl RawSurface3d {
    /// The stages' poles (taken once; undefined without stages).
    #[wasm_bindgen(js_name = takePoles)]
    pub fn take_poles(&mut self) -> Option<RawPoles> {
        self.poles.take()
    }
}

/// The 3D crust of `coords`; options `{ normalAngle?, sharpAngle?, closeHoles?, stages? }`
/// (radians; edges).
#[wasm_bindgen]
pub fn crust3d(coords: &[f64], options_value: JsValue) -> Result<RawSurface3d, JsError> {
    let o: Crust3dOptions = options(options_value, "options", &[])?;
    let r = crustmesh::crust3d::crust3d(coords, &o).map_err(option_error::<Crust3dOptions>("options"))?;
    Ok(RawSurface3d::new(r, coords))
}

/// The cocone surface of `coords`; options `{ theta?, sharpAngle?, closeHoles?, stages? }`
/// (radians; edges).
#[wasm_bindgen]
pub fn cocone(coords: &[f64], options_value: JsValue) -> Result<RawSurface3d, JsError> {
    let o: CoconeOptions = options(options_value, "options", &[])?;
    let r = crustmesh::cocone::cocone(coords, &o).map_err(option_error::<CoconeOptions>("options"))?;
    Ok(RawSurface3d::new(r, coords))
}

// ---- surfaceSamples ----

/// A non-negative integer below 2^53 from a JS number.
fn count(v: f64, what: &str) -> Result<u64, JsError> {
    if !(v >= 0.0 && v.fract() == 0.0 && v <= 9_007_199_254_740_991.0) {
        return Err(JsError::new(&format!("{what}: {v}: expected a non-negative integer")));
    }
    Ok(v as u64)
}

/// About `n` evenly spread samples of a sphere, ellipsoid or torus (a maximal Poisson-disk sample).
#[wasm_bindgen(js_name = surfaceSamples)]
pub fn surface_samples(shape_value: JsValue, n: f64, seed: f64) -> Result<Vec<f64>, JsError> {
    let s: Shape = crate::tagged(
        shape_value,
        &[("sphere", &["radius"]), ("ellipsoid", &["a", "b", "c"]), ("torus", &["major", "minor"])],
    )?;
    let n = count(n, "n")?;
    let seed = count(seed, "seed")?;
    let n = usize::try_from(n).unwrap_or(usize::MAX);
    crustmesh::sampling3d::poisson_disk(&s, n, seed).map_err(|e| match e {
        Error::TooManyPoints { count, limit } => {
            JsError::new(&format!("n: {count} samples asked for; the limit is {limit}"))
        }
        e => js_error(e),
    })
}

// ---- files ----

/// A surface read from a file.
#[wasm_bindgen]
pub struct RawSurface {
    vertices: Vec<f64>,
    triangles: Vec<u32>,
}

takes!(RawSurface {
    /// x, y, z per vertex.
    takeVertices vertices: Vec<f64>;
    /// Three vertex ids per triangle, as the file orients them.
    takeTriangles triangles: Vec<u32>;
});

/// Reads `bytes` as `format` ("xyz", "ply", "off" or "obj").
#[wasm_bindgen(js_name = readSurface)]
pub fn read_surface(bytes: &[u8], format: &str) -> Result<RawSurface, JsError> {
    let surface = match format {
        "xyz" => points3d::read(bytes, points3d::Format::Xyz),
        "ply" => points3d::read(bytes, points3d::Format::Ply),
        "off" => points3d::read(bytes, points3d::Format::Off),
        "obj" => points3d::read(bytes, points3d::Format::Obj),
        other => {
            return Err(JsError::new(&format!("format: {other:?}: expected \"xyz\", \"ply\", \"off\" or \"obj\"")))
        }
    }
    .map_err(js_error)?;
    let Surface { vertices, triangles } = surface;
    Ok(RawSurface { vertices, triangles })
}

/// Writes a surface as `format` ("off", "ply" (ASCII) or "obj").
#[wasm_bindgen(js_name = writeSurface)]
pub fn write_surface(vertices: &[f64], triangles: &[u32], format: &str) -> Result<String, JsError> {
    let format = match format {
        "off" => points3d::Format::Off,
        "ply" => points3d::Format::Ply,
        "obj" => points3d::Format::Obj,
        other => return Err(JsError::new(&format!("format: {other:?}: expected \"off\", \"ply\" or \"obj\""))),
    };
    points3d::write(vertices, triangles, format).map_err(|e| surface_error(&e).unwrap_or_else(|| js_error(e)))
}
