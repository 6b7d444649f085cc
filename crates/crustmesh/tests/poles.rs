//! Poles and pole vectors (Amenta, Bern, Kamvysselis): normal estimates against the true normals of
//! a sphere, an ellipsoid and a torus, inner poles against their medial axes (the centre, the core
//! circle), hull samples, duplicates, degenerate and bad input. The bounds below were measured
//! (the measurements are printed with `--nocapture`) and then given some headroom.

use crustmesh::delaunay3d::delaunay3d;
use crustmesh::poles::{poles, poles_from_mesh, Poles};
use crustmesh::Error;

struct Rng(u64);
impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [-1, 1).
    fn signed(&mut self) -> f64 {
        2.0 * self.next_f64() - 1.0
    }
}

/// `n` points evenly spread by the Fibonacci lattice on the unit sphere, each moved by up to
/// `jitter` along each axis and then put at a distance within `jitter / 10` of 1 from the centre,
/// so that no five are cospherical, not even nearly (points on the sphere up to rounding make
/// every insphere test exact, and slow, and put every inner Voronoi vertex at the centre).
fn fibonacci_sphere(n: usize, jitter: f64, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = Rng::new(seed);
    let golden = core::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - (2.0 * i as f64 + 1.0) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let a = golden * i as f64;
            let p =
                [r * a.cos() + jitter * rng.signed(), r * a.sin() + jitter * rng.signed(), z + jitter * rng.signed()];
            let len = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() / (1.0 + 0.1 * jitter * rng.signed());
            [p[0] / len, p[1] / len, p[2] / len]
        })
        .collect()
}

fn flat(points: &[[f64; 3]]) -> Vec<f64> {
    points.iter().flatten().copied().collect()
}

fn get(v: &[f64], i: usize) -> [f64; 3] {
    [v[3 * i], v[3 * i + 1], v[3 * i + 2]]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The angle in degrees between the lines of `n` (a unit vector) and `truth` (any length): pole
/// vectors estimate the normal line, oriented only on the hull.
fn line_angle(n: [f64; 3], truth: [f64; 3]) -> f64 {
    let len = (truth[0].powi(2) + truth[1].powi(2) + truth[2].powi(2)).sqrt();
    let c = (n[0] * truth[0] + n[1] * truth[1] + n[2] * truth[2]) / len;
    c.abs().min(1.0).acos().to_degrees()
}

/// The angle in degrees between the unit vector `n` and the direction `truth`.
fn oriented_angle(n: [f64; 3], truth: [f64; 3]) -> f64 {
    let len = (truth[0].powi(2) + truth[1].powi(2) + truth[2].powi(2)).sqrt();
    let c = (n[0] * truth[0] + n[1] * truth[1] + n[2] * truth[2]) / len;
    c.clamp(-1.0, 1.0).acos().to_degrees()
}

fn mean_max(values: &[f64]) -> (f64, f64) {
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    (mean, values.iter().copied().fold(0.0, f64::max))
}

/// The 8 corners of a cube of half-side `h` around the origin: added to a sample, they put every
/// sample strictly inside the hull, so every sample cell is bounded and the real poles are used.
fn enclosing_cube(h: f64) -> Vec<[f64; 3]> {
    (0..8)
        .map(|i| [if i & 1 == 0 { -h } else { h }, if i & 2 == 0 { -h } else { h }, if i & 4 == 0 { -h } else { h }])
        .collect()
}

fn check_lengths(p: &Poles, n: usize) {
    assert_eq!(p.len(), n);
    assert_eq!(p.positive.len(), 3 * n);
    assert_eq!(p.negative.len(), 3 * n);
    assert_eq!(p.normals.len(), 3 * n);
    assert!(p.positive.iter().chain(&p.negative).chain(&p.normals).all(|x| x.is_finite()));
}

#[test]
fn sphere_hull_normals_and_inner_poles() {
    let n = 2000;
    let pts = fibonacci_sphere(n, 1e-3, 1);
    let coords = flat(&pts);
    let p = poles(&coords).unwrap();
    check_lengths(&p, n);
    // Every sample of a convex surface is on the hull: p+ at infinity, the outward hull normal.
    assert!(p.at_infinity.iter().all(|&b| b));
    let angles: Vec<f64> = (0..n).map(|i| oriented_angle(get(&p.normals, i), pts[i])).collect();
    let (mean, max) = mean_max(&angles);
    // The inner poles: the sphere's medial axis is its centre.
    let inner: Vec<f64> = (0..n).map(|i| dist(get(&p.negative, i), [0.0; 3])).collect();
    let (inner_mean, inner_max) = mean_max(&inner);
    println!("sphere {n}, hull normals: mean {mean:.4} deg, max {max:.4} deg; p- to centre: mean {inner_mean:.4}, max {inner_max:.4}");
    assert!(mean < 0.5 && max < 2.0, "normal error mean {mean} max {max}");
    assert!(inner_mean < 0.02 && inner_max < 0.1, "p- to centre mean {inner_mean} max {inner_max}");
    // Stand-ins for the poles at infinity lie outside the hull, along the normal.
    for i in 0..n {
        assert!(dist(get(&p.positive, i), [0.0; 3]) > 2.0);
    }
    // The pole set: the 2000 inner poles (no finite p+).
    assert_eq!(p.pole_set(&coords).len(), 3 * n);
}

#[test]
fn sphere_inside_a_cube_has_bounded_cells() {
    let n = 2000;
    let pts = fibonacci_sphere(n, 1e-3, 2);
    let mut all = pts.clone();
    all.extend(enclosing_cube(50.0));
    let p = poles(&flat(&all)).unwrap();
    check_lengths(&p, n + 8);
    assert!(p.at_infinity[..n].iter().all(|&b| !b));
    assert!(p.at_infinity[n..].iter().all(|&b| b));
    let angles: Vec<f64> = (0..n).map(|i| line_angle(get(&p.normals, i), pts[i])).collect();
    let (mean, max) = mean_max(&angles);
    // One pole of each sample is inside the ball (the centre), the other outside.
    let mut inner = Vec::new();
    let mut outer_out = 0;
    for i in 0..n {
        let (a, b) = (get(&p.positive, i), get(&p.negative, i));
        let (da, db) = (dist(a, [0.0; 3]), dist(b, [0.0; 3]));
        let (near, far) = if da < db { (da, db) } else { (db, da) };
        inner.push(near);
        if far > 1.0 {
            outer_out += 1;
        }
    }
    let (inner_mean, inner_max) = mean_max(&inner);
    println!("sphere {n} in a cube, pole vectors: mean {mean:.4} deg, max {max:.4} deg; inner pole to centre: mean {inner_mean:.4}, max {inner_max:.4}; outer pole outside the ball: {outer_out}/{n}");
    // p+ is the far end of the outer part of the cell, a cone of the angular width of the sample
    // spacing (0.08 rad = 4.5 degrees here): errors up to about half of it, well within Amenta and
    // Bern's 2 asin(eps / (1 - eps)).
    assert!(mean < 3.5 && max < 4.5, "normal error mean {mean} max {max}");
    assert!(inner_mean < 0.02 && inner_max < 0.1, "inner pole to centre mean {inner_mean} max {inner_max}");
    assert_eq!(outer_out, n);
}

fn ellipsoid(n: usize, axes: [f64; 3], seed: u64) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    let sphere = fibonacci_sphere(n, 1e-3, seed);
    let points: Vec<[f64; 3]> = sphere.iter().map(|s| [axes[0] * s[0], axes[1] * s[1], axes[2] * s[2]]).collect();
    let normals =
        points.iter().map(|p| [p[0] / axes[0].powi(2), p[1] / axes[1].powi(2), p[2] / axes[2].powi(2)]).collect();
    (points, normals)
}

#[test]
fn ellipsoid_normals() {
    let n = 5000;
    let (pts, truth) = ellipsoid(n, [1.0, 0.7, 0.5], 3);
    // On the hull: the averaged hull normals.
    let p = poles(&flat(&pts)).unwrap();
    check_lengths(&p, n);
    assert!(p.at_infinity.iter().all(|&b| b));
    let angles: Vec<f64> = (0..n).map(|i| oriented_angle(get(&p.normals, i), truth[i])).collect();
    let (mean, max) = mean_max(&angles);
    // Inside a cube: the pole vectors proper.
    let mut all = pts.clone();
    all.extend(enclosing_cube(50.0));
    let q = poles(&flat(&all)).unwrap();
    assert!(q.at_infinity[..n].iter().all(|&b| !b));
    let pole_angles: Vec<f64> = (0..n).map(|i| line_angle(get(&q.normals, i), truth[i])).collect();
    let (pmean, pmax) = mean_max(&pole_angles);
    println!("ellipsoid {n}: hull normals mean {mean:.4} deg, max {max:.4} deg; pole vectors mean {pmean:.4} deg, max {pmax:.4} deg");
    assert!(mean < 0.5 && max < 2.0, "hull normal error mean {mean} max {max}");
    assert!(pmean < 2.5 && pmax < 5.0, "pole vector error mean {pmean} max {pmax}");
}

/// About `n` evenly spread samples of the torus with core radius `big` and tube radius `small`
/// around the z axis: rings of constant v with as many points as their length asks, rotated by the
/// golden angle from ring to ring, jittered in the parameters.
fn torus(n: usize, big: f64, small: f64, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = Rng::new(seed);
    let tau = core::f64::consts::TAU;
    // Area 4 pi^2 R r; spacing h with n h^2 = area; rings every h along the tube.
    let h = (tau * tau * big * small / n as f64).sqrt();
    let rings = (tau * small / h).round() as usize;
    let mut out = Vec::new();
    for j in 0..rings {
        let v = tau * j as f64 / rings as f64;
        let radius = big + small * v.cos();
        let count = (tau * radius / h).round() as usize;
        let offset = j as f64 * 0.618_033_988_749_894_9;
        for i in 0..count {
            let u = tau * (i as f64 + offset) / count as f64 + 0.05 * h * rng.signed();
            let v = v + 0.05 * h / small * rng.signed();
            let r = big + small * v.cos();
            out.push([r * u.cos(), r * u.sin(), small * v.sin()]);
        }
    }
    out
}

#[test]
fn torus_poles_near_the_core_circle() {
    let (big, small) = (1.0, 0.35);
    let pts = torus(10_000, big, small, 4);
    let n = pts.len();
    let p = poles(&flat(&pts)).unwrap();
    check_lengths(&p, n);
    let core = |q: [f64; 3]| (((q[0] * q[0] + q[1] * q[1]).sqrt() - big).powi(2) + q[2] * q[2]).sqrt();
    let normal = |q: [f64; 3]| {
        let rho = (q[0] * q[0] + q[1] * q[1]).sqrt();
        [q[0] - big * q[0] / rho, q[1] - big * q[1] / rho, q[2]]
    };
    let mut angles = Vec::new();
    let mut inner = Vec::new();
    let mut missing = 0;
    for (i, &pt) in pts.iter().enumerate().take(n) {
        angles.push(line_angle(get(&p.normals, i), normal(pt)));
        // The pole inside the solid torus, if any, should be near the core circle.
        let candidates = [get(&p.negative, i), get(&p.positive, i)];
        match candidates.iter().map(|&q| core(q)).filter(|&d| d < small).reduce(f64::min) {
            Some(d) => inner.push(d),
            None => missing += 1,
        }
    }
    let (mean, max) = mean_max(&angles);
    let (inner_mean, inner_max) = mean_max(&inner);
    let hull = p.at_infinity.iter().filter(|&&b| b).count();
    println!("torus {n} ({hull} on the hull): normals mean {mean:.4} deg, max {max:.4} deg; inner pole to core circle: mean {inner_mean:.2e}, max {inner_max:.2e} (tube radius {small}); samples without an inner pole: {missing}");
    assert!(mean < 1.5 && max < 6.0, "normal error mean {mean} max {max}");
    assert_eq!(missing, 0);
    assert!(inner_mean < 1e-4 && inner_max < 1e-3, "inner pole mean {inner_mean} max {inner_max}");
}

#[test]
fn bounded_cell_poles_are_cell_vertices() {
    // A tetrahedron with a point inside: the inner point's cell vertices are the circumcentres of
    // its four tetrahedra; p+ is the farthest, p- the farthest on the other side.
    let coords = [0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 4.0, 1.0, 1.1, 0.9];
    let mesh = delaunay3d(&coords).unwrap();
    let p = poles_from_mesh(&mesh).unwrap();
    assert_eq!(p, poles(&coords).unwrap());
    assert_eq!(p.at_infinity, [true, true, true, true, false]);
    let centres = mesh.circumcenters();
    let s = get(&coords, 4);
    let cell: Vec<[f64; 3]> = (0..mesh.len()).map(|t| get(&centres, t)).collect();
    let far = cell.iter().copied().max_by(|a, b| dist(*a, s).total_cmp(&dist(*b, s))).unwrap();
    assert_eq!(get(&p.positive, 4), far);
    let d = [far[0] - s[0], far[1] - s[1], far[2] - s[2]];
    let other = cell
        .iter()
        .copied()
        .filter(|c| (c[0] - s[0]) * d[0] + (c[1] - s[1]) * d[1] + (c[2] - s[2]) * d[2] < 0.0)
        .max_by(|a, b| dist(*a, s).total_cmp(&dist(*b, s)))
        .unwrap();
    assert_eq!(get(&p.negative, 4), other);
    let len = dist(far, s);
    let unit = [d[0] / len, d[1] / len, d[2] / len];
    for (k, u) in unit.iter().enumerate() {
        assert!((p.normals[12 + k] - u).abs() < 1e-12);
    }
    // The hull samples' normals point outward: away from the inner point.
    for i in 0..4 {
        let q = get(&coords, i);
        let n = get(&p.normals, i);
        assert!((q[0] - s[0]) * n[0] + (q[1] - s[1]) * n[1] + (q[2] - s[2]) * n[2] > 0.0);
        assert!((n[0] * n[0] + n[1] * n[1] + n[2] * n[2] - 1.0).abs() < 1e-12);
    }
}

#[test]
fn duplicates_take_the_poles_of_the_first_copy() {
    let mut pts = fibonacci_sphere(200, 1e-3, 5);
    pts.extend(enclosing_cube(3.0));
    pts.push(pts[17]);
    pts.push([-0.0 * pts[3][0], pts[3][1], pts[3][2]]);
    let mut with_zero = pts[3];
    with_zero[0] = 0.0;
    pts[3] = with_zero;
    let last = pts.len() - 1;
    pts[last] = [-0.0, with_zero[1], with_zero[2]];
    let p = poles(&flat(&pts)).unwrap();
    for (copy, first) in [(last - 1, 17), (last, 3)] {
        assert_eq!(get(&p.positive, copy), get(&p.positive, first));
        assert_eq!(get(&p.negative, copy), get(&p.negative, first));
        assert_eq!(get(&p.normals, copy), get(&p.normals, first));
        assert_eq!(p.at_infinity[copy], p.at_infinity[first]);
        assert_ne!(get(&p.normals, copy), [0.0; 3]);
    }
}

#[test]
fn no_tetrahedra_gives_the_samples_themselves() {
    for coords in [
        vec![],
        vec![0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        // Coplanar.
        vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.5, 0.2, 0.0],
    ] {
        let p = poles(&coords).unwrap();
        let n = coords.len() / 3;
        check_lengths(&p, n);
        assert_eq!(p.positive, coords);
        assert_eq!(p.negative, coords);
        assert!(p.normals.iter().all(|&x| x == 0.0));
        assert!(p.at_infinity.iter().all(|&b| !b));
        assert!(p.pole_set(&coords).is_empty());
    }
}

#[test]
fn bad_input_errors() {
    assert!(matches!(poles(&[0.0, 1.0]), Err(Error::OddLength { len: 2, dim: 3, .. })));
    assert!(matches!(poles(&[0.0, 1.0, f64::NAN]), Err(Error::NonFinite { index: 2, .. })));
    assert!(matches!(poles(&[0.0, f64::INFINITY, 0.0]), Err(Error::NonFinite { index: 1, .. })));
    assert!(matches!(poles(&[0.0, 1e300, 0.0]), Err(Error::OutOfRange { index: 1, .. })));
    // An inconsistent mesh is an error, not a panic.
    let coords = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let mut mesh = delaunay3d(&coords).unwrap();
    mesh.tetrahedra[2] = 9;
    assert!(matches!(poles_from_mesh(&mesh), Err(Error::InvalidArgument { argument: "mesh", .. })));
    let mut mesh = delaunay3d(&coords).unwrap();
    mesh.neighbors.pop();
    assert!(matches!(poles_from_mesh(&mesh), Err(Error::InvalidArgument { argument: "mesh", .. })));
    let mut mesh = delaunay3d(&coords).unwrap();
    mesh.tetrahedra.pop();
    assert!(poles_from_mesh(&mesh).is_err());
}
