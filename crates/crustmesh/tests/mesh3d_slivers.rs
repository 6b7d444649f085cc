//! Sliver removal (ODT smoothing, then perturbation) keeps a conforming Delaunay mesh of the same
//! domain: positively oriented tetrahedra that are exactly the inside Delaunay tetrahedra of the
//! vertices, the same boundary triangles and boundary vertices (bit for bit) as without sliver
//! removal, the polyhedron's volume; the smallest dihedral angle never decreases from stage to
//! stage; runs are deterministic; bad options are named.

use std::collections::HashSet;

use crustmesh::delaunay3d::{check, delaunay3d, orient3d, FACES};
use crustmesh::mesh3d::quality::{dihedral_angles, volume};
use crustmesh::mesh3d::{mesh3d, Feature, Mesh3d, Mesh3dOptions, SliverOptions};
use crustmesh::polyhedron::{cube, icosphere, torus, wedge, Polyhedron};
use crustmesh::Error;

fn p(v: &[f64], i: u32) -> [f64; 3] {
    let i = i as usize * 3;
    [v[i], v[i + 1], v[i + 2]]
}

fn corners(m: &Mesh3d, t: &[u32]) -> [[f64; 3]; 4] {
    [0, 1, 2, 3].map(|k| p(&m.vertices, t[k]))
}

fn options(max_volume: f64, slivers: SliverOptions) -> Mesh3dOptions {
    Mesh3dOptions { max_volume, slivers, ..Mesh3dOptions::default() }
}

fn no_slivers() -> SliverOptions {
    SliverOptions { odt_iterations: 0, perturbation_rounds: 0, exudation_rounds: 0, ..SliverOptions::default() }
}

/// ODT and perturbation, without exudation (which leaves the Delaunay tetrahedralization for a
/// regular one: `tests/mesh3d_exudation.rs`).
fn unweighted() -> SliverOptions {
    SliverOptions { exudation_rounds: 0, ..SliverOptions::default() }
}

/// A triangle rotated so that its smallest id comes first (orientation kept).
fn rotated(t: &[u32]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

fn boundary_set(b: &[u32]) -> HashSet<[u32; 3]> {
    b.chunks_exact(3).map(rotated).collect()
}

fn sorted4(t: &[u32]) -> [u32; 4] {
    let mut s = [t[0], t[1], t[2], t[3]];
    s.sort_unstable();
    s
}

fn min_angle(c: [[f64; 3]; 4]) -> f64 {
    dihedral_angles(c).into_iter().fold(f64::INFINITY, f64::min)
}

/// Meshes `poly` without and with sliver removal and checks every property; returns both.
fn verify(name: &str, poly: &Polyhedron, max_volume: f64) -> (Mesh3d, Mesh3d) {
    let reference = mesh3d(poly, &options(max_volume, no_slivers())).unwrap();
    let m = mesh3d(poly, &options(max_volume, unweighted())).unwrap();
    assert!(m.report.conform.complete, "{name}: {:?}", m.report.conform);
    let names: Vec<&str> = m.report.stages.iter().map(|s| s.stage).collect();
    assert_eq!(names, ["delaunay refinement", "odt", "perturbation"], "{name}");
    assert_eq!(reference.report.stages.len(), 1, "{name}");
    assert_eq!(reference.report.stages[0], m.report.stages[0], "{name}: refinement differs");

    // Same vertices on the boundary, bit for bit; only interior Steiner points moved.
    assert_eq!(m.features, reference.features, "{name}");
    assert_eq!(m.vertices.len(), reference.vertices.len(), "{name}");
    let mut moved = 0;
    for (i, f) in m.features.iter().enumerate() {
        let (a, b) = (p(&m.vertices, i as u32), p(&reference.vertices, i as u32));
        let same = a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits());
        if *f != Feature::Volume {
            assert!(same, "{name}: boundary vertex {i} ({f:?}) moved from {b:?} to {a:?}");
        } else if !same {
            moved += 1;
        }
    }
    let interior = m.features.iter().filter(|f| **f == Feature::Volume).count();
    assert!(interior > 0, "{name}: no interior vertices to move");
    assert!(moved > 0, "{name}: nothing moved ({interior} interior vertices)");

    // Same boundary triangles, same orientation, same input triangles.
    assert_eq!(boundary_set(&m.boundary), boundary_set(&reference.boundary), "{name}: boundary changed");
    assert_eq!(m.boundary.len(), reference.boundary.len(), "{name}");
    assert_eq!(m.boundary_faces.len() * 3, m.boundary.len(), "{name}");

    // Positive tetrahedra (exact), every vertex used.
    let mut used = vec![false; m.features.len()];
    for t in m.tetrahedra.chunks_exact(4) {
        let c = corners(&m, t);
        assert!(orient3d(c[0], c[1], c[2], c[3]) > 0.0, "{name}: tetrahedron {t:?} not positive");
        for &v in t {
            used[v as usize] = true;
        }
    }
    assert!(used.iter().all(|&u| u), "{name}: an unused vertex");

    // The tetrahedra are Delaunay tetrahedra of the vertices, and the boundary of their union is
    // exactly the boundary triangles (each face of the union once, oriented outwards): so they are
    // the inside of the Delaunay tetrahedralization.
    let fresh = delaunay3d(&m.vertices).unwrap();
    check(&m.vertices, &fresh).unwrap();
    let all: HashSet<[u32; 4]> = fresh.tetrahedra.chunks_exact(4).map(sorted4).collect();
    for t in m.tetrahedra.chunks_exact(4) {
        assert!(all.contains(&sorted4(t)), "{name}: {t:?} is not a Delaunay tetrahedron");
    }
    let mut faces: std::collections::HashMap<[u32; 3], [u32; 3]> = Default::default();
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
    let hull: HashSet<[u32; 3]> = faces.values().map(|f| rotated(f)).collect();
    assert_eq!(hull, boundary_set(&m.boundary), "{name}: the tetrahedra's boundary is not the boundary");

    // Volume.
    let total: f64 = m.tetrahedra.chunks_exact(4).map(|t| volume(corners(&m, t))).sum();
    let expected = poly.volume();
    assert!((total - expected).abs() <= 1e-9 * expected.abs(), "{name}: volume {total} vs {expected}");
    assert!((m.report.quality.total_volume - expected).abs() <= 1e-9 * expected.abs(), "{name}");

    // The smallest dihedral angle never decreases from stage to stage; sliver count does not grow.
    let stages = &m.report.stages;
    for w in stages.windows(2) {
        assert!(
            w[1].quality.min_dihedral >= w[0].quality.min_dihedral,
            "{name}: {} -> {}: {} < {}",
            w[0].stage,
            w[1].stage,
            w[1].quality.min_dihedral,
            w[0].quality.min_dihedral
        );
    }
    let (first, last) = (&stages[0].quality, &stages[2].quality);
    assert!(last.slivers <= first.slivers, "{name}: {} slivers, {} before", last.slivers, first.slivers);
    assert_eq!(*last, m.report.quality, "{name}");
    let boundary_slivers = m
        .tetrahedra
        .chunks_exact(4)
        .filter(|t| min_angle(corners(&m, t)) < 15.0 && t.iter().all(|&v| m.features[v as usize] != Feature::Volume))
        .count();
    let below10 = |m: &Mesh3d| m.tetrahedra.chunks_exact(4).filter(|t| min_angle(corners(m, t)) < 10.0).count();
    for s in stages {
        let q = &s.quality;
        println!(
            "{name}: {:>20}: tets {} min {:.2} mean-min {:.2} slivers<15 {}",
            s.stage, q.tetrahedra, q.min_dihedral, q.mean_min_dihedral, q.slivers,
        );
    }
    println!("{name}: slivers<10: {} before, {} after", below10(&reference), below10(&m));
    println!(
        "{name}: {moved} of {interior} interior vertices moved, {boundary_slivers} slivers with four boundary vertices"
    );
    (reference, m)
}

#[test]
fn cube_keeps_its_boundary_and_loses_slivers() {
    let (_, m) = verify("cube", &cube(1.0), 0.002);
    let q = &m.report.stages;
    assert!(q[2].quality.min_dihedral > q[0].quality.min_dihedral, "no improvement");
}

#[test]
fn sphere_keeps_its_boundary_and_loses_slivers() {
    let (_, m) = verify("sphere", &icosphere(1.0, 2), 0.01);
    let q = &m.report.stages;
    assert!(q[2].quality.slivers < q[0].quality.slivers, "no sliver removed");
}

#[test]
fn torus_keeps_its_boundary() {
    verify("torus", &torus(1.0, 0.4, 12, 6), 0.004);
}

#[test]
fn wedge_keeps_its_boundary() {
    verify("wedge30", &wedge(30.0), 0.002);
}

#[test]
fn sliver_removal_is_deterministic() {
    let poly = icosphere(1.0, 2);
    let o = options(0.01, SliverOptions::default());
    let a = mesh3d(&poly, &o).unwrap();
    let b = mesh3d(&poly, &o).unwrap();
    assert_eq!(a, b);
}

#[test]
fn stages_run_only_when_asked() {
    let poly = cube(1.0);
    let reference = mesh3d(&poly, &options(0.005, no_slivers())).unwrap();
    let names = |s: SliverOptions| -> Vec<&'static str> {
        mesh3d(&poly, &options(0.005, s)).unwrap().report.stages.iter().map(|s| s.stage).collect()
    };
    assert_eq!(names(no_slivers()), ["delaunay refinement"]);
    assert_eq!(names(SliverOptions { odt_iterations: 2, ..no_slivers() }), ["delaunay refinement", "odt"]);
    assert_eq!(
        names(SliverOptions { perturbation_rounds: 2, ..no_slivers() }),
        ["delaunay refinement", "perturbation"]
    );
    assert_eq!(names(SliverOptions { exudation_rounds: 2, ..no_slivers() }), ["delaunay refinement", "exudation"]);
    assert_eq!(names(SliverOptions::default()), ["delaunay refinement", "odt", "perturbation", "exudation"]);
    // Nothing run: the mesh is the refinement's, untouched.
    let again = mesh3d(&poly, &options(0.005, no_slivers())).unwrap();
    assert_eq!(again, reference);
    // Perturbation alone keeps the boundary too and does not lower the smallest angle.
    let m = mesh3d(&poly, &options(0.005, SliverOptions { perturbation_rounds: 5, ..no_slivers() })).unwrap();
    assert_eq!(boundary_set(&m.boundary), boundary_set(&reference.boundary));
    assert!(m.report.stages[1].quality.min_dihedral >= m.report.stages[0].quality.min_dihedral);
}

#[test]
fn bad_options_are_named() {
    let poly = cube(1.0);
    let cases: [(SliverOptions, &str); 10] = [
        (SliverOptions { exudation_weight_ratio: 0.0, ..SliverOptions::default() }, "exudationWeightRatio"),
        (SliverOptions { exudation_weight_ratio: 0.5, ..SliverOptions::default() }, "exudationWeightRatio"),
        (SliverOptions { exudation_weight_ratio: f64::NAN, ..SliverOptions::default() }, "exudationWeightRatio"),
        (SliverOptions { target_angle: f64::NAN, ..SliverOptions::default() }, "targetAngle"),
        (SliverOptions { target_angle: 80.0, ..SliverOptions::default() }, "targetAngle"),
        (SliverOptions { odt_tolerance: -1.0, ..SliverOptions::default() }, "odtTolerance"),
        (SliverOptions { step: 0.0, ..SliverOptions::default() }, "step"),
        (SliverOptions { step: 2.0, ..SliverOptions::default() }, "step"),
        (SliverOptions { guard_margin: -0.1, ..SliverOptions::default() }, "guardMargin"),
        (SliverOptions { guard_margin: f64::INFINITY, ..SliverOptions::default() }, "guardMargin"),
    ];
    for (s, field) in cases {
        match mesh3d(&poly, &options(f64::INFINITY, s)) {
            Err(Error::InvalidArgument { argument, .. }) => assert_eq!(argument, field),
            other => panic!("{field}: {other:?}"),
        }
    }
}
