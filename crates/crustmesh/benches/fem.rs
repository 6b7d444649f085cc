//! `cargo bench -p crustmesh --bench fem`: the P1 Poisson solver on quality meshes of the unit
//! square (`refine` at min_angle 25, max_area chosen for about 10^4 and 10^5 vertices), exact
//! solution x y + sin(pi x) sin(pi y). Assembly, CG (incomplete Cholesky, Jacobi, none), the Lanczos
//! condition estimate (default options: up to 200 steps)
//! and the whole `solve_poisson` (errors included) timed separately, best of several runs.

use crustmesh::fem::{
    assemble_poisson, conjugate_gradient, lanczos, solve_poisson, Poisson, Preconditioner, SolveOptions,
};
use crustmesh::ruppert::{refine, RefineOptions};
use crustmesh::Pslg;
use std::f64::consts::PI;
use std::time::Instant;

fn best<T>(runs: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..runs {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        out = Some(r);
    }
    (out.expect("at least one run"), best)
}

fn main() {
    let square = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
    let exact = |x: f64, y: f64| x * y + (PI * x).sin() * (PI * y).sin();
    let f = |x: f64, y: f64| 2.0 * PI * PI * (PI * x).sin() * (PI * y).sin();
    let problem = Poisson::new(&f, &exact).with_exact(&exact);
    println!("| vertices | unknowns | nonzeros | assembly (ms) | CG incomplete Cholesky (ms) | iterations | CG Jacobi (ms) | iterations | CG none (ms) | iterations | Lanczos (ms) | solve_poisson (ms) | condition | L2 error |");
    println!("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for max_area in [1.0 / 20_000.0, 1.0 / 130_000.0] {
        let mesh = refine(&square, &RefineOptions { max_area, min_angle: 25.0, ..Default::default() }).unwrap();
        let runs = 3;
        let (system, t_assembly) = best(runs, || assemble_poisson(&mesh, &problem).unwrap());
        let m = system.rhs.len();
        let jacobi = SolveOptions { preconditioner: Preconditioner::Jacobi, ..Default::default() };
        let ic = SolveOptions::default();
        let none = SolveOptions { preconditioner: Preconditioner::None, ..Default::default() };
        let (rj, t_jacobi) = best(runs, || {
            let mut x = vec![0.0; m];
            conjugate_gradient(&system.matrix, &system.rhs, &mut x, &jacobi)
        });
        let (ri, t_ic) = best(runs, || {
            let mut x = vec![0.0; m];
            conjugate_gradient(&system.matrix, &system.rhs, &mut x, &ic)
        });
        let (rn, t_none) = best(runs, || {
            let mut x = vec![0.0; m];
            conjugate_gradient(&system.matrix, &system.rhs, &mut x, &none)
        });
        let (_, t_lanczos) = best(runs, || lanczos(&system.matrix, 200, ic.lanczos_tolerance));
        let (s, t_solve) = best(runs, || solve_poisson(&mesh, &problem, &ic).unwrap());
        println!(
            "| {} | {m} | {} | {t_assembly:.1} | {t_ic:.1} | {} | {t_jacobi:.1} | {} | {t_none:.1} | {} | {t_lanczos:.1} | {t_solve:.1} | {:.3e} | {:.2e} |",
            mesh.vertices.len() / 2,
            system.matrix.nonzeros(),
            ri.iterations,
            rj.iterations,
            rn.iterations,
            s.condition,
            s.l2_error.unwrap_or(f64::NAN),
        );
    }
}
