//! The carved constrained Delaunay triangulation that refinement ([`crate::meshing::ruppert`]),
//! smoothing ([`crate::meshing::smoothing`]) and, through them, the structured meshes build on:
//! spade's CDT built from points in a given order (each insertion walking from the previous
//! vertex) and constraint edges (counting those spade could not add as one edge), its faces
//! labelled by flood fills that stop at constraint edges: from the outside (the hull), from hole
//! seeds, from region seeds, optionally layer by layer across the segments (the parity rule).
//!
//! Every orientation and in-circle decision is spade's, on Shewchuk's exact predicates (the
//! `robust` crate, as [`crate::kernel::predicates`]).

use crate::error::{Error, Result};
use crate::meshing::pslg::Pslg;
use spade::handles::{FixedFaceHandle, FixedVertexHandle, InnerTag};
use spade::{ConstrainedDelaunayTriangulation, Point2, PositionInTriangulation, Triangulation as _};

/// The constrained triangulation, a `u32` label per face.
pub(crate) type Cdt = ConstrainedDelaunayTriangulation<Point2<f64>, (), (), u32>;

/// An inner face of a [`Cdt`].
pub(crate) type Face = FixedFaceHandle<InnerTag>;

/// Face label: not part of the domain (outside or in a hole).
pub(crate) const OUTSIDE: u32 = 0;
/// Face label: in the domain, reached by no region seed (region k is label k + 2).
pub(crate) const DOMAIN: u32 = 1;
/// Face label: not labelled yet.
pub(crate) const UNSET: u32 = u32::MAX;

/// How the constraint edges went in.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct Constraints {
    /// Not added: the edge crosses a constraint edge added before.
    pub crossing: usize,
    /// Not added: the edge is already a constraint edge.
    pub repeated: usize,
    /// Added as a chain of more than one edge (it passes through vertices).
    pub chained: usize,
}

impl Constraints {
    /// Whether every edge went in as one new constraint edge.
    pub(crate) fn all_single(&self) -> bool {
        self.crossing == 0 && self.repeated == 0 && self.chained == 0
    }
}

/// The constrained Delaunay triangulation of `points` (inserted in the order given, vertex `k` the
/// `k`-th point, each insertion walking from the previous vertex) with the constraint edges
/// `edges` (pairs of point indices), every face [`UNSET`]. `None` when a point equals one
/// inserted before (spade merges them; the points after it are not inserted).
///
/// # Errors
/// A point spade refuses (argument `vertices`).
pub(crate) fn build(
    points: impl IntoIterator<Item = [f64; 2]>,
    edges: impl IntoIterator<Item = [usize; 2]>,
) -> Result<Option<(Cdt, Constraints)>> {
    let mut cdt = Cdt::new();
    let mut last: Option<FixedVertexHandle> = None;
    for p in points {
        let before = cdt.num_vertices();
        let p = Point2::new(p[0], p[1]);
        let h = match last {
            None => cdt.insert(p),
            Some(h) => cdt.insert_with_hint(p, h),
        }
        .map_err(|e| Error::InvalidArgument { argument: "vertices", message: format!("{e:?}") })?;
        // A point equal to one inserted before merges with it: spade returns that vertex (also
        // when it is the last one).
        if cdt.num_vertices() == before || h.index() != before {
            return Ok(None);
        }
        last = Some(h);
    }
    let mut count = Constraints::default();
    for e in edges {
        let (a, b) = (FixedVertexHandle::from_index(e[0]), FixedVertexHandle::from_index(e[1]));
        let added = cdt.try_add_constraint(a, b).len();
        if added == 0 {
            if cdt.get_edge_from_neighbors(a, b).is_some_and(|x| x.as_undirected().is_constraint_edge()) {
                count.repeated += 1;
            } else {
                count.crossing += 1;
            }
        } else if added > 1 {
            count.chained += 1;
        }
    }
    let faces: Vec<Face> = cdt.fixed_inner_faces().collect();
    for f in faces {
        *cdt.face_data_mut(f) = UNSET;
    }
    Ok(Some((cdt, count)))
}

/// Sets `label` on the faces reachable from `seeds` without crossing a constraint edge, over
/// faces labelled `unset` (a depth-first search, each face labelled when it is first met); returns
/// them in the order the search left them.
pub(crate) fn flood(cdt: &mut Cdt, seeds: Vec<Face>, label: u32, unset: u32) -> Vec<Face> {
    let mut stack = Vec::with_capacity(seeds.len());
    for f in seeds {
        if *cdt.face(f).data() == unset {
            *cdt.face_data_mut(f) = label;
            stack.push(f);
        }
    }
    let mut reached = Vec::new();
    while let Some(f) = stack.pop() {
        reached.push(f);
        let across = cdt.face(f).adjacent_edges().map(|e| {
            if e.as_undirected().is_constraint_edge() {
                None
            } else {
                e.rev().face().as_inner().map(|g| g.fix())
            }
        });
        for g in across.into_iter().flatten() {
            if *cdt.face(g).data() == unset {
                *cdt.face_data_mut(g) = label;
                stack.push(g);
            }
        }
    }
    reached
}

/// The inner face containing a point (None outside the convex hull); the walk starts at `hint`.
pub(crate) fn face_at(cdt: &Cdt, p: [f64; 2], hint: FixedVertexHandle) -> Option<Face> {
    match cdt.locate_with_hint(Point2::new(p[0], p[1]), hint) {
        PositionInTriangulation::OnFace(f) => Some(f),
        PositionInTriangulation::OnEdge(e) => {
            let e = cdt.directed_edge(e);
            e.face().as_inner().or_else(|| e.rev().face().as_inner()).map(|f| f.fix())
        }
        PositionInTriangulation::OnVertex(v) => {
            cdt.vertex(v).out_edges().find_map(|e| e.face().as_inner()).map(|f| f.fix())
        }
        _ => None,
    }
}

/// Labels every face: [`OUTSIDE`] outside the segments and in holes, region `k`'s seed's faces
/// `k + 2`, the rest [`DOMAIN`]. With `parity` the domain is what lies inside an odd number of
/// segment loops (earcut's rule for polygons with holes; hole seeds are then not needed).
/// Seeds are located by walks from `hint`.
///
/// # Errors
/// Collinear vertices (no face), a hole or region seed outside the domain, no face left in the
/// domain.
pub(crate) fn carve(cdt: &mut Cdt, seeds: &Pslg, parity: bool, hint: FixedVertexHandle) -> Result<()> {
    let faces: Vec<Face> = cdt.fixed_inner_faces().collect();
    if cdt.num_vertices() == 0 {
        // Empty input, an empty mesh (as Delaunator).
        return Ok(());
    }
    if faces.is_empty() {
        return Err(Error::InvalidArgument {
            argument: "pslg",
            message: "the vertices are collinear: the domain has no area".into(),
        });
    }
    for &f in &faces {
        *cdt.face_data_mut(f) = UNSET;
    }
    // The faces beside the hull edges that are (or are not) segments.
    let beside_hull = |cdt: &Cdt, segments: bool| -> Vec<Face> {
        let mut out = Vec::new();
        for e in cdt.convex_hull() {
            if e.as_undirected().is_constraint_edge() == segments {
                if let Some(f) = e.face().as_inner().or_else(|| e.rev().face().as_inner()) {
                    out.push(f.fix());
                }
            }
        }
        out
    };
    // From the outside: every face across a non-segment hull edge.
    let outer = beside_hull(cdt, false);
    let layer = flood(cdt, outer, OUTSIDE, UNSET);
    if parity {
        // Layer by layer across the segments: odd layers are the domain, even ones holes.
        // The first layer: across a segment from the outside, or at a segment on the hull.
        let across = |cdt: &Cdt, from: &[Face]| -> Vec<Face> {
            let mut out = Vec::new();
            for &f in from {
                for e in cdt.face(f).adjacent_edges() {
                    if e.as_undirected().is_constraint_edge() {
                        if let Some(g) = e.rev().face().as_inner() {
                            if *g.data() == UNSET {
                                out.push(g.fix());
                            }
                        }
                    }
                }
            }
            out
        };
        let mut frontier = across(cdt, &layer);
        frontier.extend(beside_hull(cdt, true));
        let mut depth = 1;
        while !frontier.is_empty() {
            let label = if depth % 2 == 1 { DOMAIN } else { OUTSIDE };
            let mut reached = Vec::new();
            for g in frontier {
                reached.extend(flood(cdt, vec![g], label, UNSET));
            }
            frontier = across(cdt, &reached);
            depth += 1;
        }
    }
    // Holes.
    for (k, h) in seeds.holes.chunks_exact(2).enumerate() {
        let f = face_at(cdt, [h[0], h[1]], hint).filter(|&f| *cdt.face(f).data() != OUTSIDE).ok_or_else(|| {
            Error::InvalidArgument {
                argument: "holes",
                message: format!("hole {k} at ({}, {}) is outside the domain", h[0], h[1]),
            }
        })?;
        flood(cdt, vec![f], OUTSIDE, UNSET);
    }
    // Regions, the last seed first: where two seeds share a region the last one wins (as in
    // Triangle).
    for (k, r) in seeds.regions.chunks_exact(4).enumerate().rev() {
        let f = face_at(cdt, [r[0], r[1]], hint).filter(|&f| *cdt.face(f).data() != OUTSIDE).ok_or_else(|| {
            Error::InvalidArgument {
                argument: "regions",
                message: format!("region {k} at ({}, {}) is outside the domain", r[0], r[1]),
            }
        })?;
        flood(cdt, vec![f], k as u32 + 2, UNSET);
    }
    let mut any = false;
    for &f in &faces {
        let d = cdt.face_data_mut(f);
        if *d == UNSET {
            *d = DOMAIN;
        }
        any |= *d != OUTSIDE;
    }
    if !any {
        return Err(Error::InvalidArgument {
            argument: "pslg",
            message: "the segments enclose no area (every triangle is outside or in a hole)".into(),
        });
    }
    Ok(())
}
