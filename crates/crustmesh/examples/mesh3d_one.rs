//! Meshes one test domain: `cargo run --release --example mesh3d_one NAME [radius_edge] [max_volume]`
//! (environment: NOSLIVERS, or STAGES with o, p, e for ODT, perturbation, exudation).
use crustmesh::mesh3d::{mesh3d, Mesh3dOptions};
use crustmesh::polyhedron::{cube, icosphere, torus, wedge};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("cube", String::as_str);
    let num = |i: usize| args.get(i).and_then(|a| a.parse::<f64>().ok());
    let mut o = Mesh3dOptions::default();
    if let Some(b) = num(1) {
        o.radius_edge = b;
    }
    if let Some(v) = num(2) {
        o.max_volume = v;
    }
    if std::env::var("NOSLIVERS").is_ok() {
        o.slivers.odt_iterations = 0;
        o.slivers.perturbation_rounds = 0;
        o.slivers.exudation_rounds = 0;
    }
    // STAGES picks the sliver stages: o (ODT), p (perturbation), e (exudation); e.g. STAGES=oe.
    if let Ok(stages) = std::env::var("STAGES") {
        o.slivers.odt_iterations = if stages.contains('o') { o.slivers.odt_iterations } else { 0 };
        o.slivers.perturbation_rounds = if stages.contains('p') { o.slivers.perturbation_rounds } else { 0 };
        o.slivers.exudation_rounds = if stages.contains('e') { o.slivers.exudation_rounds } else { 0 };
    }
    if let Some(n) = num(3) {
        o.max_steiner = n as usize;
    }
    let p = match name {
        "sphere" => icosphere(1.0, 3),
        "ico1" => icosphere(1.0, 1),
        "box" | "box2" => {
            let mut c = cube(1.0);
            let scale = if name == "box" { [3.0, 1.0, 0.5] } else { [2.0, 0.5, 0.5] };
            for (i, x) in c.vertices.iter_mut().enumerate() {
                *x *= scale[i % 3];
            }
            c
        }
        "torus" => torus(1.0, 0.4, 24, 12),
        "torus12" => torus(1.0, 0.4, 12, 6),
        "wedge30" => wedge(30.0),
        "wedge60" => wedge(60.0),
        _ => cube(1.0),
    };
    let t = std::time::Instant::now();
    let m = mesh3d(&p, &o).expect("mesh3d");
    println!("{name}: {:.2}s tets={} {:?}", t.elapsed().as_secs_f64(), m.tetrahedra.len() / 4, m.report.refine);
    let mut kinds = [0usize; 4];
    for f in &m.features {
        kinds[match f {
            crustmesh::mesh3d::Feature::Corner(_) => 0,
            crustmesh::mesh3d::Feature::Edge(_) => 1,
            crustmesh::mesh3d::Feature::Face(_) => 2,
            crustmesh::mesh3d::Feature::Volume => 3,
        }] += 1;
    }
    println!("  corners/edge/face/volume points {kinds:?} conform {:?}", m.report.conform);
    for s in &m.report.stages {
        println!("  {}: min {:.2} slivers {}", s.stage, s.quality.min_dihedral, s.quality.slivers);
    }
}
