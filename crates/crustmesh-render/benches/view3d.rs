//! `cargo bench -p crustmesh-render --bench view3d`: frame times of the 3D view at 960x640 while
//! rotating (an orbit step between frames, as a mouse drag does): a UV sphere of 10k and 100k
//! triangles, plain, with its wireframe, and with its vertices drawn as points and normals as
//! vectors; and an exploded tetrahedral grid. Best, median and worst of 60 frames
//! (the machine may be shared: the best is the least disturbed). Arguments filter the rows.

use crustmesh_render::view3d::{BackFaces, Camera3d, Renderer3d, Scene3d, SurfaceStyle, TetStyle};
use crustmesh_render::{palette, Style};
use std::time::Instant;

/// A UV sphere of radius 1 with `lon` meridians and `lat` - 1 parallels: 2 lon (lat - 1)
/// triangles, counter-clockwise seen from outside.
fn sphere(lon: usize, lat: usize) -> (Vec<f64>, Vec<u32>) {
    let mut v = vec![0.0, 0.0, 1.0];
    for i in 1..lat {
        let theta = std::f64::consts::PI * i as f64 / lat as f64;
        for j in 0..lon {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / lon as f64;
            v.extend_from_slice(&[theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()]);
        }
    }
    v.extend_from_slice(&[0.0, 0.0, -1.0]);
    let ring = |i: usize, j: usize| (1 + (i - 1) * lon + j % lon) as u32;
    let south = (1 + (lat - 1) * lon) as u32;
    let mut t = Vec::new();
    for j in 0..lon {
        t.extend_from_slice(&[0, ring(1, j), ring(1, j + 1)]);
        t.extend_from_slice(&[south, ring(lat - 1, j + 1), ring(lat - 1, j)]);
    }
    for i in 1..lat - 1 {
        for j in 0..lon {
            let (a, b, c, d) = (ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1));
            t.extend_from_slice(&[a, c, d, a, d, b]);
        }
    }
    (v, t)
}

/// A grid of n^3 cubes, each split into 6 tetrahedra (Kuhn), in [-1, 1]^3.
fn tet_grid(n: usize) -> (Vec<f64>, Vec<u32>) {
    let mut v = Vec::new();
    for k in 0..=n {
        for j in 0..=n {
            for i in 0..=n {
                v.extend([i, j, k].map(|c| -1.0 + 2.0 * c as f64 / n as f64));
            }
        }
    }
    let id = |i: usize, j: usize, k: usize| (i + (n + 1) * (j + (n + 1) * k)) as u32;
    let mut t = Vec::new();
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let c = |b: usize| id(i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1));
                for path in [[1, 3], [1, 5], [2, 3], [2, 6], [4, 5], [4, 6]] {
                    t.extend_from_slice(&[c(0), c(path[0]), c(path[1]), c(7)]);
                }
            }
        }
    }
    (v, t)
}

fn frames(scene: &Scene3d, label: &str, triangles: usize) {
    // `cargo bench --bench view3d -- wireframe` runs the rows whose label contains "wireframe".
    let filter: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    if !filter.is_empty() && !filter.iter().any(|f| format!("{label} {triangles}").contains(f.as_str())) {
        return;
    }
    let (w, h) = (960, 640);
    let (min, max) = scene.bounds().unwrap();
    let mut camera = Camera3d::fit(min, max);
    let mut renderer = Renderer3d::new();
    renderer.render(scene, &camera, w, h).unwrap(); // warm-up: allocations
    let mut times: Vec<f64> = (0..60)
        .map(|_| {
            camera.orbit(7.0, 1.5);
            let t0 = Instant::now();
            let px = renderer.render(scene, &camera, w, h).unwrap();
            std::hint::black_box(px);
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!(
        "| {label} | {triangles} | {:.2} | {:.2} | {:.2} |",
        times[0],
        times[times.len() / 2],
        times[times.len() - 1]
    );
}

fn main() {
    println!("| scene (960x640) | triangles | best ms/frame | median | worst |");
    println!("| --- | ---: | ---: | ---: | ---: |");
    let mut empty = Scene3d::new();
    empty.points(&[-1.0, -1.0, -1.0, 1.0, 1.0, 1.0], Style { radius: 0.0, ..Style::POINTS }).unwrap();
    frames(&empty, "background only", 0);
    for (lon, lat) in [(100usize, 51usize), (316, 159)] {
        let (v, t) = sphere(lon, lat);
        let n = t.len() / 3;
        let mut scene = Scene3d::new();
        scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
        frames(&scene, "sphere", n);
        let mut scene = Scene3d::new();
        scene.surface(&v, &t, &[], SurfaceStyle { back: BackFaces::Hidden, ..SurfaceStyle::DEFAULT }).unwrap();
        frames(&scene, "sphere, back faces culled", n);
        let mut scene = Scene3d::new();
        let wire = SurfaceStyle { wireframe: Some(Style { width: 1.0, ..Style::EDGES }), ..SurfaceStyle::DEFAULT };
        scene.surface(&v, &t, &[], wire).unwrap();
        frames(&scene, "sphere + wireframe", n);
        let mut scene = Scene3d::new();
        scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
        scene.points(&v, Style { radius: 1.5, ..Style::POINTS }).unwrap();
        scene.vectors(&v, &v, 0.1, Style { width: 1.0, color: palette::INK, radius: 0.0 }).unwrap();
        frames(&scene, "sphere + points + normals", n);
    }
    for n in [10usize, 20] {
        let (v, t) = tet_grid(n);
        let mut scene = Scene3d::new();
        scene.tetrahedra(&v, &t, &[], TetStyle { wireframe: None, ..TetStyle::DEFAULT }).unwrap();
        frames(&scene, &format!("{} tetrahedra, exploded 0.2", t.len() / 4), t.len());
        let mut scene = Scene3d::new();
        scene.tetrahedra(&v, &t, &[], TetStyle::DEFAULT).unwrap();
        frames(&scene, &format!("{} tetrahedra, exploded 0.2, edges", t.len() / 4), t.len());
    }
}
