//! The 2D mesh every meshing function returns (API.md's `Mesh2D`), and its quality statistics
//! (`MeshStats`).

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
pub enum Unfixed {
    /// Its smallest angle is at, or its shortest edge joins the segments of, a small input angle:
    /// splitting it would cascade (Miller, Pav, Walkington), so it is left.
    SmallInputAngle,
    /// The Steiner-point budget ran out before it was refined.
    Budget,
    /// Its Steiner point fell on an existing vertex or beyond the boundary with no segment to split
    /// (a degenerate configuration rounding creates; rare).
    NoPlace,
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
            segment_splits: 0,
            rejected: 0,
        }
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
