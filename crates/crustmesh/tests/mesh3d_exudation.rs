//! Sliver exudation keeps a tetrahedralization of the same domain and makes it regular: no vertex
//! moves, the boundary triangles are the same, the tetrahedra are positive, fill the domain
//! (their boundary is the boundary, their volume the polyhedron's) and are the locally regular
//! tetrahedralization of the weighted vertices (exact power test), no longer a Delaunay one; the
//! weights stay within their bound; the smallest dihedral angle never decreases and slivers go.

use std::collections::{HashMap, HashSet};

use crustmesh::delaunay3d::{orient3d, FACES};
use crustmesh::mesh3d::exudation::check_regular;
use crustmesh::mesh3d::quality::volume;
use crustmesh::mesh3d::{mesh3d, Mesh3d, Mesh3dOptions, SliverOptions};
use crustmesh::polyhedron::{icosphere, torus, wedge, Polyhedron};

fn p(v: &[f64], i: u32) -> [f64; 3] {
    let i = i as usize * 3;
    [v[i], v[i + 1], v[i + 2]]
}

fn options(max_volume: f64, slivers: SliverOptions) -> Mesh3dOptions {
    Mesh3dOptions { max_volume, slivers, ..Mesh3dOptions::default() }
}

fn only(odt: usize, perturbation: usize, exudation: usize) -> SliverOptions {
    SliverOptions {
        odt_iterations: odt,
        perturbation_rounds: perturbation,
        exudation_rounds: exudation,
        ..SliverOptions::default()
    }
}

fn rotated(t: &[u32]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

fn boundary_set(b: &[u32]) -> HashSet<[u32; 3]> {
    b.chunks_exact(3).map(rotated).collect()
}

/// The faces of the tetrahedra's union, oriented outwards (faces in one tetrahedron only).
fn hull(m: &Mesh3d) -> HashSet<[u32; 3]> {
    let mut faces: HashMap<[u32; 3], [u32; 3]> = HashMap::new();
    for t in m.tetrahedra.chunks_exact(4) {
        for f in FACES {
            let face = f.map(|j| t[j]);
            let mut key = face;
            key.sort_unstable();
            if faces.remove(&key).is_none() {
                faces.insert(key, face);
            }
        }
    }
    faces.values().map(|f| rotated(f)).collect()
}

/// Meshes `poly` with refinement alone and with exudation alone; checks every property.
fn verify(name: &str, poly: &Polyhedron, max_volume: f64) -> Mesh3d {
    let reference = mesh3d(poly, &options(max_volume, only(0, 0, 0))).unwrap();
    let m = mesh3d(poly, &options(max_volume, only(0, 0, 10))).unwrap();
    let names: Vec<&str> = m.report.stages.iter().map(|s| s.stage).collect();
    assert_eq!(names, ["delaunay refinement", "exudation"], "{name}");
    // No vertex moved, none was added or lost.
    assert_eq!(m.vertices, reference.vertices, "{name}");
    assert_eq!(m.features, reference.features, "{name}");
    let mut used = vec![false; m.features.len()];
    for t in m.tetrahedra.chunks_exact(4) {
        let c = t.iter().map(|&v| p(&m.vertices, v)).collect::<Vec<_>>();
        assert!(orient3d(c[0], c[1], c[2], c[3]) > 0.0, "{name}: {t:?} not positive");
        t.iter().for_each(|&v| used[v as usize] = true);
    }
    assert!(used.iter().all(|&u| u), "{name}: a vertex was lost");
    // The same boundary, and the tetrahedra fill exactly the domain.
    assert_eq!(m.boundary, reference.boundary, "{name}");
    assert_eq!(m.boundary_faces, reference.boundary_faces, "{name}");
    assert_eq!(hull(&m), boundary_set(&m.boundary), "{name}: the tetrahedra's boundary is not the boundary");
    let total: f64 = m
        .tetrahedra
        .chunks_exact(4)
        .map(|t| volume([p(&m.vertices, t[0]), p(&m.vertices, t[1]), p(&m.vertices, t[2]), p(&m.vertices, t[3])]))
        .sum();
    assert!((total - poly.volume()).abs() <= 1e-9 * poly.volume(), "{name}: volume {total}");
    // Regular for its weights; the reference is regular for zero weights (Delaunay), the exuded
    // mesh is not (the weights changed it).
    check_regular(&reference.vertices, &reference.tetrahedra, &reference.weights).unwrap();
    check_regular(&m.vertices, &m.tetrahedra, &m.weights).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(m.report.exudation.weighted > 0, "{name}: {:?}", m.report.exudation);
    assert!(check_regular(&m.vertices, &m.tetrahedra, &vec![0.0; m.weights.len()]).is_err(), "{name}: still Delaunay");
    // Weights within (ratio N(v))^2, N(v) the shortest edge at v before exudation.
    let ratio = SliverOptions::default().exudation_weight_ratio;
    let mut nearest = vec![f64::INFINITY; m.weights.len()];
    for t in reference.tetrahedra.chunks_exact(4) {
        for i in 0..4 {
            for j in 0..4 {
                let (a, b) = (p(&m.vertices, t[i]), p(&m.vertices, t[j]));
                let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
                if i != j {
                    nearest[t[i] as usize] = nearest[t[i] as usize].min(d);
                }
            }
        }
    }
    for (v, &w) in m.weights.iter().enumerate() {
        assert!(w >= 0.0 && w <= (ratio * nearest[v]).powi(2), "{name}: weight {w} of {v}, nearest {}", nearest[v]);
    }
    // Better angles.
    let (before, after) = (&m.report.stages[0].quality, &m.report.stages[1].quality);
    println!(
        "{name}: {} -> {} tetrahedra, min dihedral {:.2} -> {:.2}, slivers {} -> {}, {:?}",
        before.tetrahedra,
        after.tetrahedra,
        before.min_dihedral,
        after.min_dihedral,
        before.slivers,
        after.slivers,
        m.report.exudation
    );
    assert!(after.min_dihedral > before.min_dihedral, "{name}: no better");
    assert!(after.slivers < before.slivers, "{name}: no sliver exuded");
    m
}

#[test]
fn sphere_exudes_slivers() {
    verify("sphere", &icosphere(1.0, 2), 0.01);
}

#[test]
fn torus_exudes_slivers() {
    verify("torus", &torus(1.0, 0.4, 12, 6), 0.004);
}

#[test]
fn wedge_exudes_slivers() {
    verify("wedge30", &wedge(30.0), 0.002);
}

#[test]
fn after_odt_and_perturbation_exudation_keeps_the_mesh_regular_and_no_worse() {
    let poly = torus(1.0, 0.4, 12, 6);
    let m = mesh3d(&poly, &options(0.004, only(3, 2, 10))).unwrap();
    let names: Vec<&str> = m.report.stages.iter().map(|s| s.stage).collect();
    assert_eq!(names, ["delaunay refinement", "odt", "perturbation", "exudation"]);
    for w in m.report.stages.windows(2) {
        assert!(w[1].quality.min_dihedral >= w[0].quality.min_dihedral, "{} -> {}", w[0].stage, w[1].stage);
    }
    check_regular(&m.vertices, &m.tetrahedra, &m.weights).unwrap();
    assert_eq!(m, mesh3d(&poly, &options(0.004, only(3, 2, 10))).unwrap(), "not deterministic");
}
