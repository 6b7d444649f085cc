//! `cargo bench -p crustmesh --bench optimize`: mesh optimisation.
//!
//! Table 1: one Lloyd and one ODT iteration on a quality mesh of the unit square with about 10^4
//! and 10^5 vertices (`refine` at 28 degrees): the set-up (checks, the first constrained
//! triangulation), then the time per iteration over 10 iterations (energy, targets, guard,
//! re-triangulation by flips), median of three runs.
//!
//! Table 2: quality of every mesher of the crate on the same shapes (a disk, an L, a square with a
//! hole) at one size: triangles, smallest and largest angle, triangles with an angle over 120
//! degrees, mean radius-edge ratio. Ruppert's refinement, then Lloyd and ODT (100 iterations each)
//! on it, the alternation, and the four structured meshes.

use crustmesh::lloyd::lloyd;
use crustmesh::odt::odt;
use crustmesh::optimize::{optimize, OptimizeOptions, Smoothing};
use crustmesh::quality::quality;
use crustmesh::ruppert::{refine, Encroachment, RefineOptions};
use crustmesh::smoothing::SmoothOptions;
use crustmesh::structured::{structured_mesh, StructuredKind, StructuredOptions};
use crustmesh::{Mesh2D, Pslg};
use std::f64::consts::TAU;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let r = f();
    (r, t.elapsed().as_secs_f64() * 1e3)
}

fn circle(n: usize, r: f64, c: [f64; 2], clockwise: bool) -> Vec<f64> {
    (0..n)
        .flat_map(|i| {
            let t = TAU * i as f64 / n as f64 * if clockwise { -1.0 } else { 1.0 };
            [c[0] + r * t.cos(), c[1] + r * t.sin()]
        })
        .collect()
}

fn used(m: &Mesh2D) -> usize {
    let mut u = vec![false; m.vertices.len() / 2];
    for &v in &m.triangles {
        u[v as usize] = true;
    }
    u.iter().filter(|&&x| x).count()
}

fn main() {
    let square = Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], &[]).unwrap();
    println!("## One smoothing iteration (native)\n");
    println!("| vertices | Lloyd set-up (ms) | Lloyd per iteration (ms) | ODT set-up (ms) | ODT per iteration (ms) |");
    println!("| ---: | ---: | ---: | ---: | ---: |");
    for max_area in [1.0 / 13_000.0, 1.0 / 130_000.0] {
        let mesh = refine(&square, &RefineOptions { min_angle: 28.0, max_area, ..Default::default() }).unwrap();
        let mut row = vec![format!("{}", used(&mesh))];
        for f in [lloyd as fn(&Mesh2D, &SmoothOptions) -> _, odt] {
            let (mut setup, mut per) = (Vec::new(), Vec::new());
            for _ in 0..3 {
                let zero = SmoothOptions { iterations: 0, ..Default::default() };
                let (_, t0) = time(|| f(&mesh, &zero).unwrap());
                let ten = SmoothOptions { iterations: 10, tolerance: 0.0, ..Default::default() };
                let ((_, h), t10) = time(|| f(&mesh, &ten).unwrap());
                setup.push(t0);
                per.push((t10 - t0) / h.iterations.max(1) as f64);
            }
            row.push(format!("{:.1}", median(setup)));
            row.push(format!("{:.1}", median(per)));
        }
        println!("| {} |", row.join(" | "));
    }

    println!("\n## Quality of every mesher (size about 0.05 on shapes of diameter 1)\n");
    println!("| shape | mesher | triangles | min angle | max angle | angles > 120 | mean radius-edge |");
    println!("| --- | --- | ---: | ---: | ---: | ---: | ---: |");
    let l_shape = Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 1.0, 0.5, 0.5, 0.5, 0.5, 1.0, 0.0, 1.0], &[]).unwrap();
    let disk = Pslg::polygon(&circle(64, 0.5, [0.5, 0.5], false), &[]).unwrap();
    let mut holed = vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    holed.extend(circle(24, 0.2, [0.5, 0.5], true));
    let holed = Pslg::polygon(&holed, &[4]).unwrap();
    let h = 0.05;
    let area = h * h * 3f64.sqrt() / 4.0;
    for (name, shape) in [("disk", &disk), ("L", &l_shape), ("square with hole", &holed)] {
        let mut rows: Vec<(String, Mesh2D)> = Vec::new();
        let dr = refine(
            shape,
            &RefineOptions {
                min_angle: 28.0,
                max_area: area,
                encroachment: Encroachment::Circle,
                ..Default::default()
            },
        )
        .unwrap();
        let smooth = SmoothOptions { iterations: 100, ..Default::default() };
        rows.push(("Ruppert, 28 degrees (DR)".into(), dr.clone()));
        rows.push(("DR + 100 Lloyd".into(), lloyd(&dr, &smooth).unwrap().0));
        rows.push(("DR + 100 ODT".into(), odt(&dr, &smooth).unwrap().0));
        let alt = OptimizeOptions {
            refine: RefineOptions {
                min_angle: 28.0,
                max_area: area,
                encroachment: Encroachment::Circle,
                ..Default::default()
            },
            smoothing: Smoothing::Odt,
            ..Default::default()
        };
        rows.push(("alternation, ODT".into(), optimize(shape, &alt).unwrap().0));
        for (kind, label) in [
            (StructuredKind::Grid, "grid"),
            (StructuredKind::DeformedGrid, "deformed grid"),
            (StructuredKind::AdvancingFront, "advancing front"),
            (StructuredKind::Quadtree, "quadtree"),
        ] {
            match structured_mesh(shape, kind, &StructuredOptions { size: h, ..Default::default() }) {
                Ok(m) => rows.push((label.into(), m)),
                Err(e) => println!("| {name} | {label} | {e} | | | | |"),
            }
        }
        for (label, m) in rows {
            let q = quality(&m, None);
            println!(
                "| {name} | {label} | {} | {:.1} | {:.1} | {} | {:.3} |",
                q.triangles, q.min_angle, q.max_angle, q.above_120, q.radius_edge.mean
            );
        }
    }
}
