//! Quality statistics of any 2D mesh: angles, radius-edge ratios, areas and edge lengths, and how
//! far the triangles are from a size target. The same report for every mesher (refinement,
//! smoothing, structured meshes), so they can be compared.
//!
//! ```
//! use crustmesh::{pslg::Pslg, quality::quality, ruppert::{refine, RefineOptions}};
//! let square = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
//! let mesh = refine(&square, &RefineOptions { min_angle: 30.0, max_area: 0.01, ..Default::default() })?;
//! let q = quality(&mesh, Some(&|_, _| 0.01));
//! assert!(q.min_angle >= 30.0 && q.radius_edge.max <= 1.0 + 1e-9); // 1 / (2 sin 30)
//! assert!(q.size.unwrap().max <= 1.0);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! The radius-edge ratio of a triangle is its circumradius over its shortest edge: 1/sqrt(3) for
//! the equilateral triangle, 1 / (2 sin theta_min) in general (Ruppert's and Shewchuk's measure).

use crate::meshing::mesh::{angles, area, Mesh2D};

/// Minimum, maximum, mean and standard deviation of a quantity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Spread {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Mean.
    pub mean: f64,
    /// Standard deviation (population).
    pub std: f64,
}

impl Spread {
    /// The spread of some values (all 0 when there are none).
    pub fn of(values: impl Iterator<Item = f64>) -> Spread {
        let (mut n, mut sum, mut sum2) = (0usize, 0.0, 0.0);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values {
            n += 1;
            sum += v;
            sum2 += v * v;
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if n == 0 {
            return Spread::default();
        }
        let mean = sum / n as f64;
        Spread { min: lo, max: hi, mean, std: (sum2 / n as f64 - mean * mean).max(0.0).sqrt() }
    }
}

/// The quality report of a mesh.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Quality {
    /// Number of triangles.
    pub triangles: usize,
    /// Number of vertices used by a triangle.
    pub vertices: usize,
    /// Smallest angle, degrees.
    pub min_angle: f64,
    /// Largest angle, degrees.
    pub max_angle: f64,
    /// Angles (three per triangle) per one-degree bin, 180 bins.
    pub angle_histogram: Vec<u32>,
    /// Smallest angle per triangle, over the triangles.
    pub triangle_min_angle: Spread,
    /// Circumradius over shortest edge, over the triangles.
    pub radius_edge: Spread,
    /// Triangle areas.
    pub area: Spread,
    /// Edge lengths (each edge once).
    pub edge_length: Spread,
    /// Area over the target area at the centroid, over the triangles (None without a target).
    pub size: Option<Spread>,
    /// Triangles with an angle below 20 degrees, and above 120 degrees.
    pub below_20: usize,
    /// Triangles with an angle above 120 degrees.
    pub above_120: usize,
}

/// The quality report of `mesh`; `target_area(t, centroid)` gives the wanted area of triangle `t`.
pub fn quality(mesh: &Mesh2D, target_area: Option<&dyn Fn(usize, [f64; 2]) -> f64>) -> Quality {
    let n = mesh.vertices.len() / 2;
    let tri = |t: usize| [0, 1, 2].map(|k| mesh.vertex(mesh.triangles[3 * t + k]));
    let count = mesh.triangles.len() / 3;
    let mut histogram = vec![0u32; 180];
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    let (mut below, mut above) = (0, 0);
    let mut mins = Vec::with_capacity(count);
    for t in 0..count {
        let [a, b, c] = tri(t);
        let g = angles(a, b, c);
        for &x in &g {
            histogram[(x.floor().max(0.0) as usize).min(179)] += 1;
            lo = lo.min(x);
            hi = hi.max(x);
        }
        let m = g[0].min(g[1]).min(g[2]);
        below += usize::from(m < 20.0);
        above += usize::from(g[0].max(g[1]).max(g[2]) > 120.0);
        mins.push(m);
    }
    let l = |p: [f64; 2], q: [f64; 2]| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
    let radius_edge = Spread::of((0..count).map(|t| {
        let [a, b, c] = tri(t);
        let (x, y, z) = (l(a, b), l(b, c), l(c, a));
        let k = area(a, b, c).abs();
        if k == 0.0 {
            f64::INFINITY
        } else {
            x * y * z / (4.0 * k) / x.min(y).min(z)
        }
    }));
    let mut edges: Vec<(u32, u32)> = mesh
        .triangles
        .chunks_exact(3)
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    edges.sort_unstable();
    edges.dedup();
    let mut used = vec![false; n];
    for &v in &mesh.triangles {
        used[v as usize] = true;
    }
    let size = target_area.map(|f| {
        Spread::of((0..count).map(|t| {
            let [a, b, c] = tri(t);
            let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
            area(a, b, c).abs() / f(t, g)
        }))
    });
    Quality {
        triangles: count,
        vertices: used.iter().filter(|&&u| u).count(),
        min_angle: if count == 0 { 0.0 } else { lo },
        max_angle: hi,
        angle_histogram: histogram,
        triangle_min_angle: Spread::of(mins.into_iter()),
        radius_edge,
        area: Spread::of((0..count).map(|t| {
            let [a, b, c] = tri(t);
            area(a, b, c).abs()
        })),
        edge_length: Spread::of(edges.iter().map(|&(a, b)| l(mesh.vertex(a), mesh.vertex(b)))),
        size,
        below_20: below,
        above_120: above,
    }
}
