//! The incremental interface of the 3D Delaunay kernel: [`Delaunay3d`].
//!
//! The same kernel as [`delaunay3d`](super::delaunay3d) (its `Builder`, untouched: Bowyer-Watson
//! insertion, ghost tetrahedra, exact filtered predicates), kept alive between insertions.
//!
//! # Guarantees
//!
//! - **Ids**: the initial points keep their input indices `0..n`; each inserted point that is not
//!   a duplicate gets the next id (`n`, `n + 1`, ...); a duplicate (equal coordinates, `-0.0` equal
//!   to `0.0`) returns the id of the existing point and changes nothing.
//! - **Determinism**: the symbolic perturbation ranks points by these ids, so the tetrahedra are
//!   those of the unique perturbed Delaunay tetrahedralization: for any insertion order they equal
//!   the batch [`delaunay3d`](super::delaunay3d) of [`Delaunay3d::to_mesh`]'s vertices (as a set of
//!   tetrahedra).
//! - **Exactness**: every decision (location, conflicts, duplicates) is exact.
//!
//! # Limitations
//!
//! - While the points have no four affinely independent ones (all coplanar), there are no
//!   tetrahedra; each insertion then searches the points again for a first tetrahedron (linear
//!   time per insertion).
//! - Location walks from the last tetrahedron created: insertions close to the previous one are
//!   fast, scattered ones cost a walk across the mesh (about `n^(1/3)` steps for uniform points).
//!   For a large set known in advance, [`Delaunay3d::new`] (BRIO order) is much faster.
//! - Points are only inserted, never removed.
//! - At most [`crate::delaunay::MAX_POINTS`] points.

use std::collections::HashMap;

use super::{batch, Builder, TetMesh, DEAD, INF};
use crate::error::{Error, Result};
use crate::kernel::predicates::orient3d_sign;

/// Where a point lies in a [`Delaunay3d`] (see [`Delaunay3d::locate`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// The point is this vertex.
    Vertex(u32),
    /// A finite tetrahedron (public vertex ids, positively oriented) whose closed region contains
    /// the point (on its boundary or inside).
    Tetrahedron([u32; 4]),
    /// The point is strictly outside the convex hull.
    Outside,
    /// There are no tetrahedra yet (fewer than four affinely independent points).
    NoTetrahedra,
}

/// An incremental 3D Delaunay tetrahedralization (see the [module documentation](self)).
///
/// ```
/// use crustmesh::delaunay3d::{Delaunay3d, Location};
/// let mut dt = Delaunay3d::new(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0])?;
/// let id = dt.insert([0.2, 0.2, 0.2])?;
/// assert_eq!(id, 4);
/// assert_eq!(dt.insert([1.0, 0.0, 0.0])?, 1); // a duplicate
/// assert_eq!(dt.tetrahedra().count(), 4);
/// assert!(dt.has_edge(4, 0));
/// assert_eq!(dt.locate([5.0, 5.0, 5.0]), Location::Outside);
/// crustmesh::delaunay3d::check(&dt.to_mesh().vertices, &dt.to_mesh()).unwrap();
/// # Ok::<(), crustmesh::Error>(())
/// ```
pub struct Delaunay3d {
    /// Coordinates by public id.
    coords: Vec<[f64; 3]>,
    /// Internal (builder) id by public id; merged duplicates point to the kept copy.
    internal: Vec<u32>,
    /// Public id by exact coordinates (bit patterns, `-0.0` folded into `0.0`).
    by_coords: HashMap<[u64; 3], u32>,
    builder: Builder,
    /// Whether the first tetrahedron exists.
    started: bool,
    /// Per internal id, a slot that contained it when last seen (checked before use): the start
    /// of the walks to a vertex's star.
    hint: Vec<u32>,
}

fn key(p: [f64; 3]) -> [u64; 3] {
    // `+ 0.0` turns -0.0 into 0.0.
    p.map(|x| (x + 0.0).to_bits())
}

impl Delaunay3d {
    /// The Delaunay tetrahedralization of `coords` (x, y, z per point; argument `coords`: finite,
    /// within the exact range of [`crate::kernel::predicates`], at most [`crate::delaunay::MAX_POINTS`]
    /// points), built in the BRIO order of [`delaunay3d`](super::delaunay3d). Duplicates are merged
    /// (the first index is kept; the others are ids of the same point, in no tetrahedron).
    pub fn new(coords: &[f64]) -> Result<Self> {
        let (pts, builder) = batch(coords)?;
        let n = pts.len();
        let order = &builder.orig;
        let mut by_coords = HashMap::with_capacity(order.len());
        let mut internal = vec![u32::MAX; n];
        for (k, &i) in order.iter().enumerate() {
            internal[i as usize] = k as u32;
            by_coords.insert(key(pts[i as usize]), i);
        }
        for (i, p) in pts.iter().enumerate() {
            if internal[i] == u32::MAX {
                let kept = by_coords[&key(*p)];
                internal[i] = internal[kept as usize];
            }
        }
        let started = !builder.tets.is_empty();
        let mut dt = Delaunay3d { coords: pts, internal, by_coords, builder, started, hint: Vec::new() };
        dt.refresh_hints();
        Ok(dt)
    }

    /// Inserts the point `p` (argument `p`: finite, within the exact range) and returns its id: the
    /// next id for a new point, the existing id for a duplicate.
    pub fn insert(&mut self, p: [f64; 3]) -> Result<u32> {
        crate::kernel::predicates::check_coords("p", &p, 3)?;
        if let Some(&id) = self.by_coords.get(&key(p)) {
            return Ok(id);
        }
        let id = self.coords.len();
        if id >= crate::delaunay::MAX_POINTS {
            return Err(Error::TooManyPoints { count: id + 1, limit: crate::delaunay::MAX_POINTS });
        }
        let id = id as u32;
        let v = self.builder.pts.len() as u32;
        self.builder.pts.push(p);
        self.builder.orig.push(id);
        if self.started {
            if let Err(e) = self.builder.insert(v) {
                self.builder.pts.pop();
                self.builder.orig.pop();
                return Err(e);
            }
        } else {
            let sequence: Vec<u32> = (0..=v).collect();
            self.builder.build(&sequence)?;
            self.started = !self.builder.tets.is_empty();
        }
        self.coords.push(p);
        self.internal.push(v);
        self.by_coords.insert(key(p), id);
        let last = self.builder.last;
        let fresh = (last as usize) < self.builder.tets.len() && self.builder.tets[last as usize].v.contains(&v);
        if self.hint.len() == v as usize && fresh {
            // The new tetrahedra are the star of v; each of their vertices is in one.
            self.hint.push(self.builder.last);
            for t in self.star_slots(v, self.builder.last) {
                for x in self.builder.tets[t as usize].v {
                    if (x as usize) < self.hint.len() {
                        self.hint[x as usize] = t;
                    }
                }
            }
        } else {
            self.refresh_hints();
        }
        Ok(id)
    }

    /// Number of ids (initial points, merged duplicates included, and inserted points).
    pub fn len(&self) -> usize {
        self.coords.len()
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.coords.is_empty()
    }

    /// The coordinates of point `id`, `None` when out of range.
    pub fn vertex(&self, id: u32) -> Option<[f64; 3]> {
        self.coords.get(id as usize).copied()
    }

    /// The finite tetrahedra, four public ids each, positively oriented, in slot order.
    pub fn tetrahedra(&self) -> impl Iterator<Item = [u32; 4]> + '_ {
        let orig = &self.builder.orig;
        self.builder.tets.iter().filter(|t| t.v[0] != DEAD && t.v[3] != INF).map(move |t| t.v.map(|x| orig[x as usize]))
    }

    /// The tetrahedralization as a [`TetMesh`]: vertices by public id (merged duplicates
    /// included), tetrahedra as in [`Self::tetrahedra`], their adjacency.
    pub fn to_mesh(&self) -> TetMesh {
        let (tetrahedra, neighbors) = self.builder.finite_tetrahedra();
        TetMesh { vertices: self.coords.iter().flatten().copied().collect(), tetrahedra, neighbors }
    }

    /// A live slot to start walks from.
    fn start_slot(&self) -> Option<u32> {
        let b = &self.builder;
        if !self.started {
            return None;
        }
        let t = b.last;
        if (t as usize) < b.tets.len() && b.tets[t as usize].v[0] != DEAD {
            return Some(t);
        }
        (0..b.tets.len() as u32).find(|&s| b.tets[s as usize].v[0] != DEAD)
    }

    /// The visibility walk towards `p`: the slot of a finite tetrahedron whose closure contains
    /// `p`, or of a ghost whose hull triangle `p` is strictly beyond; from the slot `start` (when
    /// live), else from the last insertion.
    fn walk_from(&self, p: [f64; 3], start: Option<u32>) -> Option<u32> {
        let b = &self.builder;
        let live = |t: u32| (t as usize) < b.tets.len() && b.tets[t as usize].v[0] != DEAD;
        let t = match start {
            Some(t) if self.started && live(t) => t,
            _ => self.start_slot()?,
        };
        if let Some(t) = b.walk(t, p, &mut 0) {
            return Some(t);
        }
        // No visibility cycles in a Delaunay triangulation; a scan anyway.
        b.tets.iter().enumerate().find_map(|(s, tet)| {
            if tet.v[0] == DEAD || tet.v[3] == INF {
                return None;
            }
            let q = tet.v.map(|x| b.p(x));
            let inside = (0..4).all(|k| {
                let mut w = q;
                w[k] = p;
                orient3d_sign(w[0], w[1], w[2], w[3]) >= 0.0
            });
            let outside = (0..4).any(|k| {
                let nb = tet.n[k] >> 2;
                let mut w = q;
                w[k] = p;
                b.is_ghost(nb) && orient3d_sign(w[0], w[1], w[2], w[3]) < 0.0
            });
            (inside || outside).then_some(s as u32)
        })
    }

    /// Where `p` lies (exact): a vertex, a finite tetrahedron containing it, or outside the hull.
    /// Non-finite coordinates are [`Location::Outside`].
    pub fn locate(&self, p: [f64; 3]) -> Location {
        self.locate_near(p, u32::MAX)
    }

    /// One slot per internal id containing it (a scan; after builds from scratch).
    fn refresh_hints(&mut self) {
        let b = &self.builder;
        let mut hint = vec![u32::MAX; b.pts.len()];
        for (t, tet) in b.tets.iter().enumerate() {
            if tet.v[0] != DEAD {
                for x in tet.v {
                    if (x as usize) < hint.len() {
                        hint[x as usize] = t as u32;
                    }
                }
            }
        }
        self.hint = hint;
    }

    /// A live slot containing the internal vertex `ia`: its hint when still valid, else a walk.
    fn slot_of(&self, ia: u32) -> Option<u32> {
        let b = &self.builder;
        if let Some(&t) = self.hint.get(ia as usize) {
            if (t as usize) < b.tets.len() && b.tets[t as usize].v[0] != DEAD && b.tets[t as usize].v.contains(&ia) {
                return Some(t);
            }
        }
        let t0 = self.walk_from(b.p(ia), None)?;
        b.tets[t0 as usize].v.contains(&ia).then_some(t0)
    }

    /// The slots around internal vertex `ia`, from the slot `t0` containing it.
    fn star_slots(&self, ia: u32, t0: u32) -> Vec<u32> {
        let b = &self.builder;
        let mut out = vec![t0];
        // Linear membership while the star is small, a hash set beyond (stars of a few hundred
        // tetrahedra around boundary vertices).
        let mut seen: Option<std::collections::HashSet<u32>> = None;
        let mut i = 0;
        while i < out.len() {
            let t = out[i];
            i += 1;
            let tet = b.tets[t as usize];
            for k in 0..4 {
                if tet.v[k] == ia {
                    continue;
                }
                let nb = tet.n[k] >> 2;
                let new = match &mut seen {
                    Some(set) => set.insert(nb),
                    None => !out.contains(&nb),
                };
                if new {
                    out.push(nb);
                    if seen.is_none() && out.len() > 48 {
                        seen = Some(out.iter().copied().collect());
                    }
                }
            }
        }
        out
    }

    /// The slots of the tetrahedra (ghosts included) incident to the vertex of public id `a`.
    fn star(&self, a: u32) -> Vec<u32> {
        let Some(&ia) = self.internal.get(a as usize) else {
            return Vec::new();
        };
        match self.slot_of(ia) {
            Some(t0) => self.star_slots(ia, t0),
            None => Vec::new(),
        }
    }

    /// Like [`Self::locate`], walking from a tetrahedron of vertex `near` (a public id close to
    /// `p`, e.g. a vertex of the tetrahedron whose circumcentre `p` is): much shorter walks than
    /// from the last insertion when queries jump around.
    pub fn locate_near(&self, p: [f64; 3], near: u32) -> Location {
        if let Some(&id) = self.by_coords.get(&key(p)) {
            return Location::Vertex(id);
        }
        if !p.iter().all(|x| x.is_finite()) {
            return Location::Outside;
        }
        let start = self.internal.get(near as usize).and_then(|&ia| self.slot_of(ia));
        let Some(t) = self.walk_from(p, start) else {
            return Location::NoTetrahedra;
        };
        let b = &self.builder;
        let tet = b.tets[t as usize];
        if tet.v[3] == INF {
            return Location::Outside;
        }
        Location::Tetrahedron(tet.v.map(|x| b.orig[x as usize]))
    }

    /// The finite tetrahedra incident to the vertex `a` (public ids, positively oriented); empty
    /// when `a` is out of range or there are no tetrahedra. A merged duplicate id answers for the
    /// kept copy (with the kept id).
    pub fn tetrahedra_around(&self, a: u32) -> Vec<[u32; 4]> {
        let b = &self.builder;
        self.star(a)
            .into_iter()
            .filter(|&t| b.tets[t as usize].v[3] != INF)
            .map(|t| b.tets[t as usize].v.map(|x| b.orig[x as usize]))
            .collect()
    }

    /// Whether `a`-`b` (public ids) is an edge of a finite tetrahedron.
    pub fn has_edge(&self, a: u32, b: u32) -> bool {
        self.has_simplex(&[a, b])
    }

    /// Whether `a`, `b`, `c` (public ids, any order) is a face of a finite tetrahedron.
    pub fn has_face(&self, a: u32, b: u32, c: u32) -> bool {
        self.has_simplex(&[a, b, c])
    }

    /// Whether `a b c d` (public ids, any order) is a finite tetrahedron.
    pub fn has_tetrahedron(&self, t: [u32; 4]) -> bool {
        self.has_simplex(&t)
    }

    /// The finite tetrahedra (public ids, positively oriented) whose circumsphere contains `p`
    /// (exact, with the kernel's symbolic perturbation, `p` ranked after every vertex): the cavity
    /// that inserting `p` would replace, without inserting it. Empty when `p` is a vertex, is not
    /// finite, or there are no tetrahedra. It is connected, so it is found by a search from the
    /// tetrahedron containing `p` (or, outside the hull, from the hull triangles `p` sees).
    pub fn conflicts(&self, p: [f64; 3]) -> Vec<[u32; 4]> {
        self.conflicts_near(p, u32::MAX)
    }

    /// [`Self::conflicts`], walking from a tetrahedron of vertex `near` (see [`Self::locate_near`]).
    pub fn conflicts_near(&self, p: [f64; 3], near: u32) -> Vec<[u32; 4]> {
        if self.by_coords.contains_key(&key(p)) || !p.iter().all(|x| x.is_finite()) {
            return Vec::new();
        }
        let start = self.internal.get(near as usize).and_then(|&ia| self.slot_of(ia));
        let Some(seed) = self.walk_from(p, start) else {
            return Vec::new();
        };
        let b = &self.builder;
        let rank = self.coords.len() as u32;
        let conflict = |t: u32| -> bool {
            let v = b.tets[t as usize].v;
            if v[3] == INF {
                let o = orient3d_sign(b.p(v[0]), b.p(v[1]), b.p(v[2]), p);
                return o > 0.0;
            }
            b.in_sphere(t, p, rank)
        };
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![seed];
        seen.insert(seed);
        let mut out = Vec::new();
        while let Some(t) = stack.pop() {
            let tet = b.tets[t as usize];
            if tet.v[3] != INF {
                out.push(tet.v.map(|x| b.orig[x as usize]));
            }
            for k in 0..4 {
                let nb = tet.n[k] >> 2;
                if !seen.contains(&nb) && conflict(nb) {
                    seen.insert(nb);
                    stack.push(nb);
                }
            }
        }
        out
    }

    fn has_simplex(&self, ids: &[u32]) -> bool {
        let Some(inner) = ids.iter().map(|&x| self.internal.get(x as usize).copied()).collect::<Option<Vec<u32>>>()
        else {
            return false;
        };
        if (0..inner.len()).any(|i| (0..i).any(|j| inner[i] == inner[j])) {
            return false;
        }
        let bld = &self.builder;
        self.star(ids[0]).into_iter().any(|t| {
            let v = bld.tets[t as usize].v;
            v[3] != INF && inner.iter().all(|x| v.contains(x))
        })
    }
}
