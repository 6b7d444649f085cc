//! Conforming boundary recovery of polyhedra: every input triangle is a union of boundary
//! triangles of the inside tetrahedra (areas within 1e-12 relative), the inside volume is the
//! polyhedron's, every inside tetrahedron's centroid is inside the polyhedron (winding number),
//! Steiner points lie on the features they are tagged with.

use crustmesh::mesh3d::{conforming, ConformOptions, ConformingMesh, Feature};
use crustmesh::polyhedron::{cube, icosphere, torus, wedge, Polyhedron};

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
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
fn area(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    0.5 * norm(cross(sub(b, a), sub(c, a)))
}

/// The winding number of the closed surface around `q` (solid angles, Van Oosterom and Strackee).
fn winding(poly: &Polyhedron, q: [f64; 3]) -> f64 {
    let mut total = 0.0;
    for t in poly.triangles.chunks_exact(3) {
        let (a, b, c) =
            (sub(p(&poly.vertices, t[0]), q), sub(p(&poly.vertices, t[1]), q), sub(p(&poly.vertices, t[2]), q));
        let (la, lb, lc) = (norm(a), norm(b), norm(c));
        let num = dot(a, cross(b, c));
        let den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
        total += 2.0 * num.atan2(den);
    }
    total / (4.0 * std::f64::consts::PI)
}

/// The boundary conforms: every boundary triangle lies in its facet (in the plane of the facet's
/// triangles, inside one of them, oriented as they are) and the areas of each facet's boundary
/// triangles sum to the facet's area, so each facet (each input triangle, when nothing is merged)
/// is a union of boundary triangles.
fn check_boundary(poly: &Polyhedron, name: &str, v: &[f64], boundary: &[u32], faces: &[u32], facets: &[Vec<u32>]) {
    let (lo, hi) = poly.bounding_box();
    let size = norm(sub(hi, lo));
    let tri = |t: u32| {
        let t = &poly.triangles[3 * t as usize..3 * t as usize + 3];
        (p(v, t[0]), p(v, t[1]), p(v, t[2]))
    };
    // Every input triangle in exactly one facet, each facet flat.
    let mut seen = vec![0; poly.triangle_count()];
    for f in facets {
        for &t in f {
            seen[t as usize] += 1;
        }
    }
    assert!(seen.iter().all(|&c| c == 1), "{name}: facets do not partition the triangles");
    let mut covered = vec![0.0; facets.len()];
    for (k, q) in boundary.chunks_exact(3).enumerate() {
        let f = faces[k] as usize;
        assert!(f < facets.len(), "{name}: boundary triangle {q:?} in no facet");
        let q = [p(v, q[0]), p(v, q[1]), p(v, q[2])];
        let (a, b, c) = tri(facets[f][0]);
        let n = cross(sub(b, a), sub(c, a));
        for x in q {
            assert!(dot(n, sub(x, a)).abs() / norm(n) <= 1e-14 * size, "{name}: off the plane of facet {f}");
        }
        // Inside one of the facet's triangles (barycentric, with rounding): its centroid.
        let g = [0, 1, 2].map(|i| (q[0][i] + q[1][i] + q[2][i]) / 3.0);
        let inside = facets[f].iter().any(|&t| {
            let (a, b, c) = tri(t);
            [(a, b), (b, c), (c, a)].iter().all(|&(u, w)| dot(cross(sub(w, u), sub(g, u)), n) >= -1e-13 * dot(n, n))
        });
        assert!(inside, "{name}: boundary triangle outside facet {f}");
        assert!(dot(cross(sub(q[1], q[0]), sub(q[2], q[0])), n) > 0.0, "{name}: boundary triangle reversed");
        covered[f] += area(q[0], q[1], q[2]);
    }
    for (f, ts) in facets.iter().enumerate() {
        let whole: f64 = ts
            .iter()
            .map(|&t| {
                let (a, b, c) = tri(t);
                area(a, b, c)
            })
            .sum();
        assert!((covered[f] - whole).abs() <= 1e-12 * whole, "{name}: facet {f} covered {} of {whole}", covered[f]);
    }
}

fn verify(poly: &Polyhedron, name: &str) -> ConformingMesh {
    verify_with(poly, name, &ConformOptions::default())
}

fn verify_with(poly: &Polyhedron, name: &str, options: &ConformOptions) -> ConformingMesh {
    let mesh = conforming(poly, options).unwrap();
    let r = mesh.report;
    assert!(r.complete, "{name}: {r:?}");
    let v = &mesh.vertices;
    let (lo, hi) = poly.bounding_box();
    let size = norm(sub(hi, lo));
    // Features: Steiner points on their edge (within rounding) or in their triangle's plane.
    for (i, f) in mesh.features.iter().enumerate() {
        let x = p(v, i as u32);
        match *f {
            Feature::Corner(c) => assert_eq!(c as usize, i),
            Feature::Edge(e) => {
                let [a, b] = mesh.edges[e as usize];
                let (pa, pb) = (p(v, a), p(v, b));
                let d = norm(cross(sub(pb, pa), sub(x, pa))) / norm(sub(pb, pa));
                assert!(d <= 1e-14 * size, "{name}: vertex {i} is {d} off its edge");
            }
            Feature::Face(f) => {
                let t = mesh.facets[f as usize][0] as usize;
                let t = &poly.triangles[3 * t..3 * t + 3];
                let (a, b, c) = (p(v, t[0]), p(v, t[1]), p(v, t[2]));
                let n = cross(sub(b, a), sub(c, a));
                let d = dot(n, sub(x, a)).abs() / norm(n);
                assert!(d <= 1e-14 * size, "{name}: vertex {i} is {d} off its face");
            }
            Feature::Volume => panic!("{name}: boundary recovery added an interior point"),
        }
    }
    check_boundary(poly, name, &mesh.vertices, &mesh.boundary, &mesh.boundary_faces, &mesh.facets);
    // Volume and centroids.
    let vol: f64 = mesh.volumes().iter().sum();
    let want = poly.volume();
    assert!((vol - want).abs() <= 1e-9 * want, "{name}: volume {vol} against {want}");
    for t in mesh.tetrahedra.chunks_exact(4) {
        let c = [0, 1, 2].map(|k| t.iter().map(|&i| p(v, i)[k]).sum::<f64>() / 4.0);
        let w = winding(poly, c);
        assert!((w - 1.0).abs() < 1e-6, "{name}: centroid {c:?} of {t:?} has winding number {w}");
    }
    println!("{name}: {r:?}, {} vertices, {} tetrahedra", mesh.features.len(), mesh.tetrahedra.len() / 4);
    mesh
}

#[test]
fn cube_is_recovered() {
    let m = verify(&cube(1.0), "cube");
    assert_eq!(m.boundary.len() / 3, m.boundary_faces.len());
    verify(&cube(3.5), "cube 3.5");
}

#[test]
fn icosphere_is_recovered() {
    let m = verify(&icosphere(1.0, 1), "icosphere(1, 1)");
    // Convex, no cospherical trouble: the Delaunay tetrahedralization of the vertices conforms.
    assert_eq!(m.report.edge_points + m.report.face_points, 0);
}

#[test]
fn wedge_is_recovered() {
    verify(&wedge(30.0), "wedge(30)");
    // Acute dihedral angles: only missing subfaces refined.
    let missing_only = ConformOptions { max_steiner: 5000, split_encroached_subfaces: false, ..Default::default() };
    for angle in [90.0, 120.0, 150.0] {
        verify_with(&wedge(angle), &format!("wedge({angle}), missing subfaces only"), &missing_only);
    }
    verify_with(&torus(2.0, 0.7, 8, 5), "torus, missing subfaces only", &missing_only);
}

#[test]
fn torus_is_recovered() {
    let m = verify(&torus(2.0, 0.7, 8, 5), "torus(2, 0.7, 8, 5)");
    assert!(m.report.edge_points + m.report.face_points > 0);
}

#[test]
fn budget_is_respected() {
    let m = conforming(&torus(2.0, 0.7, 8, 5), &ConformOptions { max_steiner: 3, ..Default::default() }).unwrap();
    assert!(!m.report.complete);
    assert!(m.features.len() <= 8 * 5 + 3);
}

#[test]
fn bad_polyhedra_are_errors() {
    let c = cube(1.0);
    let inward: Vec<u32> = c.triangles.chunks(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
    let e = conforming(&Polyhedron { vertices: c.vertices.clone(), triangles: inward }, &ConformOptions::default());
    assert!(e.unwrap_err().to_string().contains("inward"));
    let mut v = c.vertices.clone();
    v[0] = f64::NAN;
    assert!(
        conforming(&Polyhedron { vertices: v, triangles: c.triangles.clone() }, &ConformOptions::default()).is_err()
    );
}

/// wedge(120) has two 30-degree dihedral edges, wedge(90) two 45-degree ones: with the default
/// protection (a vertex on one face does not encroach the other across an acute edge) the face
/// stage does not cascade there.
#[test]
fn acute_dihedral_angles_are_protected() {
    for angle in [90.0, 120.0] {
        verify(&wedge(angle), &format!("wedge({angle})"));
    }
}

/// Without merging, every input triangle is its own facet, and is a union of boundary triangles.
#[test]
fn triangles_conform_without_merging() {
    let o = ConformOptions { merge_coplanar: false, ..Default::default() };
    let m = verify_with(&cube(1.0), "cube, triangles as facets", &o);
    assert_eq!(m.facets.len(), 12);
    let merged = verify(&cube(1.0), "cube");
    assert_eq!(merged.facets.len(), 6);
    // A long box: its faces' diagonals make 9.5-degree angles with its edges, which only
    // matter when they are constraints.
    let mut b = cube(1.0);
    for (i, x) in b.vertices.iter_mut().enumerate() {
        *x *= [3.0, 1.0, 0.5][i % 3];
    }
    let m = verify(&b, "box 3 x 1 x 0.5");
    assert!(m.features.len() < 100, "{} vertices", m.features.len());
}

#[test]
fn more_domains() {
    use crustmesh::polyhedron::octahedron;
    verify(&octahedron(1.0), "octahedron");
    verify(&icosphere(2.0, 2), "icosphere(2, 2)");
    verify(&torus(3.0, 1.0, 12, 6), "torus(3, 1, 12, 6)");
    // A thin slab: each big face's vertices encroach the other's subfaces, so the face stage
    // inserts circumcentres.
    let mut slab = cube(1.0);
    for z in slab.vertices.iter_mut().skip(2).step_by(3) {
        *z *= 0.125;
    }
    let m = verify(&slab, "slab 1 x 1 x 0.125");
    assert!(m.report.face_points > 0);
}

// ---- the whole pipeline: refinement and sliver removal ----

use crustmesh::delaunay3d::orient3d;
use crustmesh::mesh3d::quality::tet_quality;
use crustmesh::mesh3d::{mesh3d, Mesh3d, Mesh3dOptions, SliverOptions};

/// Checks what `mesh3d` guarantees on `poly`: complete, positively oriented tetrahedra (exact),
/// centroids inside, the boundary conforming to the facets, the volume; the radius-edge bound
/// met after refinement (run without sliver removal), then the run with sliver removal.
fn pipeline(poly: &Polyhedron, name: &str, options: &Mesh3dOptions) -> Mesh3d {
    let mut plain = *options;
    plain.slivers = SliverOptions { odt_iterations: 0, perturbation_rounds: 0, exudation_rounds: 0, ..options.slivers };
    let dr = mesh3d(poly, &plain).unwrap();
    assert!(dr.report.complete, "{name}: {:?}", dr.report);
    for t in dr.tetrahedra.chunks_exact(4) {
        let v = &dr.vertices;
        let c = [0, 1, 2].map(|k| t.iter().map(|&i| p(v, i)[k]).sum::<f64>() / 4.0);
        assert!((winding(poly, c) - 1.0).abs() < 1e-6, "{name}: centroid {c:?} outside after refinement");
    }
    let q = tet_quality(&dr.vertices, &dr.tetrahedra, 10.0);
    assert!(q.max_radius_edge <= options.radius_edge * (1.0 + 1e-9), "{name}: radius-edge {}", q.max_radius_edge);
    let m = mesh3d(poly, options).unwrap();
    assert!(m.report.complete, "{name}: {:?}", m.report);
    let v = &m.vertices;
    for t in m.tetrahedra.chunks_exact(4) {
        assert!(orient3d(p(v, t[0]), p(v, t[1]), p(v, t[2]), p(v, t[3])) > 0.0, "{name}: {t:?} not positive");
        let c = [0, 1, 2].map(|k| t.iter().map(|&i| p(v, i)[k]).sum::<f64>() / 4.0);
        assert!(
            (winding(poly, c) - 1.0).abs() < 1e-6,
            "{name}: centroid {c:?} outside: {} {:?} {:?}",
            winding(poly, c),
            t,
            t.iter()
                .map(|&i| (
                    m.features[i as usize],
                    p(v, i),
                    (0..3).map(|k| p(v, i)[k] * p(v, i)[k]).sum::<f64>().sqrt()
                ))
                .collect::<Vec<_>>()
        );
    }
    check_boundary(poly, name, v, &m.boundary, &m.boundary_faces, &m.facets);
    let q = tet_quality(v, &m.tetrahedra, options.sliver_angle);
    let want = poly.volume();
    assert!((q.total_volume - want).abs() <= 1e-9 * want, "{name}: volume {} against {want}", q.total_volume);
    assert_eq!(q, m.report.quality, "{name}: the report is the mesh's quality");
    let stages: Vec<String> =
        m.report.stages.iter().map(|s| format!("{} {:.2}", s.stage, s.quality.min_dihedral)).collect();
    println!("{name}: {} tetrahedra, min dihedral per stage {stages:?}", m.tetrahedra.len() / 4);
    m
}

/// The bar: after sliver removal, no dihedral angle below 10 degrees on the cube, the
/// sphere and the torus, with the radius-edge bound met after refinement.
#[test]
fn meshes_of_the_cube_sphere_and_torus_have_no_slivers() {
    let o = Mesh3dOptions { max_volume: 0.002, ..Default::default() };
    for (name, poly) in [("cube", cube(1.0)), ("sphere", icosphere(1.0, 2)), ("torus", torus(1.0, 0.4, 16, 8))] {
        let m = pipeline(&poly, name, &o);
        assert!(m.report.quality.min_dihedral >= 10.0, "{name}: {:?}", m.report.stages);
    }
}

/// A sharp dihedral edge (30 degrees): complete, bounds met away from it. Perturbation leaves the
/// smallest dihedral angle at 12.94 degrees, and exudation, the last stage, takes it to 15.73
/// (BENCHMARKS.md, the sliver stages); the stages are deterministic, the tolerance is the figures'
/// rounding.
#[test]
fn a_sharp_wedge_is_meshed() {
    let m = pipeline(&wedge(30.0), "wedge(30)", &Mesh3dOptions { max_volume: 0.002, ..Default::default() });
    let stage = |name: &str| {
        m.report
            .stages
            .iter()
            .find(|s| s.stage == name)
            .unwrap_or_else(|| panic!("no stage {name}"))
            .quality
            .min_dihedral
    };
    let (perturbed, exuded) = (stage("perturbation"), stage("exudation"));
    assert!((perturbed - 12.94).abs() <= WEDGE_ANGLE_TOLERANCE, "after perturbation: {perturbed}");
    assert!((exuded - 15.73).abs() <= WEDGE_ANGLE_TOLERANCE, "after exudation: {exuded}");
    assert_eq!(m.report.quality.min_dihedral, exuded, "exudation is the last stage");
}

/// The wedge's angles are quoted to two decimals.
const WEDGE_ANGLE_TOLERANCE: f64 = 0.005;

/// A tighter radius-edge bound makes more, rounder tetrahedra.
#[test]
fn a_tighter_bound_refines_more() {
    let loose = pipeline(&icosphere(1.0, 2), "sphere at 2", &Mesh3dOptions::default());
    let tight =
        pipeline(&icosphere(1.0, 2), "sphere at 1.4", &Mesh3dOptions { radius_edge: 1.4, ..Default::default() });
    assert!(tight.tetrahedra.len() > loose.tetrahedra.len());
}

#[test]
fn bad_options_are_named() {
    for (o, name) in [
        (Mesh3dOptions { radius_edge: 0.5, ..Default::default() }, "radiusEdge"),
        (Mesh3dOptions { max_volume: -1.0, ..Default::default() }, "maxVolume"),
        (Mesh3dOptions { sliver_angle: f64::NAN, ..Default::default() }, "sliverAngle"),
    ] {
        let e = mesh3d(&cube(1.0), &o).unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
}

/// The subsegments, from the features: each input edge a chain from its first vertex to its
/// second through exactly the Steiner points on it, every piece a boundary edge.
#[test]
fn subsegments_chain_each_input_edge() {
    for (name, poly) in [("cube", cube(1.0)), ("wedge", wedge(30.0)), ("icosphere", icosphere(1.0, 1))] {
        let m = mesh3d(&poly, &Mesh3dOptions { max_volume: 0.01, ..Default::default() }).unwrap();
        assert!(m.report.complete, "{name}");
        let subs = m.subsegments();
        let mut boundary_edges = std::collections::HashSet::new();
        for f in m.boundary.chunks_exact(3) {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                boundary_edges.insert([a.min(b), a.max(b)]);
            }
        }
        assert!(subs.iter().all(|&[a, b]| boundary_edges.contains(&[a.min(b), a.max(b)])), "{name}");
        let on_edges = m.features.iter().filter(|f| matches!(f, Feature::Edge(_))).count();
        assert_eq!(subs.len(), m.edges.len() + on_edges, "{name}");
        let mut k = 0;
        for (e, &[a, b]) in m.edges.iter().enumerate() {
            let inner = m.features.iter().filter(|&&f| f == Feature::Edge(e as u32)).count();
            let chain = &subs[k..k + inner + 1];
            assert_eq!(chain[0][0], a, "{name}: edge {e} starts at its first vertex");
            assert_eq!(chain[inner][1], b, "{name}: edge {e} ends at its second vertex");
            assert!(chain.windows(2).all(|w| w[0][1] == w[1][0]), "{name}: edge {e} is a chain");
            k += inner + 1;
        }
    }
}
