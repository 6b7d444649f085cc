//! Lloyd's algorithm towards a centroidal Voronoi tessellation (CVT) of the domain: each vertex
//! moves to the centroid of its Voronoi cell clipped by the domain, then the mesh is
//! re-triangulated; repeated, the vertices spread evenly and the triangles become nearly
//! equilateral.
//!
//! ```
//! use crustmesh::{lloyd::lloyd, pslg::Pslg, ruppert::{refine, RefineOptions}};
//! use crustmesh::smoothing::{Density, SmoothOptions};
//! let square = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
//! let mesh = refine(&square, &RefineOptions { min_angle: 25.0, max_area: 0.01, ..Default::default() })?;
//! let options = SmoothOptions { iterations: 20, density: Density::Uniform, ..Default::default() };
//! let (smooth, history) = lloyd(&mesh, &options)?;
//! assert!(history.energy.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-12)));
//! assert!(smooth.stats.min_angle >= mesh.stats.min_angle);
//! assert!((smooth.area() - 1.0).abs() < 1e-12);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # The cells
//! The cell of vertex v is the intersection of the half-planes closer to v than to each of its
//! mesh neighbours (its Voronoi cell when the mesh is Delaunay, as the constrained Delaunay meshes of
//! [`crate::meshing::ruppert`] are away from their segments), clipped by the domain: it is the union of its
//! intersections with the domain's triangles, found from v's star across every triangle edge the
//! cell crosses. Boundary and holes clip it (not a bounding box). Moments (area, centroid, the CVT
//! energy `sum over cells of the integral of |x - v|^2`) are exact sums over these convex pieces.
//!
//! # Guarantees
//! Those of [`crate::meshing::smoothing`]: segments kept, corners fixed, sliding vertices on their segment,
//! no minimum angle below the input's (with the guard), a bounded run. Jacobi moves to the
//! centroids lower the energy for fixed cells, and re-assigning the cells lowers it again, so the
//! reported energy decreases at every iteration (tested on random domains) whenever the cells are
//! the domain's Voronoi partition.
//!
//! # Limitations
//! A cell's part that the domain separates from v's star (around a hole, beyond a reflex corner) is
//! not counted. Near a segment the mesh is not Delaunay across, the cells of the two sides may
//! overlap a little, and the energy is then an approximation.
//!
//! # References
//! Lloyd, "Least squares quantization in PCM" (1982); Du, Faber, Gunzburger, "Centroidal Voronoi
//! tessellations: applications and algorithms" (SIAM Review 1999); CGAL's `lloyd_optimize_mesh_2`.

use crate::error::Result;
use crate::kernel::geometry::circumcenter;
use crate::kernel::predicates::orient2d;
use crate::meshing::mesh::Mesh2D;
use crate::meshing::smoothing::{Density, History, Kind, SmoothOptions, Smoother, NONE};

/// A vertex's clipped Voronoi cell.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Cell {
    /// Its convex pieces (one per domain triangle it meets), each a counter-clockwise polygon.
    pub pieces: Vec<Vec<[f64; 2]>>,
    /// Its area.
    pub area: f64,
    /// Its mass: the integral of the density over it (its area with [`Density::Uniform`]).
    pub mass: f64,
    /// Its centroid for the density (the vertex itself when the mass is 0).
    pub centroid: [f64; 2],
    /// The integral of rho |x - v|^2 over it.
    pub energy: f64,
}

/// Moves every free vertex to its clipped cell's centroid, `options.iterations` times at most;
/// returns the smoothed mesh (same vertex ids and segments) and the history (CVT energy, angles).
pub fn lloyd(mesh: &Mesh2D, options: &SmoothOptions) -> Result<(Mesh2D, History)> {
    let mut s = Smoother::new(mesh, options)?;
    let history = s.run(&|s| targets(s))?;
    Ok((s.into_mesh(), history))
}

/// The clipped Voronoi cell of every vertex of a mesh (empty for vertices in no triangle), as the
/// Lloyd iteration with `density` sees them.
pub fn cvt_cells(mesh: &Mesh2D, density: Density) -> Result<Vec<Cell>> {
    let s = Smoother::new(mesh, &SmoothOptions { density, ..Default::default() })?;
    let mut scratch = Scratch::new(s.tris.len());
    Ok((0..s.pos.len() as u32)
        .map(|x| {
            let mut pieces = Vec::new();
            let m = moments(&s, x, &mut scratch, Some(&mut pieces));
            Cell { pieces, area: m.area, mass: m.mass, centroid: m.centroid(s.pos[x as usize]), energy: m.energy }
        })
        .collect())
}

/// The CVT energy of a mesh: the sum over its vertices of the integral of rho |x - v|^2 over their
/// clipped cells.
pub fn cvt_energy(mesh: &Mesh2D, density: Density) -> Result<f64> {
    Ok(energy(&Smoother::new(mesh, &SmoothOptions { density, ..Default::default() })?))
}

fn targets(s: &Smoother) -> (Vec<[f64; 2]>, f64) {
    let mut scratch = Scratch::new(s.tris.len());
    let t = &s.tris;
    // Every domain triangle's circumcentre, once (shared by its three corners' cells).
    let centres: Vec<[f64; 2]> = (0..t.len())
        .map(|f| {
            if t.inside[f] {
                let [a, b, c] = [0, 1, 2].map(|k| s.pos[t.v[3 * f + k] as usize]);
                circumcenter(a, b, c)
            } else {
                [f64::NAN; 2]
            }
        })
        .collect();
    let mut energy = 0.0;
    let goal = (0..s.pos.len() as u32)
        .map(|x| {
            let m = dual_moments(s, x, &centres, &mut scratch).unwrap_or_else(|| moments(s, x, &mut scratch, None));
            energy += m.energy;
            match s.kind[x as usize] {
                Kind::Free | Kind::Slide { .. } => m.centroid(s.pos[x as usize]),
                _ => s.pos[x as usize],
            }
        })
        .collect();
    (goal, energy)
}

fn energy(s: &Smoother) -> f64 {
    targets(s).1
}

/// The moments of a free vertex's cell from its Delaunay dual, when the cell lies in its star: the
/// cell is then the polygon of its triangles' circumcentres, the signed union of the quadrilaterals
/// (v, midpoint of v u, circumcentre, midpoint of v w) over its triangles (v, u, w), each with its
/// triangle's density. None when a circumcentre leaves the star (the clipping path then decides),
/// or the vertex is not free.
fn dual_moments(s: &Smoother, x: u32, centres: &[[f64; 2]], w: &mut Scratch) -> Option<Moments> {
    if s.kind[x as usize] != Kind::Free {
        return None;
    }
    let t = &s.tris;
    let v = s.pos[x as usize];
    t.star(x, &mut w.star);
    let corner = |f: u32, k: usize| s.pos[t.v[3 * f as usize + k % 3] as usize];
    let contains = |f: u32, p: [f64; 2]| {
        let [a, b, c] = [0, 1, 2].map(|k| corner(f, k));
        orient2d(a, b, p) >= 0.0 && orient2d(b, c, p) >= 0.0 && orient2d(c, a, p) >= 0.0
    };
    let mut m = Moments::default();
    for &(f, k) in &w.star {
        let fi = f as usize;
        if !t.inside[fi] {
            return None;
        }
        let c = centres[fi];
        if !(c[0].is_finite() && c[1].is_finite()) {
            return None;
        }
        // In its own triangle, or in a star neighbour across one of the edges at v.
        let (before, after) = (t.n[3 * fi + k], t.n[3 * fi + (k + 2) % 3]);
        let placed = contains(f, c)
            || (before != NONE && t.inside[before as usize] && contains(before, c))
            || (after != NONE && t.inside[after as usize] && contains(after, c));
        if !placed {
            return None;
        }
        let (u, z) = (corner(f, k + 1), corner(f, k + 2));
        let rel = |p: [f64; 2]| [p[0] - v[0], p[1] - v[1]];
        let (mu, mz, cc) =
            (rel([0.5 * (v[0] + u[0]), 0.5 * (v[1] + u[1])]), rel([0.5 * (v[0] + z[0]), 0.5 * (v[1] + z[1])]), rel(c));
        let (r0, g) = density(s, fi, v);
        fan(mu, cc, r0, g, &mut m);
        fan(cc, mz, r0, g, &mut m);
    }
    Some(m)
}

/// Area, mass, first moment and second moment about the vertex (both weighted by the density),
/// of a cell.
#[derive(Default)]
struct Moments {
    area: f64,
    mass: f64,
    first: [f64; 2],
    energy: f64,
}

impl Moments {
    fn centroid(&self, v: [f64; 2]) -> [f64; 2] {
        if self.mass > 0.0 {
            [v[0] + self.first[0] / self.mass, v[1] + self.first[1] / self.mass]
        } else {
            v
        }
    }
}

struct Scratch {
    stamp: Vec<u32>,
    round: u32,
    queue: Vec<u32>,
    star: Vec<(u32, usize)>,
    planes: Vec<([f64; 2], f64)>,
    poly: Vec<([f64; 2], u8)>,
    next: Vec<([f64; 2], u8)>,
}

impl Scratch {
    fn new(faces: usize) -> Scratch {
        Scratch {
            stamp: vec![0; faces],
            round: 0,
            queue: Vec::new(),
            star: Vec::new(),
            planes: Vec::new(),
            poly: Vec::new(),
            next: Vec::new(),
        }
    }
}

/// Adds the moments of the fan triangle (v, v + q, v + r) (signed: negative when clockwise) with
/// the linear density r0 + g . x (x relative to v): area, mass, first moment, and the energy
/// (the integral of rho |x|^2). Closed forms over the triangle parametrised by s q + t r.
#[inline]
fn fan(q: [f64; 2], r: [f64; 2], r0: f64, g: [f64; 2], m: &mut Moments) {
    let c = q[0] * r[1] - q[1] * r[0];
    let (qq, rr, qr) = (q[0] * q[0] + q[1] * q[1], r[0] * r[0] + r[1] * r[1], q[0] * r[0] + q[1] * r[1]);
    let m1 = [c / 6.0 * (q[0] + r[0]), c / 6.0 * (q[1] + r[1])];
    let sxx = c / 12.0 * (q[0] * q[0] + q[0] * r[0] + r[0] * r[0]);
    let syy = c / 12.0 * (q[1] * q[1] + q[1] * r[1] + r[1] * r[1]);
    let sxy = c / 24.0 * (2.0 * q[0] * q[1] + q[0] * r[1] + r[0] * q[1] + 2.0 * r[0] * r[1]);
    m.area += 0.5 * c;
    m.mass += r0 * 0.5 * c + g[0] * m1[0] + g[1] * m1[1];
    m.first[0] += r0 * m1[0] + sxx * g[0] + sxy * g[1];
    m.first[1] += r0 * m1[1] + sxy * g[0] + syy * g[1];
    m.energy += r0 * (sxx + syy);
    if g != [0.0, 0.0] {
        // The third moments, the integral of x |x|^2.
        let t = |k: usize| {
            c * ((qq * q[k] + rr * r[k]) / 20.0 + (qq * r[k] + 2.0 * qr * q[k] + 2.0 * qr * r[k] + rr * q[k]) / 60.0)
        };
        m.energy += g[0] * t(0) + g[1] * t(1);
    }
}

/// The density over triangle f, as r0 + g . q with q relative to v.
fn density(s: &Smoother, f: usize, v: [f64; 2]) -> (f64, [f64; 2]) {
    let c = [0, 1, 2].map(|k| s.tris.v[3 * f + k] as usize);
    let [ra, rb, rc] = c.map(|x| s.rho[x]);
    if ra == rb && rb == rc {
        return (ra, [0.0, 0.0]);
    }
    let [a, b, d] = c.map(|x| s.pos[x]);
    let (u, w) = ([b[0] - a[0], b[1] - a[1]], [d[0] - a[0], d[1] - a[1]]);
    let det = u[0] * w[1] - u[1] * w[0];
    if det == 0.0 {
        return ((ra + rb + rc) / 3.0, [0.0, 0.0]);
    }
    let (db, dc) = (rb - ra, rc - ra);
    let g = [(db * w[1] - dc * u[1]) / det, (dc * u[0] - db * w[0]) / det];
    (ra + g[0] * (v[0] - a[0]) + g[1] * (v[1] - a[1]), g)
}

/// Edge label of a piece of a bisector (not a triangle edge).
const BISECTOR: u8 = 3;

fn moments(s: &Smoother, x: u32, w: &mut Scratch, mut pieces: Option<&mut Vec<Vec<[f64; 2]>>>) -> Moments {
    let mut m = Moments::default();
    if s.kind[x as usize] == Kind::Unused {
        return m;
    }
    let v = s.pos[x as usize];
    let t = &s.tris;
    t.star(x, &mut w.star);
    // Half-planes n . q <= c (q relative to v) of the bisectors with every neighbour.
    w.planes.clear();
    for &(f, k) in &w.star {
        for j in [1, 2] {
            let u = s.pos[t.v[3 * f as usize + (k + j) % 3] as usize];
            let n = [u[0] - v[0], u[1] - v[1]];
            let plane = (n, 0.5 * (n[0] * n[0] + n[1] * n[1]));
            if !w.planes.contains(&plane) {
                w.planes.push(plane);
            }
        }
    }
    w.round = w.round.wrapping_add(1);
    if w.round == 0 {
        w.stamp.iter_mut().for_each(|s| *s = 0);
        w.round = 1;
    }
    w.queue.clear();
    for &(f, _) in &w.star {
        if t.inside[f as usize] && w.stamp[f as usize] != w.round {
            w.stamp[f as usize] = w.round;
            w.queue.push(f);
        }
    }
    let mut visits = 0usize;
    while let Some(f) = w.queue.pop() {
        visits += 1;
        if visits > 100_000 {
            break;
        }
        let f = f as usize;
        w.poly.clear();
        for k in 0..3 {
            let p = s.pos[t.v[3 * f + k] as usize];
            w.poly.push(([p[0] - v[0], p[1] - v[1]], k as u8));
        }
        for &(n, c) in &w.planes {
            clip(&w.poly, n, c, &mut w.next);
            std::mem::swap(&mut w.poly, &mut w.next);
            if w.poly.len() < 3 {
                break;
            }
        }
        if w.poly.len() < 3 {
            continue;
        }
        // The density on this triangle: linear, rho(q) = r0 + g . q (q relative to v).
        let (r0, g) = density(s, f, v);
        let len = w.poly.len();
        let mut crossed = [false; 3];
        for i in 0..len {
            let (q, label) = w.poly[i];
            let r = w.poly[(i + 1) % len].0;
            fan(q, r, r0, g, &mut m);
            if label < BISECTOR && q != r {
                crossed[label as usize] = true;
            }
        }
        if let Some(p) = pieces.as_deref_mut() {
            p.push(w.poly.iter().map(|(q, _)| [q[0] + v[0], q[1] + v[1]]).collect());
        }
        for (k, &c) in crossed.iter().enumerate() {
            let g = t.n[3 * f + k];
            if c && g != NONE && t.inside[g as usize] && w.stamp[g as usize] != w.round {
                w.stamp[g as usize] = w.round;
                w.queue.push(g);
            }
        }
    }
    m
}

/// Sutherland-Hodgman: the part of the convex polygon `poly` where n . q <= c, each vertex with the
/// label of the edge leaving it (triangle edges keep theirs, the cut gets [`BISECTOR`]).
fn clip(poly: &[([f64; 2], u8)], n: [f64; 2], c: f64, out: &mut Vec<([f64; 2], u8)>) {
    out.clear();
    let len = poly.len();
    for i in 0..len {
        let (p, label) = poly[i];
        let q = poly[(i + 1) % len].0;
        let dp = n[0] * p[0] + n[1] * p[1] - c;
        let dq = n[0] * q[0] + n[1] * q[1] - c;
        if dp <= 0.0 {
            out.push((p, label));
            if dq > 0.0 {
                out.push((cut(p, q, dp, dq), BISECTOR));
            }
        } else if dq <= 0.0 {
            out.push((cut(p, q, dp, dq), label));
        }
    }
}

fn cut(p: [f64; 2], q: [f64; 2], dp: f64, dq: f64) -> [f64; 2] {
    let s = dp / (dp - dq);
    [p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::meshing::pslg::Pslg;
    use crate::meshing::ruppert::{refine, RefineOptions};
    use crate::meshing::smoothing::Density;

    #[test]
    fn the_dual_cells_equal_the_clipped_ones() {
        let square = Pslg::new(vec![0.0, 0.0, 2.0, 0.0, 2.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
        let o = RefineOptions { min_angle: 25.0, max_area: 0.005, ..Default::default() };
        let mesh = refine(&square, &o).unwrap();
        let mut s = Smoother::new(&mesh, &SmoothOptions { density: Density::Uniform, ..Default::default() }).unwrap();
        s.tris = s.retriangulate(&s.pos).unwrap().unwrap();
        let centres: Vec<[f64; 2]> = (0..s.tris.len())
            .map(|f| {
                let [a, b, c] = [0, 1, 2].map(|k| s.pos[s.tris.v[3 * f + k] as usize]);
                circumcenter(a, b, c)
            })
            .collect();
        let mut w = Scratch::new(s.tris.len());
        let (mut dual, mut free) = (0, 0);
        for x in 0..s.pos.len() as u32 {
            if s.kind[x as usize] != Kind::Free {
                continue;
            }
            free += 1;
            let clipped = moments(&s, x, &mut w, None);
            if let Some(d) = dual_moments(&s, x, &centres, &mut w) {
                dual += 1;
                let scale = clipped.area;
                assert!((d.area - clipped.area).abs() < 1e-9 * scale, "{x}: area {} vs {}", d.area, clipped.area);
                let (p, q) = (d.centroid(s.pos[x as usize]), clipped.centroid(s.pos[x as usize]));
                assert!((p[0] - q[0]).hypot(p[1] - q[1]) < 1e-9 * scale.sqrt(), "{x}: centroid");
                assert!((d.energy - clipped.energy).abs() < 1e-9 * clipped.energy, "{x}: energy");
            }
        }
        assert!(dual > free / 2, "the dual path served {dual} of {free} free vertices");
    }

    #[test]
    fn cells_partition_the_domain() {
        let square = Pslg::new(vec![0.0, 0.0, 2.0, 0.0, 2.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
        let mesh = refine(&square, &RefineOptions { min_angle: 30.0, max_area: 0.02, ..Default::default() }).unwrap();
        let cells = cvt_cells(&mesh, Density::Uniform).unwrap();
        let total: f64 = cells.iter().map(|c| c.area).sum();
        assert!((total - 2.0).abs() < 1e-9, "cells cover {total}");
        for c in &cells {
            assert!(c.area > 0.0);
            assert!(c.centroid[0] >= 0.0 && c.centroid[0] <= 2.0 && c.centroid[1] >= 0.0 && c.centroid[1] <= 1.0);
        }
    }
}
