//! 3D reconstruction: the crust and the cocone on Poisson-disk samples of a sphere (2k), an
//! ellipsoid (5k) and a torus (10k) give closed, oriented manifolds of the right genus through
//! every sample, within twice the mean spacing of the true surface; on the two scans, an oriented
//! manifold with boundary (no non-manifold edge or vertex), its holes reported.

use crustmesh::cocone::{cocone, CoconeOptions};
use crustmesh::crust3d::{crust3d, Crust3dOptions, Reconstruction3d};
use crustmesh::manifold::{check, signed_volume};
use crustmesh::sampling3d::{poisson_disk, Shape};
use std::collections::HashMap;

type P3 = [f64; 3];

fn point(coords: &[f64], i: u32) -> P3 {
    let i = 3 * i as usize;
    [coords[i], coords[i + 1], coords[i + 2]]
}

fn dist2(a: P3, b: P3) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

/// The samples bucketed in cubic cells of side `h`, for nearest-sample queries within `h`.
struct Grid<'a> {
    coords: &'a [f64],
    h: f64,
    cells: HashMap<[i64; 3], Vec<u32>>,
}

impl<'a> Grid<'a> {
    fn new(coords: &'a [f64], h: f64) -> Grid<'a> {
        let mut grid = Grid { coords, h, cells: HashMap::new() };
        for i in 0..coords.len() as u32 / 3 {
            grid.cells.entry(grid.cell(point(coords, i))).or_default().push(i);
        }
        grid
    }

    fn cell(&self, p: P3) -> [i64; 3] {
        p.map(|x| (x / self.h).floor() as i64)
    }

    /// The squared distance from `q` to the nearest sample other than `skip` in the 27 cells
    /// around it (infinite when there is none).
    fn nearest2(&self, q: P3, skip: Option<u32>) -> f64 {
        let c = self.cell(q);
        let mut best = f64::INFINITY;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    for &j in self.cells.get(&[c[0] + dx, c[1] + dy, c[2] + dz]).into_iter().flatten() {
                        if Some(j) != skip {
                            best = best.min(dist2(q, point(self.coords, j)));
                        }
                    }
                }
            }
        }
        best
    }
}

/// Mean distance from each sample to its nearest other sample (a grid of cells of size `h`).
fn mean_spacing(coords: &[f64], h: f64) -> f64 {
    let n = coords.len() / 3;
    let grid = Grid::new(coords, h);
    let mut sum = 0.0;
    for i in 0..n as u32 {
        let best = grid.nearest2(point(coords, i), Some(i));
        assert!(best.is_finite(), "sample {i} has no neighbour within {h}");
        sum += best.sqrt();
    }
    sum / n as f64
}

/// Hausdorff distance between the reconstruction and the true surface, both ways: points spread
/// over every triangle to the surface (exactly), and dense points of the surface to the nearest
/// sample (an upper bound of their distance to the mesh, whose vertices are the samples).
fn hausdorff(shape: &Shape, coords: &[f64], triangles: &[u32], spacing: f64) -> f64 {
    let mut worst: f64 = 0.0;
    for t in triangles.chunks_exact(3) {
        let (a, b, c) = (point(coords, t[0]), point(coords, t[1]), point(coords, t[2]));
        for (u, v) in [(1.0 / 3.0, 1.0 / 3.0), (0.5, 0.0), (0.0, 0.5), (0.5, 0.5), (0.25, 0.25), (0.5, 0.25)] {
            let w = 1.0 - u - v;
            let p = [0, 1, 2].map(|k| w * a[k] + u * b[k] + v * c[k]);
            worst = worst.max(shape.distance(p));
        }
    }
    let dense = poisson_disk(shape, 4 * coords.len() / 3, 99).unwrap();
    let grid = Grid::new(coords, 4.0 * spacing);
    for q in dense.chunks_exact(3) {
        worst = worst.max(grid.nearest2([q[0], q[1], q[2]], None).sqrt());
    }
    worst
}

fn assert_reconstructs(name: &str, shape: Shape, n: usize, out: &Reconstruction3d, coords: &[f64]) {
    let report = check(coords.len() / 3, &out.surface.triangles);
    assert_eq!(report, out.report, "{name}: the reported check is the checker's");
    assert!(report.is_closed_manifold(), "{name}: not a closed oriented manifold: {report:?}");
    assert_eq!(report.components, 1, "{name}");
    assert_eq!(report.genus(), Some(shape.genus()), "{name}: {report:?}");
    assert_eq!(report.vertices, coords.len() / 3, "{name}: unused samples {:?}", out.unused);
    assert!(out.unused.is_empty());
    let volume = signed_volume(coords, &out.surface.triangles);
    assert!(volume > 0.0, "{name}: normals point inward ({volume})");
    assert!((volume - shape.volume()).abs() < 0.05 * shape.volume(), "{name}: volume {volume} vs {}", shape.volume());
    let spacing = mean_spacing(coords, 4.0 * (shape.area() / n as f64).sqrt());
    let h = hausdorff(&shape, coords, &out.surface.triangles, spacing);
    assert!(h <= 2.0 * spacing, "{name}: Hausdorff {h} above twice the spacing {spacing}");
    eprintln!(
        "{name}: {} samples, {} triangles, Hausdorff {h:.4} / spacing {spacing:.4}",
        coords.len() / 3,
        report.faces
    );
}

fn cases() -> Vec<(&'static str, Shape, usize)> {
    vec![
        ("sphere", Shape::Sphere { radius: 1.0 }, 2_000),
        ("ellipsoid", Shape::Ellipsoid { a: 1.0, b: 0.8, c: 0.5 }, 5_000),
        ("torus", Shape::Torus { major: 1.0, minor: 0.4 }, 10_000),
    ]
}

#[test]
fn crust_reconstructs_sphere_ellipsoid_and_torus() {
    for (name, shape, n) in cases() {
        let coords = poisson_disk(&shape, n, 1).unwrap();
        let out = crust3d(&coords, &Crust3dOptions::default()).unwrap();
        assert_reconstructs(&format!("crust {name}"), shape, n, &out, &coords);
    }
}

#[test]
fn cocone_reconstructs_sphere_ellipsoid_and_torus() {
    for (name, shape, n) in cases() {
        let coords = poisson_disk(&shape, n, 2).unwrap();
        let out = cocone(&coords, &CoconeOptions::default()).unwrap();
        assert_reconstructs(&format!("cocone {name}"), shape, n, &out, &coords);
    }
}

fn scan(name: &str) -> Vec<f64> {
    let path = format!("{}/../../web/data/points3d/{name}.xyz", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    crustmesh::formats::points3d::read_xyz(&text).unwrap()
}

#[test]
fn scans_give_oriented_surfaces_without_non_manifold_edges() {
    for name in ["bunny", "horse"] {
        let coords = scan(name);
        let n = coords.len() / 3;
        for (method, out) in [
            ("crust", crust3d(&coords, &Crust3dOptions::default()).unwrap()),
            ("cocone", cocone(&coords, &CoconeOptions::default()).unwrap()),
        ] {
            let r = check(n, &out.surface.triangles);
            assert_eq!(r.non_manifold_edges, 0, "{method} {name}: {r:?}");
            assert_eq!(r.non_manifold_vertices, 0, "{method} {name}: pinches are removed");
            assert!(r.is_oriented_manifold());
            assert_eq!(r.misoriented_edges, 0, "{method} {name}");
            assert_eq!(r.degenerate_faces, 0);
            // Most samples are used, and the surface is one piece with a few holes.
            assert!(r.vertices >= n * 95 / 100, "{method} {name}: {} of {n} samples used", r.vertices);
            let loops: Vec<usize> = r.boundary_loops.iter().map(|l| l.len()).collect();
            eprintln!(
                "{method} {name}: {n} samples, {} used, {} triangles, {} components, {} non-manifold vertices, boundary loops {loops:?}",
                r.vertices, r.faces, r.components, r.non_manifold_vertices
            );
            assert!(signed_volume(&coords, &out.surface.triangles) > 0.0, "{method} {name}: inward");
        }
    }
}
