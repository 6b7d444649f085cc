//! Optimal Delaunay triangulation (ODT) smoothing (Chen and Xu): each free vertex moves to the
//! area-weighted average of the circumcentres of its triangles, then the mesh is re-triangulated.
//! It lowers the ODT energy, the L1 error of interpolating |x|^2 on the mesh,
//! `E = sum over triangles T of |T| (l1^2 + l2^2 + l3^2) / 12`, and tends to remove bad triangles
//! (in 3D it chases slivers, which Lloyd does not).
//!
//! ```
//! use crustmesh::{odt::odt, pslg::Pslg, ruppert::{refine, RefineOptions}, smoothing::SmoothOptions};
//! let square = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
//! let mesh = refine(&square, &RefineOptions { min_angle: 25.0, max_area: 0.01, ..Default::default() })?;
//! let (smooth, history) = odt(&mesh, &SmoothOptions { iterations: 20, ..Default::default() })?;
//! assert!(history.energy.last() <= history.energy.first());
//! assert!(smooth.stats.min_angle >= mesh.stats.min_angle);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # The rule
//! For a free vertex with triangles T_i of areas |T_i| and circumcentres c_i, the target is
//! `sum |T_i| c_i / sum |T_i|`: for a fixed connectivity, the minimiser of the ODT energy over that
//! vertex. Where a triangle has a boundary edge (a segment with no domain triangle across) and its
//! circumcentre lies beyond that edge, its centroid is used instead, so boundary triangles do not
//! pull vertices out of the domain. Sliding boundary vertices take the same average, projected on
//! their segment (a heuristic: Chen's boundary rule needs the boundary's curvature).
//!
//! # Guarantees and limitations
//! Those of [`crate::meshing::smoothing`]. Jacobi moves (every target from the same mesh) can raise the
//! energy slightly where neighbouring vertices move together; the history records it.
//!
//! # References
//! L. Chen, J. Xu, "Optimal Delaunay triangulations" (J. Comput. Math. 2004); L. Chen, "Mesh
//! smoothing schemes based on optimal Delaunay triangulations" (IMR 2004); P. Alliez et al.,
//! "Variational tetrahedral meshing" (SIGGRAPH 2005).

use crate::error::Result;
use crate::kernel::geometry::circumcenter;
use crate::kernel::predicates::orient2d;
use crate::meshing::mesh::{area, Mesh2D};
use crate::meshing::smoothing::{History, Kind, SmoothOptions, Smoother, NONE};

/// Moves every free vertex to the area-weighted average of its triangles' circumcentres,
/// `options.iterations` times at most; returns the smoothed mesh (same vertex ids and segments)
/// and the history (ODT energy, angles).
pub fn odt(mesh: &Mesh2D, options: &SmoothOptions) -> Result<(Mesh2D, History)> {
    let mut s = Smoother::new(mesh, options)?;
    let history = s.run(&|s| (targets(s), energy(s)))?;
    Ok((s.into_mesh(), history))
}

/// The ODT energy of a mesh: `sum over triangles of |T| (l1^2 + l2^2 + l3^2) / 12`.
pub fn odt_energy(mesh: &Mesh2D) -> f64 {
    mesh.triangles
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = [0, 1, 2].map(|k| mesh.vertex(t[k]));
            triangle_energy(a, b, c)
        })
        .sum()
}

fn triangle_energy(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let l2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
    area(a, b, c).abs() * (l2(a, b) + l2(b, c) + l2(c, a)) / 12.0
}

fn energy(s: &Smoother) -> f64 {
    (0..s.tris.len())
        .filter(|&f| s.tris.inside[f])
        .map(|f| {
            let [a, b, c] = [0, 1, 2].map(|k| s.pos[s.tris.v[3 * f + k] as usize]);
            triangle_energy(a, b, c)
        })
        .sum()
}

fn targets(s: &Smoother) -> Vec<[f64; 2]> {
    let t = &s.tris;
    // The circumcentre (or centroid) and area of every domain triangle, once.
    let centres: Vec<([f64; 2], f64)> = (0..t.len())
        .map(|f| {
            if !t.inside[f] {
                return ([0.0; 2], 0.0);
            }
            let [a, b, c] = [0, 1, 2].map(|k| s.pos[t.v[3 * f + k] as usize]);
            let mut centre = circumcenter(a, b, c);
            let beyond = (0..3).any(|k| {
                let g = t.n[3 * f + k];
                let boundary = g == NONE || !t.inside[g as usize];
                let (p, q) = (s.pos[t.v[3 * f + k] as usize], s.pos[t.v[3 * f + (k + 1) % 3] as usize]);
                boundary && orient2d(p, q, centre) < 0.0
            });
            if beyond || !(centre[0].is_finite() && centre[1].is_finite()) {
                centre = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
            }
            (centre, area(a, b, c))
        })
        .collect();
    let mut star = Vec::new();
    (0..s.pos.len() as u32)
        .map(|x| {
            let p = s.pos[x as usize];
            if !matches!(s.kind[x as usize], Kind::Free | Kind::Slide { .. }) {
                return p;
            }
            t.star(x, &mut star);
            let (mut w, mut sx, mut sy) = (0.0, 0.0, 0.0);
            for &(f, _) in &star {
                let (c, a) = centres[f as usize];
                if t.inside[f as usize] {
                    w += a;
                    sx += a * (c[0] - p[0]);
                    sy += a * (c[1] - p[1]);
                }
            }
            if w > 0.0 {
                [p[0] + sx / w, p[1] + sy / w]
            } else {
                p
            }
        })
        .collect()
}
