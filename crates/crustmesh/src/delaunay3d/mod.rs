//! The 3D Delaunay tetrahedralization: exact, deterministic on degenerate input, no unsafe code.
//!
//! [`delaunay3d`] builds the Delaunay tetrahedralization of a point cloud by incremental
//! Bowyer-Watson insertion (the conflict region of each new point, the tetrahedra whose circumsphere
//! contains it, is removed and its boundary coned to the point):
//!
//! - **Order**: a biased randomized insertion order (BRIO, Amenta, Choi and Rote 2003): up to four
//!   rounds chosen by a fixed hash of the input index (the last round half of the points, the one
//!   before a quarter, ...), each round along a 3D Hilbert curve over the bounding box (Skilling's
//!   transform, 21 bits per axis). The same order as the 2D kernel, in one more dimension.
//! - **Location**: a visibility walk from the last tetrahedron created, starting each step at a
//!   rotating face and never re-testing the face it came through. Delaunay (and regular)
//!   triangulations have no visibility cycles, so it terminates; a step bound and a linear scan
//!   guard it anyway.
//! - **Hull**: an "infinite vertex" (CGAL's `Triangulation_3` design): every hull triangle carries a
//!   ghost tetrahedron joining it to a symbolic point at infinity, so a point outside the hull is
//!   just a point in conflict with ghost tetrahedra. No enclosing tetrahedron with large finite
//!   coordinates, which would break exactness.
//! - **Cavity**: a depth-first search over neighbours with per-slot stamps (no hash sets); the new
//!   tetrahedra are linked to each other through a small open-addressing table keyed by the
//!   boundary edges, cleared by a stamp. Adjacency stores the face index on the other side
//!   (`4 t + j`), so nothing is searched. Slots (vertices and neighbours, one 32-byte record each)
//!   are reused through a free list; nothing is allocated per insertion once the buffers have grown.
//! - **Memory order**: points are renumbered internally in insertion order, so that points close in
//!   space are close in memory; the output uses the input indices again.
//! - **Predicates**: exact signs, in stages: Shewchuk's floating-point stage inlined (first with a
//!   cheaper semi-static error bound from the largest coordinate differences), then, for
//!   `insphere`, the same determinant in double-word arithmetic with exact coordinate differences
//!   and a rigorous error bound (this decides nearly every test of nearly cospherical points, such
//!   as samples of a surface), and last the adaptive exact predicates of the `robust` crate. The
//!   coordinate range of [`crate::kernel::predicates`] (magnitudes in 2^-142..2^201) also keeps the degree-5
//!   insphere determinant free of overflow and underflow; the double-word stage only runs when the
//!   coordinate differences are within 2^-100..2^100 and falls through to `robust` otherwise.
//!
//! [`Delaunay3d`] keeps the same kernel alive for incremental insertion (stable ids, exact
//! duplicate detection, point location, edge and face queries); see [`incremental`].
//!
//! # Orientation
//!
//! A tetrahedron `(a, b, c, d)` is positive when `(b - a) . ((c - a) x (d - a)) > 0`: with the
//! right-hand rule, `d` lies on the side the normal of `a, b, c` points to. (Shewchuk's
//! `robust::orient3d(a, b, c, d)` has the opposite sign: it is positive when `d` lies *below*
//! `a, b, c` seen counter-clockwise; [`orient3d`] here swaps two arguments.) Every tetrahedron of a
//! [`TetMesh`] is positive, and its face opposite vertex `k` seen from outside, counter-clockwise,
//! is [`FACES`]`[k]`.
//!
//! # Degeneracies: symbolic perturbation
//!
//! Cospherical points (a cube's corners, grids, integer points on a sphere) make `insphere` zero.
//! The tie is decided by perturbing the lifting map (Edelsbrunner and Mucke 1990, in the
//! lifted-weight form of Devillers and Teillaud 2011): point `i` is lifted to
//! `|p_i|^2 + eps^(N - i)` for an infinitesimal `eps > 0`, so the point with the *largest input
//! index* is perturbed the most. The in-sphere determinant is linear in the lifted column, so its
//! perturbed value is `insphere + sum_i eps^(N - i) C_i` where the cofactor `C_i` is, up to a sign
//! fixed by the position of `i`, the `orient3d` of the four other points. Its sign is the sign of
//! the first nonzero `C_i` in decreasing index order. For a proper tetrahedron `a, b, c, d` and a
//! query point `e` the cofactor of `e` is `orient3d(a, b, c, d) != 0`, so the decision always ends
//! after at most five exact `orient3d`s; see [`insphere_perturbed`]. The perturbation is only
//! evaluated when the exact determinant is zero.
//!
//! The perturbed points have a unique Delaunay (regular) triangulation, with every input point a
//! vertex (a point on the sphere of a tetrahedron containing it would have to be its vertex), so
//! the output is a Delaunay tetrahedralization of the input, the same tetrahedra for any insertion
//! order, and identical arrays for identical input.
//!
//! Ties in `orient3d` come only from coplanar points. Tetrahedra of the triangulation are never
//! flat; the one place a coplanar tie is decided is a point on the plane of a hull triangle
//! `a, b, c`: it conflicts with that triangle's ghost tetrahedron exactly when it lies inside the
//! (perturbed) circumcircle of `a, b, c`, which is decided, as in CGAL, by the perturbed in-sphere
//! test against the finite tetrahedron behind the hull triangle (any sphere through `a, b, c` cuts
//! their plane in that circle, and the perturbed determinant factors into the distance of the
//! fourth vertex to the plane times the perturbed in-circle determinant, so the answer does not
//! depend on that vertex).
//!
//! # Limitations
//!
//! - Duplicate points are merged: the first index is kept, later copies appear in no
//!   tetrahedron (`-0.0` and `0.0` are one value).
//! - Fewer than four affinely independent points (at most three points, or all collinear or
//!   coplanar): the result has no tetrahedra ([`TetMesh::tetrahedra`] empty), not an error.
//! - At most [`crate::delaunay::MAX_POINTS`] points.
//!
//! # References
//!
//! - J. R. Shewchuk, *Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
//!   Predicates*, Discrete & Computational Geometry 18, 1997.
//! - H. Edelsbrunner and E. P. Mucke, *Simulation of Simplicity*, ACM Transactions on Graphics 9,
//!   1990.
//! - O. Devillers and M. Teillaud, *Perturbations for Delaunay and weighted Delaunay 3D
//!   triangulations*, Computational Geometry 44, 2011.
//! - N. Amenta, S. Choi and G. Rote, *Incremental constructions con BRIO*, SoCG 2003.
//! - M. Joldes, J.-M. Muller and V. Popescu, *Tight and rigorous error bounds for basic building
//!   blocks of double-word arithmetic*, ACM Transactions on Mathematical Software 44, 2017.
//! - CGAL's `Triangulation_3` (the infinite vertex, the conflict test of infinite cells).
//!
//! ```
//! // The 8 corners of a cube are cospherical: the perturbation picks a valid tetrahedralization.
//! let mut cube = Vec::new();
//! for i in 0..8 {
//!     cube.extend([(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]);
//! }
//! let mesh = crustmesh::delaunay3d::delaunay3d(&cube)?;
//! crustmesh::delaunay3d::check(&cube, &mesh).unwrap();
//! assert_eq!(mesh.hull().len(), 12 * 3); // two triangles per square face
//! # Ok::<(), crustmesh::Error>(())
//! ```

use crate::error::{Error, Result};

pub mod incremental;
/// The power test, now in the kernel (this path is kept).
pub use crate::kernel::power;
pub use incremental::{Delaunay3d, Location};

/// The face opposite vertex `k` of a positive tetrahedron, as positions `0..4`, counter-clockwise
/// seen from outside (outward normal by the right-hand rule).
pub const FACES: [[usize; 3]; 4] = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]];

/// A tetrahedralization: the input's coordinates, tetrahedra (four vertex ids each, positively
/// oriented, see the [module documentation](self)), and their adjacency.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TetMesh {
    /// x, y, z per point: a copy of the input (merged duplicates included, unused).
    pub vertices: Vec<f64>,
    /// Four vertex ids per tetrahedron, positively oriented.
    pub tetrahedra: Vec<u32>,
    /// Four entries per tetrahedron: entry `4 t + k` is the tetrahedron across the face opposite
    /// vertex `k` of tetrahedron `t`, or `-1` when that face is on the hull.
    pub neighbors: Vec<i32>,
}

impl TetMesh {
    /// Number of tetrahedra.
    pub fn len(&self) -> usize {
        self.tetrahedra.len() / 4
    }

    /// Whether there are no tetrahedra.
    pub fn is_empty(&self) -> bool {
        self.tetrahedra.is_empty()
    }

    /// The boundary triangles (three vertex ids each), counter-clockwise seen from outside (outward
    /// normals by the right-hand rule), in the order of their tetrahedra and faces.
    pub fn hull(&self) -> Vec<u32> {
        let mut out = Vec::new();
        for (t, tet) in self.tetrahedra.chunks_exact(4).enumerate() {
            for (k, face) in FACES.iter().enumerate() {
                if self.neighbors.get(4 * t + k) == Some(&-1) {
                    out.extend(face.iter().map(|&j| tet[j]));
                }
            }
        }
        out
    }

    /// The circumcentres of the tetrahedra (the Voronoi vertices), x, y, z per tetrahedron. A
    /// construction in floating point, not a decision: nearly flat tetrahedra (slivers) have far,
    /// imprecise centres.
    pub fn circumcenters(&self) -> Vec<f64> {
        let p = |i: u32| {
            let i = i as usize * 3;
            match self.vertices.get(i..i + 3) {
                Some(s) => [s[0], s[1], s[2]],
                None => [f64::NAN; 3],
            }
        };
        let mut out = Vec::with_capacity(self.tetrahedra.len() / 4 * 3);
        for tet in self.tetrahedra.chunks_exact(4) {
            out.extend(circumcenter(p(tet[0]), p(tet[1]), p(tet[2]), p(tet[3])));
        }
        out
    }
}

pub use crate::kernel::geometry::circumcenter_3d as circumcenter;
pub use crate::kernel::predicates::{insphere, insphere_perturbed, orient3d};
pub(crate) use crate::kernel::predicates::{insphere_sign, orient3d_sign, sos_insphere};

/// The ghost vertex (the point at infinity).
const INF: u32 = u32::MAX;
/// No tetrahedron.
const NONE: u32 = u32::MAX;
/// The first vertex slot of a freed tetrahedron.
const DEAD: u32 = u32::MAX - 1;

/// Validates `coords` (argument `coords`: length a multiple of 3, finite, within the exact range,
/// at most [`crate::delaunay::MAX_POINTS`] points) and returns its Delaunay tetrahedralization. See
/// the [module documentation](self) for the guarantees: exact, every distinct point a vertex,
/// duplicates merged (first index kept), no tetrahedra for fewer than four affinely independent
/// points, deterministic.
///
/// ```
/// let coords = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.2, 0.2, 0.2];
/// let mesh = crustmesh::delaunay3d::delaunay3d(&coords)?;
/// assert_eq!(mesh.len(), 4);
/// assert_eq!(mesh.hull().len(), 4 * 3);
/// # Ok::<(), crustmesh::Error>(())
/// ```
pub fn delaunay3d(coords: &[f64]) -> Result<TetMesh> {
    let (_, tri) = batch(coords)?;
    Ok(tri.into_mesh(coords.to_vec()))
}

/// Validates `coords` (as [`delaunay3d`]) and builds the tetrahedralization of its distinct points
/// in BRIO order; returns the points and the builder.
fn batch(coords: &[f64]) -> Result<(Vec<[f64; 3]>, Builder)> {
    crate::kernel::predicates::check_coords("coords", coords, 3)?;
    let n = coords.len() / 3;
    if n > crate::delaunay::MAX_POINTS {
        return Err(Error::TooManyPoints { count: n, limit: crate::delaunay::MAX_POINTS });
    }
    let pts: Vec<[f64; 3]> = coords.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    let distinct = distinct_points(&pts);
    let order = crate::kernel::order::brio_order_3d(&pts, &distinct);
    // Internally the points are renumbered in insertion order (neighbours in space are neighbours in
    // memory); `orig` maps back, for the output and for the perturbation, which ranks input indices.
    let internal: Vec<[f64; 3]> = order.iter().map(|&i| pts[i as usize]).collect();
    let mut tri = Builder::new(internal, order);
    let sequence: Vec<u32> = (0..tri.pts.len() as u32).collect();
    tri.build(&sequence)?;
    Ok((pts, tri))
}

/// The indices of the distinct points (the first of each group of equal points), ascending.
fn distinct_points(pts: &[[f64; 3]]) -> Vec<u32> {
    let mut idx: Vec<u32> = (0..pts.len() as u32).collect();
    let cmp = |a: &u32, b: &u32| {
        let (p, q) = (pts[*a as usize], pts[*b as usize]);
        // Finite values: partial_cmp is total here, and -0.0 equals 0.0.
        p[0].partial_cmp(&q[0])
            .unwrap_or(core::cmp::Ordering::Equal)
            .then(p[1].partial_cmp(&q[1]).unwrap_or(core::cmp::Ordering::Equal))
            .then(p[2].partial_cmp(&q[2]).unwrap_or(core::cmp::Ordering::Equal))
            .then(a.cmp(b))
    };
    idx.sort_unstable_by(cmp);
    let mut keep = Vec::with_capacity(idx.len());
    let mut last: Option<[f64; 3]> = None;
    for i in idx {
        let p = pts[i as usize];
        if last != Some(p) {
            keep.push(i);
            last = Some(p);
        }
    }
    keep.sort_unstable();
    keep
}

/// The incremental construction: tetrahedra (finite and ghost) in slots, with a free list.
///
/// A ghost tetrahedron has the ghost vertex [`INF`] in its last position (the first tetrahedron's
/// ghosts are made so, and a new tetrahedron copies a cavity tetrahedron with one vertex replaced
/// by the new point, which keeps the position of `INF` or removes it). Adjacency is stored with the
/// face index on the other side: `tets[t].n[k] = 4 s + j` when face `k` of `t` is face `j` of `s`.
/// One slot: four vertex ids and four encoded neighbours, one 32-byte record (half a cache line).
#[derive(Clone, Copy)]
#[repr(C, align(32))]
struct Tet {
    v: [u32; 4],
    n: [u32; 4],
}

struct Builder {
    pts: Vec<[f64; 3]>,
    /// The input index of each (internal) point id.
    orig: Vec<u32>,
    tets: Vec<Tet>,
    /// Per slot, a stamp: `3 s` in the cavity of insertion `s`, `3 s + 1` tested and not in
    /// conflict, `3 s + 2` created by it.
    mark: Vec<u32>,
    free: Vec<u32>,
    stamp: u32,
    last: u32,
    rotate: u32,
    // Scratch buffers of one insertion.
    stack: Vec<u32>,
    cavity: Vec<u32>,
    /// (cavity tetrahedron, its face on the boundary, the encoded face of the outside neighbour)
    boundary: Vec<(u32, u8, u32)>,
    /// Open-addressing table of the edges of the cavity boundary: (edge key, encoded face of the
    /// new tetrahedron waiting for its neighbour, insertion stamp); a power-of-two length.
    edges: Vec<(u64, u32, u32)>,
    first_created: u32,
}

fn internal(message: &str) -> Error {
    Error::InvalidArgument {
        argument: "coords",
        message: format!("internal error of the 3D Delaunay kernel: {message}"),
    }
}

/// The vertex positions of the edge shared by faces `j` and `k` (`j != k`) of a tetrahedron.
const EDGE_OF_FACES: [[(u8, u8); 4]; 4] = {
    let mut t = [[(0u8, 0u8); 4]; 4];
    let mut j = 0;
    while j < 4 {
        let mut k = 0;
        while k < 4 {
            if j != k {
                let mut e = [0u8; 2];
                let mut m = 0;
                let mut i = 0;
                while i < 4 {
                    if i != j && i != k {
                        e[m] = i as u8;
                        m += 1;
                    }
                    i += 1;
                }
                t[j][k] = (e[0], e[1]);
            }
            k += 1;
        }
        j += 1;
    }
    t
};

impl Builder {
    fn new(pts: Vec<[f64; 3]>, orig: Vec<u32>) -> Self {
        Builder {
            pts,
            orig,
            tets: Vec::new(),
            mark: Vec::new(),
            free: Vec::new(),
            stamp: 0,
            last: 0,
            rotate: 0,
            stack: Vec::new(),
            cavity: Vec::new(),
            boundary: Vec::new(),
            edges: Vec::new(),
            first_created: NONE,
        }
    }

    #[inline(always)]
    fn p(&self, v: u32) -> [f64; 3] {
        self.pts[v as usize]
    }

    #[inline(always)]
    fn is_ghost(&self, t: u32) -> bool {
        self.tets[t as usize].v[3] == INF
    }

    #[inline]
    fn alloc(&mut self, v: [u32; 4]) -> u32 {
        if let Some(t) = self.free.pop() {
            self.tets[t as usize] = Tet { v, n: [NONE; 4] };
            t
        } else {
            self.tets.push(Tet { v, n: [NONE; 4] });
            self.mark.push(0);
            (self.tets.len() - 1) as u32
        }
    }

    fn build(&mut self, order: &[u32]) -> Result<()> {
        let Some((first, rest)) = self.initial_simplex(order) else {
            return Ok(());
        };
        self.start(first);
        self.tets.reserve(rest.len() * 7);
        self.mark.reserve(rest.len() * 7);
        for p in rest {
            self.insert(p)?;
        }
        Ok(())
    }

    /// Four affinely independent points, the first ones met along `order`, and the others in order.
    fn initial_simplex(&self, order: &[u32]) -> Option<([u32; 4], Vec<u32>)> {
        let &a = order.first()?;
        let &b = order.get(1)?;
        let (pa, pb) = (self.p(a), self.p(b));
        let collinear = |q: [f64; 3]| {
            let o = |i: usize, j: usize| {
                robust::orient2d(
                    robust::Coord { x: pa[i], y: pa[j] },
                    robust::Coord { x: pb[i], y: pb[j] },
                    robust::Coord { x: q[i], y: q[j] },
                )
            };
            o(0, 1) == 0.0 && o(1, 2) == 0.0 && o(0, 2) == 0.0
        };
        let ic = order.iter().skip(2).position(|&c| !collinear(self.p(c)))? + 2;
        let c = order[ic];
        let pc = self.p(c);
        let id = order.iter().skip(ic + 1).position(|&d| orient3d(pa, pb, pc, self.p(d)) != 0.0)? + ic + 1;
        let d = order[id];
        let rest = order.iter().enumerate().filter(|&(k, _)| k > 1 && k != ic && k != id).map(|(_, &v)| v).collect();
        Some(([a, b, c, d], rest))
    }

    /// The first tetrahedron and its four ghosts.
    fn start(&mut self, [a, b, c, d]: [u32; 4]) {
        let v = if orient3d(self.p(a), self.p(b), self.p(c), self.p(d)) > 0.0 { [a, b, c, d] } else { [b, a, c, d] };
        let t = self.alloc(v);
        let mut all = vec![t];
        for face in FACES.iter() {
            all.push(self.alloc([v[face[0]], v[face[1]], v[face[2]], INF]));
        }
        // Link every pair of the five that shares a face.
        for &g in &all {
            for j in 0..4 {
                let gv = self.tets[g as usize].v;
                let face: Vec<u32> = (0..4).filter(|&i| i != j).map(|i| gv[i]).collect();
                for &h in &all {
                    let hv = self.tets[h as usize].v;
                    if h != g && face.iter().all(|x| hv.contains(x)) {
                        let i = (0..4).find(|&i| !face.contains(&hv[i])).unwrap_or(0);
                        self.tets[g as usize].n[j] = 4 * h + i as u32;
                    }
                }
            }
        }
        self.last = t;
    }

    /// Whether the query `p` conflicts with the (live) tetrahedron `t`.
    #[inline]
    fn conflict(&self, t: u32, p: u32) -> bool {
        let v = self.tets[t as usize].v;
        if v[3] == INF {
            let o = orient3d_sign(self.p(v[0]), self.p(v[1]), self.p(v[2]), self.p(p));
            if o != 0.0 {
                return o > 0.0;
            }
            // On the plane of the hull triangle: inside its circumcircle, decided by the finite
            // tetrahedron behind it (module documentation).
            return self.conflict_finite(self.tets[t as usize].n[3] >> 2, p);
        }
        self.conflict_finite(t, p)
    }

    #[inline(always)]
    fn conflict_finite(&self, t: u32, p: u32) -> bool {
        self.in_sphere(t, self.p(p), self.orig[p as usize])
    }

    /// Whether the point `q`, ranked `rank` by the symbolic perturbation, is inside the
    /// circumsphere of the finite tetrahedron `t` (exact, ties broken by the perturbation).
    #[inline(always)]
    fn in_sphere(&self, t: u32, q: [f64; 3], rank: u32) -> bool {
        let v = self.tets[t as usize].v;
        let pts = [self.p(v[0]), self.p(v[1]), self.p(v[2]), self.p(v[3]), q];
        let s = insphere_sign(pts[0], pts[1], pts[2], pts[3], pts[4]);
        if s != 0.0 {
            return s > 0.0;
        }
        let o = |x: u32| self.orig[x as usize];
        sos_insphere(pts, [o(v[0]), o(v[1]), o(v[2]), o(v[3]), rank])
    }

    /// A tetrahedron in conflict with `p`: a finite one containing it, or a ghost whose hull
    /// triangle it sees.
    fn locate(&mut self, p: u32) -> Result<u32> {
        let mut t = self.last;
        if self.tets[t as usize].v[0] == DEAD {
            t = (0..self.tets.len() as u32)
                .find(|&s| self.tets[s as usize].v[0] != DEAD)
                .ok_or_else(|| internal("no tetrahedron"))?;
        }
        let mut rotate = self.rotate;
        let found = self.walk(t, self.p(p), &mut rotate);
        self.rotate = rotate;
        if let Some(t) = found {
            return Ok(t);
        }
        // Unreachable for a Delaunay triangulation (no visibility cycles); a linear scan anyway.
        (0..self.tets.len() as u32)
            .find(|&s| self.tets[s as usize].v[0] != DEAD && self.conflict(s, p))
            .ok_or_else(|| internal("point location failed"))
    }

    /// The visibility walk towards `p` from the live slot `t`: the slot of a finite tetrahedron
    /// whose closure contains `p`, or of a ghost whose hull triangle `p` is strictly beyond (exact
    /// `orient3d`). Each step tries the faces from a rotating start (`rotate`, carried from walk to
    /// walk), so that no visibility cycle can trap it; `None` after more steps than there are
    /// slots (unreachable for a Delaunay triangulation).
    #[inline(always)]
    fn walk(&self, mut t: u32, p: [f64; 3], rotate: &mut u32) -> Option<u32> {
        if self.is_ghost(t) {
            t = self.tets[t as usize].n[3] >> 2;
        }
        let mut prev = NONE;
        let mut r = *rotate;
        let limit = self.tets.len() + 16;
        'walk: for _ in 0..limit {
            let v = self.tets[t as usize].v;
            let q = [self.p(v[0]), self.p(v[1]), self.p(v[2]), self.p(v[3])];
            r = r.wrapping_add(1);
            for i in 0..4 {
                let k = (r as usize + i) & 3;
                let nb = self.tets[t as usize].n[k] >> 2;
                if nb == prev {
                    continue;
                }
                let mut w = q;
                w[k] = p;
                if orient3d_sign(w[0], w[1], w[2], w[3]) < 0.0 {
                    if self.is_ghost(nb) {
                        *rotate = r;
                        return Some(nb);
                    }
                    prev = t;
                    t = nb;
                    continue 'walk;
                }
            }
            *rotate = r;
            return Some(t);
        }
        *rotate = r;
        None
    }

    fn insert(&mut self, p: u32) -> Result<()> {
        let seed = self.locate(p)?;
        self.stamp = self.stamp.wrapping_add(1);
        let base = self.stamp.wrapping_mul(3);
        let (in_cavity, outside, created_mark) = (base, base.wrapping_add(1), base.wrapping_add(2));
        self.stack.clear();
        self.cavity.clear();
        self.boundary.clear();
        self.mark[seed as usize] = in_cavity;
        self.stack.push(seed);
        while let Some(c) = self.stack.pop() {
            self.cavity.push(c);
            let cn = self.tets[c as usize].n;
            for (k, &code) in cn.iter().enumerate() {
                let nb = code >> 2;
                let m = self.mark[nb as usize];
                if m == in_cavity {
                    continue;
                }
                if m != outside && self.conflict(nb, p) {
                    self.mark[nb as usize] = in_cavity;
                    self.stack.push(nb);
                } else {
                    self.mark[nb as usize] = outside;
                    self.boundary.push((c, k as u8, code));
                }
            }
        }
        // The edge table: at most 3/2 entries per boundary face live at once; keep it under 40% full.
        let want = (4 * self.boundary.len()).next_power_of_two().max(64);
        if self.edges.len() < want {
            self.edges = vec![(0, 0, 0); want];
        }
        let mask = self.edges.len() - 1;
        let bits = self.edges.len().trailing_zeros();
        let stamp = self.stamp;
        // Cone the boundary to p; new-to-new adjacency through the boundary edges (each in exactly
        // two boundary triangles, so in exactly two new tetrahedra).
        self.first_created = NONE;
        let mut any_created = NONE;
        let mut matched = 0usize;
        for bi in 0..self.boundary.len() {
            let (c, k, code) = self.boundary[bi];
            let k = k as usize;
            let mut v = self.tets[c as usize].v;
            v[k] = p;
            let t = self.alloc(v);
            self.mark[t as usize] = created_mark;
            self.tets[t as usize].n[k] = code;
            self.tets[(code >> 2) as usize].n[(code & 3) as usize] = 4 * t + k as u32;
            any_created = t;
            if self.first_created == NONE && v[3] != INF {
                self.first_created = t;
            }
            for (j, edges_of_j) in EDGE_OF_FACES.iter().enumerate() {
                if j == k {
                    continue;
                }
                let (a, b) = edges_of_j[k];
                let (x, y) = (v[a as usize], v[b as usize]);
                let key = if x < y { (u64::from(x) << 32) | u64::from(y) } else { (u64::from(y) << 32) | u64::from(x) };
                let mut h = (key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - bits)) as usize;
                loop {
                    let e = self.edges[h];
                    if e.2 != stamp {
                        self.edges[h] = (key, 4 * t + j as u32, stamp);
                        break;
                    }
                    if e.0 == key {
                        let other = e.1;
                        if other == NONE {
                            return Err(internal("an edge in more than two new tetrahedra"));
                        }
                        matched += 1;
                        self.tets[t as usize].n[j] = other;
                        self.tets[(other >> 2) as usize].n[(other & 3) as usize] = 4 * t + j as u32;
                        // Each edge is met exactly twice: the entry is done.
                        self.edges[h].1 = NONE;
                        break;
                    }
                    h = (h + 1) & mask;
                }
            }
        }
        if any_created == NONE {
            return Err(internal("empty cavity"));
        }
        if 2 * matched != 3 * self.boundary.len() {
            return Err(internal("the cavity boundary is not closed"));
        }
        if self.first_created == NONE {
            self.first_created = any_created;
        }
        for ci in 0..self.cavity.len() {
            let c = self.cavity[ci];
            self.tets[c as usize].v[0] = DEAD;
            self.free.push(c);
        }
        self.last = self.first_created;
        Ok(())
    }

    fn into_mesh(self, vertices: Vec<f64>) -> TetMesh {
        let (tetrahedra, neighbors) = self.finite_tetrahedra();
        TetMesh { vertices, tetrahedra, neighbors }
    }

    /// The finite tetrahedra (input ids) in slot order and their adjacency (`-1` across the hull),
    /// as [`TetMesh`] has them.
    fn finite_tetrahedra(&self) -> (Vec<u32>, Vec<i32>) {
        let mut id = vec![-1i32; self.tets.len()];
        let mut count = 0i32;
        for (t, tet) in self.tets.iter().enumerate() {
            if tet.v[0] != DEAD && tet.v[3] != INF {
                id[t] = count;
                count += 1;
            }
        }
        let mut tetrahedra = Vec::with_capacity(4 * count as usize);
        let mut neighbors = Vec::with_capacity(4 * count as usize);
        for (t, tet) in self.tets.iter().enumerate() {
            if id[t] >= 0 {
                tetrahedra.extend(tet.v.iter().map(|&x| self.orig[x as usize]));
                neighbors.extend(tet.n.iter().map(|&nb| id[(nb >> 2) as usize]));
            }
        }
        (tetrahedra, neighbors)
    }
}

/// Checks a tetrahedralization of `coords` exactly; `Err` describes the first violation found.
///
/// - the arrays: lengths, vertex ids in range and distinct per tetrahedron;
/// - every tetrahedron positively oriented (exact [`orient3d`]);
/// - neighbour symmetry: the neighbour across face `k` has this tetrahedron as a neighbour across
///   the same three vertices;
/// - empty spheres: across each interior face, the neighbour's opposite vertex is not strictly
///   inside the circumsphere (exact [`insphere`], ties allowed), the local Delaunay property;
/// - the hull: each hull edge in exactly two hull triangles, once in each direction, and locally
///   convex (so the local property implies the global one);
/// - every distinct input point is a vertex (when there are tetrahedra; when there are none, the
///   points must be coplanar).
pub fn check(coords: &[f64], mesh: &TetMesh) -> core::result::Result<(), String> {
    if coords.len() % 3 != 0 {
        return Err(format!("coords: length {} is not a multiple of 3", coords.len()));
    }
    let n = coords.len() / 3;
    let p = |i: u32| {
        let i = i as usize * 3;
        [coords[i], coords[i + 1], coords[i + 2]]
    };
    let tets = &mesh.tetrahedra;
    if tets.len() % 4 != 0 {
        return Err(format!("tetrahedra: length {} is not a multiple of 4", tets.len()));
    }
    if mesh.neighbors.len() != tets.len() {
        return Err(format!("neighbors: length {} differs from tetrahedra's {}", mesh.neighbors.len(), tets.len()));
    }
    let m = tets.len() / 4;
    let pts: Vec<[f64; 3]> = coords.chunks_exact(3).map(|q| [q[0], q[1], q[2]]).collect();
    let distinct = distinct_points(&pts);
    if m == 0 {
        // Empty: only allowed for inputs without four affinely independent points.
        let orig = (0..pts.len() as u32).collect();
        let b = Builder::new(pts, orig);
        return match b.initial_simplex(&distinct) {
            None => Ok(()),
            Some(s) => Err(format!("no tetrahedra, but points {s:?} are affinely independent")),
        };
    }
    for (t, tet) in tets.chunks_exact(4).enumerate() {
        for (k, &v) in tet.iter().enumerate() {
            if v as usize >= n {
                return Err(format!("tetrahedron {t}: vertex {v} out of range"));
            }
            if tet[..k].contains(&v) {
                return Err(format!("tetrahedron {t}: vertex {v} repeated"));
            }
        }
        if orient3d(p(tet[0]), p(tet[1]), p(tet[2]), p(tet[3])) <= 0.0 {
            return Err(format!("tetrahedron {t} {tet:?} is not positively oriented"));
        }
    }
    let face_of = |t: usize, k: usize| {
        let mut f = [0u32; 3];
        let mut i = 0;
        for (j, &v) in tets[4 * t..4 * t + 4].iter().enumerate() {
            if j != k {
                f[i] = v;
                i += 1;
            }
        }
        f.sort_unstable();
        f
    };
    let mut hull_edges: Vec<(u32, u32)> = Vec::new();
    for t in 0..m {
        for (k, face) in FACES.iter().enumerate() {
            let nb = mesh.neighbors[4 * t + k];
            if nb == -1 {
                let tet = &tets[4 * t..4 * t + 4];
                let f = face.map(|j| tet[j]);
                for e in 0..3 {
                    hull_edges.push((f[e], f[(e + 1) % 3]));
                }
                continue;
            }
            if nb < 0 || nb as usize >= m {
                return Err(format!("tetrahedron {t}: neighbor {nb} across face {k} out of range"));
            }
            let nb = nb as usize;
            let Some(j) = (0..4).find(|&j| mesh.neighbors[4 * nb + j] == t as i32) else {
                return Err(format!("tetrahedron {t}: neighbor {nb} does not point back"));
            };
            if face_of(t, k) != face_of(nb, j) {
                return Err(format!("tetrahedra {t} and {nb}: shared faces differ"));
            }
            let tet = &tets[4 * t..4 * t + 4];
            let apex = tets[4 * nb + j];
            if insphere(p(tet[0]), p(tet[1]), p(tet[2]), p(tet[3]), p(apex)) > 0.0 {
                return Err(format!(
                    "tetrahedron {t} {tet:?}: vertex {apex} of neighbor {nb} is inside its circumsphere"
                ));
            }
        }
    }
    // Closed, consistently oriented, convex hull.
    let mut directed = hull_edges.clone();
    directed.sort_unstable();
    for w in directed.windows(2) {
        if w[0] == w[1] {
            return Err(format!("hull edge {:?} appears twice in the same direction", w[0]));
        }
    }
    for &(a, b) in &hull_edges {
        if directed.binary_search(&(b, a)).is_err() {
            return Err(format!("hull edge ({a}, {b}) has no opposite edge: the hull is not closed"));
        }
    }
    let hull = mesh.hull();
    let mut third: Vec<((u32, u32), u32)> = Vec::with_capacity(hull.len());
    for f in hull.chunks_exact(3) {
        for e in 0..3 {
            third.push(((f[e], f[(e + 1) % 3]), f[(e + 2) % 3]));
        }
    }
    third.sort_unstable();
    for f in hull.chunks_exact(3) {
        for e in 0..3 {
            let (a, b) = (f[e], f[(e + 1) % 3]);
            if let Ok(i) = third.binary_search_by(|x| x.0.cmp(&(b, a))) {
                let q = third[i].1;
                if orient3d(p(f[0]), p(f[1]), p(f[2]), p(q)) > 0.0 {
                    return Err(format!("hull is not convex at edge ({a}, {b})"));
                }
            }
        }
    }
    // Every distinct point used.
    let mut used = vec![false; n];
    for &v in tets {
        used[v as usize] = true;
    }
    for &i in &distinct {
        if !used[i as usize] {
            return Err(format!("point {i} is not a vertex"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perturbation_is_symmetric_across_a_face() {
        // Two tetrahedra sharing a face, cospherical apexes: exactly one of them "sees" the other
        // apex inside, and the answer is the same from both sides.
        let cube: Vec<[f64; 3]> =
            (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
        let mut tested = 0;
        for a in 0..8u32 {
            for b in 0..8u32 {
                for c in 0..8u32 {
                    for d in 0..8u32 {
                        for e in 0..8u32 {
                            let ids = [a, b, c, d, e];
                            if (0..5).any(|i| (0..i).any(|j| ids[i] == ids[j])) {
                                continue;
                            }
                            let q = ids.map(|i| cube[i as usize]);
                            if orient3d(q[0], q[1], q[2], q[3]) <= 0.0 || orient3d(q[0], q[2], q[1], q[4]) <= 0.0 {
                                continue;
                            }
                            let one = insphere_perturbed(q, ids);
                            let other = insphere_perturbed([q[0], q[2], q[1], q[4], q[3]], [a, c, b, e, d]);
                            assert_eq!(one, other);
                            // Even permutations of the tetrahedron do not change the answer.
                            let rot = insphere_perturbed([q[1], q[2], q[0], q[3], q[4]], [b, c, a, d, e]);
                            assert_eq!(one, rot);
                            tested += 1;
                        }
                    }
                }
            }
        }
        assert!(tested > 100);
    }

    /// xorshift64*, for reproducible test points.
    fn rng(state: &mut u64) -> f64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn on_sphere(state: &mut u64, centre: [f64; 3], r: f64) -> [f64; 3] {
        let z = 2.0 * rng(state) - 1.0;
        let t = core::f64::consts::TAU * rng(state);
        let s = (1.0 - z * z).sqrt();
        [centre[0] + r * s * t.cos(), centre[1] + r * s * t.sin(), centre[2] + r * z]
    }

    #[test]
    fn samples_of_surfaces_are_exact_delaunay() {
        // Points on a sphere and on a thin spherical shell: nearly every in-sphere test is decided by
        // the double-word stage; the checker uses the exact `robust` predicates.
        let mut state = 0x1234_5678u64;
        let mut coords = Vec::new();
        for _ in 0..3000 {
            coords.extend(on_sphere(&mut state, [0.5, 0.25, -2.0], 3.0));
        }
        let mesh = delaunay3d(&coords).unwrap();
        check(&coords, &mesh).unwrap();
        assert_eq!(mesh, delaunay3d(&coords).unwrap());
        let mut shell = Vec::new();
        for i in 0..3000 {
            shell.extend(on_sphere(&mut state, [0.0; 3], 1.0 + 1e-12 * (i % 3) as f64));
        }
        let mesh = delaunay3d(&shell).unwrap();
        check(&shell, &mesh).unwrap();
    }
}
