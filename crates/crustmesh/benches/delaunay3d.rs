//! `cargo bench -p crustmesh --bench delaunay3d`: native timings of the 3D Delaunay kernel
//! (`crustmesh::delaunay3d`) on random points in a cube (10k, 100k, 1M) and on a sphere's and a
//! torus's surface (100k), median of several runs (one run for 1M), wall time. The comparison with
//! TetGen and Qhull (same points, CPU time, one run) is `bash scripts/bench-delaunay3d-peers.sh`
//! (bench/delaunay3d-peers.py). The `delaunay` crate is not a dev-dependency (it needs a newer
//! toolchain in its current release and pulls in ~45 crates); its numbers, from a scratch crate,
//! are in ARCHITECTURE.md ("3D Delaunay: choice").

use std::time::Instant;

struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        // xorshift64*: reproducible point sets without a dependency
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn cube(n: usize, rng: &mut Rng) -> Vec<f64> {
    (0..3 * n).map(|_| rng.next_f64()).collect()
}

/// Uniform on the unit sphere (normalized Gaussian-free: z uniform, angle uniform).
fn sphere(n: usize, rng: &mut Rng) -> Vec<f64> {
    let mut v = Vec::with_capacity(3 * n);
    for _ in 0..n {
        let z = 2.0 * rng.next_f64() - 1.0;
        let t = std::f64::consts::TAU * rng.next_f64();
        let r = (1.0 - z * z).sqrt();
        v.extend([r * t.cos(), r * t.sin(), z]);
    }
    v
}

/// Uniform on the torus surface with radii 1 and 0.4 (rejection on the tube angle).
fn torus(n: usize, rng: &mut Rng) -> Vec<f64> {
    let (big, small) = (1.0, 0.4);
    let mut v = Vec::with_capacity(3 * n);
    while v.len() < 3 * n {
        let u = std::f64::consts::TAU * rng.next_f64();
        let t = std::f64::consts::TAU * rng.next_f64();
        if rng.next_f64() * (big + small) > big + small * t.cos() {
            continue;
        }
        let w = big + small * t.cos();
        v.extend([w * u.cos(), w * u.sin(), small * t.sin()]);
    }
    v
}

fn time(label: &str, coords: &[f64], runs: usize) {
    let mut times = Vec::new();
    let mut tets = 0;
    for _ in 0..runs {
        let t = Instant::now();
        let mesh = crustmesh::delaunay3d::delaunay3d(coords).expect("valid points");
        times.push(t.elapsed().as_secs_f64());
        tets = mesh.len();
    }
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    println!(
        "{label:<24} {:>8} points {:>9} tetrahedra  {:>9.1} ms  ({:.2} us/point)",
        coords.len() / 3,
        tets,
        median * 1e3,
        median * 1e6 / (coords.len() / 3) as f64
    );
}

fn main() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    time("cube", &cube(10_000, &mut rng), 9);
    time("cube", &cube(100_000, &mut rng), 5);
    time("sphere surface", &sphere(100_000, &mut rng), 5);
    time("torus surface", &torus(100_000, &mut rng), 3);
    time("cube", &cube(1_000_000, &mut rng), 1);
}
