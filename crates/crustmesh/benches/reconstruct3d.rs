//! `cargo bench -p crustmesh --bench reconstruct3d`: native timings of the 3D crust and the cocone
//! (and their stages: the Delaunay tetrahedralization of the samples, the poles) on the two scans
//! of `web/data/points3d` (the repository's copies: bunny, horse) and on Poisson-disk samples of a torus (10k, 100k).
//! Median of several runs (one run at 100k).

use crustmesh::cocone::{cocone, CoconeOptions};
use crustmesh::crust3d::{crust3d, Crust3dOptions};
use crustmesh::sampling3d::{poisson_disk, Shape};
use std::time::Instant;

fn median(runs: usize, mut f: impl FnMut() -> usize) -> (f64, usize) {
    let mut times = Vec::new();
    let mut out = 0;
    for _ in 0..runs {
        let t = Instant::now();
        out = f();
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], out)
}

fn row(label: &str, coords: &[f64], runs: usize) {
    let n = coords.len() / 3;
    let (del, tets) = median(runs, || crustmesh::delaunay3d::delaunay3d(coords).unwrap().len());
    let (poles, _) = median(runs, || crustmesh::poles::poles(coords).unwrap().len());
    let (crust, ct) = median(runs, || crust3d(coords, &Crust3dOptions::default()).unwrap().surface.triangles.len() / 3);
    let (cone, kt) = median(runs, || cocone(coords, &CoconeOptions::default()).unwrap().surface.triangles.len() / 3);
    println!(
        "{label:<14} {n:>7} samples  delaunay3d {:>8.1} ms ({tets} tets)  poles {:>8.1} ms  crust3d {:>8.1} ms ({ct} triangles)  cocone {:>8.1} ms ({kt} triangles)",
        del * 1e3,
        poles * 1e3,
        crust * 1e3,
        cone * 1e3
    );
}

fn main() {
    for name in ["bunny", "horse"] {
        let path = format!("{}/../../web/data/points3d/{name}.xyz", env!("CARGO_MANIFEST_DIR"));
        match std::fs::read_to_string(&path) {
            Ok(text) => row(name, &crustmesh::formats::points3d::read_xyz(&text).unwrap(), 5),
            Err(e) => println!("{name}: skipped ({path}: {e})"),
        }
    }
    let torus = Shape::Torus { major: 1.0, minor: 0.4 };
    row("torus", &poisson_disk(&torus, 10_000, 1).unwrap(), 5);
    row("torus", &poisson_disk(&torus, 100_000, 1).unwrap(), 1);
}
