//! Bindings of the 3D meshing inputs and measures: the test polyhedra (`crustmesh::polyhedron`),
//! their sharp edges, the quality measures of tetrahedra (`crustmesh::mesh3d::quality`) and the
//! circumcentres of triangles and tetrahedra in 3D (`crustmesh::geometry`). Arrays cross flat
//! (x, y, z per vertex, three ids per triangle, four per tetrahedron); parameters as plain numbers
//! (the TypeScript wrapper names and defaults them).

use crate::js_error;
use crustmesh::geometry::{circumcenter_3d, triangle_circumcenter_3d};
use crustmesh::mesh3d::quality;
use crustmesh::polyhedron::{self, Polyhedron};
use crustmesh::predicates::check_coords;
use crustmesh::Error;
use wasm_bindgen::prelude::*;

/// The most subdivisions of an icosphere (`20 * 4^7 = 327 680` triangles).
const MAX_SUBDIVISIONS: f64 = 7.0;
/// The most quads of a torus (`2^20`, two triangles each).
const MAX_TORUS_QUADS: f64 = 1_048_576.0;

/// A closed, outward-oriented polyhedron: its arrays, each taken once, and its volume.
#[wasm_bindgen]
pub struct RawPolyhedron {
    vertices: Vec<f64>,
    triangles: Vec<u32>,
    volume: f64,
}

#[wasm_bindgen]
impl RawPolyhedron {
    /// x, y, z per vertex.
    #[wasm_bindgen(js_name = takeVertices)]
    pub fn take_vertices(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.vertices)
    }
    /// Three vertex ids per triangle, counter-clockwise seen from outside.
    #[wasm_bindgen(js_name = takeTriangles)]
    pub fn take_triangles(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.triangles)
    }
    /// The enclosed volume (positive).
    pub fn volume(&self) -> f64 {
        self.volume
    }
}

/// A core error about the surface, with the names the JS caller wrote (`surface.vertices[4]`).
fn surface_error(e: Error) -> JsError {
    let named = match &e {
        Error::OddLength { argument, .. }
        | Error::NonFinite { argument, .. }
        | Error::OutOfRange { argument, .. }
        | Error::InvalidArgument { argument, .. } => matches!(*argument, "vertices" | "triangles"),
        _ => false,
    };
    if named {
        JsError::new(&format!("surface.{e}"))
    } else {
        js_error(e)
    }
}

fn positive(v: f64, name: &str) -> Result<f64, JsError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(JsError::new(&format!("params.{name}: {v}: expected a positive number")))
    }
}

fn whole(v: f64, name: &str, lo: f64, hi: f64) -> Result<f64, JsError> {
    if v.is_finite() && v.fract() == 0.0 && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(JsError::new(&format!("params.{name}: {v}: expected an integer from {lo} to {hi}")))
    }
}

/// One of the test domains of 3D meshing, validated (closed, oriented outward, not
/// self-intersecting): `kind` "cube" (`params` [size]), "octahedron" [radius], "icosphere"
/// [radius, subdivisions], "torus" [majorRadius, minorRadius, majorSegments, minorSegments] or
/// "wedge" [angle in degrees, in (0, 180)].
#[wasm_bindgen]
pub fn polyhedron(kind: &str, params: &[f64]) -> Result<RawPolyhedron, JsError> {
    let names: &[&str] = match kind {
        "cube" => &["size"],
        "octahedron" => &["radius"],
        "icosphere" => &["radius", "subdivisions"],
        "torus" => &["majorRadius", "minorRadius", "majorSegments", "minorSegments"],
        "wedge" => &["angle"],
        other => {
            return Err(JsError::new(&format!(
                "kind: {other:?}: expected \"cube\", \"octahedron\", \"icosphere\", \"torus\" or \"wedge\""
            )))
        }
    };
    if params.len() != names.len() {
        return Err(JsError::new(&format!("params: {} values for {kind}: expected {}", params.len(), names.len())));
    }
    let p = match kind {
        "cube" => polyhedron::cube(positive(params[0], "size")?),
        "octahedron" => polyhedron::octahedron(positive(params[0], "radius")?),
        "icosphere" => polyhedron::icosphere(
            positive(params[0], "radius")?,
            whole(params[1], "subdivisions", 0.0, MAX_SUBDIVISIONS)? as u32,
        ),
        "torus" => {
            let (big, small) = (positive(params[0], "majorRadius")?, positive(params[1], "minorRadius")?);
            if small >= big {
                return Err(JsError::new(&format!(
                    "params.minorRadius: {small}: expected less than majorRadius ({big})"
                )));
            }
            let nu = whole(params[2], "majorSegments", 3.0, MAX_TORUS_QUADS / 3.0)?;
            let nv = whole(params[3], "minorSegments", 3.0, MAX_TORUS_QUADS / 3.0)?;
            if nu * nv > MAX_TORUS_QUADS {
                return Err(JsError::new(&format!(
                    "params: majorSegments * minorSegments = {}: expected at most {MAX_TORUS_QUADS}",
                    nu * nv
                )));
            }
            polyhedron::torus(big, small, nu as usize, nv as usize)
        }
        _ => {
            let a = params[0];
            if !(a.is_finite() && a > 0.0 && a < 180.0) {
                return Err(JsError::new(&format!("params.angle: {a}: expected degrees in (0, 180)")));
            }
            polyhedron::wedge(a)
        }
    };
    let p = Polyhedron::validated(&p.vertices, &p.triangles).map_err(|e| JsError::new(&format!("{kind}: {e}")))?;
    let volume = p.volume();
    Ok(RawPolyhedron { volume, vertices: p.vertices, triangles: p.triangles })
}

/// The edges of the closed surface whose interior dihedral angle is below `angle_degrees` or above
/// `360 - angle_degrees` (pairs of ids, smaller first, sorted); the surface is validated first.
#[wasm_bindgen(js_name = sharpEdges)]
pub fn sharp_edges(vertices: &[f64], triangles: &[u32], angle_degrees: f64) -> Result<Vec<u32>, JsError> {
    if !(angle_degrees.is_finite() && (0.0..=180.0).contains(&angle_degrees)) {
        return Err(JsError::new(&format!("angle: {angle_degrees}: expected degrees in [0, 180]")));
    }
    let p = Polyhedron::validated(vertices, triangles).map_err(surface_error)?;
    Ok(p.sharp_edges(angle_degrees).into_iter().flatten().collect())
}

/// Checks `vertices` (x, y, z each, finite) and `cells` (`k` ids each, in range); the error names
/// the argument and the first bad index.
fn check_cells(vertices: &[f64], cells: &[u32], k: usize, what: &str) -> Result<(), JsError> {
    check_coords("vertices", vertices, 3).map_err(js_error)?;
    if !cells.len().is_multiple_of(k) {
        return Err(JsError::new(&format!(
            "{what}: length {} is not a multiple of {k} (expected {k} vertex ids each)",
            cells.len()
        )));
    }
    let n = vertices.len() / 3;
    if let Some(i) = cells.iter().position(|&v| v as usize >= n) {
        return Err(JsError::new(&format!("{what}[{i}] = {}: out of range, there are {n} vertices", cells[i])));
    }
    Ok(())
}

/// The six dihedral angles (degrees) of each tetrahedron, along its edges 01, 02, 03, 12, 13, 23.
#[wasm_bindgen(js_name = dihedralAngles)]
pub fn dihedral_angles(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>, JsError> {
    check_cells(vertices, tetrahedra, 4, "tetrahedra")?;
    Ok((0..tetrahedra.len() / 4)
        .flat_map(|t| quality::dihedral_angles(quality::corners(vertices, tetrahedra, t)))
        .collect())
}

/// The smallest dihedral angle (degrees) of each tetrahedron.
#[wasm_bindgen(js_name = minDihedrals)]
pub fn min_dihedrals(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>, JsError> {
    check_cells(vertices, tetrahedra, 4, "tetrahedra")?;
    Ok(quality::min_dihedrals(vertices, tetrahedra))
}

/// The radius-edge ratio of each tetrahedron (Infinity for a flat one).
#[wasm_bindgen(js_name = radiusEdgeRatios)]
pub fn radius_edge_ratios(vertices: &[f64], tetrahedra: &[u32]) -> Result<Vec<f64>, JsError> {
    check_cells(vertices, tetrahedra, 4, "tetrahedra")?;
    Ok((0..tetrahedra.len() / 4).map(|t| quality::radius_edge(quality::corners(vertices, tetrahedra, t))).collect())
}

/// The quality statistics of the tetrahedra (as `mesh3d`'s report gives them), slivers counted
/// below `sliver_angle` degrees.
#[wasm_bindgen(js_name = tetQuality)]
pub fn tet_quality(vertices: &[f64], tetrahedra: &[u32], sliver_angle: f64) -> Result<JsValue, JsError> {
    check_cells(vertices, tetrahedra, 4, "tetrahedra")?;
    if !(sliver_angle.is_finite() && (0.0..=180.0).contains(&sliver_angle)) {
        return Err(JsError::new(&format!("sliverAngle: {sliver_angle}: expected degrees in [0, 180]")));
    }
    let q = quality::tet_quality(vertices, tetrahedra, sliver_angle);
    serde_wasm_bindgen::to_value(&q).map_err(|e| JsError::new(&format!("quality: {e}")))
}

/// The circumcentre (x, y, z) of each cell of `corners` vertex ids: 3, a triangle (the centre of
/// its circumcircle, in its plane), or 4, a tetrahedron (of its circumsphere). Not finite for a
/// degenerate cell.
#[wasm_bindgen(js_name = circumcenters3d)]
pub fn circumcenters_3d(vertices: &[f64], cells: &[u32], corners: u32) -> Result<Vec<f64>, JsError> {
    let p = |i: u32| [vertices[3 * i as usize], vertices[3 * i as usize + 1], vertices[3 * i as usize + 2]];
    match corners {
        3 => {
            check_cells(vertices, cells, 3, "cells")?;
            Ok(cells.chunks_exact(3).flat_map(|t| triangle_circumcenter_3d(p(t[0]), p(t[1]), p(t[2]))).collect())
        }
        4 => {
            check_cells(vertices, cells, 4, "cells")?;
            Ok(cells.chunks_exact(4).flat_map(|t| circumcenter_3d(p(t[0]), p(t[1]), p(t[2]), p(t[3]))).collect())
        }
        other => Err(JsError::new(&format!("corners: {other}: expected 3 (triangles) or 4 (tetrahedra)"))),
    }
}
