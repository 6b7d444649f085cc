//! `cargo bench -p crustmesh --bench reconstruct`: crust (one-step and staged) and NN-crust on
//! epsilon-samples of 10k, 100k and 1M points, beside triangulate on the same points. The samples:
//! a 0.25-sample of a rose, copied on a grid of rotated, spread-out copies up to the size wanted
//! (as bench/reconstruct.mjs does for the npm package). Median of several runs, alternating.

use crustmesh::curve::{Curve, Shape};
use crustmesh::sampling::{epsilon_sample, SampleOptions};
use std::time::Instant;

fn tiled(base: &[f64], n: usize) -> Vec<f64> {
    let per = base.len() / 2;
    let copies = n.div_ceil(per);
    let side = (copies as f64).sqrt().ceil() as usize;
    let mut out = Vec::with_capacity(2 * copies * per);
    for c in 0..copies {
        let (ox, oy, a) = (8.0 * (c % side) as f64, 8.0 * (c / side) as f64, c as f64 * 0.7);
        let (ca, sa) = (a.cos(), a.sin());
        for p in base.chunks_exact(2) {
            out.push(ox + ca * p[0] - sa * p[1]);
            out.push(oy + sa * p[0] + ca * p[1]);
        }
    }
    out.truncate(2 * n);
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let rose = Curve::parametric(Shape::Rose { a: 0.4, k: 5 }, 20000);
    let base = epsilon_sample(&[rose], 0.25, &SampleOptions::default()).unwrap().points;
    println!("({} samples per rose copy)", base.len() / 2);
    println!(
        "| samples | triangulate (ms) | crust (ms) | ratio | crust, staged (ms) | ratio | NN-crust (ms) | ratio |"
    );
    println!("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for n in [10_000usize, 100_000, 1_000_000] {
        let pts = tiled(&base, n);
        let runs = if n >= 1_000_000 { 3 } else { 9 };
        let mut times = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
        for r in 0..runs {
            let jobs: [&dyn Fn(); 4] = [
                &|| drop(crustmesh::triangulate(&pts).unwrap()),
                &|| drop(crustmesh::crust(&pts).unwrap()),
                &|| drop(crustmesh::crust_stages(&pts).unwrap()),
                &|| drop(crustmesh::nn_crust(&pts).unwrap()),
            ];
            for k in 0..4 {
                let j = (k + r) % 4;
                let t = Instant::now();
                jobs[j]();
                times[j].push(t.elapsed().as_secs_f64() * 1e3);
            }
        }
        let [t, c, s, nn] = times.map(median);
        println!("| {n} | {t:.1} | {c:.1} | {:.2} | {s:.1} | {:.2} | {nn:.1} | {:.2} |", c / t, s / t, nn / t);
    }
}
