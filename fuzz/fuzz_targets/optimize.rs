//! The optimisers on small refined meshes: `lloyd` and `odt` (a few iterations, boundary Slide or
//! Fixed, the angle guard on or off, both densities), `optimize` with tiny budgets, `quality`; on
//! Ok the exact mesh checker passes on the smoothed meshes, and with the angle guard the smallest
//! angle does not go down (nor the largest up), to rounding (1e-9 degrees). Also `Mesh2D::from_parts` on arbitrary arrays, and one Lloyd iteration
//! on whatever it accepts.
#![no_main]
use crustmesh::check::check_mesh;
use crustmesh::optimize::{optimize, OptimizeOptions, Smoothing};
use crustmesh::smoothing::{Boundary, Density, SmoothOptions};
use crustmesh::{Mesh2D, RefineOptions};
use crustmesh_fuzz::{ensure, pslg, Bytes};
use libfuzzer_sys::fuzz_target;

/// Degrees: the guard and the statistics measure angles by different formulas, and sliding
/// vertices are rounded onto their segments, so the two agree to rounding only (the project's own
/// tests use the same tolerance, tests/optimize.rs).
const ANGLE_TOLERANCE: f64 = 1e-9;

fn arrays(b: &mut Bytes) {
    let n = 3 + b.below(20);
    let mut vertices = Vec::with_capacity(2 * n);
    for _ in 0..n {
        vertices.push(b.tame());
        vertices.push(b.tame());
    }
    let t = b.below(30);
    let triangles: Vec<u32> = (0..3 * t).map(|_| (b.u8() as usize % n) as u32).collect();
    let s = b.below(10);
    let segments: Vec<u32> = (0..2 * s).map(|_| (b.u8() as usize % n) as u32).collect();
    if let Ok(mesh) = Mesh2D::from_parts(vertices, triangles, segments) {
        let options = SmoothOptions {
            iterations: 1,
            boundary: if b.bool() { Boundary::Slide } else { Boundary::Fixed },
            keep_angle_range: b.bool(),
            ..Default::default()
        };
        let _ = crustmesh::lloyd::lloyd(&mesh, &options);
        let _ = crustmesh::odt::odt(&mesh, &options);
        let _ = crustmesh::quality::quality(&mesh, None);
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    if b.u8() % 4 == 0 {
        arrays(&mut b);
        return;
    }
    let min_angle = b.unit() * 30.0;
    let iterations = 1 + b.below(3);
    let flags = b.u8();
    let d = pslg(&mut b, 24);
    let refine = RefineOptions { min_angle, max_steiner: 300, ..Default::default() };
    let Ok(mesh) = crustmesh::refine(&d.pslg, &refine) else { return };
    let valid = d.pslg.validated().expect("refine accepted an invalid PSLG");
    let options = SmoothOptions {
        iterations,
        tolerance: 0.0,
        boundary: if flags & 1 == 0 { Boundary::Fixed } else { Boundary::Slide },
        keep_angle_range: flags & 2 == 0,
        density: if flags & 4 == 0 { Density::MeshSize } else { Density::Uniform },
        ..Default::default()
    };
    let _ = crustmesh::quality::quality(&mesh, None);
    for (name, result) in
        [("lloyd", crustmesh::lloyd::lloyd(&mesh, &options)), ("odt", crustmesh::odt::odt(&mesh, &options))]
    {
        let Ok((smoothed, _history)) = result else { continue };
        ensure(check_mesh(&valid, &smoothed), name, &smoothed);
        if options.keep_angle_range && !mesh.is_empty() {
            assert!(
                smoothed.stats.min_angle >= mesh.stats.min_angle - ANGLE_TOLERANCE,
                "{name} with keep_angle_range: min angle {} < input's {}\nvertices: {:?}\ntriangles: {:?}",
                smoothed.stats.min_angle,
                mesh.stats.min_angle,
                mesh.vertices,
                mesh.triangles
            );
            assert!(
                smoothed.stats.max_angle <= mesh.stats.max_angle + ANGLE_TOLERANCE,
                "{name} with keep_angle_range: max angle {} > input's {}\nvertices: {:?}\ntriangles: {:?}",
                smoothed.stats.max_angle,
                mesh.stats.max_angle,
                mesh.vertices,
                mesh.triangles
            );
        }
        let _ = crustmesh::quality::quality(&smoothed, None);
    }
    if flags & 8 == 0 {
        let opt = OptimizeOptions {
            refine: RefineOptions { min_angle, max_steiner: 200, ..Default::default() },
            smoothing: if flags & 16 == 0 { Smoothing::Lloyd } else { Smoothing::Odt },
            steps: 2,
            rounds: 2,
            smooth: options.clone(),
        };
        if let Ok((m, _phases)) = optimize(&d.pslg, &opt) {
            ensure(check_mesh(&valid, &m), "optimize", &m);
        }
    }
});
