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
            Feature::Face(t) => {
                let t = &poly.triangles[3 * t as usize..3 * t as usize + 3];
                let (a, b, c) = (p(v, t[0]), p(v, t[1]), p(v, t[2]));
                let n = cross(sub(b, a), sub(c, a));
                let d = dot(n, sub(x, a)).abs() / norm(n);
                assert!(d <= 1e-14 * size, "{name}: vertex {i} is {d} off its face");
            }
        }
    }
    // Boundary triangles cover each input triangle: mapped to it, in its plane and inside it, areas
    // summing to its area; every boundary triangle is mapped.
    let nf = poly.triangle_count();
    let mut covered = vec![0.0; nf];
    for (k, tri) in mesh.boundary.chunks_exact(3).enumerate() {
        let f = mesh.boundary_faces[k];
        assert!((f as usize) < nf, "{name}: boundary triangle {tri:?} in no input triangle");
        let t = &poly.triangles[3 * f as usize..3 * f as usize + 3];
        let (a, b, c) = (p(v, t[0]), p(v, t[1]), p(v, t[2]));
        let n = cross(sub(b, a), sub(c, a));
        let q = [p(v, tri[0]), p(v, tri[1]), p(v, tri[2])];
        for x in q {
            assert!(dot(n, sub(x, a)).abs() / norm(n) <= 1e-14 * size, "{name}: off the plane");
            // Inside the triangle (barycentric, with rounding).
            for (u, w) in [(a, b), (b, c), (c, a)] {
                assert!(dot(cross(sub(w, u), sub(x, u)), n) >= -1e-13 * dot(n, n), "{name}: outside {f}");
            }
        }
        // Same orientation as the input triangle (outward).
        assert!(dot(cross(sub(q[1], q[0]), sub(q[2], q[0])), n) > 0.0, "{name}: boundary triangle reversed");
        covered[f as usize] += area(q[0], q[1], q[2]);
    }
    for (f, t) in poly.triangles.chunks_exact(3).enumerate() {
        let whole = area(p(v, t[0]), p(v, t[1]), p(v, t[2]));
        assert!((covered[f] - whole).abs() <= 1e-12 * whole, "{name}: face {f} covered {} of {whole}", covered[f]);
    }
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
    let missing_only = ConformOptions { max_steiner: 5000, split_encroached_subfaces: false };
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

/// Open: wedge(120) has two 30-degree dihedral edges (wedge(90) two 45-degree ones), and the face
/// stage cascades there
/// (circumcentres on one face encroach the subfaces of the other). Prints the reports for growing
/// budgets (`cargo test --release --test mesh3d -- --ignored --nocapture`).
#[test]
#[ignore]
fn acute_dihedral_angles_cascade() {
    for budget in [100, 1000, 4000] {
        let m = conforming(&wedge(120.0), &ConformOptions { max_steiner: budget, ..Default::default() }).unwrap();
        println!("wedge(120), budget {budget}: {:?}", m.report);
    }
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
