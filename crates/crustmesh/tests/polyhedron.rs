//! Polyhedral domains: the constructors validate with the right volumes and topology, every
//! invalid input is rejected with a message naming the problem, sharp edges are found.

use crustmesh::manifold;
use crustmesh::polyhedron::{cube, icosphere, octahedron, torus, wedge, Polyhedron};
use std::f64::consts::PI;

fn valid(p: &Polyhedron) -> Polyhedron {
    Polyhedron::validated(&p.vertices, &p.triangles).unwrap_or_else(|e| panic!("{e}"))
}

fn error(vertices: &[f64], triangles: &[u32]) -> String {
    match Polyhedron::validated(vertices, triangles) {
        Ok(_) => panic!("accepted an invalid polyhedron"),
        Err(e) => e.to_string(),
    }
}

fn assert_mentions(message: &str, words: &[&str]) {
    for w in words {
        assert!(message.contains(w), "{message:?} does not mention {w:?}");
    }
}

/// Volume by the sum of signed tetrahedra from vertex 0 (independent of the crate's formula).
fn volume_from_vertex0(p: &Polyhedron) -> f64 {
    let v = |i: u32| {
        let i = i as usize * 3;
        [p.vertices[i], p.vertices[i + 1], p.vertices[i + 2]]
    };
    let o = v(0);
    p.triangles
        .chunks(3)
        .map(|t| {
            let (a, b, c) = (v(t[0]), v(t[1]), v(t[2]));
            let (a, b, c) =
                ([0, 1, 2].map(|k| a[k] - o[k]), [0, 1, 2].map(|k| b[k] - o[k]), [0, 1, 2].map(|k| c[k] - o[k]));
            a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])
        })
        .sum::<f64>()
        / 6.0
}

/// Two cubes of side 1, the second translated by `offset`, as one vertex and triangle list.
fn two_cubes(offset: [f64; 3]) -> (Vec<f64>, Vec<u32>) {
    let c = cube(1.0);
    let mut vertices = c.vertices.clone();
    vertices.extend(c.vertices.chunks(3).flat_map(|p| [p[0] + offset[0], p[1] + offset[1], p[2] + offset[2]]));
    let mut triangles = c.triangles.clone();
    triangles.extend(c.triangles.iter().map(|&i| i + 8));
    (vertices, triangles)
}

#[test]
fn constructors_validate_with_their_topology() {
    for (name, p, genus) in [
        ("cube", cube(3.0), 0),
        ("octahedron", octahedron(2.0), 0),
        ("icosphere 0", icosphere(1.0, 0), 0),
        ("icosphere 3", icosphere(2.5, 3), 0),
        ("torus", torus(2.0, 0.5, 24, 12), 1),
        ("wedge 20", wedge(20.0), 0),
        ("wedge 150", wedge(150.0), 0),
    ] {
        let p = valid(&p);
        let report = manifold::check(p.vertex_count(), &p.triangles);
        assert_eq!(report.genus(), Some(genus), "{name}: {report:?}");
        assert_eq!(report.components, 1, "{name}");
        assert!(p.volume() > 0.0, "{name}");
        assert!((p.volume() - volume_from_vertex0(&p)).abs() <= 1e-12 * p.volume(), "{name}");
    }
    assert_eq!(cube(1.0).triangles.len(), 36);
    assert_eq!(icosphere(1.0, 2).triangle_count(), 20 * 16);
    assert_eq!(torus(3.0, 1.0, 10, 5).triangle_count(), 100);
}

#[test]
fn volumes() {
    assert_eq!(valid(&cube(3.0)).volume(), 27.0);
    assert_eq!(valid(&cube(0.5)).volume(), 0.125);
    assert_eq!(valid(&octahedron(3.0)).volume(), 36.0); // 4/3 r^3
    let sphere = 4.0 / 3.0 * PI * 8.0;
    let mut last_error = f64::INFINITY;
    for k in 0..6 {
        let p = valid(&icosphere(2.0, k));
        let v = p.volume();
        assert!((v - volume_from_vertex0(&p)).abs() <= 1e-12 * v, "subdivisions {k}");
        // Inscribed: below the sphere, and closer with every subdivision.
        assert!(v < sphere, "subdivisions {k}: {v}");
        assert!(sphere - v < last_error, "subdivisions {k}");
        last_error = sphere - v;
    }
    assert!(last_error / sphere < 1e-3, "{last_error}");
    let (big, small) = (3.0, 0.75);
    let exact = 2.0 * PI * PI * big * small * small;
    let v = valid(&torus(big, small, 200, 100)).volume();
    assert!((v - exact).abs() / exact < 2e-3, "{v} vs {exact}");
    let coarse = valid(&torus(big, small, 12, 6)).volume();
    assert!((coarse - exact).abs() > (v - exact).abs());
}

#[test]
fn bounding_box() {
    assert_eq!(cube(2.0).bounding_box(), ([0.0; 3], [2.0; 3]));
    assert_eq!(octahedron(1.5).bounding_box(), ([-1.5; 3], [1.5; 3]));
    let (lo, hi) = torus(2.0, 0.5, 40, 16).bounding_box();
    assert!((hi[0] - 2.5).abs() < 1e-12 && (lo[2] + 0.5).abs() < 0.02 && hi[2] <= 0.5);
}

#[test]
fn open_box_is_rejected() {
    let c = cube(1.0);
    let e = error(&c.vertices, &c.triangles[6..]);
    assert_mentions(&e, &["not closed", "edge (", "hole"]);
}

#[test]
fn flipped_face_is_rejected() {
    let c = cube(1.0);
    let mut t = c.triangles.clone();
    t.swap(1, 2);
    let e = error(&c.vertices, &t);
    assert_mentions(&e, &["triangles 0 and", "inconsistent orientation", "flipped"]);
}

#[test]
fn inward_orientation_is_rejected() {
    for p in [cube(1.0), icosphere(1.0, 2), torus(2.0, 1.0, 12, 8)] {
        let t: Vec<u32> = p.triangles.chunks(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
        assert_mentions(&error(&p.vertices, &t), &["oriented inward", "< 0"]);
    }
}

#[test]
fn overlapping_and_touching_cubes() {
    // Disjoint: a valid polyhedron with two components.
    let (v, t) = two_cubes([2.0, 0.0, 0.0]);
    let p = Polyhedron::validated(&v, &t).unwrap();
    assert_eq!(p.report().components, 2);
    assert_eq!(p.volume(), 2.0);
    // Overlapping.
    let (v, t) = two_cubes([0.5, 0.25, 0.125]);
    assert_mentions(&error(&v, &t), &["self-intersection", "intersect"]);
    // One inside the other: the faces do not cross, but an outward cube inside a cube is not a
    // solid. Documented limitation: nesting is not checked, it is accepted.
    // Touching along a face with separate vertex ids: the two faces coincide, a contact, reported
    // as a self-intersection.
    let (v, t) = two_cubes([1.0, 0.0, 0.0]);
    assert_mentions(&error(&v, &t), &["self-intersection"]);
    // Touching along a face with merged vertex ids: the face's edges have four triangles.
    let (mut v, mut t) = two_cubes([1.0, 0.0, 0.0]);
    for i in t.iter_mut() {
        // Vertices 8 + (0, 2, 4, 6) of the second cube are 1, 3, 5, 7 of the first.
        if *i >= 8 && (*i - 8) % 2 == 0 {
            *i = *i - 8 + 1;
        }
    }
    let used: Vec<u32> = {
        let mut u: Vec<u32> = t.clone();
        u.sort_unstable();
        u.dedup();
        u
    };
    let remap = |i: u32| used.binary_search(&i).unwrap() as u32;
    t.iter_mut().for_each(|i| *i = remap(*i));
    v = used.iter().flat_map(|&i| v[3 * i as usize..3 * i as usize + 3].to_vec()).collect();
    assert_mentions(&error(&v, &t), &["non-manifold edge", "4 triangles"]);
    // Touching at one corner with separate vertex ids: a contact at a point.
    let (v, t) = two_cubes([1.0, 1.0, 1.0]);
    assert_mentions(&error(&v, &t), &["self-intersection"]);
    // Touching along an edge with separate ids.
    let (v, t) = two_cubes([1.0, 1.0, 0.0]);
    assert_mentions(&error(&v, &t), &["self-intersection"]);
    // Apart by a hair: valid.
    let (v, t) = two_cubes([1.0 + f64::EPSILON * 2.0, 0.0, 0.0]);
    assert!(Polyhedron::validated(&v, &t).is_ok());
}

#[test]
fn bowtie_vertex_is_rejected() {
    // Two cubes sharing one vertex id: vertex 7 of the first is vertex 0 of the second.
    let c = cube(1.0);
    let mut v = c.vertices.clone();
    v.extend(c.vertices.chunks(3).skip(1).flat_map(|p| [p[0] + 1.0, p[1] + 1.0, p[2] + 1.0]));
    let mut t = c.triangles.clone();
    t.extend(c.triangles.iter().map(|&i| if i == 0 { 7 } else { i + 7 }));
    assert_mentions(&error(&v, &t), &["non-manifold vertex 7", "2 separate fans"]);
}

#[test]
fn folded_face_is_rejected() {
    // A square pyramid over the square 0 1 2 3 whose apex is moved into the base plane, onto the
    // side of triangle (0 1 2): faces fold back onto their neighbours.
    let vertices = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.5, 1.0];
    let triangles = [0, 2, 1, 0, 3, 2, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4];
    assert!(Polyhedron::validated(&vertices, &triangles).is_ok());
    // A flat "pillow": two triangles on each side of the same quad, folded at their shared edges.
    let flat = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.25, 0.25, 0.0];
    let e = error(&flat, &triangles);
    assert_mentions(&e, &["self-intersection"]);
    // A tetrahedron whose apex lies in the plane of the base, outside it, across edge (1, 2):
    // triangle (1 2 3) folds onto the base at edge (1, 2).
    let tet = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let tris = [0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3];
    assert!(Polyhedron::validated(&tet, &tris).is_ok());
    let mut folded = tet;
    folded[9..12].copy_from_slice(&[0.25, 0.25, 0.0]); // apex inside the base: all folded
    assert_mentions(&error(&folded, &tris), &["folded onto each other", "coplanar"]);
}

#[test]
fn degenerate_triangles_are_rejected() {
    let c = cube(1.0);
    // A repeated id.
    let mut t = c.triangles.clone();
    t[1] = t[0];
    assert_mentions(&error(&c.vertices, &t), &["triangle 0", "repeats vertex", "degenerate"]);
    // Collinear vertices: vertex 0 moved onto the segment from 1 to 2? Use the midpoint of 3 and 1.
    let mut v = c.vertices.clone();
    // Triangle 0 is (0, 2, 3); put vertex 0 at the middle of 2 and 3.
    v[0..3].copy_from_slice(&[0.5, 1.0, 0.0]);
    assert_mentions(&error(&v, &c.triangles), &["collinear", "zero area"]);
}

#[test]
fn bad_numbers_and_ids_are_rejected() {
    let c = cube(1.0);
    let mut v = c.vertices.clone();
    v[4] = f64::NAN;
    assert_mentions(&error(&v, &c.triangles), &["vertices[4]", "NaN"]);
    v[4] = 1e300;
    assert_mentions(&error(&v, &c.triangles), &["vertices[4]", "range"]);
    assert_mentions(&error(&c.vertices[..23], &c.triangles), &["vertices", "multiple of 3"]);
    assert_mentions(&error(&c.vertices, &c.triangles[..35]), &["triangles", "multiple of 3"]);
    let mut t = c.triangles.clone();
    t[7] = 8;
    assert_mentions(&error(&c.vertices, &t), &["triangle 2", "triangles[7]", "vertex 8", "out of range"]);
    assert_mentions(&error(&c.vertices, &[]), &["no triangles"]);
    // An unused vertex.
    let mut v = c.vertices.clone();
    v.extend([5.0, 5.0, 5.0]);
    assert_mentions(&error(&v, &c.triangles), &["vertex 8", "used by no triangle"]);
}

/// xorshift64*: reproducible pseudo-random numbers without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn random_perturbations() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let sphere = icosphere(1.0, 3);
    let n = sphere.vertex_count();
    for trial in 0..20 {
        // Small perturbations (well below the edge length, about 0.15) keep it valid.
        let mut v = sphere.vertices.clone();
        v.iter_mut().for_each(|x| *x += 0.01 * (rng.next() - 0.5));
        assert!(Polyhedron::validated(&v, &sphere.triangles).is_ok(), "trial {trial}");
        // Pushing one vertex through the opposite side of the sphere: its triangles cross others.
        let i = (rng.next() * n as f64) as usize % n;
        for k in 0..3 {
            v[3 * i + k] *= -1.2;
        }
        let e = error(&v, &sphere.triangles);
        assert_mentions(&e, &["self-intersection"]);
    }
    // Pushed just inside the centre (not through): still valid, a dent.
    let mut v = sphere.vertices.clone();
    v[0..3].iter_mut().for_each(|x| *x *= 0.5);
    assert!(Polyhedron::validated(&v, &sphere.triangles).is_ok());
}

#[test]
fn cube_sharp_edges() {
    let c = valid(&cube(1.0));
    let sharp = c.sharp_edges(100.0);
    assert_eq!(sharp.len(), 12);
    // The cube's edges are the pairs of vertex ids differing in one bit.
    for [a, b] in &sharp {
        assert!(a < b && (a ^ b).count_ones() == 1, "{a} {b}");
    }
    assert!(c.sharp_edges(80.0).is_empty());
    // The face diagonals are flat (180 degrees): sharp only for a threshold above 180.
    assert_eq!(c.sharp_edges(181.0).len(), 18);
}

#[test]
fn wedge_sharp_edge() {
    for angle in [5.0, 20.0, 45.0] {
        let w = valid(&wedge(angle));
        assert_eq!(w.sharp_edges(angle + 1.0), vec![[0, 3]], "{angle}");
        assert!(w.sharp_edges(angle - 1.0).is_empty(), "{angle}");
    }
    // The two other long edges have (180 - 20) / 2 = 80 degrees, the six end edges 90.
    let w = valid(&wedge(20.0));
    assert_eq!(w.sharp_edges(85.0), vec![[0, 3], [1, 4], [2, 5]]);
    assert_eq!(w.sharp_edges(95.0).len(), 9);
}

#[test]
fn reflex_edge_is_sharp_from_above() {
    // An L-shaped prism (a cube with a quarter cut away) has one reflex edge at 270 degrees.
    // Cross-section in (x, y): the L polygon, extruded along z from 0 to 1, fan-triangulated caps.
    let l = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
    let mut vertices = Vec::new();
    for z in [0.0, 1.0] {
        for p in l {
            vertices.extend([p[0], p[1], z]);
        }
    }
    // Bottom (outward -z): the polygon is counter-clockwise seen from +z, so reversed. Fan from the
    // reflex corner 3, which sees every other corner.
    let mut triangles = Vec::new();
    for k in [4, 5, 0, 1] {
        let next = (k + 1) % 6;
        triangles.extend([3, next, k]);
        triangles.extend([9, k + 6, next + 6]);
    }
    for k in 0..6u32 {
        let next = (k + 1) % 6;
        triangles.extend([k, next, next + 6, k, next + 6, k + 6]);
    }
    let p = Polyhedron::validated(&vertices, &triangles).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(p.volume(), 3.0);
    // At 100: the 17 convex 90-degree edges (6 vertical less the reflex one, 12 on the caps) and the
    // reflex one (270 > 260).
    let sharp = p.sharp_edges(100.0);
    assert!(sharp.contains(&[3, 9]));
    assert_eq!(sharp.len(), 18);
    // At 85: none.
    assert!(p.sharp_edges(85.0).is_empty());
}

#[test]
#[ignore = "timing: run with --ignored --nocapture in release"]
fn timing_large_inputs() {
    for p in [icosphere(1.0, 6), torus(3.0, 1.0, 400, 125), icosphere(1.0, 7)] {
        let start = std::time::Instant::now();
        let q = Polyhedron::validated(&p.vertices, &p.triangles).unwrap();
        println!("{} triangles: validated in {:?}", q.triangle_count(), start.elapsed());
    }
}
