//! The regular grid: squares of side `h` over the bounding box, each split into two right triangles
//! along its rising diagonal, kept when the centroid is strictly inside the domain (even-odd rule,
//! exact). The kept triangles' outer edges form a staircase.

use super::{finish, over_budget, Shape, Side, StructuredOptions};
use crate::error::Result;
use crate::meshing::mesh::Mesh2D;
use std::collections::{HashMap, HashSet};

pub(crate) fn grid(shape: &Shape, options: &StructuredOptions) -> Result<Mesh2D> {
    let [x0, y0, x1, y1] = shape.bbox;
    let h = shape.h;
    // Enough squares to cover the box (at least one each way).
    let (nx, ny) = (((x1 - x0) / h).ceil().max(1.0), ((y1 - y0) / h).ceil().max(1.0));
    let estimate = 2.0 * nx * ny;
    if estimate > options.max_triangles as f64 {
        return Err(over_budget(h, estimate, options));
    }
    let (nx, ny) = (nx as usize, ny as usize);
    let node = |i: usize, j: usize| [x0 + i as f64 * h, y0 + j as f64 * h];
    let mut ids: HashMap<(usize, usize), u32> = HashMap::new();
    let mut points: Vec<[f64; 2]> = Vec::new();
    let mut triangles = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            // Counter-clockwise halves: below and above the diagonal (i, j) - (i + 1, j + 1).
            for tri in [[(i, j), (i + 1, j), (i + 1, j + 1)], [(i, j), (i + 1, j + 1), (i, j + 1)]] {
                let [a, b, c] = tri.map(|(u, v)| node(u, v));
                let centroid = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
                if shape.domain.classify(centroid) != Side::Inside {
                    continue;
                }
                for (u, v) in tri {
                    let id = *ids.entry((u, v)).or_insert_with(|| {
                        points.push(node(u, v));
                        (points.len() - 1) as u32
                    });
                    triangles.push(id);
                }
            }
        }
    }
    // The boundary: directed edges whose reverse is not used (the domain on their left).
    let mut directed: HashSet<(u32, u32)> = HashSet::with_capacity(triangles.len());
    for t in triangles.chunks_exact(3) {
        for k in 0..3 {
            directed.insert((t[k], t[(k + 1) % 3]));
        }
    }
    let (mut segments, mut sources) = (Vec::new(), Vec::new());
    for t in triangles.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if directed.contains(&(b, a)) {
                continue;
            }
            segments.extend_from_slice(&[a, b]);
            let (pa, pb) = (points[a as usize], points[b as usize]);
            // The input segment containing both ends (exact), if any.
            let source = shape.domain.edge_with(pa, pb).map(|k| shape.edge_sources[k]);
            sources.push(source.unwrap_or(u32::MAX));
        }
    }
    Ok(finish(&points, triangles, segments, sources, 0))
}
