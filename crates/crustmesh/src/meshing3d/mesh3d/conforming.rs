//! Conforming Delaunay boundary recovery, the first stage of 3D meshing.
//!
//! [`conforming`] starts from the Delaunay tetrahedralization of a [`Polyhedron`]'s vertices (the
//! incremental [`Delaunay3d`]) and adds Steiner points on the boundary until every input edge and
//! every input triangle is a union of Delaunay edges and faces (Shewchuk's conforming Delaunay
//! refinement, the boundary stage of Delaunay refinement):
//!
//! 1. **Edges**: while some subsegment (a piece of an input edge between consecutive vertices on
//!    it) is not a Delaunay edge, or is encroached (a vertex of a tetrahedron around it strictly
//!    inside its diametral sphere), it is split, at a point constructed on the input edge from the
//!    edge's two ends (`a + t (b - a)`): at its midpoint, or, when exactly one of its ends is an
//!    input vertex, at the power of two nearest half its length from that vertex (Ruppert's
//!    concentric shells).
//! 2. **Faces**: the subfaces of an input triangle are the 2D Delaunay triangulation (in its plane)
//!    of the vertices on it (corners, points on its edges, points inside). While some subface is
//!    not a Delaunay face, or is encroached (the apex of a tetrahedron on it strictly inside its
//!    equatorial sphere), its circumcentre is inserted, unless that point encroaches a subsegment:
//!    then those subsegments are split instead (back to 1).
//!
//! Every vertex keeps the input feature it lies on ([`Feature`]). The inside is then classified by
//! a flood fill from the hull that flips between inside and outside across subfaces.
//!
//! # Guarantees
//!
//! - When [`ConformReport::complete`] is `true`: every subsegment and subface is a Delaunay edge or
//!   face and unencroached (decided as below), the flood fill was consistent, and the boundary of
//!   the inside tetrahedra is exactly the set of subfaces.
//! - Never more than [`ConformOptions::max_steiner`] Steiner points; when the budget runs out (or a
//!   constructed point rounds onto an existing vertex) the result is returned with
//!   `complete: false` and the counts of what is left.
//! - Deterministic: the same input gives the same mesh.
//!
//! # Limitations
//!
//! - The Delaunay tests are exact; the encroachment tests are in floating point with a relative
//!   margin of `1e-10` (a vertex on, or within rounding of, a diametral or equatorial sphere does
//!   not encroach), and constructed points are rounded: a Steiner point on a tilted input triangle
//!   is within rounding of its plane, not exactly on it.
//! - Small input angles (edges or faces meeting at well below 90 degrees) can make the splitting
//!   cascade; there is no protection (no protecting balls) beyond the budget.
//! - The encroachment tests are local (vertices of the tetrahedra around a Delaunay edge, apexes of
//!   the two tetrahedra on a Delaunay face), which is what Delaunay refinement programs test.
//! - Subfaces whose three vertices lie on one input edge (flat, from rounding) are ignored.
//! - No quality refinement, no sliver removal yet.
//!
//! # References
//!
//! - J. R. Shewchuk, *Tetrahedral mesh generation by Delaunay refinement*, SoCG 1998.
//! - M. Murphy, D. M. Mount and C. W. Gable, *A point-placement strategy for conforming Delaunay
//!   tetrahedralization*, SODA 2000.
//! - S.-W. Cheng, T. K. Dey and J. R. Shewchuk, *Delaunay Mesh Generation*, CRC Press 2012,
//!   chapters 4 and 6.
//!
//! ```
//! use crustmesh::mesh3d::{conforming, ConformOptions};
//! let cube = crustmesh::polyhedron::cube(1.0);
//! let mesh = conforming(&cube, &ConformOptions::default())?;
//! assert!(mesh.report.complete);
//! let volume: f64 = mesh.volumes().iter().sum();
//! assert!((volume - 1.0).abs() < 1e-12);
//! # Ok::<(), crustmesh::Error>(())
//! ```

use std::collections::HashMap;

use crate::delaunay3d::{Delaunay3d, FACES};
use crate::kernel::geometry::norm2_3 as norm2;

use super::Mesh3d;
use crate::error::{Error, Result};
use crate::kernel::geometry::{cross3, dot3, sub3};
use crate::meshing3d::polyhedron::Polyhedron;

/// The input feature a vertex lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feature {
    /// An input vertex (its id).
    Corner(u32),
    /// The interior of an input edge (an index into [`Mesh3d::edges`]).
    Edge(u32),
    /// The interior of a facet (an index into [`Mesh3d::facets`]: a group of coplanar
    /// input triangles, or one triangle).
    Face(u32),
    /// The interior of the domain (a point added by quality refinement).
    Volume,
}

/// Options of [`conforming`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConformOptions {
    /// The most Steiner points to add (default 100 000).
    pub max_steiner: usize,
    /// Whether an encroached subface is refined too (default `true`, Shewchuk's rule, which the
    /// later quality stage relies on). With `false` only subfaces missing from the
    /// tetrahedralization are refined: the boundary still conforms, with fewer points, and domains
    /// with acute dihedral angles (where the encroachment rule cascades) can complete.
    pub split_encroached_subfaces: bool,
    /// The relative margin of the encroachment tests (default `1e-10`): a point encroaches a
    /// subsegment `a b` when `(a - p).(b - p) < -margin |a - b|^2`, and a subface when its squared
    /// distance to the circumcentre is below `(1 - margin) r^2`. Points within rounding of a
    /// diametral or equatorial sphere (constructed points on a sphere, cospherical input) are then
    /// not encroaching, which keeps refinement from splitting for rounding noise.
    pub encroachment_margin: f64,
    /// Protect input edges whose dihedral angle (between the two faces on it) is below this many
    /// degrees (default 90): a subface is not counted encroached by a vertex on a face meeting it
    /// along such an edge, so the mutual encroachment of two faces at an acute angle does not
    /// cascade. Missing subfaces are still recovered. `0` protects nothing.
    pub protect_below_degrees: f64,
    /// Merge exactly coplanar neighbouring input triangles into one facet (default `true`, as
    /// TetGen does): the diagonals of a triangulated flat face are then not constraints, so
    /// they neither need Steiner points nor make small angles with the face's edges. Boundary
    /// faces then conform to the facets (each facet a union of them).
    pub merge_coplanar: bool,
}

impl Default for ConformOptions {
    fn default() -> Self {
        ConformOptions {
            max_steiner: 100_000,
            split_encroached_subfaces: true,
            encroachment_margin: 1e-10,
            protect_below_degrees: 90.0,
            merge_coplanar: true,
        }
    }
}

impl ConformOptions {
    /// Checks the values: `encroachmentMargin` in [0, 0.5), `protectBelowDegrees` in [0, 180].
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        if !(self.encroachment_margin.is_finite() && (0.0..0.5).contains(&self.encroachment_margin)) {
            return Err(Error::InvalidArgument {
                argument: "encroachmentMargin",
                message: format!("must be in [0, 0.5), got {}", self.encroachment_margin),
            });
        }
        if !(self.protect_below_degrees.is_finite() && (0.0..=180.0).contains(&self.protect_below_degrees)) {
            return Err(Error::InvalidArgument {
                argument: "protectBelowDegrees",
                message: format!("must be in [0, 180], got {}", self.protect_below_degrees),
            });
        }
        Ok(())
    }
}

/// What [`conforming`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct ConformReport {
    /// Every subsegment and subface recovered and unencroached (subfaces: when
    /// [`ConformOptions::split_encroached_subfaces`]), and the inside consistent.
    pub complete: bool,
    /// Steiner points on input edges.
    pub edge_points: usize,
    /// Steiner points inside input triangles.
    pub face_points: usize,
    /// At the end: subsegments missing from the tetrahedralization or encroached.
    pub bad_subsegments: usize,
    /// At the end: subfaces missing from the tetrahedralization or (when
    /// [`ConformOptions::split_encroached_subfaces`]) encroached.
    pub bad_subfaces: usize,
    /// Of those, the subfaces missing from the tetrahedralization.
    pub missing_subfaces: usize,
    /// Faces where the flood fill met a contradiction (0 when the boundary is recovered).
    pub inconsistent_faces: usize,
    /// Constructed points that rounded onto an existing vertex (not inserted; not in the npm
    /// package's report).
    #[cfg_attr(feature = "serde", serde(skip_serializing))]
    pub duplicates: usize,
}

/// The result of [`conforming`]: a [`Mesh3d`] whose report is the boundary recovery's (every
/// weight zero: the tetrahedra are Delaunay).
pub type ConformingMesh = Mesh3d<ConformReport>;

pub(super) fn point(v: &[f64], i: u32) -> [f64; 3] {
    let i = i as usize * 3;
    [v[i], v[i + 1], v[i + 2]]
}

/// The inside of a tetrahedralization by a flood fill: the outside of the hull is outside, and
/// inside flips across every face for which `is_boundary` (sorted vertex ids) holds. `conflict(t)`
/// is called at each contradiction met from tetrahedron `t` (none when the faces bound a solid).
pub(super) fn flood_fill(
    mesh: &crate::delaunay3d::TetMesh,
    is_boundary: impl Fn([u32; 3]) -> bool,
    mut conflict: impl FnMut(usize),
) -> Vec<Option<bool>> {
    let key_of = |t: usize, k: usize| {
        let mut f = FACES[k].map(|j| mesh.tetrahedra[4 * t + j]);
        f.sort_unstable();
        f
    };
    let mut inside: Vec<Option<bool>> = vec![None; mesh.len()];
    let mut queue = Vec::new();
    for (t, slot) in inside.iter_mut().enumerate() {
        for k in 0..4 {
            if mesh.neighbors[4 * t + k] == -1 {
                let v = is_boundary(key_of(t, k));
                match *slot {
                    None => {
                        *slot = Some(v);
                        queue.push(t);
                    }
                    Some(x) if x != v => conflict(t),
                    _ => {}
                }
            }
        }
    }
    while let Some(t) = queue.pop() {
        let here = inside[t].unwrap_or(false);
        for k in 0..4 {
            let nb = mesh.neighbors[4 * t + k];
            if nb < 0 {
                continue;
            }
            let nb = nb as usize;
            let v = here ^ is_boundary(key_of(t, k));
            match inside[nb] {
                None => {
                    inside[nb] = Some(v);
                    queue.push(nb);
                }
                Some(x) if x != v => conflict(t),
                _ => {}
            }
        }
    }
    inside
}

/// The power of two nearest `x > 0` on a log scale (`2^round(log2 x)`), from its exponent bits and
/// one comparison with `sqrt(2)`: the same on every platform (`log2` may round differently).
fn nearest_power_of_two(x: f64) -> f64 {
    if !(x.is_finite() && x >= f64::MIN_POSITIVE) {
        return x;
    }
    let e = ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let below = 2f64.powi(e); // exact: a power of two
    if x >= below * core::f64::consts::SQRT_2 {
        2.0 * below
    } else {
        below
    }
}

/// The centre of the circle through `a, b, c` (floating point), `None` for a degenerate triangle.
pub(super) fn circumcenter3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> Option<[f64; 3]> {
    let (u, v) = (sub3(b, a), sub3(c, a));
    let n = cross3(u, v);
    let den = 2.0 * norm2(n);
    if den.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) || !den.is_finite() {
        return None;
    }
    let x = cross3(n, u);
    let y = cross3(v, n);
    let (lu, lv) = (norm2(u), norm2(v));
    let o = [0, 1, 2].map(|k| a[k] + (lv * x[k] + lu * y[k]) / den);
    o.iter().all(|x| x.is_finite()).then_some(o)
}

pub(super) struct State {
    pub(super) dt: Delaunay3d,
    pub(super) corners: Vec<[f64; 3]>,
    /// The input triangles.
    pub(super) triangles: Vec<[u32; 3]>,
    /// The facets: maximal groups of exactly coplanar input triangles connected across edges
    /// (one triangle each without [`ConformOptions::merge_coplanar`]).
    pub(super) facets: Vec<Vec<u32>>,
    /// The input vertices of each facet.
    pub(super) facet_corners: Vec<Vec<u32>>,
    /// `0, 1, 2, ...`: facet ids to borrow as slices.
    pub(super) face_ids: Vec<u32>,
    pub(super) features: Vec<Feature>,
    pub(super) edges: Vec<[u32; 2]>,
    /// The edges bounding each facet ("faces" below are facets).
    pub(super) face_edges: Vec<Vec<u32>>,
    /// The facets of each edge (two).
    pub(super) edge_faces: Vec<Vec<u32>>,
    /// The facets around each corner.
    pub(super) corner_faces: Vec<Vec<u32>>,
    /// Per facet, the facets meeting it along a protected (acute) edge.
    pub(super) sharp_neighbours: Vec<Vec<u32>>,
    /// Per edge, whether it is protected.
    pub(super) sharp_edge: Vec<bool>,
    /// Per corner, whether it is an end of a protected edge.
    pub(super) sharp_corner: Vec<bool>,
    /// Per edge, `(t, id)` of its vertices sorted by the parameter `t` (ends included).
    pub(super) edge_points: Vec<Vec<(f64, u32)>>,
    /// Per triangle, its Steiner points inside.
    pub(super) face_points: Vec<Vec<u32>>,
    pub(super) steiner: usize,
    pub(super) max_steiner: usize,
    pub(super) encroachment: bool,
    pub(super) margin: f64,
    pub(super) report: ConformReport,
    /// Set when a point could not be added (budget, or it rounded onto a vertex).
    pub(super) stuck: bool,
    /// While recovering after insertions: the vertices near them (the new vertices and their
    /// links); only subsegments and subfaces with every vertex in it can have become bad.
    /// (the first new id, the links of the new vertices): a subsegment or subface with a new
    /// vertex (new ones always have one) or with all of its vertices in the links.
    pub(super) watch: Option<(u32, std::collections::HashSet<u32>)>,
}

/// The inside of the current tetrahedralization (see [`State::classify`]).
pub(super) struct Classified {
    pub(super) mesh: crate::delaunay3d::TetMesh,
    pub(super) inside: Vec<Option<bool>>,
    /// The input triangle of each subface (sorted vertex ids).
    pub(super) sub_of: HashMap<[u32; 3], u32>,
    pub(super) inconsistent: usize,
}

impl State {
    pub(super) fn p(&self, id: u32) -> [f64; 3] {
        self.dt.vertex(id).unwrap_or([f64::NAN; 3])
    }

    /// Adds a Steiner point; `None` when it is not new or the budget is spent.
    pub(super) fn add(&mut self, p: [f64; 3], feature: Feature) -> Result<Option<u32>> {
        if self.steiner >= self.max_steiner {
            self.stuck = true;
            return Ok(None);
        }
        let id = self.dt.insert(p)?;
        if (id as usize) < self.features.len() {
            // A constructed point that rounds onto a vertex: not inserted (the callers see no
            // progress and stop treating what asked for it).
            self.report.duplicates += 1;
            return Ok(None);
        }
        self.features.push(feature);
        self.steiner += 1;
        Ok(Some(id))
    }

    /// The star of the edge `a b` (the other vertices of the tetrahedra around it), `None` when it
    /// is not a Delaunay edge.
    fn edge_star(&self, a: u32, b: u32) -> Option<Vec<u32>> {
        let around: Vec<[u32; 4]> = self.dt.tetrahedra_around(a).into_iter().filter(|t| t.contains(&b)).collect();
        if around.is_empty() {
            return None;
        }
        Some(around.iter().flat_map(|t| t.iter().copied().filter(|&v| v != a && v != b)).collect())
    }

    pub(super) fn segment_bad(&self, a: u32, b: u32) -> bool {
        let Some(star) = self.edge_star(a, b) else {
            return true;
        };
        star.iter().any(|&v| self.encroaches_subsegment(a, b, self.p(v)))
    }

    /// Splits the subsegment of edge `e` starting at position `i` of its list.
    pub(super) fn split(&mut self, e: usize, i: usize) -> Result<bool> {
        let ((ta, ia), (tb, ib)) = (self.edge_points[e][i], self.edge_points[e][i + 1]);
        let [a, b] = self.edges[e];
        let (pa, pb) = (self.corners[a as usize], self.corners[b as usize]);
        // Concentric shells (Ruppert): a subsegment with one end at an input vertex is split at a
        // power-of-two distance from it, so that splits of edges meeting there stop encroaching
        // each other; other subsegments at their midpoint.
        let corner = |id: u32| matches!(self.features[id as usize], Feature::Corner(_));
        let len = norm2(sub3(pb, pa)).sqrt();
        let l = (tb - ta) * len;
        let shell = if l > 0.0 && len > 0.0 { nearest_power_of_two(0.5 * l) / len } else { 0.0 };
        let t = match (corner(ia), corner(ib)) {
            (true, false) if shell > 0.0 && ta + shell < tb => ta + shell,
            (false, true) if shell > 0.0 && tb - shell > ta => tb - shell,
            _ => 0.5 * (ta + tb),
        };
        let p = [0, 1, 2].map(|k| pa[k] + t * (pb[k] - pa[k]));
        let Some(id) = self.add(p, Feature::Edge(e as u32))? else {
            return Ok(false);
        };
        self.edge_points[e].insert(i + 1, (t, id));
        self.report.edge_points += 1;
        Ok(true)
    }

    /// Splits every bad subsegment once; returns how many were bad.
    fn edge_pass(&mut self) -> Result<usize> {
        let mut bad = 0;
        for e in 0..self.edges.len() {
            let mut i = 0;
            while i + 1 < self.edge_points[e].len() {
                let (a, b) = (self.edge_points[e][i].1, self.edge_points[e][i + 1].1);
                if self.watched(&[a, b]) && self.segment_bad(a, b) {
                    bad += 1;
                    if !self.split(e, i)? {
                        if self.stuck {
                            return Ok(bad);
                        }
                        i += 1; // the split point rounded onto a vertex: leave this one
                        continue;
                    }
                    i += 2;
                } else {
                    i += 1;
                }
            }
        }
        Ok(bad)
    }

    fn on_edge(&self, id: u32, e: usize) -> bool {
        match self.features[id as usize] {
            Feature::Edge(x) => x as usize == e,
            Feature::Corner(c) => self.edges[e].contains(&c),
            Feature::Face(_) | Feature::Volume => false,
        }
    }

    /// The subfaces of facet `f`: the 2D Delaunay triangulation of its vertices, without the
    /// flat triangles along one edge and (for a facet of several triangles, maybe not convex)
    /// those whose centroid is outside the facet.
    pub(super) fn subfaces(&self, f: usize) -> Result<Vec<[u32; 3]>> {
        let [a, b, c] = self.triangles[self.facets[f][0] as usize];
        let mut ids: Vec<u32> = self.facet_corners[f].clone();
        for &e in &self.face_edges[f] {
            let pts = &self.edge_points[e as usize];
            ids.extend(pts[1..pts.len() - 1].iter().map(|x| x.1));
        }
        ids.extend(self.face_points[f].iter().copied());
        let (pa, pb, pc) = (self.p(a), self.p(b), self.p(c));
        let u = sub3(pb, pa);
        let n = cross3(u, sub3(pc, pa));
        let w = cross3(n, u);
        let (lu, lw) = (norm2(u).sqrt(), norm2(w).sqrt());
        let mut flat = Vec::with_capacity(2 * ids.len());
        for &i in &ids {
            let d = sub3(self.p(i), pa);
            flat.extend([dot3(d, u) / lu, dot3(d, w) / lw]);
        }
        let tri = crate::delaunay::triangulate_hilbert(&flat)?;
        let mut out = Vec::with_capacity(tri.triangles.len() / 3);
        for t in tri.triangles.chunks_exact(3) {
            let s = [ids[t[0] as usize], ids[t[1] as usize], ids[t[2] as usize]];
            let along_one_edge = self.face_edges[f].iter().any(|&e| s.iter().all(|&v| self.on_edge(v, e as usize)));
            if along_one_edge {
                continue;
            }
            if self.facets[f].len() > 1 {
                let g = [0, 1].map(|k| t.iter().map(|&i| flat[2 * i as usize + k]).sum::<f64>() / 3.0);
                let inside = self.facets[f].iter().any(|&tr| {
                    let q = self.triangles[tr as usize].map(|v| {
                        let d = sub3(self.corners[v as usize], pa);
                        [dot3(d, u) / lu, dot3(d, w) / lw]
                    });
                    let side =
                        |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]) * (g[1] - a[1]) - (b[1] - a[1]) * (g[0] - a[0]) >= 0.0;
                    side(q[0], q[1]) && side(q[1], q[2]) && side(q[2], q[0])
                });
                if !inside {
                    continue;
                }
            }
            out.push(s);
        }
        Ok(out)
    }

    /// Whether vertex `v` is exempt from encroaching the subfaces of triangle `f`: it lies on a
    /// triangle meeting `f` along a protected edge (and not on `f`).
    pub(super) fn protected_against(&self, f: usize, v: u32) -> bool {
        let nb = &self.sharp_neighbours[f];
        if nb.is_empty() {
            return false;
        }
        match self.features[v as usize] {
            Feature::Face(g) => nb.contains(&g),
            Feature::Edge(e) => {
                !self.face_edges[f].contains(&e) && self.edge_faces[e as usize].iter().any(|g| nb.contains(g))
            }
            Feature::Corner(c) => {
                !self.facet_corners[f].contains(&c) && self.corner_faces[c as usize].iter().any(|g| nb.contains(g))
            }
            Feature::Volume => false,
        }
    }

    /// Whether vertex `v` lies on a protected edge (its interior or one of its ends): the quality
    /// stage leaves the tetrahedra there, and does not split the boundary near them.
    pub(super) fn near_protected(&self, v: u32) -> bool {
        match self.features[v as usize] {
            Feature::Edge(e) => self.sharp_edge[e as usize],
            Feature::Corner(c) => self.sharp_corner[c as usize],
            Feature::Face(_) | Feature::Volume => false,
        }
    }

    /// Whether `p` is strictly inside the equatorial sphere of the subface `s` (margin included).
    pub(super) fn encroaches_subface(&self, s: [u32; 3], p: [f64; 3]) -> bool {
        let Some(cc) = circumcenter3(self.p(s[0]), self.p(s[1]), self.p(s[2])) else {
            return false;
        };
        let r2 = norm2(sub3(self.p(s[0]), cc));
        norm2(sub3(p, cc)) < (1.0 - self.margin) * r2
    }

    /// Whether `p` is strictly inside the diametral sphere of the subsegment `a b` (margin included).
    pub(super) fn encroaches_subsegment(&self, a: u32, b: u32, p: [f64; 3]) -> bool {
        let (pa, pb) = (self.p(a), self.p(b));
        dot3(sub3(pa, p), sub3(pb, p)) < -self.margin * norm2(sub3(pa, pb))
    }

    /// Whether the subface `s` of triangle `f` is missing from the tetrahedralization or (when
    /// refining encroached subfaces) encroached by an apex of a tetrahedron on it.
    pub(super) fn subface_bad(&self, f: usize, s: [u32; 3]) -> bool {
        let [a, b, c] = s;
        let around: Vec<[u32; 4]> =
            self.dt.tetrahedra_around(a).into_iter().filter(|t| t.contains(&b) && t.contains(&c)).collect();
        if around.is_empty() {
            return true;
        }
        if !self.encroachment {
            return false;
        }
        around
            .iter()
            .flat_map(|t| t.iter().copied())
            .filter(|&v| v != a && v != b && v != c)
            .any(|v| !self.protected_against(f, v) && self.encroaches_subface(s, self.p(v)))
    }

    /// The subsegments (edge, position) whose diametral sphere contains `p` strictly.
    fn encroached_by(&self, p: [f64; 3]) -> Vec<(usize, u32, u32)> {
        let mut out = Vec::new();
        for (e, pts) in self.edge_points.iter().enumerate() {
            for w in pts.windows(2) {
                if self.encroaches_subsegment(w[0].1, w[1].1, p) {
                    out.push((e, w[0].1, w[1].1));
                }
            }
        }
        out
    }

    /// Splits the subsegment `a b` of edge `e` if it is still one.
    pub(super) fn split_if_present(&mut self, e: usize, a: u32, b: u32) -> Result<bool> {
        let pts = &self.edge_points[e];
        match pts.iter().position(|x| x.1 == a) {
            Some(i) if i + 1 < pts.len() && pts[i + 1].1 == b => self.split(e, i),
            _ => Ok(true),
        }
    }

    /// Treats the bad subfaces of every triangle (those whose circumcircle holds no point added
    /// to the triangle in this pass); returns how many subfaces were bad.
    fn face_pass(&mut self) -> Result<usize> {
        let mut bad = 0;
        let facets: Vec<usize> = match &self.watch {
            None => (0..self.facets.len()).collect(),
            Some(w) => {
                let mut fs: Vec<usize> =
                    w.1.iter()
                        .flat_map(|&v| match self.features[v as usize] {
                            Feature::Corner(c) => self.corner_faces[c as usize].clone(),
                            Feature::Edge(e) => self.edge_faces[e as usize].clone(),
                            Feature::Face(f) => vec![f],
                            Feature::Volume => Vec::new(),
                        })
                        .map(|f| f as usize)
                        .collect();
                fs.sort_unstable();
                fs.dedup();
                fs
            }
        };
        for f in facets {
            let subs = self.subfaces(f)?;
            let bad_subs: Vec<[u32; 3]> =
                subs.into_iter().filter(|&s| self.watched(&s) && self.subface_bad(f, s)).collect();
            bad += bad_subs.len();
            let mut added: Vec<[f64; 3]> = Vec::new();
            for s in bad_subs {
                let (pa, pb, pc) = (self.p(s[0]), self.p(s[1]), self.p(s[2]));
                let Some(cc) = circumcenter3(pa, pb, pc) else {
                    continue;
                };
                let r2 = norm2(sub3(pa, cc));
                if added.iter().any(|&q| norm2(sub3(q, cc)) < r2) {
                    continue; // this subface is gone; the next pass sees the new ones
                }
                match self.split_subface(f, s)? {
                    Some(p) => added.push(p),
                    None if self.stuck => return Ok(bad),
                    None => {}
                }
            }
        }
        Ok(bad)
    }

    /// Splits the subface `s` of triangle `f`: inserts its circumcentre, unless that point
    /// encroaches subsegments, which are split instead. Returns the point inserted on `f`, if any.
    pub(super) fn split_subface(&mut self, f: usize, s: [u32; 3]) -> Result<Option<[f64; 3]>> {
        let (pa, pb, pc) = (self.p(s[0]), self.p(s[1]), self.p(s[2]));
        let Some(cc) = circumcenter3(pa, pb, pc) else {
            return Ok(None);
        };
        let mut enc = self.encroached_by(cc);
        if enc.is_empty() && !self.inside_face(f, cc) {
            // Outside its triangle without encroaching (rounding): split the nearest subsegment
            // of the triangle instead.
            let mut best: Option<(f64, (usize, u32, u32))> = None;
            for &e in &self.face_edges[f] {
                for w in self.edge_points[e as usize].windows(2) {
                    let m = [0, 1, 2].map(|k| 0.5 * (self.p(w[0].1)[k] + self.p(w[1].1)[k]));
                    let d = norm2(sub3(m, cc));
                    if best.map_or(true, |b| d < b.0) {
                        best = Some((d, (e as usize, w[0].1, w[1].1)));
                    }
                }
            }
            enc.extend(best.map(|b| b.1));
        }
        if enc.is_empty() {
            return Ok(match self.add(cc, Feature::Face(f as u32))? {
                Some(id) => {
                    self.face_points[f].push(id);
                    self.report.face_points += 1;
                    Some(cc)
                }
                None => None,
            });
        }
        for (e, a, b) in enc {
            if !self.split_if_present(e, a, b)? {
                return Ok(None);
            }
        }
        Ok(None)
    }

    /// Whether `p`, projected onto the plane of triangle `f`, is inside it (floating point).
    fn inside_face(&self, f: usize, p: [f64; 3]) -> bool {
        // Strictly inside, by more than the encroachment margin of the triangle's area, across the
        // facet's boundary edges (a point within rounding of one is split on the edge instead);
        // across edges inside the facet, closed.
        self.facets[f].iter().any(|&tr| {
            let t = self.triangles[tr as usize];
            let [a, b, c] = t.map(|i| self.corners[i as usize]);
            let n = cross3(sub3(b, a), sub3(c, a));
            let floor = self.margin * dot3(n, n);
            (0..3).all(|k| {
                let (i, j) = (t[k], t[(k + 1) % 3]);
                let (u, v) = (self.corners[i as usize], self.corners[j as usize]);
                let x = dot3(cross3(sub3(v, u), sub3(p, u)), n);
                let boundary = self.face_edges[f].iter().any(|&e| self.edges[e as usize] == [i.min(j), i.max(j)]);
                if boundary {
                    x > floor
                } else {
                    x >= 0.0
                }
            })
        })
    }
}

/// The conforming Delaunay tetrahedralization of the polyhedron `poly` (checked with
/// [`Polyhedron::validated`]; its problem is the error) and its inside. See the
/// [module documentation](self).
pub fn conforming(poly: &Polyhedron, options: &ConformOptions) -> Result<ConformingMesh> {
    options.check()?;
    let poly = Polyhedron::validated(&poly.vertices, &poly.triangles)?;
    let mut s = State::start(&poly, options)?;
    s.recover()?;
    s.finish()
}

impl State {
    /// The Delaunay tetrahedralization of `poly`'s vertices, with its features (`poly` validated
    /// and `options` checked by the caller).
    pub(super) fn start(poly: &Polyhedron, options: &ConformOptions) -> Result<State> {
        let nv = poly.vertex_count();
        let dt = Delaunay3d::new(&poly.vertices)?;
        if dt.tetrahedra().next().is_none() {
            return Err(Error::InvalidArgument { argument: "poly", message: "the vertices are coplanar".into() });
        }
        let triangles: Vec<[u32; 3]> = poly.triangles.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        // The triangles of each input edge.
        let mut tri_edges: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
        for (f, t) in triangles.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]));
                tri_edges.entry((a, b)).or_default().push(f as u32);
            }
        }
        // Facets: union of triangles across exactly coplanar edges (validated: a manifold without
        // self-intersection, so two coplanar triangles on an edge continue each other flat).
        let mut parent: Vec<u32> = (0..triangles.len() as u32).collect();
        fn root(parent: &mut [u32], mut x: u32) -> u32 {
            while parent[x as usize] != x {
                parent[x as usize] = parent[parent[x as usize] as usize];
                x = parent[x as usize];
            }
            x
        }
        let mut flat_edge: std::collections::HashSet<(u32, u32)> = Default::default();
        if options.merge_coplanar {
            let mut keys: Vec<&(u32, u32)> = tri_edges.keys().collect();
            keys.sort_unstable();
            for &(a, b) in keys {
                let ts = &tri_edges[&(a, b)];
                if ts.len() != 2 {
                    continue;
                }
                let apex = |t: u32| triangles[t as usize].iter().copied().find(|&v| v != a && v != b).unwrap_or(a);
                let q = |v: u32| point(&poly.vertices, v);
                if crate::kernel::predicates::orient3d(q(a), q(b), q(apex(ts[0])), q(apex(ts[1]))) == 0.0 {
                    flat_edge.insert((a, b));
                    let (x, y) = (root(&mut parent, ts[0]), root(&mut parent, ts[1]));
                    parent[x.max(y) as usize] = x.min(y);
                }
            }
        }
        let mut facet_id: HashMap<u32, u32> = HashMap::new();
        let mut facets: Vec<Vec<u32>> = Vec::new();
        for t in 0..triangles.len() as u32 {
            let r = root(&mut parent, t);
            let id = *facet_id.entry(r).or_insert_with(|| {
                facets.push(Vec::new());
                (facets.len() - 1) as u32
            });
            facets[id as usize].push(t);
        }
        let facet_of: Vec<u32> = (0..triangles.len() as u32).map(|t| facet_id[&root(&mut parent, t)]).collect();
        let mut edges = Vec::new();
        let mut edge_id: HashMap<(u32, u32), u32> = HashMap::new();
        let mut face_edges: Vec<Vec<u32>> = vec![Vec::new(); facets.len()];
        let mut edge_faces: Vec<Vec<u32>> = Vec::new();
        let mut corner_faces: Vec<Vec<u32>> = vec![Vec::new(); nv];
        let mut facet_corners: Vec<Vec<u32>> = vec![Vec::new(); facets.len()];
        for (tr, t) in triangles.iter().enumerate() {
            let f = facet_of[tr];
            for k in 0..3 {
                if !corner_faces[t[k] as usize].contains(&f) {
                    corner_faces[t[k] as usize].push(f);
                }
                if !facet_corners[f as usize].contains(&t[k]) {
                    facet_corners[f as usize].push(t[k]);
                }
                let (a, b) = (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]));
                if flat_edge.contains(&(a, b)) {
                    continue;
                }
                let e = *edge_id.entry((a, b)).or_insert_with(|| {
                    edges.push([a, b]);
                    edge_faces.push(Vec::new());
                    (edges.len() - 1) as u32
                });
                if !edge_faces[e as usize].contains(&f) {
                    edge_faces[e as usize].push(f);
                }
                if !face_edges[f as usize].contains(&e) {
                    face_edges[f as usize].push(e);
                }
            }
        }
        let sharp: std::collections::HashSet<[u32; 2]> = if options.protect_below_degrees > 0.0 {
            poly.sharp_edges(options.protect_below_degrees).into_iter().map(|[a, b]| [a.min(b), a.max(b)]).collect()
        } else {
            Default::default()
        };
        let sharp_edge: Vec<bool> = edges.iter().map(|e| sharp.contains(e)).collect();
        let mut sharp_neighbours = vec![Vec::new(); facets.len()];
        for (e, fs) in edge_faces.iter().enumerate() {
            if sharp_edge[e] {
                for &f in fs {
                    sharp_neighbours[f as usize].extend(fs.iter().copied().filter(|&g| g != f));
                }
            }
        }
        let mut sharp_corner = vec![false; nv];
        for (e, &[a, b]) in edges.iter().enumerate() {
            if sharp_edge[e] {
                sharp_corner[a as usize] = true;
                sharp_corner[b as usize] = true;
            }
        }
        let edge_points = edges.iter().map(|&[a, b]| vec![(0.0, a), (1.0, b)]).collect();
        let corners = (0..nv as u32).map(|i| point(&poly.vertices, i)).collect();
        Ok(State {
            dt,
            corners,
            face_points: vec![Vec::new(); facets.len()],
            triangles,
            face_ids: (0..facets.len() as u32).collect(),
            facets,
            facet_corners,
            features: (0..nv as u32).map(Feature::Corner).collect(),
            edges,
            face_edges,
            edge_faces,
            corner_faces,
            sharp_neighbours,
            sharp_edge,
            sharp_corner,
            edge_points,
            steiner: 0,
            max_steiner: options.max_steiner,
            encroachment: options.split_encroached_subfaces,
            margin: options.encroachment_margin,
            report: ConformReport::default(),
            stuck: false,
            watch: None,
        })
    }

    /// Whether every vertex of `ids` is watched (always, outside [`Self::recover_since`]).
    fn watched(&self, ids: &[u32]) -> bool {
        self.watch
            .as_ref()
            .map_or(true, |(since, w)| ids.iter().any(|&v| v >= *since) || ids.iter().all(|v| w.contains(v)))
    }

    /// Boundary recovery after the vertices from id `since` on were inserted: only the subsegments
    /// and subfaces with a new vertex, or with all their vertices in the links of new vertices,
    /// are tested (a vertex that deletes or encroaches one lies in the circumsphere of a
    /// tetrahedron on it, so that tetrahedron was in its cavity and its vertices are in the new
    /// vertex's link), round after round until a round adds nothing.
    pub(super) fn recover_since(&mut self, mut since: usize) -> Result<()> {
        while !self.stuck && since < self.features.len() {
            let mut w = std::collections::HashSet::new();
            for id in since as u32..self.features.len() as u32 {
                w.insert(id);
                for t in self.dt.tetrahedra_around(id) {
                    w.extend(t);
                }
            }
            self.watch = Some((since as u32, w));
            let mark = self.features.len();
            let r = self.edge_pass().and_then(|_| if self.stuck { Ok(0) } else { self.face_pass() });
            self.watch = None;
            r?;
            since = mark;
        }
        Ok(())
    }

    /// Boundary recovery: edge and face passes until nothing is bad or the budget is spent.
    pub(super) fn recover(&mut self) -> Result<()> {
        loop {
            if self.stuck {
                return Ok(());
            }
            let before = self.steiner;
            if self.edge_pass()? > 0 && self.steiner > before {
                continue;
            }
            if self.stuck || self.face_pass()? == 0 || self.steiner == before {
                // Done, or nothing more can be inserted (the final counts tell what is left).
                return Ok(());
            }
        }
    }

    /// Every current subface (sorted ids) and its input triangle.
    pub(super) fn subface_map(&self) -> Result<HashMap<[u32; 3], u32>> {
        let mut sub_of: HashMap<[u32; 3], u32> = HashMap::new();
        for f in 0..self.facets.len() {
            for mut sf in self.subfaces(f)? {
                sf.sort_unstable();
                sub_of.insert(sf, f as u32);
            }
        }
        Ok(sub_of)
    }

    /// The flood fill: inside flips across subfaces, the outside of the hull is outside.
    pub(super) fn classify(&self) -> Result<Classified> {
        let sub_of = self.subface_map()?;
        let mesh = self.dt.to_mesh();
        let mut inconsistent = 0usize;
        let inside = flood_fill(&mesh, |f| sub_of.contains_key(&f), |_| inconsistent += 1);
        Ok(Classified { mesh, inside, sub_of, inconsistent })
    }

    /// The final counts and the inside tetrahedra with their boundary.
    pub(super) fn finish(self) -> Result<ConformingMesh> {
        let mut bad_segments = 0;
        for pts in &self.edge_points {
            for w in pts.windows(2) {
                bad_segments += usize::from(self.segment_bad(w[0].1, w[1].1));
            }
        }
        let mut bad_faces = 0;
        let mut missing_faces = 0;
        for f in 0..self.facets.len() {
            for sf in self.subfaces(f)? {
                bad_faces += usize::from(self.subface_bad(f, sf));
                missing_faces += usize::from(!self.dt.has_face(sf[0], sf[1], sf[2]));
            }
        }
        let Classified { mesh, inside, sub_of, mut inconsistent } = self.classify()?;
        let key_of = |t: usize, k: usize| {
            let mut f = FACES[k].map(|j| mesh.tetrahedra[4 * t + j]);
            f.sort_unstable();
            f
        };
        let mut tetrahedra = Vec::new();
        let mut boundary = Vec::new();
        let mut boundary_faces = Vec::new();
        for t in 0..mesh.len() {
            if inside[t] != Some(true) {
                continue;
            }
            tetrahedra.extend_from_slice(&mesh.tetrahedra[4 * t..4 * t + 4]);
            for (k, face) in FACES.iter().enumerate() {
                let nb = mesh.neighbors[4 * t + k];
                if nb < 0 || inside[nb as usize] != Some(true) {
                    boundary.extend(face.map(|j| mesh.tetrahedra[4 * t + j]));
                    let f = sub_of.get(&key_of(t, k)).copied().unwrap_or(u32::MAX);
                    inconsistent += usize::from(f == u32::MAX);
                    boundary_faces.push(f);
                }
            }
        }
        // Every subface must bound the inside exactly once.
        inconsistent += sub_of.len().abs_diff(boundary_faces.len());
        let mut report = self.report;
        report.bad_subsegments = bad_segments;
        report.bad_subfaces = bad_faces;
        report.missing_subfaces = missing_faces;
        report.inconsistent_faces = inconsistent;
        report.complete = bad_segments == 0 && bad_faces == 0 && inconsistent == 0;
        Ok(ConformingMesh {
            weights: vec![0.0; self.features.len()],
            vertices: mesh.vertices,
            features: self.features,
            edges: self.edges,
            tetrahedra,
            boundary,
            boundary_faces,
            facets: self.facets,
            report,
        })
    }
}
