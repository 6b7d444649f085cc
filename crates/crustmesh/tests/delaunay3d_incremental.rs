//! The incremental 3D Delaunay interface: after insertions into random and degenerate (grid,
//! cospherical, coplanar start) sets, the exact checker passes, the tetrahedra equal the batch
//! build's (the perturbation ranks the same ids), duplicates return existing ids, bad coordinates
//! are errors, location and edge/face queries agree with the tetrahedra.

use std::collections::BTreeSet;

use crustmesh::delaunay3d::{check, delaunay3d, orient3d, Delaunay3d, Location, TetMesh};
use crustmesh::Error;

struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next_f64() * n as f64) as usize % n
    }
}

fn random_points(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    (0..n).map(|_| [rng.next_f64(), rng.next_f64(), rng.next_f64()]).collect()
}

fn grid(side: usize) -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for i in 0..side {
        for j in 0..side {
            for k in 0..side {
                v.push([i as f64, j as f64, k as f64]);
            }
        }
    }
    v
}

fn integer_sphere(r2: i64) -> Vec<[f64; 3]> {
    let r = (r2 as f64).sqrt() as i64 + 1;
    let mut v = Vec::new();
    for x in -r..=r {
        for y in -r..=r {
            for z in -r..=r {
                if x * x + y * y + z * z == r2 {
                    v.push([x as f64, y as f64, z as f64]);
                }
            }
        }
    }
    v
}

fn shuffle<T>(v: &mut [T], seed: u64) {
    let mut rng = Rng(seed | 1);
    for i in (1..v.len()).rev() {
        v.swap(i, rng.below(i + 1));
    }
}

fn flat(p: &[[f64; 3]]) -> Vec<f64> {
    p.iter().flatten().copied().collect()
}

/// Tetrahedra as sorted vertex quadruples.
fn canonical(mesh: &TetMesh) -> BTreeSet<[u32; 4]> {
    mesh.tetrahedra
        .chunks_exact(4)
        .map(|t| {
            let mut q = [t[0], t[1], t[2], t[3]];
            q.sort_unstable();
            q
        })
        .collect()
}

/// Builds from `initial`, inserts `rest` in order, and checks everything against the batch build.
fn verify(initial: &[[f64; 3]], rest: &[[f64; 3]]) -> Delaunay3d {
    let mut dt = Delaunay3d::new(&flat(initial)).unwrap();
    for p in rest {
        let id = dt.insert(*p).unwrap();
        assert_eq!(dt.vertex(id), Some(*p));
    }
    let mesh = dt.to_mesh();
    check(&mesh.vertices, &mesh).unwrap();
    let batch = delaunay3d(&mesh.vertices).unwrap();
    assert_eq!(canonical(&mesh), canonical(&batch));
    let listed: Vec<[u32; 4]> = dt.tetrahedra().collect();
    assert_eq!(listed.len(), mesh.len());
    for t in &listed {
        let p = t.map(|i| dt.vertex(i).unwrap());
        assert!(orient3d(p[0], p[1], p[2], p[3]) > 0.0);
    }
    dt
}

#[test]
fn random_insertions_into_random_points() {
    let pts = random_points(1500, 1);
    verify(&pts[..500], &pts[500..]);
    // From nothing: every point inserted, ids in order.
    let mut dt = Delaunay3d::new(&[]).unwrap();
    for (i, p) in pts[..300].iter().enumerate() {
        assert_eq!(dt.insert(*p).unwrap(), i as u32);
    }
    let mesh = dt.to_mesh();
    check(&mesh.vertices, &mesh).unwrap();
    assert_eq!(canonical(&mesh), canonical(&delaunay3d(&flat(&pts[..300])).unwrap()));
}

#[test]
fn grids_in_random_order() {
    let mut pts = grid(6);
    shuffle(&mut pts, 7);
    verify(&pts[..20], &pts[20..]);
    verify(&[], &pts);
    // Inserting outside the hull, on its planes, on its edges.
    let mut outer = grid(8);
    outer.retain(|p| p.iter().any(|&x| x >= 6.0));
    shuffle(&mut outer, 9);
    let mut all = pts.clone();
    all.extend(outer);
    verify(&pts, &all[pts.len()..]);
}

#[test]
fn cospherical_points() {
    let mut pts = integer_sphere(50);
    shuffle(&mut pts, 3);
    verify(&pts[..10], &pts[10..]);
    // The centre last: in conflict with everything.
    let mut with_centre = pts.clone();
    with_centre.push([0.0; 3]);
    verify(&pts, &with_centre[pts.len()..]);
    // The cube's corners, one at a time.
    let cube: Vec<[f64; 3]> = (0..8).map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    verify(&[], &cube);
}

#[test]
fn coplanar_start_then_lift() {
    // All points coplanar (no tetrahedra), then one off the plane.
    let mut plane: Vec<[f64; 3]> = Vec::new();
    for i in 0..6 {
        for j in 0..6 {
            plane.push([i as f64, j as f64, 0.0]);
        }
    }
    let mut dt = Delaunay3d::new(&flat(&plane)).unwrap();
    assert_eq!(dt.tetrahedra().count(), 0);
    assert_eq!(dt.locate([0.5, 0.5, 0.0]), Location::NoTetrahedra);
    dt.insert([2.5, 2.5, 0.0]).unwrap();
    assert_eq!(dt.tetrahedra().count(), 0);
    verify(&plane, &[[2.5, 2.5, 0.0], [2.0, 2.0, 1.0], [2.0, 2.0, -1.0]]);
}

#[test]
fn duplicates_return_existing_ids() {
    let pts = random_points(200, 5);
    let mut dt = Delaunay3d::new(&flat(&pts)).unwrap();
    let before = dt.to_mesh();
    for (i, p) in pts.iter().enumerate() {
        assert_eq!(dt.insert(*p).unwrap(), i as u32);
    }
    let new = dt.insert([0.5, 0.5, 0.5]).unwrap();
    assert_eq!(new, 200);
    assert_eq!(dt.insert([0.5, 0.5, 0.5]).unwrap(), 200);
    assert_eq!(dt.len(), 201);
    // -0.0 is 0.0.
    let z = dt.insert([0.0, 0.0, 0.0]).unwrap();
    assert_eq!(dt.insert([-0.0, 0.0, -0.0]).unwrap(), z);
    assert_ne!(dt.to_mesh(), before);
    // Duplicates in the initial points: the first index is kept.
    let dt = Delaunay3d::new(&flat(&[pts[0], pts[1], pts[2], pts[3], pts[1]])).unwrap();
    assert_eq!(dt.locate(pts[1]), Location::Vertex(1));
    assert!(dt.tetrahedra().all(|t| !t.contains(&4)));
}

#[test]
fn bad_coordinates_are_errors() {
    let mut dt = Delaunay3d::new(&flat(&random_points(10, 2))).unwrap();
    let before = dt.to_mesh();
    assert!(matches!(dt.insert([f64::NAN, 0.0, 0.0]), Err(Error::NonFinite { argument: "p", index: 0, .. })));
    assert!(matches!(dt.insert([0.0, f64::INFINITY, 0.0]), Err(Error::NonFinite { index: 1, .. })));
    assert!(matches!(dt.insert([0.0, 0.0, 1e300]), Err(Error::OutOfRange { index: 2, .. })));
    assert!(matches!(dt.insert([0.0, 1e-300, 0.0]), Err(Error::OutOfRange { index: 1, .. })));
    assert_eq!(dt.to_mesh(), before);
    assert_eq!(dt.len(), 10);
    assert!(matches!(Delaunay3d::new(&[0.0, 1.0]), Err(Error::OddLength { .. })));
    assert!(matches!(Delaunay3d::new(&[0.0, f64::NAN, 1.0]), Err(Error::NonFinite { argument: "coords", .. })));
    assert_eq!(dt.vertex(10), None);
}

#[test]
fn locate_and_adjacency_queries() {
    let pts = random_points(400, 11);
    let dt = verify(&pts[..100], &pts[100..]);
    let tets: Vec<[u32; 4]> = dt.tetrahedra().collect();
    let mut edges = BTreeSet::new();
    let mut faces = BTreeSet::new();
    for t in &tets {
        for i in 0..4 {
            for j in i + 1..4 {
                edges.insert((t[i].min(t[j]), t[i].max(t[j])));
                for k in j + 1..4 {
                    let mut f = [t[i], t[j], t[k]];
                    f.sort_unstable();
                    faces.insert(f);
                }
            }
        }
    }
    let mut rng = Rng(99);
    for _ in 0..2000 {
        let (a, b, c) = (rng.below(400) as u32, rng.below(400) as u32, rng.below(400) as u32);
        assert_eq!(dt.has_edge(a, b), edges.contains(&(a.min(b), a.max(b))), "{a} {b}");
        let mut f = [a, b, c];
        f.sort_unstable();
        assert_eq!(dt.has_face(a, b, c), faces.contains(&f));
    }
    for &(a, b) in edges.iter().take(500) {
        assert!(dt.has_edge(b, a));
    }
    for f in faces.iter().take(500) {
        assert!(dt.has_face(f[2], f[0], f[1]));
    }
    for a in [0u32, 17, 250, 399] {
        let mut around = dt.tetrahedra_around(a);
        around.sort_unstable();
        let mut expected: Vec<[u32; 4]> = tets.iter().filter(|t| t.contains(&a)).copied().collect();
        expected.sort_unstable();
        assert_eq!(around, expected);
    }
    assert!(dt.tetrahedra_around(9999).is_empty());
    assert!(!dt.has_edge(0, 0));
    assert!(!dt.has_edge(0, 9999));
    // Location: a containing tetrahedron (exact), vertices, outside.
    for _ in 0..500 {
        let q = [rng.next_f64() * 1.2 - 0.1, rng.next_f64() * 1.2 - 0.1, rng.next_f64() * 1.2 - 0.1];
        match dt.locate(q) {
            Location::Tetrahedron(t) => {
                let p = t.map(|i| dt.vertex(i).unwrap());
                for k in 0..4 {
                    let mut w = p;
                    w[k] = q;
                    assert!(orient3d(w[0], w[1], w[2], w[3]) >= 0.0);
                }
                assert!(tets.contains(&t));
            }
            Location::Outside => {
                // Strictly beyond some hull triangle.
                let hull = dt.to_mesh().hull();
                assert!(hull.chunks_exact(3).any(|f| {
                    let p = [0, 1, 2].map(|i| dt.vertex(f[i]).unwrap());
                    orient3d(p[0], p[1], p[2], q) > 0.0
                }));
            }
            other => panic!("{other:?}"),
        }
    }
    assert_eq!(dt.locate(pts[17]), Location::Vertex(17));
    assert_eq!(dt.locate([5.0, 0.5, 0.5]), Location::Outside);
}

/// Insertion rate against the batch build (release: `cargo test --release -- --ignored --nocapture`).
#[test]
#[ignore]
fn timing_100k() {
    let pts = random_points(100_000, 42);
    let t = std::time::Instant::now();
    let batch = delaunay3d(&flat(&pts)).unwrap();
    let tb = t.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let mut dt = Delaunay3d::new(&[]).unwrap();
    for p in &pts {
        dt.insert(*p).unwrap();
    }
    let ti = t.elapsed().as_secs_f64();
    // Spatially coherent insertions (sorted along x), the case of refinement.
    let mut sorted = pts.clone();
    sorted.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let t = std::time::Instant::now();
    let mut ds = Delaunay3d::new(&[]).unwrap();
    for p in &sorted {
        ds.insert(*p).unwrap();
    }
    let tsorted = t.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let mut dh = Delaunay3d::new(&flat(&pts[..50_000])).unwrap();
    for p in &pts[50_000..] {
        dh.insert(*p).unwrap();
    }
    let thalf = t.elapsed().as_secs_f64();
    assert_eq!(canonical(&dt.to_mesh()), canonical(&batch));
    println!(
        "100k random: batch {tb:.3} s ({:.0} pts/s); incremental random order {ti:.3} s ({:.0} pts/s); \
         sorted by x {tsorted:.3} s; new(50k) + 50k inserts {thalf:.3} s",
        1e5 / tb,
        1e5 / ti
    );
}
