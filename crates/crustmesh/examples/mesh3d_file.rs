//! 3D meshing of a polyhedron from a file, timed, for `bench/mesh3d-peers.py`:
//!
//! - `cargo run --release -p crustmesh --example mesh3d_file -- write DIR` writes the test domains
//!   as `.off` files in `DIR`: `cube.off` (`cube(1.0)`), `sphere.off` (`icosphere(1.0, 3)`),
//!   `torus.off` (`torus(1.0, 0.4, 24, 12)`) and `wedge30.off` (`wedge(30.0)`), with the shortest
//!   decimals that read back exactly (`formats::points3d::write_off`), so TetGen and crustmesh mesh
//!   the same surfaces.
//! - `... mesh3d_file -- mesh FILE.off RADIUS_EDGE [MAX_VOLUME [STAGES]]` reads the file, runs
//!   `crustmesh::mesh3d::mesh3d` with that radius-edge bound (and volume bound, default none or
//!   `inf`; the default sliver removal, or with STAGES the sliver stages it names: `o` ODT, `p`
//!   perturbation, `e` exudation, `-` none) and prints one line
//!   `tetrahedra T seconds S wall W refined_min_dihedral A refined_max_radius_edge R min_dihedral
//!   A max_radius_edge R slivers10 N angles10 K complete B`: `S` is the CPU time of the thread
//!   during the `mesh3d` call alone (Linux `/proc/thread-self/schedstat`; the wall time elsewhere,
//!   and for a call too short for schedstat to see, as the cube's), comparable with TetGen's own
//!   `clock()` timings and steadier than the wall time `W` on a shared machine; `refined_*` are the
//!   quality after Delaunay refinement (before sliver removal), the others at the end; `slivers10`
//!   counts the final tetrahedra with a dihedral angle below 10 degrees, `angles10` the final
//!   dihedral angles below 10 degrees (six per tetrahedron, as TetGen's -V histogram counts them);
//!   `complete` is `report.complete`.

use crustmesh::formats::points3d::{read_off, write_off};
use crustmesh::mesh3d::{mesh3d, quality, Mesh3dOptions};
use crustmesh::polyhedron::{cube, icosphere, torus, wedge, Polyhedron};
use std::time::Instant;

/// CPU time of this thread in seconds, when the OS tells it.
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns as f64 * 1e-9)
}

fn fail(message: String) -> ! {
    eprintln!("{message}");
    std::process::exit(1);
}

fn write(dir: &str) {
    std::fs::create_dir_all(dir).unwrap_or_else(|e| fail(format!("{dir}: {e}")));
    for (name, p) in [
        ("cube", cube(1.0)),
        ("sphere", icosphere(1.0, 3)),
        ("torus", torus(1.0, 0.4, 24, 12)),
        ("wedge30", wedge(30.0)),
    ] {
        let path = std::path::Path::new(dir).join(format!("{name}.off"));
        std::fs::write(&path, write_off(&p.vertices, &p.triangles))
            .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
        println!("{}", path.display());
    }
}

fn mesh(path: &str, radius_edge: f64, max_volume: f64, stages: Option<&str>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("{path}: {e}")));
    let surface = read_off(&text).unwrap_or_else(|e| fail(format!("{path}: {e}")));
    let poly =
        Polyhedron::validated(&surface.vertices, &surface.triangles).unwrap_or_else(|e| fail(format!("{path}: {e}")));
    let mut options = Mesh3dOptions { radius_edge, max_volume, ..Mesh3dOptions::default() };
    if let Some(stages) = stages {
        let s = &mut options.slivers;
        s.odt_iterations = if stages.contains('o') { s.odt_iterations } else { 0 };
        s.perturbation_rounds = if stages.contains('p') { s.perturbation_rounds } else { 0 };
        s.exudation_rounds = if stages.contains('e') { s.exudation_rounds } else { 0 };
    }
    let (c, t) = (cpu_seconds(), Instant::now());
    let m = mesh3d(&poly, &options).unwrap_or_else(|e| fail(format!("mesh3d: {e}")));
    let wall = t.elapsed().as_secs_f64();
    // schedstat is updated at context switches and scheduler ticks: a call shorter than that
    // reads 0, and then the wall time is the better measure.
    let cpu = match (c, cpu_seconds()) {
        (Some(a), Some(b)) if b > a => b - a,
        _ => wall,
    };
    let refined = &m.report.stages.first().unwrap_or_else(|| fail("no stage reported".into())).quality;
    let q = &m.report.quality;
    let slivers10 = quality::tet_quality(&m.vertices, &m.tetrahedra, 10.0).slivers;
    println!(
        "tetrahedra {} seconds {cpu:.6} wall {wall:.6} refined_min_dihedral {:.3} refined_max_radius_edge {:.4} \
         min_dihedral {:.3} max_radius_edge {:.4} slivers10 {slivers10} angles10 {} complete {}",
        m.tetrahedra.len() / 4,
        refined.min_dihedral,
        refined.max_radius_edge,
        q.min_dihedral,
        q.max_radius_edge,
        q.histogram[0],
        m.report.complete,
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, default: f64| match args.get(i) {
        Some(a) => a.parse::<f64>().unwrap_or_else(|e| fail(format!("{a}: {e}"))),
        None => default,
    };
    match (args.first().map(String::as_str), args.get(1)) {
        (Some("write"), Some(dir)) => write(dir),
        (Some("mesh"), Some(path)) if args.len() >= 3 => {
            mesh(path, num(2, 2.0), num(3, f64::INFINITY), args.get(4).map(String::as_str))
        }
        _ => {
            eprintln!("usage: mesh3d_file write DIR | mesh3d_file mesh FILE.off RADIUS_EDGE [MAX_VOLUME [STAGES]]");
            std::process::exit(2);
        }
    }
}
