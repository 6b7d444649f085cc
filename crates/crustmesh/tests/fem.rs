//! The P1 Poisson solver: second-order convergence in L2 on quality meshes (a square, a square with a
//! hole), exactness on linear functions, the Babuska-Aziz large-angle effect against thin right
//! triangles, small angles and the condition number (against the closed-form spectrum of a grid),
//! and bad input. Run in release: `cargo test -p crustmesh --release --test fem`.

use crustmesh::fem::{solve_poisson, Poisson, PoissonSolution, Preconditioner, SolveOptions};
use crustmesh::ruppert::{refine, RefineOptions};
use crustmesh::{Mesh2D, Pslg};
use std::f64::consts::PI;

fn exact(x: f64, y: f64) -> f64 {
    (PI * x).sin() * (PI * y).sin() + x * y
}

fn rhs(x: f64, y: f64) -> f64 {
    2.0 * PI * PI * (PI * x).sin() * (PI * y).sin()
}

fn gradient(x: f64, y: f64) -> [f64; 2] {
    [PI * (PI * x).cos() * (PI * y).sin() + y, PI * (PI * x).sin() * (PI * y).cos() + x]
}

fn solve(mesh: &Mesh2D) -> PoissonSolution {
    let problem = Poisson::new(&rhs, &exact).with_exact(&exact).with_exact_gradient(&gradient);
    solve_poisson(mesh, &problem, &SolveOptions::default()).unwrap()
}

/// h as the square root of the mean triangle area.
fn mesh_size(mesh: &Mesh2D) -> f64 {
    (mesh.area() / mesh.len() as f64).sqrt()
}

/// The least-squares slope of log(error) against log(h).
fn order(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (xs, ys): (Vec<f64>, Vec<f64>) = points.iter().map(|&(h, e)| (h.ln(), e.ln())).unzip();
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

fn square() -> Pslg {
    Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0])
}

/// The unit square with a 16-gon hole of radius 0.2 around (0.5, 0.5).
fn square_with_hole() -> Pslg {
    let mut v = vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    let mut s = vec![0, 1, 1, 2, 2, 3, 3, 0];
    for k in 0..16u32 {
        let t = 2.0 * PI * k as f64 / 16.0;
        v.extend_from_slice(&[0.5 + 0.2 * t.cos(), 0.5 + 0.2 * t.sin()]);
        s.extend_from_slice(&[4 + k, 4 + (k + 1) % 16]);
    }
    Pslg::new(v, s).with_holes(vec![0.5, 0.5])
}

fn convergence(pslg: &Pslg, name: &str) -> (f64, f64) {
    let mut l2 = Vec::new();
    let mut h1 = Vec::new();
    for level in 0..4 {
        let max_area = 0.01 / 4f64.powi(level);
        let mesh = refine(pslg, &RefineOptions { max_area, min_angle: 25.0, ..Default::default() }).unwrap();
        let s = solve(&mesh);
        assert!(s.converged, "{name}: CG did not converge at level {level}");
        let h = mesh_size(&mesh);
        println!(
            "{name}: max_area {max_area:.2e} vertices {} h {h:.4} L2 {:.3e} H1 {:.3e} max {:.3e} iterations {} condition {:.0}",
            mesh.vertices.len() / 2,
            s.l2_error.unwrap(),
            s.h1_error.unwrap(),
            s.max_error.unwrap(),
            s.iterations,
            s.condition
        );
        l2.push((h, s.l2_error.unwrap()));
        h1.push((h, s.h1_error.unwrap()));
    }
    let (p, q) = (order(&l2), order(&h1));
    println!("{name}: L2 order {p:.3}, H1 order {q:.3}");
    (p, q)
}

#[test]
fn second_order_in_l2_on_the_square() {
    let (p, q) = convergence(&square(), "square");
    assert!((1.8..=2.2).contains(&p), "L2 order {p}");
    assert!((0.85..=1.2).contains(&q), "H1 order {q}");
}

#[test]
fn second_order_in_l2_with_a_hole() {
    let (p, q) = convergence(&square_with_hole(), "square with hole");
    assert!((1.8..=2.2).contains(&p), "L2 order {p}");
    assert!((0.85..=1.2).contains(&q), "H1 order {q}");
}

#[test]
fn the_h1_approximation_without_the_gradient_is_close() {
    let mesh = refine(&square(), &RefineOptions { max_area: 0.001, min_angle: 25.0, ..Default::default() }).unwrap();
    let with = solve(&mesh).h1_error.unwrap();
    let problem = Poisson::new(&rhs, &exact).with_exact(&exact);
    let without = solve_poisson(&mesh, &problem, &SolveOptions::default()).unwrap().h1_error.unwrap();
    println!("H1 with the exact gradient {with:.5e}, with the P2 interpolant {without:.5e}");
    assert!((with - without).abs() < 0.05 * with);
}

#[test]
fn linear_functions_are_reproduced() {
    let u = |x: f64, y: f64| 1.0 + 2.0 * x - 3.0 * y;
    let zero = |_: f64, _: f64| 0.0;
    for pslg in [square(), square_with_hole()] {
        let mesh = refine(&pslg, &RefineOptions { max_area: 0.002, min_angle: 20.0, ..Default::default() }).unwrap();
        let problem = Poisson::new(&zero, &u).with_exact(&u);
        let s = solve_poisson(&mesh, &problem, &SolveOptions { tolerance: 1e-13, ..Default::default() }).unwrap();
        assert!(s.converged);
        let worst = s.max_error.unwrap();
        println!("linear: {} unknowns, max vertex error {worst:.2e}, L2 {:.2e}", s.unknowns, s.l2_error.unwrap());
        assert!(worst < 1e-10, "{worst}");
        assert!(s.l2_error.unwrap() < 1e-10);
    }
}

/// A mesh of the unit square by rows of vertices: `rows[j]` are the x positions (increasing, from 0
/// to 1) on the line y = j / (rows - 1); each strip between two rows is zipped into triangles.
fn rows_mesh(rows: &[Vec<f64>]) -> Mesh2D {
    let m = rows.len() - 1;
    let mut vertices = Vec::new();
    let mut first = Vec::new();
    for (j, r) in rows.iter().enumerate() {
        first.push((vertices.len() / 2) as u32);
        for &x in r {
            vertices.extend_from_slice(&[x, j as f64 / m as f64]);
        }
    }
    let mut triangles = Vec::new();
    for j in 0..m {
        let (bottom, top) = (&rows[j], &rows[j + 1]);
        let (mut a, mut b) = (0usize, 0usize);
        while a + 1 < bottom.len() || b + 1 < top.len() {
            let advance_bottom = b + 1 == top.len() || (a + 1 < bottom.len() && bottom[a + 1] <= top[b + 1]);
            let (pa, pb) = (first[j] + a as u32, first[j + 1] + b as u32);
            if advance_bottom {
                triangles.extend_from_slice(&[pa, pa + 1, pb]);
                a += 1;
            } else {
                triangles.extend_from_slice(&[pa, pb + 1, pb]);
                b += 1;
            }
        }
    }
    Mesh2D::from_parts(vertices, triangles, Vec::new()).unwrap()
}

/// n columns, m strips; every other row shifted by half a column: isosceles triangles of base
/// 1/n and height 1/m, whose apex angle 2 atan(m / 2n) tends to 180 degrees as m / n grows.
fn lantern(n: usize, m: usize) -> Mesh2D {
    let rows: Vec<Vec<f64>> = (0..=m)
        .map(|j| {
            if j % 2 == 0 {
                (0..=n).map(|i| i as f64 / n as f64).collect()
            } else {
                let mut r = vec![0.0];
                r.extend((0..n).map(|i| (i as f64 + 0.5) / n as f64));
                r.push(1.0);
                r
            }
        })
        .collect();
    rows_mesh(&rows)
}

/// n columns, m strips, each rectangle split by a diagonal: right triangles, anisotropic when m
/// differs from n (largest angle 90 degrees).
fn grid(n: usize, m: usize) -> Mesh2D {
    rows_mesh(&vec![(0..=n).map(|i| i as f64 / n as f64).collect(); m + 1])
}

#[test]
fn large_angles_spoil_the_error_small_angles_do_not() {
    let n = 8;
    let mut rows = Vec::new();
    for m in [8usize, 32, 128, 512] {
        let (b, c) = (lantern(n, m), grid(n, m));
        let (sb, sc) = (solve(&b), solve(&c));
        // The well-shaped grid with about as many vertices as the lantern.
        let k = ((b.vertices.len() / 2) as f64).sqrt().round() as usize - 1;
        let a = grid(k, k);
        let sa = solve(&a);
        println!(
            "n {n} m {m}: lantern ({} vertices, max angle {:.1}) H1 {:.3e} L2 {:.3e} | thin right ({} vertices, min angle {:.2}) H1 {:.3e} L2 {:.3e} | square grid {k}x{k} ({} vertices) H1 {:.3e} L2 {:.3e}",
            b.vertices.len() / 2,
            b.stats.max_angle,
            sb.h1_error.unwrap(),
            sb.l2_error.unwrap(),
            c.vertices.len() / 2,
            c.stats.min_angle,
            sc.h1_error.unwrap(),
            sc.l2_error.unwrap(),
            a.vertices.len() / 2,
            sa.h1_error.unwrap(),
            sa.l2_error.unwrap(),
        );
        rows.push((m, sb, sc, sa));
    }
    let last = &rows[rows.len() - 1];
    let (b, c, a) = (&last.1, &last.2, &last.3);
    let h1 = |s: &PoissonSolution| s.h1_error.unwrap();
    let l2 = |s: &PoissonSolution| s.l2_error.unwrap();
    // The lantern's error grows as its apex angle goes to 180 degrees, although it gains vertices.
    for w in rows.windows(2).skip(1) {
        assert!(h1(&w[1].1) > 1.5 * h1(&w[0].1), "lantern H1 should grow with m");
    }
    // At m = 512 (apex angle 176.4 degrees): against thin right triangles with the same vertices
    // and the same h, and against the well-shaped grid with as many vertices.
    // Measured: H1 2.03 against 0.313 (6.5x) and 0.054 (38x); L2 0.418 against 0.0161 (26x).
    assert!(h1(b) > 5.0 * h1(c), "{} vs {}", h1(b), h1(c));
    assert!(l2(b) > 10.0 * l2(c), "{} vs {}", l2(b), l2(c));
    assert!(h1(b) > 25.0 * h1(a));
    // Thin right triangles only cost what their long side (1/n) costs: their error does not grow.
    for w in rows.windows(2) {
        assert!(h1(&w[1].2) <= 1.01 * h1(&w[0].2), "right-triangle H1 should not grow with m");
    }
    assert!(h1(c) / h1(a) < 0.2 * h1(b) / h1(a));
}

/// The Dirichlet eigenvalues of the P1 stiffness matrix on the grid of right triangles with n
/// columns and m rows on the unit square (the 5-point stencil with spacings 1/n, 1/m):
/// (hy/hx)(2 - 2 cos(i pi / n)) + (hx/hy)(2 - 2 cos(j pi / m)).
fn grid_extremes(n: usize, m: usize) -> (f64, f64) {
    let r = n as f64 / m as f64; // hy / hx
    let lam = |i: usize, j: usize| {
        r * (2.0 - 2.0 * (i as f64 * PI / n as f64).cos()) + (2.0 - 2.0 * (j as f64 * PI / m as f64).cos()) / r
    };
    (lam(1, 1), lam(n - 1, m - 1))
}

#[test]
fn condition_estimate_matches_the_grid_spectrum() {
    for (n, m) in [(32, 32), (64, 16), (48, 24)] {
        let mesh = grid(n, m);
        for preconditioner in [Preconditioner::Jacobi, Preconditioner::None] {
            let problem = Poisson::new(&rhs, &exact);
            let s = solve_poisson(&mesh, &problem, &SolveOptions { preconditioner, ..Default::default() }).unwrap();
            let (lo, hi) = grid_extremes(n, m);
            println!(
                "grid {n}x{m} {preconditioner:?}: lambda_min {:.5e} (true {lo:.5e}) lambda_max {:.5} (true {hi:.5}) condition {:.1} (true {:.1}), iterations {}",
                s.lambda_min, s.lambda_max, s.condition, hi / lo, s.iterations
            );
            assert!((s.lambda_max - hi).abs() < 0.01 * hi);
            assert!((s.condition - hi / lo).abs() < 0.2 * hi / lo);
            assert!(s.lambda_max <= hi * (1.0 + 1e-9) && s.lambda_min >= lo * (1.0 - 1e-9));
        }
    }
}

#[test]
fn small_angles_spoil_the_conditioning() {
    // 1024 cells of right triangles, ever thinner: the smallest angle atan(m / n) goes down.
    let mut last = (0.0, 0.0, 0usize);
    for (n, m) in [(32usize, 32usize), (64, 16), (128, 8), (256, 4)] {
        let mesh = grid(n, m);
        let s = solve_poisson(&mesh, &Poisson::new(&rhs, &exact), &SolveOptions::default()).unwrap();
        let jacobi = SolveOptions { preconditioner: Preconditioner::Jacobi, ..Default::default() };
        let sj = solve_poisson(&mesh, &Poisson::new(&rhs, &exact), &jacobi).unwrap();
        let (lo, hi) = grid_extremes(n, m);
        println!(
            "grid {n}x{m}: min angle {:.2}, condition {:.1} (true {:.1}), lambda_max {:.2}, lambda_min {:.4e}, CG iterations: Jacobi {} (preconditioned condition {:.1}), incomplete Cholesky {} ({:.1})",
            mesh.stats.min_angle,
            s.condition,
            hi / lo,
            s.lambda_max,
            s.lambda_min,
            sj.iterations,
            sj.preconditioned_condition,
            s.iterations,
            s.preconditioned_condition
        );
        assert!(s.condition > 1.8 * last.0, "condition should grow as the smallest angle shrinks");
        assert!(s.lambda_max > last.1);
        last = (s.condition, s.lambda_max, s.iterations);
    }
    // From 45 to 0.9 degrees: the condition number grows about 30-fold.
    let square = solve_poisson(&grid(32, 32), &Poisson::new(&rhs, &exact), &SolveOptions::default()).unwrap();
    assert!(last.0 > 15.0 * square.condition);

    // The same with Ruppert meshes: a lower angle bound admits smaller angles and a larger lambda_max
    // (at comparable vertex counts the upper bound of the element matrices is what moves).
    let mut previous = 0.0;
    for min_angle in [30.0, 0.0] {
        let pslg = Pslg::new(
            vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.3, 0.5, 0.31, 0.52],
            vec![0, 1, 1, 2, 2, 3, 3, 0, 4, 5],
        );
        let mesh = refine(&pslg, &RefineOptions { min_angle, max_area: 0.01, ..Default::default() }).unwrap();
        let s = solve_poisson(&mesh, &Poisson::new(&rhs, &exact), &SolveOptions::default()).unwrap();
        println!(
            "refine min_angle {min_angle}: {} vertices, min angle {:.2}, lambda_max {:.2}, condition {:.1}",
            mesh.vertices.len() / 2,
            mesh.stats.min_angle,
            s.lambda_max,
            s.condition
        );
        assert!(s.lambda_max > previous);
        previous = s.lambda_max;
    }
}

#[test]
fn bad_input_names_the_problem() {
    let one = |_: f64, _: f64| 1.0;
    let nan = |x: f64, _: f64| if x > 0.5 { f64::NAN } else { 0.0 };
    let mesh = grid(4, 4);
    let o = SolveOptions::default();
    let e = solve_poisson(&mesh, &Poisson::new(&nan, &one), &o).unwrap_err().to_string();
    assert!(e.starts_with("f: f(") && e.contains("NaN"), "{e}");
    let e = solve_poisson(&mesh, &Poisson::new(&one, &nan), &o).unwrap_err().to_string();
    assert!(e.starts_with("g: g(0.75, 0)") && e.contains("NaN"), "{e}");
    let e = solve_poisson(&mesh, &Poisson::new(&one, &one).with_exact(&nan), &o).unwrap_err().to_string();
    assert!(e.starts_with("exact: exact("), "{e}");

    let e = solve_poisson(&Mesh2D::default(), &Poisson::new(&one, &one), &o).unwrap_err().to_string();
    assert!(e.starts_with("mesh:") && e.contains("no triangles"), "{e}");

    let mut inverted = grid(4, 4);
    inverted.triangles.swap(30, 31);
    let e = solve_poisson(&inverted, &Poisson::new(&one, &one), &o).unwrap_err().to_string();
    assert!(e.starts_with("mesh: triangle 10 ") && e.contains("clockwise"), "{e}");

    let mut flat = grid(4, 4);
    flat.vertices.extend_from_slice(&[0.5, 0.0]);
    flat.triangles.extend_from_slice(&[0, 1, 25]);
    let e = solve_poisson(&flat, &Poisson::new(&one, &one), &o).unwrap_err().to_string();
    assert!(e.starts_with("mesh: triangle 32 ") && e.contains("zero area"), "{e}");

    let mut out_of_range = grid(2, 2);
    out_of_range.triangles[4] = 99;
    let e = solve_poisson(&out_of_range, &Poisson::new(&one, &one), &o).unwrap_err().to_string();
    assert!(e.starts_with("mesh: triangles[4] = 99"), "{e}");

    let mut doubled = grid(2, 2);
    let first: Vec<u32> = doubled.triangles[..3].to_vec();
    doubled.triangles.extend_from_slice(&first);
    let e = solve_poisson(&doubled, &Poisson::new(&one, &one), &o).unwrap_err().to_string();
    assert!(e.starts_with("mesh: edge") && e.contains("twice"), "{e}");

    let bad = SolveOptions { tolerance: f64::NAN, ..Default::default() };
    let e = solve_poisson(&mesh, &Poisson::new(&one, &one), &bad).unwrap_err().to_string();
    assert!(e.starts_with("tolerance"), "{e}");
}

#[test]
fn non_convergence_is_data() {
    let mesh = grid(32, 32);
    let s =
        solve_poisson(&mesh, &Poisson::new(&rhs, &exact), &SolveOptions { max_iterations: 5, ..Default::default() })
            .unwrap();
    assert!(!s.converged && s.iterations == 5 && s.residual > 1e-6);
    assert!(s.u.iter().all(|v| v.is_finite()));
    // No unknowns at all (every vertex on the boundary): u = g, nothing to iterate.
    let s = solve_poisson(&grid(1, 1), &Poisson::new(&rhs, &exact), &SolveOptions::default()).unwrap();
    assert!(s.converged && s.unknowns == 0 && s.iterations == 0 && s.condition.is_nan());
    assert_eq!(s.boundary_vertices, 4);
}
