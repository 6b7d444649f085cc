//! `solve_poisson` on small meshes (refined, or the bare constrained triangulation with its bad
//! angles), f and g quadratic polynomials with decoded coefficients, sometimes tabulated (possibly
//! with the wrong length) or with the exact solution; every preconditioner, small iteration
//! limits: no panic; when converged, u is finite everywhere.
#![no_main]
use crustmesh::fem::{solve_poisson, Poisson, Preconditioner, SolveOptions};
use crustmesh::RefineOptions;
use crustmesh_fuzz::{pslg, Bytes};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let how = b.u8();
    let fc: [f64; 6] = std::array::from_fn(|_| (b.u8() as i8) as f64 / 8.0);
    let gc: [f64; 6] = std::array::from_fn(|_| (b.u8() as i8) as f64 / 8.0);
    let max_iterations = b.below(200);
    let relaxation = b.unit();
    let lanczos_steps = b.below(20);
    let tol_byte = b.u8();
    let d = pslg(&mut b, 24);
    let mesh = if how & 1 == 0 {
        let options = RefineOptions { min_angle: 20.0, max_steiner: 300, ..Default::default() };
        crustmesh::refine(&d.pslg, &options)
    } else {
        crustmesh::constrained(&d.pslg)
    };
    let Ok(mesh) = mesh else { return };
    let poly =
        |c: [f64; 6]| move |x: f64, y: f64| c[0] + c[1] * x + c[2] * y + c[3] * x * x + c[4] * x * y + c[5] * y * y;
    let (f, g) = (poly(fc), poly(gc));
    let preconditioner =
        [Preconditioner::IncompleteCholesky, Preconditioner::Jacobi, Preconditioner::None][(how as usize >> 1) % 3];
    let options = SolveOptions {
        tolerance: if tol_byte < 200 { 1e-10 } else { 0.0 },
        max_iterations,
        preconditioner,
        relaxation,
        lanczos_steps,
        lanczos_tolerance: 1e-6,
    };
    let n = mesh.vertices.len() / 2;
    let fv: Vec<f64>;
    let gv: Vec<f64>;
    let problem = if how & 8 != 0 {
        // Tabulated, one value per vertex (or one too few).
        let short = usize::from(how & 16 != 0);
        fv = (0..n.saturating_sub(short)).map(|i| f(mesh.vertices[2 * i], mesh.vertices[2 * i + 1])).collect();
        gv = (0..n).map(|i| g(mesh.vertices[2 * i], mesh.vertices[2 * i + 1])).collect();
        Poisson::tabulated(&fv, &gv)
    } else {
        Poisson::new(&f, &g)
    };
    let problem = if how & 32 != 0 { problem.with_exact(&g) } else { problem };
    match solve_poisson(&mesh, &problem, &options) {
        Ok(s) => {
            assert_eq!(s.u.len(), n);
            if s.converged {
                assert!(s.u.iter().all(|u| u.is_finite()), "converged with a non-finite u: {:?}", s.u);
            }
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
});
