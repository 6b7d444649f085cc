//! The 2D mesh every meshing function returns (`Mesh2D`, README.md), and its quality statistics
//! (`MeshStats`).

use crate::{Error, Result};

/// A triangle mesh of a planar domain.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh2D {
    /// x, y per vertex: the input vertices first (with their input ids), then Steiner points.
    pub vertices: Vec<f64>,
    /// Three vertex ids per triangle, counter-clockwise (y up).
    pub triangles: Vec<u32>,
    /// Mesh edges lying on input segments, pairs of vertex ids.
    pub segments: Vec<u32>,
    /// For each mesh segment, the input segment (its index in the input) it lies on.
    pub segment_sources: Vec<u32>,
    /// The region attribute of each triangle (0 where no region seed reached).
    pub triangle_attributes: Vec<f64>,
    /// What the meshing did and the quality reached.
    pub stats: MeshStats,
}

/// Why a triangle misses the quality bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub enum Unfixed {
    /// Its shortest edge joins two split points on two input segments that share an endpoint, at
    /// the same distance from it (within 0.1%: the concentric shells put them on one circle).
    /// Splitting it would only start a cascade of splits around that corner (Miller, Pav and
    /// Walkington; Triangle's rule), so it is left. [`MeshStats::unfixed_corners`] names the
    /// endpoint and the two segments.
    SmallInputAngle,
    /// The Steiner-point budget ran out before it was refined.
    Budget,
    /// Its Steiner point fell on an existing vertex or beyond the boundary with no segment to split
    /// (a degenerate configuration rounding creates; rare).
    NoPlace,
}

/// The corner a [`Unfixed::SmallInputAngle`] triangle is left for: the shared endpoint of two input
/// segments, and the two segments (indices into the input's segments) its shortest edge joins.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Corner {
    /// The shared endpoint (an input vertex id).
    pub apex: u32,
    /// The two input segments, one per end of the triangle's shortest edge.
    pub segments: [u32; 2],
}

/// What a meshing function did, and the quality of the result.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshStats {
    /// False when a budget ended the work before every bound was met.
    pub complete: bool,
    /// Smallest angle of any triangle, degrees.
    pub min_angle: f64,
    /// Largest angle of any triangle, degrees.
    pub max_angle: f64,
    /// Number of angles (three per triangle) in each one-degree bin, 0..180.
    pub angle_histogram: Vec<u32>,
    /// Vertices added to the input.
    pub steiner_points: usize,
    /// Triangles (ids into `triangles`) that miss the angle bound, and why.
    pub unfixed: Vec<(u32, Unfixed)>,
    /// For each entry of `unfixed`: the corner that protects it (for [`Unfixed::SmallInputAngle`]),
    /// None for the other reasons.
    pub unfixed_corners: Vec<Option<Corner>>,
    /// Segment splits performed.
    pub segment_splits: usize,
    /// Candidates rejected because they encroached a segment (the segment was split instead).
    pub rejected: usize,
}

impl Default for MeshStats {
    fn default() -> Self {
        MeshStats {
            complete: true,
            min_angle: 0.0,
            max_angle: 0.0,
            angle_histogram: vec![0; 180],
            steiner_points: 0,
            unfixed: Vec::new(),
            unfixed_corners: Vec::new(),
            segment_splits: 0,
            rejected: 0,
        }
    }
}

impl MeshStats {
    /// `unfixed` with its corners, flat: per entry the triangle, then the corner's apex and two
    /// segments (u32::MAX three times without a corner), as the npm package reads it.
    pub fn unfixed_flat(&self) -> Vec<u32> {
        let corner = |k: usize| self.unfixed_corners.get(k).copied().flatten();
        (0..self.unfixed.len())
            .flat_map(|k| match corner(k) {
                Some(c) => [self.unfixed[k].0, c.apex, c.segments[0], c.segments[1]],
                None => [self.unfixed[k].0, u32::MAX, u32::MAX, u32::MAX],
            })
            .collect()
    }
}

/// The three angles of a triangle, degrees (NaN-free: a degenerate triangle gives 0, 0, 180).
pub fn angles(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> [f64; 3] {
    // atan2(|cross|, dot) at each corner: accurate for small angles too (the law of cosines loses
    // them to cancellation), and without square roots.
    let corner = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        let (u, v) = ([q[0] - p[0], q[1] - p[1]], [r[0] - p[0], r[1] - p[1]]);
        if (u[0] == 0.0 && u[1] == 0.0) || (v[0] == 0.0 && v[1] == 0.0) {
            return 0.0;
        }
        (u[0] * v[1] - u[1] * v[0]).abs().atan2(u[0] * v[0] + u[1] * v[1]).to_degrees()
    };
    let (x, y) = (corner(a, b, c), corner(b, c, a));
    [x, y, (180.0 - x - y).max(0.0)]
}

/// The smallest angle of a triangle, degrees.
pub fn min_angle(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let [x, y, z] = angles(a, b, c);
    x.min(y).min(z)
}

/// The squared sine of a triangle's smallest angle, without square roots or inverse cosines:
/// sin(theta_min) = 2 K / (l2 l3), twice the area over the two longer edges. Increasing in the
/// smallest angle (which is at most 60 degrees), so it orders triangles by quality.
pub fn sin2_min_angle(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    let l2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]);
    let (x, y, z) = (l2(a, b), l2(b, c), l2(c, a));
    let shortest = x.min(y).min(z);
    let product = x * y * z;
    if product == 0.0 {
        return 0.0;
    }
    // The two longer edges: the product divided by the shortest.
    d * d * shortest / product
}

/// Signed area (positive counter-clockwise).
pub fn area(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
}

impl Mesh2D {
    /// A mesh from a user's arrays (vertices, counter-clockwise triangles, segment edges), checked:
    /// coordinates finite and in the exact range, ids in range, every triangle counter-clockwise
    /// (exact `orient2d`), no edge shared by more than two triangles, every segment an edge of a
    /// triangle. The statistics are measured; region attributes are 0; the segments' input sources
    /// are unknown (`u32::MAX`).
    pub fn from_parts(vertices: Vec<f64>, triangles: Vec<u32>, segments: Vec<u32>) -> Result<Mesh2D> {
        Mesh2D::from_parts_in(vertices, triangles, segments, crate::Orientation::CounterClockwise)
    }

    /// The triangles (kept counter-clockwise) in `orientation`, three ids each
    /// ([`crate::Orientation::triangle`]).
    pub fn oriented_triangles(&self, orientation: crate::Orientation) -> Vec<u32> {
        self.triangles.chunks_exact(3).flat_map(|t| orientation.triangle([t[0], t[1], t[2]])).collect()
    }

    /// [`Mesh2D::from_parts`] for triangles given in `orientation` (Delaunator's order is
    /// [`crate::Orientation::Clockwise`]); the mesh keeps them counter-clockwise, and errors name
    /// the triangles as given.
    pub fn from_parts_in(
        vertices: Vec<f64>,
        mut triangles: Vec<u32>,
        segments: Vec<u32>,
        orientation: crate::Orientation,
    ) -> Result<Mesh2D> {
        let flip = orientation == crate::Orientation::Clockwise;
        if flip {
            for c in triangles.chunks_exact_mut(3) {
                c.swap(1, 2);
            }
        }
        crate::kernel::predicates::check_coords("vertices", &vertices, 2)?;
        if triangles.len() % 3 != 0 {
            return Err(Error::OddLength { argument: "triangles", len: triangles.len(), dim: 3 });
        }
        if segments.len() % 2 != 0 {
            return Err(Error::OddLength { argument: "segments", len: segments.len(), dim: 2 });
        }
        let n = vertices.len() / 2;
        let bad = |argument: &'static str, message: String| Err(Error::InvalidArgument { argument, message });
        for (name, ids) in [("triangles", &triangles), ("segments", &segments)] {
            if let Some(i) = ids.iter().position(|&v| v as usize >= n) {
                // The index in the caller's array: the flip above swapped slots 1 and 2.
                let given = if flip && name == "triangles" { i - i % 3 + [0, 2, 1][i % 3] } else { i };
                return bad(name, format!("id {} at index {given} is not a vertex (there are {n})", ids[i]));
            }
        }
        let p = |i: u32| [vertices[2 * i as usize], vertices[2 * i as usize + 1]];
        for (t, c) in triangles.chunks_exact(3).enumerate() {
            if crate::kernel::predicates::orient2d(p(c[0]), p(c[1]), p(c[2])) <= 0.0 {
                let (order, ids) = if flip {
                    ("Delaunator's order (counter-clockwise on a y-down screen)", [c[0], c[2], c[1]])
                } else {
                    ("counter-clockwise", [c[0], c[1], c[2]])
                };
                return bad(
                    "triangles",
                    format!("triangle {t} ({}, {}, {}) is flat or not in {order}", ids[0], ids[1], ids[2]),
                );
            }
        }
        // Each directed edge once, each undirected edge at most twice: sorted, not hashed.
        let key = |a: u32, b: u32| ((a as u64) << 32) | b as u64;
        let mut directed: Vec<u64> =
            triangles.chunks_exact(3).flat_map(|c| (0..3).map(move |k| key(c[k], c[(k + 1) % 3]))).collect();
        directed.sort_unstable();
        if let Some(w) = directed.windows(2).find(|w| w[0] == w[1]) {
            let (a, b) = ((w[0] >> 32) as u32, w[0] as u32);
            return bad("triangles", format!("edge ({a}, {b}) is used twice in one direction (triangles overlap)"));
        }
        let has_edge =
            |a: u32, b: u32| directed.binary_search(&key(a, b)).is_ok() || directed.binary_search(&key(b, a)).is_ok();
        for (s, e) in segments.chunks_exact(2).enumerate() {
            if !has_edge(e[0], e[1]) {
                return bad("segments", format!("segment {s} ({}, {}) is not an edge of a triangle", e[0], e[1]));
            }
        }
        let count = segments.len() / 2;
        let mut mesh = Mesh2D {
            vertices,
            triangle_attributes: vec![0.0; triangles.len() / 3],
            triangles,
            segments,
            segment_sources: vec![u32::MAX; count],
            stats: MeshStats::default(),
        };
        mesh.measure();
        Ok(mesh)
    }

    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.triangles.len() / 3
    }

    /// True when there are no triangles.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// Vertex `i`.
    pub fn vertex(&self, i: u32) -> [f64; 2] {
        [self.vertices[2 * i as usize], self.vertices[2 * i as usize + 1]]
    }

    /// Fills `stats` with the angles of the triangles (keeping the counters already there).
    pub fn measure(&mut self) {
        let mut histogram = vec![0u32; 180];
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for t in self.triangles.chunks_exact(3) {
            for a in angles(self.vertex(t[0]), self.vertex(t[1]), self.vertex(t[2])) {
                histogram[(a.floor() as usize).min(179)] += 1;
                lo = lo.min(a);
                hi = hi.max(a);
            }
        }
        self.stats.angle_histogram = histogram;
        self.stats.min_angle = if self.triangles.is_empty() { 0.0 } else { lo };
        self.stats.max_angle = hi;
    }

    /// Total area of the triangles.
    pub fn area(&self) -> f64 {
        self.triangles.chunks_exact(3).map(|t| area(self.vertex(t[0]), self.vertex(t[1]), self.vertex(t[2]))).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_of_known_triangles() {
        let [a, b, c] = angles([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
        assert!((a - 90.0).abs() < 1e-12 && (b - 45.0).abs() < 1e-12 && (c - 45.0).abs() < 1e-12);
        let eq = angles([0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]);
        assert!(eq.iter().all(|x| (x - 60.0).abs() < 1e-9));
        assert_eq!(min_angle([0.0, 0.0], [1.0, 0.0], [2.0, 0.0]), 0.0);
    }
}
