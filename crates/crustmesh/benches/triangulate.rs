//! `cargo bench -p crustmesh`: native timings of the 2D Delaunay triangulation on the point sets of
//! BENCHMARKS.md (uniform, gaussian, grid), with spade's bare bulk load beside it so the cost of the
//! conversion to Delaunator's arrays is visible. Median of several runs.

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

fn uniform(n: usize, rng: &mut Rng) -> Vec<f64> {
    (0..2 * n).map(|_| rng.next_f64() * 1000.0).collect()
}

fn gaussian(n: usize, rng: &mut Rng) -> Vec<f64> {
    let mut v = Vec::with_capacity(2 * n);
    while v.len() < 2 * n {
        let (u1, u2) = (rng.next_f64().max(1e-300), rng.next_f64());
        let r = (-2.0 * u1.ln()).sqrt() * 100.0;
        v.push(r * (std::f64::consts::TAU * u2).cos());
        v.push(r * (std::f64::consts::TAU * u2).sin());
    }
    v
}

fn grid(n: usize) -> Vec<f64> {
    let side = (n as f64).sqrt().ceil() as usize;
    (0..n).flat_map(|i| [(i % side) as f64, (i / side) as f64]).collect()
}

/// Points along `count` random segments: many collinear points.
fn segments(n: usize, count: usize, rng: &mut Rng) -> Vec<f64> {
    let per = n.div_ceil(count);
    let mut out = Vec::with_capacity(2 * n);
    let mut ends = [0.0; 4];
    for i in 0..n {
        if i % per == 0 {
            ends = [rng.next_f64() * 1000.0, rng.next_f64() * 1000.0, rng.next_f64() * 1000.0, rng.next_f64() * 1000.0];
        }
        let t = (i % per) as f64 / per as f64;
        out.push(ends[0] + t * (ends[2] - ends[0]));
        out.push(ends[1] + t * (ends[3] - ends[1]));
    }
    out
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn time_ms(f: &mut impl FnMut()) -> f64 {
    let t = Instant::now();
    f();
    t.elapsed().as_secs_f64() * 1e3
}

/// Medians of `a` and `b` over `runs` runs, alternating which goes first, so that drift on a noisy
/// machine hits both alike.
fn side_by_side(runs: usize, mut a: impl FnMut(), mut b: impl FnMut()) -> (f64, f64) {
    let (mut ta, mut tb) = (Vec::new(), Vec::new());
    for r in 0..runs {
        if r % 2 == 0 {
            ta.push(time_ms(&mut a));
            tb.push(time_ms(&mut b));
        } else {
            tb.push(time_ms(&mut b));
            ta.push(time_ms(&mut a));
        }
    }
    (median(ta), median(tb))
}

fn spade_only(coords: &[f64]) -> usize {
    use spade::{DelaunayTriangulation, Point2, Triangulation};
    let pts: Vec<Point2<f64>> = coords.chunks_exact(2).map(|p| Point2::new(p[0], p[1])).collect();
    let dt = DelaunayTriangulation::<Point2<f64>>::bulk_load(pts).unwrap();
    dt.num_inner_faces()
}

fn main() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let sets: Vec<(&str, Vec<f64>)> = vec![
        ("100k uniform", uniform(100_000, &mut rng)),
        ("1M uniform", uniform(1_000_000, &mut rng)),
        ("1M gaussian", gaussian(1_000_000, &mut rng)),
        ("1M grid", grid(1_000_000)),
        ("200k on 100 segments", segments(200_000, 100, &mut rng)),
    ];
    println!("| points | crustmesh::triangulate (ms) | spade bulk_load alone (ms) | ratio |");
    println!("| --- | ---: | ---: | ---: |");
    for (name, coords) in &sets {
        let runs = if coords.len() > 1_000_000 { 7 } else { 15 };
        let (ours, spade) = side_by_side(
            runs,
            || {
                let t = crustmesh::triangulate(coords).unwrap();
                std::hint::black_box(t.triangles.len());
            },
            || {
                std::hint::black_box(spade_only(coords));
            },
        );
        println!("| {name} | {ours:.1} | {spade:.1} | {:.2} |", ours / spade);
    }
}
