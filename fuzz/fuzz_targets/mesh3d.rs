//! 3D meshing: `mesh3d` on small test domains (a cube, an octahedron, a coarse icosphere, a
//! wedge, a box) with vertices nudged by a few ulps, moved to grid points or scaled per axis, and
//! fuzzed options (bounds, budgets, sliver stages, margins, protection, merging). No panic; bad
//! polyhedra and options are errors; the budget holds; a complete mesh has positively oriented
//! tetrahedra (exact), the polyhedron's volume, a boundary that tiles each facet (area and vector
//! area), Steiner points in tetrahedra, input vertices kept bit for bit, and a report that is the
//! mesh's own quality.
#![no_main]
use crustmesh::delaunay3d::orient3d;
use crustmesh::mesh3d::exudation::check_regular;
use crustmesh::mesh3d::quality::tet_quality;
use crustmesh::mesh3d::{mesh3d, Mesh3dOptions, SliverOptions};
use crustmesh::polyhedron::{cube, icosphere, octahedron, wedge, Polyhedron};
use crustmesh_fuzz::{nudge, Bytes};
use libfuzzer_sys::fuzz_target;

fn p(v: &[f64], i: u32) -> [f64; 3] {
    let i = i as usize * 3;
    [v[i], v[i + 1], v[i + 2]]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn area_vector(v: &[f64], t: &[u32]) -> [f64; 3] {
    let c = cross(sub(p(v, t[1]), p(v, t[0])), sub(p(v, t[2]), p(v, t[0])));
    c.map(|x| 0.5 * x)
}

fn check(poly: &Polyhedron, o: &Mesh3dOptions) {
    let m = match mesh3d(poly, o) {
        Ok(m) => m,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            return;
        }
    };
    let nv = poly.vertex_count();
    assert!(m.vertices.len() / 3 <= nv + o.max_steiner, "budget: {} vertices", m.vertices.len() / 3);
    for (a, b) in m.vertices.iter().zip(&poly.vertices) {
        assert_eq!(a.to_bits(), b.to_bits(), "an input vertex moved");
    }
    let n = m.vertices.len() / 3;
    let mut used = vec![false; n];
    for &i in &m.tetrahedra {
        assert!((i as usize) < n);
        used[i as usize] = true;
    }
    assert!(used[nv..].iter().all(|&u| u), "a Steiner point in no tetrahedron");
    assert_eq!(m.report.quality, tet_quality(&m.vertices, &m.tetrahedra, o.sliver_angle), "report");
    if !m.report.conform.complete {
        return;
    }
    let v = &m.vertices;
    for t in m.tetrahedra.chunks_exact(4) {
        assert!(orient3d(p(v, t[0]), p(v, t[1]), p(v, t[2]), p(v, t[3])) > 0.0, "tetrahedron {t:?} not positive");
    }
    // Regular for the weights (Delaunay when all are zero), every interior face checked exactly.
    check_regular(v, &m.tetrahedra, &m.weights).unwrap();
    let want = poly.volume();
    let vol = m.report.quality.total_volume;
    // Relative to the volume, or, for a nearly flat polyhedron (vertices moved onto a plane), to
    // the rounding of the sum: each tetrahedron's volume is off by a few ulps of L^3, L the extent.
    let extent = poly.vertices.iter().fold(0.0f64, |a, &x| a.max(x.abs()));
    let rounding = 16.0 * f64::EPSILON * (m.tetrahedra.len() / 4 + 1) as f64 * (2.0 * extent).powi(3);
    assert!((vol - want).abs() <= 1e-9 * want.abs() + rounding, "volume {vol} against {want}");
    // Each facet tiled: the boundary faces on it add up to its vector area.
    let mut sums = vec![[0.0f64; 3]; m.facets.len()];
    for (k, t) in m.boundary.chunks_exact(3).enumerate() {
        let f = m.boundary_faces[k] as usize;
        assert!(f < m.facets.len(), "boundary face {k} in no facet");
        let a = area_vector(v, t);
        for c in 0..3 {
            sums[f][c] += a[c];
        }
    }
    for (f, ts) in m.facets.iter().enumerate() {
        let mut w = [0.0f64; 3];
        for &t in ts {
            let a = area_vector(&poly.vertices, &poly.triangles[3 * t as usize..3 * t as usize + 3]);
            for c in 0..3 {
                w[c] += a[c];
            }
        }
        let size = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let d = sub(sums[f], w);
        assert!((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() <= 1e-9 * size, "facet {f} not tiled");
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let mut poly = match b.u8() % 5 {
        0 => cube(1.0),
        1 => octahedron(1.0),
        2 => icosphere(1.0, 1),
        3 => wedge(15.0 + 150.0 * b.unit()),
        _ => {
            let mut c = cube(1.0);
            let s = [0.1 + 3.0 * b.unit(), 0.1 + 3.0 * b.unit(), 0.1 + 3.0 * b.unit()];
            for (i, x) in c.vertices.iter_mut().enumerate() {
                *x *= s[i % 3];
            }
            c
        }
    };
    for _ in 0..b.below(3) {
        let k = b.below(poly.vertices.len() - 1);
        poly.vertices[k] = if b.u8() % 2 == 0 {
            nudge(poly.vertices[k], b.below(9) as i64 - 4)
        } else {
            (b.below(8) as f64 - 4.0) * 0.25
        };
    }
    let mut o = Mesh3dOptions {
        radius_edge: [2.0, 1.5, 1.2, f64::INFINITY, 0.5][b.below(4)],
        max_volume: [f64::INFINITY, 0.05, 0.01, 0.0][b.below(3)],
        max_steiner: b.below(600),
        max_passes: 1 + b.below(60),
        sliver_angle: [15.0, 10.0, 0.0, 80.0][b.below(3)],
        boundary_sliver_angle: [10.0, 0.0, 20.0][b.below(2)],
        slivers: SliverOptions {
            odt_iterations: b.below(4),
            perturbation_rounds: b.below(6),
            exudation_rounds: b.below(4),
            target_angle: [15.0, 25.0, 5.0][b.below(2)],
            ..SliverOptions::default()
        },
        ..Mesh3dOptions::default()
    };
    o.conform.split_encroached_subfaces = b.u8() % 4 != 0;
    o.conform.merge_coplanar = b.u8() % 4 != 0;
    o.conform.protect_below_degrees = [90.0, 0.0, 60.0][b.below(2)];
    o.conform.encroachment_margin = [1e-10, 0.0, 1e-6][b.below(2)];
    check(&poly, &o);
});
