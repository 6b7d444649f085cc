//! Meshes the test domains and prints each stage's quality: `cargo run --release --example
//! mesh3d_stats [radius_edge] [max_volume]`.
use crustmesh::mesh3d::{mesh3d, Mesh3dOptions};
use crustmesh::polyhedron::{cube, icosphere, torus, wedge};

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let mut o = Mesh3dOptions::default();
    if let Some(&b) = args.first() {
        o.radius_edge = b;
    }
    if let Some(&v) = args.get(1) {
        o.max_volume = v;
    }
    for (name, p) in [
        ("cube", cube(1.0)),
        ("sphere", icosphere(1.0, 3)),
        ("torus", torus(1.0, 0.4, 24, 12)),
        ("wedge30", wedge(30.0)),
        ("wedge60", wedge(60.0)),
    ] {
        let t = std::time::Instant::now();
        match mesh3d(&p, &o) {
            Ok(m) => {
                let r = &m.report;
                println!(
                    "{name}: {:.2}s complete={} tets={} verts={} conform={:?} refine={:?}",
                    t.elapsed().as_secs_f64(),
                    r.complete,
                    m.tetrahedra.len() / 4,
                    m.features.len(),
                    r.conform,
                    r.refine
                );
                for s in &r.stages {
                    let q = &s.quality;
                    println!(
                        "   {:>20}: min {:.2} max {:.2} mean-min {:.2} re {:.3} slivers {} vol {:.12} hist {:?}",
                        s.stage,
                        q.min_dihedral,
                        q.max_dihedral,
                        q.mean_min_dihedral,
                        q.max_radius_edge,
                        q.slivers,
                        q.total_volume,
                        &q.histogram[..4]
                    );
                }
            }
            Err(e) => println!("{name}: error {e}"),
        }
    }
}
