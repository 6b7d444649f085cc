//! `cargo run --release -p crustmesh-render --example reconstruction_onset`: where the crust and
//! NN-crust start to fail. For each curve family, the smallest epsilon (on a 0.025 grid) at which
//! the reconstruction of the epsilon-sample is no longer exactly the curve's polygon; for 30 random
//! smooth shapes, the fraction reconstructed exactly at each epsilon, drawn as a plot
//! (docs/reconstruction-onset.png) by crustmesh-render.

use crustmesh::curve::{Curve, Shape};
use crustmesh::lfs::FeatureSize;
use crustmesh::sampling::{epsilon_sample_with, SampleOptions};
use crustmesh_render::{palette, Rgba, Scene, Style, View};

fn exact(edges: &[u32], curve_of: &[u32]) -> bool {
    let n = curve_of.len();
    let mut truth = Vec::new();
    let mut start = 0;
    while start < n {
        let mut end = start;
        while end < n && curve_of[end] == curve_of[start] {
            end += 1;
        }
        for i in start..end {
            let j = if i + 1 < end { i + 1 } else { start };
            truth.push([i.min(j) as u32, i.max(j) as u32]);
        }
        start = end;
    }
    truth.sort_unstable();
    truth.dedup();
    let found: Vec<[u32; 2]> = edges.chunks_exact(2).map(|e| [e[0], e[1]]).collect();
    found == truth
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A random smooth star-shaped curve r(t) = 1 + sum of decaying harmonics.
fn fourier(rng: &mut Rng, n: usize) -> Curve {
    let harmonics = 2 + (rng.next() * 5.0) as usize;
    let coeffs: Vec<(f64, f64)> = (1..=harmonics)
        .map(|k| {
            let amp = 0.35 / (k as f64).powf(1.3);
            ((rng.next() - 0.5) * 2.0 * amp, (rng.next() - 0.5) * 2.0 * amp)
        })
        .collect();
    let fine = 16 * n;
    let points = (0..fine)
        .flat_map(|i| {
            let t = std::f64::consts::TAU * i as f64 / fine as f64;
            let r = (1.0
                + coeffs
                    .iter()
                    .enumerate()
                    .map(|(k, (a, b))| a * ((k + 1) as f64 * t).cos() + b * ((k + 1) as f64 * t).sin())
                    .sum::<f64>())
            .max(0.2);
            [r * t.cos(), r * t.sin()]
        })
        .collect();
    Curve { points, closed: true }.resampled(n)
}

const EPS: std::ops::RangeInclusive<u32> = 2..=60; // epsilon = k / 40

fn results(curve: &Curve) -> Vec<(f64, bool, bool)> {
    let f = FeatureSize::new(std::slice::from_ref(curve)).expect("a dense smooth curve");
    EPS.map(|k| {
        let eps = k as f64 / 40.0;
        let s = epsilon_sample_with(std::slice::from_ref(curve), eps, &SampleOptions::default(), &f).unwrap();
        let c = crustmesh::crust(&s.points).unwrap();
        let nn = crustmesh::nn_crust(&s.points).unwrap();
        (eps, exact(&c.edges, &s.curve), exact(&nn.edges, &s.curve))
    })
    .collect()
}

fn onset(r: &[(f64, bool, bool)], pick: impl Fn(&(f64, bool, bool)) -> bool) -> String {
    r.iter().find(|x| !pick(x)).map_or("> 1.5".into(), |x| format!("{:.3}", x.0))
}

fn main() {
    let n = 3000;
    println!("| curve | crust first fails at epsilon | NN-crust first fails at epsilon |");
    println!("| --- | ---: | ---: |");
    for (name, shape) in [
        ("ellipse 2:1", Shape::Ellipse { a: 2.0, b: 1.0 }),
        ("rounded square (superellipse p = 4)", Shape::Superellipse { a: 1.0, b: 1.0, p: 4.0 }),
        ("rose, 5 petals, a = 0.4", Shape::Rose { a: 0.4, k: 5 }),
        ("spiral band, 2 turns", Shape::SpiralBand { turns: 2.0, width: 0.4 }),
        ("narrow neck 0.22", Shape::Neck { neck: 0.22 }),
    ] {
        let r = results(&Curve::parametric(shape, n));
        println!("| {name} | {} | {} |", onset(&r, |x| x.1), onset(&r, |x| x.2));
    }
    let mut rng = Rng(2026);
    let shapes = 30;
    let mut crust_ok = vec![0u32; EPS.count()];
    let mut nn_ok = vec![0u32; EPS.count()];
    let mut crust_onsets = Vec::new();
    let mut nn_onsets = Vec::new();
    for _ in 0..shapes {
        let r = results(&fourier(&mut rng, n));
        for (i, x) in r.iter().enumerate() {
            crust_ok[i] += x.1 as u32;
            nn_ok[i] += x.2 as u32;
        }
        crust_onsets.push(r.iter().find(|x| !x.1).map_or(1.5, |x| x.0));
        nn_onsets.push(r.iter().find(|x| !x.2).map_or(1.5, |x| x.0));
    }
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    println!(
        "| {shapes} random smooth shapes: earliest / median | {:.3} / {:.3} | {:.3} / {:.3} |",
        min(&crust_onsets),
        median(&mut crust_onsets.clone()),
        min(&nn_onsets),
        median(&mut nn_onsets.clone())
    );

    // The plot: x = epsilon in [0, 1.5], y = fraction of the random shapes reconstructed exactly.
    let (w, h) = (900u32, 420u32);
    let mut scene = Scene::new(w, h).unwrap();
    // World: x in [0, 1.5], y (the fraction) in [0, 1] drawn Y units tall; y up.
    const Y: f64 = 0.62;
    scene.set_view(View::fit([-0.04, -0.04, 1.54, Y + 0.04], w as f64, h as f64, 10.0, true, 1.0));
    let grid = scene.layer("grid");
    let muted = Style { width: 1.0, ..Style::new(palette::MUTED.fade(0.6)) };
    for x in [0.25, 1.0 / 3.0, 0.4, 1.0] {
        scene.polyline(grid, &[x, 0.0, x, Y], false, muted).unwrap();
    }
    for y in [0.5, 1.0] {
        scene.polyline(grid, &[0.0, y * Y, 1.5, y * Y], false, muted).unwrap();
    }
    let axes = scene.layer("axes");
    scene
        .polyline(axes, &[0.0, Y * 1.03, 0.0, 0.0, 1.5, 0.0], false, Style { width: 1.5, ..Style::new(palette::INK) })
        .unwrap();
    let curve_of = |ok: &[u32]| -> Vec<f64> {
        EPS.zip(ok).flat_map(|(k, &c)| [k as f64 / 40.0, Y * c as f64 / shapes as f64]).collect()
    };
    let lines = scene.layer("lines");
    scene.polyline(lines, &curve_of(&crust_ok), false, Style { width: 2.5, ..Style::EDGES }).unwrap();
    scene.polyline(lines, &curve_of(&nn_ok), false, Style { width: 2.5, ..Style::new(palette::POINT) }).unwrap();
    let dots = scene.layer("dots");
    scene.points(dots, &curve_of(&crust_ok), Style { radius: 3.0, ..Style::EDGES }).unwrap();
    scene.points(dots, &curve_of(&nn_ok), Style { radius: 3.0, ..Style::new(palette::POINT) }).unwrap();
    scene.set_background(Rgba::new(255, 255, 255, 255));
    scene.render();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/reconstruction-onset.png");
    std::fs::write(path, scene.png().unwrap()).unwrap();
    println!("\nplot: docs/reconstruction-onset.png (x: epsilon 0 to 1.5, grid at 0.25, 1/3, 0.4, 1; y: fraction exact; blue crust, vermillion NN-crust)");
}
