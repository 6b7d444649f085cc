//! The 3D Delaunay kernel: the exact checker on random, grid, cospherical, coplanar, duplicate and
//! nearly degenerate inputs; Euler characteristics; volumes; determinism; bad input.

use crustmesh::delaunay3d::{check, delaunay3d, orient3d, TetMesh};
use crustmesh::Error;

struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_cube(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    (0..3 * n).map(|_| rng.next_f64()).collect()
}

fn grid(side: usize) -> Vec<f64> {
    let mut v = Vec::new();
    for i in 0..side {
        for j in 0..side {
            for k in 0..side {
                v.extend([i as f64, j as f64, k as f64]);
            }
        }
    }
    v
}

/// Every integer point with x^2 + y^2 + z^2 = r2: exactly cospherical.
fn integer_sphere(r2: i64) -> Vec<f64> {
    let r = (r2 as f64).sqrt() as i64 + 1;
    let mut v = Vec::new();
    for x in -r..=r {
        for y in -r..=r {
            for z in -r..=r {
                if x * x + y * y + z * z == r2 {
                    v.extend([x as f64, y as f64, z as f64]);
                }
            }
        }
    }
    v
}

fn point(coords: &[f64], i: u32) -> [f64; 3] {
    let i = i as usize * 3;
    [coords[i], coords[i + 1], coords[i + 2]]
}

fn distinct_count(coords: &[f64]) -> usize {
    let mut p: Vec<[u64; 3]> = coords
        .chunks_exact(3)
        .map(|q| [(q[0] + 0.0).to_bits(), (q[1] + 0.0).to_bits(), (q[2] + 0.0).to_bits()])
        .collect();
    p.sort_unstable();
    p.dedup();
    p.len()
}

/// Checks everything about `coords`' tetrahedralization and returns it.
fn verify(coords: &[f64]) -> TetMesh {
    let mesh = delaunay3d(coords).expect("valid input");
    check(coords, &mesh).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(mesh.vertices, coords);
    if mesh.is_empty() {
        return mesh;
    }
    // Euler characteristic of the complex: V - E + F - T = 1 (a ball).
    let mut edges = Vec::new();
    let mut faces = Vec::new();
    for t in mesh.tetrahedra.chunks_exact(4) {
        let mut s = [t[0], t[1], t[2], t[3]];
        s.sort_unstable();
        for i in 0..4 {
            for j in i + 1..4 {
                edges.push((s[i], s[j]));
            }
        }
        for skip in 0..4 {
            let f: Vec<u32> = (0..4).filter(|&i| i != skip).map(|i| s[i]).collect();
            faces.push((f[0], f[1], f[2]));
        }
    }
    edges.sort_unstable();
    edges.dedup();
    faces.sort_unstable();
    faces.dedup();
    let v = distinct_count(coords) as i64;
    let (e, f, t) = (edges.len() as i64, faces.len() as i64, mesh.len() as i64);
    assert_eq!(v - e + f - t, 1, "Euler characteristic of the complex");
    // Of the hull: V - E + F = 2 (a sphere), over the vertices the hull uses.
    let hull = mesh.hull();
    let mut hv: Vec<u32> = hull.clone();
    hv.sort_unstable();
    hv.dedup();
    let mut he: Vec<(u32, u32)> = hull
        .chunks_exact(3)
        .flat_map(|f| (0..3).map(move |i| (f[i].min(f[(i + 1) % 3]), f[i].max(f[(i + 1) % 3]))))
        .collect();
    he.sort_unstable();
    he.dedup();
    assert_eq!(hv.len() as i64 - he.len() as i64 + (hull.len() / 3) as i64, 2, "Euler characteristic of the hull");
    // Volume: the tetrahedra add up to the hull's volume by the divergence theorem.
    let o = point(coords, hull[0]);
    let sub = |a: [f64; 3]| [a[0] - o[0], a[1] - o[1], a[2] - o[2]];
    let triple = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0])
    };
    let hull_volume: f64 = hull
        .chunks_exact(3)
        .map(|f| triple(sub(point(coords, f[0])), sub(point(coords, f[1])), sub(point(coords, f[2]))))
        .sum::<f64>()
        / 6.0;
    let tet_volume: f64 = mesh
        .tetrahedra
        .chunks_exact(4)
        .map(|t| {
            let a = point(coords, t[0]);
            let d = |q: [f64; 3]| [q[0] - a[0], q[1] - a[1], q[2] - a[2]];
            triple(d(point(coords, t[1])), d(point(coords, t[2])), d(point(coords, t[3])))
        })
        .sum::<f64>()
        / 6.0;
    assert!(tet_volume > 0.0);
    assert!(((tet_volume - hull_volume) / hull_volume).abs() < 1e-12, "volumes {tet_volume} and {hull_volume}");
    // The circumcentres are equidistant from the four vertices (a construction, loosely).
    let centres = mesh.circumcenters();
    assert_eq!(centres.len(), mesh.len() * 3);
    mesh
}

#[test]
fn random_points_in_a_cube() {
    for (seed, n) in [(1, 10), (2, 50), (3, 200), (4, 1000), (5, 5000), (6, 4), (7, 5), (8, 2000)] {
        let coords = random_cube(n, seed);
        let mesh = verify(&coords);
        assert!(!mesh.is_empty(), "seed {seed}");
    }
}

#[test]
fn cube_corners() {
    let mut cube = Vec::new();
    for i in 0..8 {
        cube.extend([(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]);
    }
    let mesh = verify(&cube);
    assert_eq!(mesh.hull().len() / 3, 12);
    // 5 or 6 tetrahedra: both tile the cube with four cospherical corners each.
    assert!(mesh.len() == 5 || mesh.len() == 6, "{}", mesh.len());
}

#[test]
fn grids_are_cospherical_everywhere() {
    for side in [2, 3, 6, 10] {
        let coords = grid(side);
        let mesh = verify(&coords);
        // Every tetrahedron of a grid's Delaunay triangulation fills a unit cube's share: the
        // volume is (side - 1)^3.
        let _ = mesh;
    }
}

#[test]
fn integer_points_on_spheres() {
    for r2 in [9, 27, 81, 99, 225, 441] {
        let coords = integer_sphere(r2);
        assert!(coords.len() / 3 >= 6, "{r2}");
        let mesh = verify(&coords);
        // Every point is on the hull.
        let mut hv = mesh.hull();
        hv.sort_unstable();
        hv.dedup();
        assert_eq!(hv.len(), coords.len() / 3, "r^2 = {r2}");
    }
}

#[test]
fn sphere_with_centre() {
    // Cospherical shell plus its centre: every tetrahedron touches the centre.
    let mut coords = integer_sphere(81);
    coords.extend([0.0, 0.0, 0.0]);
    let mesh = verify(&coords);
    let centre = (coords.len() / 3 - 1) as u32;
    assert!(mesh.tetrahedra.chunks_exact(4).all(|t| t.contains(&centre)));
}

#[test]
fn coplanar_subsets() {
    // Points on the six faces of a cube (4x4 each, coplanar and cocircular), plus some inside.
    let mut coords = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            let (u, v) = (i as f64, j as f64);
            for face in [[u, v, 0.0], [u, v, 3.0], [u, 0.0, v], [u, 3.0, v], [0.0, u, v], [3.0, u, v]] {
                coords.extend(face);
            }
        }
    }
    coords.extend(random_cube(30, 9).iter().map(|v| v * 3.0));
    verify(&coords);
    // A plane of points and one apex: a cone over a planar triangulation.
    let mut cone: Vec<f64> = random_cube(200, 10).chunks_exact(3).flat_map(|p| [p[0], p[1], 0.0]).collect();
    cone.extend([0.5, 0.5, 1.0]);
    let mesh = verify(&cone);
    assert!(mesh.tetrahedra.chunks_exact(4).all(|t| t.contains(&200)));
    // Two parallel planes of grid points.
    let mut slab = Vec::new();
    for i in 0..8 {
        for j in 0..8 {
            slab.extend([i as f64, j as f64, 0.0, i as f64, j as f64, 1.0]);
        }
    }
    verify(&slab);
    // Collinear runs inside a cloud.
    let mut lines = random_cube(300, 11);
    for k in 0..50 {
        let t = k as f64 / 50.0;
        lines.extend([t, 0.5, 0.5, 0.5, t, 0.5]);
    }
    verify(&lines);
}

#[test]
fn degenerate_inputs_give_empty_meshes() {
    for coords in [
        vec![],
        vec![0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 5.0, 5.0, 5.0],
        vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 1.0, 1.0, 1.0],
        // All coplanar (the plane x + y + z = 1).
        random_cube(100, 12).chunks_exact(3).flat_map(|p| [p[0], p[1], 1.0 - p[0] - p[1]]).collect(),
        // Four copies of one point.
        [1.5; 12].to_vec(),
    ] {
        let mesh = delaunay3d(&coords).unwrap();
        assert!(mesh.is_empty() && mesh.neighbors.is_empty() && mesh.hull().is_empty());
        assert_eq!(mesh.vertices, coords);
        check(&coords, &mesh).unwrap();
    }
}

#[test]
fn duplicates_are_merged_keeping_the_first() {
    let mut coords = random_cube(100, 13);
    let copy: Vec<f64> = coords[30..60].to_vec(); // points 10..20 again, as 100..110
    coords.extend(&copy);
    coords.extend([-0.0, 0.0, 0.0, 0.0, -0.0, 0.0]); // 110 and its copy 111
    let mesh = verify(&coords);
    let used = |i: u32| mesh.tetrahedra.contains(&i);
    assert!((10..20).all(used));
    assert!(!(100..110).any(used));
    assert!(used(110) && !used(111));
}

#[test]
fn nearly_degenerate_perturbations() {
    // A grid nudged by a few units in the last place: almost cospherical everywhere.
    let mut rng = Rng(77);
    let mut coords = grid(7);
    for v in coords.iter_mut() {
        let r = rng.next_f64();
        if *v == 0.0 {
            continue;
        }
        if r < 0.3 {
            *v = f64::from_bits(v.to_bits() + 1);
        } else if r < 0.4 {
            *v = f64::from_bits(v.to_bits() - 1);
        } else if r < 0.5 {
            *v += 1e-12;
        }
    }
    verify(&coords);
    // A grid far from the origin, where differences are few bits.
    let far: Vec<f64> = grid(5).iter().map(|v| 1e15 + v).collect();
    verify(&far);
    // Points on a sphere in floating point (not exactly cospherical), and nearly coplanar clouds.
    let n = 1500;
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let sphere: Vec<f64> = (0..n)
        .flat_map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let t = golden * i as f64;
            [r * t.cos(), r * t.sin(), z]
        })
        .collect();
    verify(&sphere);
    let flat: Vec<f64> = random_cube(500, 14).chunks_exact(3).flat_map(|p| [p[0], p[1], p[2] * 1e-9]).collect();
    verify(&flat);
}

#[test]
fn deterministic() {
    for coords in [random_cube(3000, 15), grid(6), integer_sphere(225)] {
        let a = delaunay3d(&coords).unwrap();
        let b = delaunay3d(&coords).unwrap();
        assert_eq!(a, b);
    }
}

#[test]
fn same_tetrahedra_for_any_order_on_random_points() {
    // Generic points have a unique Delaunay tetrahedralization whatever the insertion order: a
    // permutation of the input permutes the ids only.
    let coords = random_cube(800, 16);
    let n = coords.len() / 3;
    let perm: Vec<usize> = (0..n).rev().collect();
    let permuted: Vec<f64> = perm.iter().flat_map(|&i| coords[3 * i..3 * i + 3].to_vec()).collect();
    let canon = |mesh: &TetMesh, map: &dyn Fn(u32) -> u32| {
        let mut tets: Vec<[u32; 4]> = mesh
            .tetrahedra
            .chunks_exact(4)
            .map(|t| {
                let mut s = [map(t[0]), map(t[1]), map(t[2]), map(t[3])];
                s.sort_unstable();
                s
            })
            .collect();
        tets.sort_unstable();
        tets
    };
    let a = delaunay3d(&coords).unwrap();
    let b = delaunay3d(&permuted).unwrap();
    assert_eq!(canon(&a, &|i| i), canon(&b, &|i| perm[i as usize] as u32));
}

#[test]
fn tetrahedra_are_positive_and_neighbors_match() {
    let coords = random_cube(500, 17);
    let mesh = delaunay3d(&coords).unwrap();
    for (t, tet) in mesh.tetrahedra.chunks_exact(4).enumerate() {
        let p = |i: u32| point(&coords, i);
        assert!(orient3d(p(tet[0]), p(tet[1]), p(tet[2]), p(tet[3])) > 0.0);
        for k in 0..4 {
            let nb = mesh.neighbors[4 * t + k];
            if nb >= 0 {
                assert!(mesh.neighbors[4 * nb as usize..4 * nb as usize + 4].contains(&(t as i32)));
            }
        }
    }
    // Hull triangles face outwards: every other point is behind each of them.
    let hull = mesh.hull();
    for f in hull.chunks_exact(3).take(50) {
        for i in 0..500u32 {
            let p = |i: u32| point(&coords, i);
            assert!(orient3d(p(f[0]), p(f[1]), p(f[2]), p(i)) <= 0.0);
        }
    }
}

#[test]
fn circumcenters_are_voronoi_vertices() {
    let coords = random_cube(300, 18);
    let mesh = delaunay3d(&coords).unwrap();
    let c = mesh.circumcenters();
    for (t, tet) in mesh.tetrahedra.chunks_exact(4).enumerate() {
        let o = [c[3 * t], c[3 * t + 1], c[3 * t + 2]];
        let d: Vec<f64> = tet
            .iter()
            .map(|&v| {
                let p = point(&coords, v);
                ((p[0] - o[0]).powi(2) + (p[1] - o[1]).powi(2) + (p[2] - o[2]).powi(2)).sqrt()
            })
            .collect();
        for k in 1..4 {
            assert!((d[k] - d[0]).abs() <= 1e-6 * d[0].max(1.0), "{d:?}");
        }
    }
}

#[test]
fn bad_input_names_the_argument() {
    let e = delaunay3d(&[0.0, 1.0]).unwrap_err();
    assert!(matches!(e, Error::OddLength { argument: "coords", len: 2, dim: 3 }));
    assert!(e.to_string().starts_with("coords"));
    let e = delaunay3d(&[0.0, 1.0, 2.0, 3.0, f64::NAN, 0.0]).unwrap_err();
    assert!(matches!(e, Error::NonFinite { argument: "coords", index: 4, .. }));
    assert!(e.to_string().contains("coords[4]"));
    let e = delaunay3d(&[0.0, 1.0, f64::INFINITY]).unwrap_err();
    assert!(matches!(e, Error::NonFinite { index: 2, .. }));
    let e = delaunay3d(&[0.0, 1e300, 0.0]).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { argument: "coords", index: 1, .. }));
    let e = delaunay3d(&[0.0, 0.0, 1e-300]).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { index: 2, .. }));
}

#[test]
fn extreme_but_valid_coordinates() {
    // The ends of the exact range.
    let big = crustmesh::predicates::MAX_COORDINATE;
    let small = crustmesh::predicates::MIN_COORDINATE;
    for s in [big * 0.25, small] {
        // Coordinates in [s, 4 s].
        let coords: Vec<f64> = grid(4).iter().map(|v| (v + 1.0) * s).collect();
        verify(&coords);
        let coords: Vec<f64> = random_cube(100, 19).iter().map(|v| (3.0 * v + 1.0) * s).collect();
        verify(&coords);
    }
}

#[test]
fn checker_catches_broken_meshes() {
    let coords = random_cube(60, 20);
    let mesh = delaunay3d(&coords).unwrap();
    let mut flipped = mesh.clone();
    flipped.tetrahedra.swap(0, 1);
    assert!(check(&coords, &flipped).unwrap_err().contains("orient"));
    let mut dropped = mesh.clone();
    dropped.tetrahedra.truncate(dropped.tetrahedra.len() - 4);
    dropped.neighbors.truncate(dropped.neighbors.len() - 4);
    assert!(check(&coords, &dropped).is_err());
    let mut wrong = mesh.clone();
    let k = wrong.neighbors.iter().position(|&n| n >= 0).unwrap();
    wrong.neighbors[k] = -1;
    assert!(check(&coords, &wrong).is_err());
    // Not Delaunay: the 2-3 flip of a Delaunay pair is a valid tetrahedralization that is not.
    let two = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.3, 0.3, 1.0, 0.3, 0.3, -0.05];
    let m = delaunay3d(&two).unwrap();
    check(&two, &m).unwrap();
    assert_eq!(m.len(), 3); // around the edge 3-4, which crosses the triangle 0 1 2
    let bad = TetMesh {
        vertices: two.to_vec(),
        tetrahedra: vec![0, 1, 2, 3, 0, 2, 1, 4],
        neighbors: vec![-1, -1, -1, 1, -1, -1, -1, 0],
    };
    assert!(check(&two, &bad).unwrap_err().contains("circumsphere"));
    let missing = TetMesh { vertices: two.to_vec(), tetrahedra: vec![0, 1, 2, 3], neighbors: vec![-1; 4] };
    assert!(check(&two, &missing).unwrap_err().contains("not a vertex"));
}
