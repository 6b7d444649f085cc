//! Poles: the Voronoi vertices that approximate the medial axis of a sampled surface, and the pole
//! vectors that approximate its normals (Amenta, Bern and Kamvysselis 1998).
//!
//! In 3D, unlike 2D, not every Voronoi vertex of a dense sample lies near the medial axis: slivers
//! (flat Delaunay tetrahedra of four nearly cocircular samples) have their circumcentres near the
//! surface. But the Voronoi cell of a sample `p` of a smooth surface is long and thin along the
//! normal at `p`, and its two far ends approach the medial axis on either side:
//!
//! - `p+` (the **positive pole**): the vertex of the Voronoi cell of `p` farthest from `p`. The
//!   cell's vertices are the circumcentres of the Delaunay tetrahedra incident to `p`.
//! - `p-` (the **negative pole**): the cell vertex farthest from `p` among those `v` with
//!   `(v - p) . (p+ - p) < 0`, on the other side of the surface.
//! - The **pole vector** `p+ - p` approximates the normal line at `p`: for an epsilon-sample it is
//!   within about `2 asin(eps / (1 - eps))` of it.
//!
//! # Samples on the convex hull
//!
//! The Voronoi cell of a sample on the convex hull is unbounded and `p+` is "at infinity". As
//! Amenta, Bern and Kamvysselis do, its direction is the average of the outward normals of the
//! hull triangles at `p`, weighted by their areas; `p-` is then the farthest cell vertex `v` with
//! `(v - p) . direction < 0`. Such a sample is flagged in [`Poles::at_infinity`], its normal is
//! that direction (so hull normals point outward), and [`Poles::positive`] holds the finite
//! stand-in `p + D * direction` with `D` the diagonal of the input's bounding box (a point outside
//! the hull, at the scale of the data; never an infinite coordinate).
//!
//! # Orientation of the normals
//!
//! Pole vectors are normal *lines*: for samples inside the hull, `p+` may be on either side of the
//! surface, so [`Poles::normals`] are not consistently oriented (the crust and cocone orient the
//! surface they build). On the hull they point outward.
//!
//! # Limitations
//!
//! - A sample in no tetrahedron, that is a duplicate (later copies of a point, merged by
//!   [`delaunay3d`]) takes the poles and normal of the first copy.
//! - When there are no tetrahedra at all (fewer than four points, or all coplanar), every sample's
//!   poles are the sample itself, its normal is `(0, 0, 0)` and it is not at infinity.
//! - A sample with no cell vertex on the negative side (possible only on the hull, for a cell
//!   whose finite vertices all lie on the positive side) has `p-` = the sample itself.
//! - Circumcentres are floating-point constructions; a circumcentre that is not finite (a
//!   numerically flat tetrahedron) is skipped.
//!
//! # References
//!
//! - N. Amenta, M. Bern and M. Kamvysselis, *A New Voronoi-Based Surface Reconstruction
//!   Algorithm*, SIGGRAPH 1998.
//! - N. Amenta and M. Bern, *Surface Reconstruction by Voronoi Filtering*, Discrete &
//!   Computational Geometry 22, 1999.
//!
//! ```
//! // A tetrahedron's vertices around an inner point: the inner point has a bounded cell.
//! let coords = [
//!     0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 4.0, // the hull
//!     1.0, 1.0, 1.0, // inside
//! ];
//! let poles = crustmesh::poles::poles(&coords)?;
//! assert_eq!(poles.at_infinity, [true, true, true, true, false]);
//! // The hull normal of the origin points away from the tetrahedron.
//! let n = &poles.normals[0..3];
//! assert!(n.iter().all(|&c| c < 0.0));
//! # Ok::<(), crustmesh::Error>(())
//! ```

use crate::delaunay3d::{delaunay3d, TetMesh};
use crate::error::{Error, Result};
use crate::kernel::geometry::{cross3 as cross, dot3 as dot, normalized3 as normalized, sub3 as sub};
use std::collections::HashMap;

/// The poles of every sample: x, y, z per sample in each array.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Poles {
    /// `p+` per sample: the farthest vertex of its Voronoi cell; for a sample at infinity, the
    /// finite stand-in `p + D * direction` (see the [module documentation](self)).
    pub positive: Vec<f64>,
    /// `p-` per sample: the farthest cell vertex on the other side of `p` from `p+`.
    pub negative: Vec<f64>,
    /// The unit pole vector `(p+ - p) / |p+ - p|` per sample, the normal estimate (the hull
    /// direction for samples at infinity; `(0, 0, 0)` for a sample with no cell).
    pub normals: Vec<f64>,
    /// Whether the sample's cell is unbounded (the sample is on the convex hull).
    pub at_infinity: Vec<bool>,
}

impl Poles {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.at_infinity.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.at_infinity.is_empty()
    }

    /// The pole set, the approximation of the medial axis: x, y, z per pole, the `p+` of every
    /// sample not at infinity, then the `p-` of every sample, leaving out samples with no cell and
    /// poles equal to their sample. `coords` are the samples these poles were computed from.
    pub fn pole_set(&self, coords: &[f64]) -> Vec<f64> {
        let n = self.len().min(coords.len() / 3);
        let has_cell = |i: usize| self.normals[3 * i..3 * i + 3] != [0.0; 3];
        let mut out = Vec::with_capacity(6 * n);
        for i in (0..n).filter(|&i| !self.at_infinity[i] && has_cell(i)) {
            out.extend_from_slice(&self.positive[3 * i..3 * i + 3]);
        }
        for i in (0..n).filter(|&i| has_cell(i)) {
            let negative = &self.negative[3 * i..3 * i + 3];
            if negative != &coords[3 * i..3 * i + 3] {
                out.extend_from_slice(negative);
            }
        }
        out
    }
}

/// The poles of the samples `coords` (x, y, z per sample), through their Delaunay
/// tetrahedralization. Errors as [`delaunay3d`] (length, non-finite or out-of-range coordinates,
/// too many points). See the [module documentation](self).
pub fn poles(coords: &[f64]) -> Result<Poles> {
    let mesh = delaunay3d(coords)?;
    poles_from_mesh(&mesh)
}

fn mesh_error(message: String) -> Error {
    Error::InvalidArgument { argument: "mesh", message }
}

/// The poles from a ready tetrahedralization (as [`delaunay3d`] returns it: positive tetrahedra,
/// `-1` neighbours on the hull). Errors when the arrays are inconsistent (lengths, a vertex id out
/// of range); the Delaunay property itself is not checked (see [`crate::delaunay3d::check`]).
pub fn poles_from_mesh(mesh: &TetMesh) -> Result<Poles> {
    crate::kernel::predicates::check_coords("mesh.vertices", &mesh.vertices, 3)?;
    let n = mesh.vertices.len() / 3;
    if mesh.tetrahedra.len() % 4 != 0 {
        return Err(mesh_error(format!("tetrahedra: length {} is not a multiple of 4", mesh.tetrahedra.len())));
    }
    if mesh.neighbors.len() != mesh.tetrahedra.len() {
        return Err(mesh_error(format!(
            "neighbors: length {} differs from the length of tetrahedra, {}",
            mesh.neighbors.len(),
            mesh.tetrahedra.len()
        )));
    }
    if let Some(k) = mesh.tetrahedra.iter().position(|&v| v as usize >= n) {
        return Err(mesh_error(format!("tetrahedra[{k}] = {} is not a vertex id (there are {n})", mesh.tetrahedra[k])));
    }
    let point = |i: usize| [mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]];

    // Area-weighted outward hull normals: the cross product of a triangle's edges is twice its
    // area times its unit normal.
    let mut hull_sum = vec![[0.0f64; 3]; n];
    let mut on_hull = vec![false; n];
    for tri in mesh.hull().chunks_exact(3) {
        let (a, b, c) = (point(tri[0] as usize), point(tri[1] as usize), point(tri[2] as usize));
        let w = cross(sub(b, a), sub(c, a));
        for &v in tri {
            let s = &mut hull_sum[v as usize];
            for k in 0..3 {
                s[k] += w[k];
            }
            on_hull[v as usize] = true;
        }
    }
    let centres = mesh.circumcenters();
    let centre = |t: usize| {
        let c = [centres[3 * t], centres[3 * t + 1], centres[3 * t + 2]];
        c.iter().all(|x| x.is_finite()).then_some(c)
    };

    // Pass 1: the direction of p+ per sample (None: no cell, or no usable vertex).
    let mut direction: Vec<Option<[f64; 3]>> = vec![None; n];
    let mut at_infinity = vec![false; n];
    let mut farthest: Vec<Option<(f64, [f64; 3])>> = vec![None; n];
    for v in 0..n {
        if on_hull[v] {
            if let Some(d) = normalized(hull_sum[v]) {
                direction[v] = Some(d);
                at_infinity[v] = true;
            }
        }
    }
    for (t, tet) in mesh.tetrahedra.chunks_exact(4).enumerate() {
        let Some(c) = centre(t) else { continue };
        for &v in tet {
            let v = v as usize;
            if at_infinity[v] {
                continue;
            }
            let d = sub(c, point(v));
            let d2 = dot(d, d);
            if !matches!(farthest[v], Some((best, _)) if best >= d2) {
                farthest[v] = Some((d2, c));
            }
        }
    }
    let mut positive = vec![0.0; 3 * n];
    for v in 0..n {
        let p = point(v);
        positive[3 * v..3 * v + 3].copy_from_slice(&p);
        if at_infinity[v] {
            continue;
        }
        if let Some((_, c)) = farthest[v] {
            if let Some(d) = normalized(sub(c, p)) {
                direction[v] = Some(d);
                positive[3 * v..3 * v + 3].copy_from_slice(&c);
            }
        }
    }
    if at_infinity.iter().any(|&b| b) {
        let reach = bounding_diagonal(&mesh.vertices);
        for v in 0..n {
            if let (true, Some(d)) = (at_infinity[v], direction[v]) {
                let p = point(v);
                for k in 0..3 {
                    positive[3 * v + k] = p[k] + reach * d[k];
                }
            }
        }
    }

    // Pass 2: p-, the farthest cell vertex on the other side.
    let mut best_negative: Vec<Option<(f64, [f64; 3])>> = vec![None; n];
    for (t, tet) in mesh.tetrahedra.chunks_exact(4).enumerate() {
        let Some(c) = centre(t) else { continue };
        for &v in tet {
            let v = v as usize;
            let Some(dir) = direction[v] else { continue };
            let d = sub(c, point(v));
            if dot(d, dir) >= 0.0 {
                continue;
            }
            let d2 = dot(d, d);
            if !matches!(best_negative[v], Some((best, _)) if best >= d2) {
                best_negative[v] = Some((d2, c));
            }
        }
    }
    let mut negative = vec![0.0; 3 * n];
    let mut normals = vec![0.0; 3 * n];
    for v in 0..n {
        let q = best_negative[v].map_or(point(v), |(_, c)| c);
        negative[3 * v..3 * v + 3].copy_from_slice(&q);
        if let Some(d) = direction[v] {
            normals[3 * v..3 * v + 3].copy_from_slice(&d);
        }
    }

    let mut result = Poles { positive, negative, normals, at_infinity };
    copy_to_duplicates(mesh, &mut result);
    Ok(result)
}

/// The diagonal of the bounding box of `coords` (1 when it is 0 or not finite).
fn bounding_diagonal(coords: &[f64]) -> f64 {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in coords.chunks_exact(3) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // Halved extents keep the squares finite for coordinates up to the exact range.
    let e = [(hi[0] - lo[0]) / 2.0, (hi[1] - lo[1]) / 2.0, (hi[2] - lo[2]) / 2.0];
    let d = 2.0 * dot(e, e).sqrt();
    if d > 0.0 && d.is_finite() {
        d
    } else {
        1.0
    }
}

/// Gives every vertex in no tetrahedron that duplicates a vertex in some tetrahedron the poles of
/// that vertex (the first copy, as [`delaunay3d`] keeps it).
fn copy_to_duplicates(mesh: &TetMesh, poles: &mut Poles) {
    let n = mesh.vertices.len() / 3;
    let mut used = vec![false; n];
    for &v in &mesh.tetrahedra {
        used[v as usize] = true;
    }
    if mesh.tetrahedra.is_empty() || used.iter().all(|&u| u) {
        return;
    }
    // -0.0 and 0.0 are one value, as in the kernel.
    let key = |i: usize| {
        let c = |x: f64| if x == 0.0 { 0u64 } else { x.to_bits() };
        [c(mesh.vertices[3 * i]), c(mesh.vertices[3 * i + 1]), c(mesh.vertices[3 * i + 2])]
    };
    let mut first: HashMap<[u64; 3], usize> = HashMap::new();
    for (v, _) in used.iter().enumerate().filter(|(_, &u)| u) {
        first.entry(key(v)).or_insert(v);
    }
    for v in (0..n).filter(|&v| !used[v]) {
        if let Some(&w) = first.get(&key(v)) {
            for field in [&mut poles.positive, &mut poles.negative, &mut poles.normals] {
                field.copy_within(3 * w..3 * w + 3, 3 * v);
            }
            poles.at_infinity[v] = poles.at_infinity[w];
        }
    }
}
