//! Linear (P1) finite elements for the Poisson problem `-lap(u) = f` in the domain of a
//! [`Mesh2D`], `u = g` on its boundary: what a mesh is *for*, and why its quality matters.
//!
//! ```
//! use crustmesh::fem::{solve_poisson, Poisson, SolveOptions};
//! use crustmesh::{refine, Pslg, RefineOptions};
//! use std::f64::consts::PI;
//!
//! let square = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
//! let mesh = refine(&square, &RefineOptions { max_area: 0.002, min_angle: 25.0, ..Default::default() })?;
//! // u = x y + sin(pi x) sin(pi y), so -lap(u) = 2 pi^2 sin(pi x) sin(pi y).
//! let exact = |x: f64, y: f64| x * y + (PI * x).sin() * (PI * y).sin();
//! let f = |x: f64, y: f64| 2.0 * PI * PI * (PI * x).sin() * (PI * y).sin();
//! let problem = Poisson::new(&f, &exact).with_exact(&exact);
//! let s = solve_poisson(&mesh, &problem, &SolveOptions::default())?;
//! assert!(s.converged && s.residual < 1e-9);
//! assert!(s.l2_error.unwrap() < 1e-2 && s.max_error.unwrap() < 2e-2);
//! assert!(s.condition > 10.0 && s.lambda_min > 0.0);
//! # Ok::<(), crustmesh::Error>(())
//! ```
//!
//! # What is computed
//! - **Unknowns.** Boundary vertices are the vertices of boundary edges (edges of exactly one
//!   triangle); they take `u = g` and are eliminated. Every other vertex of a triangle is an unknown.
//!   Vertices in no triangle are neither: their `u` is reported as 0 and they enter no error.
//! - **Assembly.** The element stiffness matrix from the gradients of the barycentric coordinates,
//!   i.e. the cotangent formula: the edge opposite the angle `theta` gets `-cot(theta) / 2`. The load
//!   vector integrates the linear interpolant of `f` exactly (vertex values of `f` times the
//!   consistent mass matrix `area / 12 * [2 1 1; 1 2 1; 1 1 2]`), which keeps the second order of
//!   the L2 error and evaluates `f` once per vertex. The matrix on the interior unknowns is stored in
//!   CSR (u32 column indices, f64 values), rows built one vertex at a time from its triangles; it is
//!   symmetric positive definite whenever the mesh is connected to its boundary.
//! - **Solver.** Conjugate gradients from `u = 0` on the interior unknowns, numbered in a sweep
//!   along the longer side of the bounding box, preconditioned by default with a relaxed modified
//!   incomplete Cholesky factor (Jacobi or none as options, [`Preconditioner`]), stopped when the relative residual
//!   `|r| / |b|` of the CG recurrence is at most [`SolveOptions::tolerance`]. The reported
//!   [`PoissonSolution::residual`] is recomputed from the solution (`|b - A u| / |b|`).
//!   Not converging within [`SolveOptions::max_iterations`] is reported (`converged: false`), not an
//!   error.
//! - **Condition number.** [`PoissonSolution::condition`] is `lambda_max / lambda_min` of the
//!   *unpreconditioned* stiffness matrix `A` on the interior unknowns, estimated by Lanczos: the
//!   extreme eigenvalues of the tridiagonal Lanczos matrix `T_k` (Sturm-sequence bisection). Without
//!   a preconditioner, `T_k` comes for free from CG's own `alpha`, `beta` (every iteration);
//!   with one, a separate Lanczos run on `A` of at most [`SolveOptions::lanczos_steps`] steps
//!   (fewer once the estimates settle, [`SolveOptions::lanczos_tolerance`]) from a fixed start
//!   vector, ones plus a pseudo-random part (no reorthogonalization). The preconditioned matrix's
//!   estimate, from the CG coefficients, is [`PoissonSolution::preconditioned_condition`].
//! - **Errors** (when [`Poisson::exact`] is given): the L2 error `sqrt(int (u - u_h)^2)` by
//!   Dunavant's 6-point rule on each triangle (exact for degree 4), the largest error at the
//!   vertices, and the H1 seminorm error `sqrt(int |grad u - grad u_h|^2)`: exact up to rounding
//!   and quadrature (6 points) when [`Poisson::exact_gradient`] is given, else with `grad u` replaced
//!   by the gradient of the quadratic (P2) interpolant of `u` on each triangle (vertices and edge
//!   midpoints), an approximation whose own error is of higher order (`O(h^2)` against the `O(h)`
//!   being measured).
//!
//! # Guarantees
//! - Never panics; every loop is bounded (CG by `max_iterations`, Lanczos by `lanczos_steps`,
//!   bisection by a fixed count).
//! - Bad input is an [`Error`] naming it: an empty mesh, ids out of range, non-finite coordinates,
//!   an inverted or zero-area triangle (exact `orient2d`, the convention of [`Mesh2D::from_parts`]),
//!   an edge used twice in one direction, a mesh without boundary vertices, a NaN or infinite value
//!   of `f`, `g` or `exact` (naming the function and the point).
//! - P1 reproduces linear functions: for a linear `u` with `f = 0`, `u_h = u` at every vertex up to
//!   the solver tolerance.
//! - The Lanczos extremes lie inside the spectrum (up to rounding): `lambda_max` is a lower bound
//!   of the true one and converges in a few dozen steps; `lambda_min` is an upper bound that
//!   converges slowly (roughly after `sqrt(condition)` steps), so `condition` is a lower bound of
//!   the true condition number, accurate on small and medium meshes (a few thousand unknowns with
//!   the default 200 steps) and an underestimate beyond. The tests compare it with the closed-form
//!   spectrum of a structured grid.
//!
//! # Why mesh quality matters (the lessons this module serves)
//! - **Large angles spoil the accuracy** (Babuska and Aziz): as a triangle's largest angle approaches
//!   180 degrees, the gradient of the linear interpolant can be arbitrarily wrong, and with it the
//!   finite-element solution. Small angles alone (thin right triangles) do not do this.
//! - **Small angles spoil the conditioning** (Shewchuk): the element stiffness matrix of a triangle
//!   has entries `cot(theta) / 2`, so `lambda_max` grows like the cotangent of the smallest angle, and
//!   CG needs more iterations.
//!
//! # Limitations
//! - Linear elements, the Laplacian only (no coefficients), Dirichlet conditions only (the whole
//!   boundary; holes' boundaries included).
//! - The boundary condition is imposed by interpolation (`u = g` at boundary vertices); on a curved
//!   domain the polygon is the domain.
//! - Not multigrid: the iterations grow with the mesh. Jacobi-preconditioned CG needs
//!   `O(sqrt(condition))` iterations, i.e. `O(1/h)`: about 1100 at 100k vertices for the default
//!   tolerance; the incomplete Cholesky default about 110 (see the `fem` benchmark).
//! - The condition estimate is only as good as the Lanczos steps allow (see Guarantees); it costs
//!   one matrix-vector product per step.
//!
//! # References
//! - I. Babuska and A. K. Aziz, *On the angle condition in the finite element method*, SIAM J.
//!   Numer. Anal. 13(2), 1976.
//! - J. R. Shewchuk, *What is a good linear finite element? Interpolation, conditioning, anisotropy,
//!   and quality measures*, 2002.
//! - D. A. Dunavant, *High degree efficient symmetrical Gaussian quadrature rules for the
//!   triangle*, Int. J. Numer. Meth. Eng. 21, 1985.
//! - G. H. Golub and C. F. Van Loan, *Matrix Computations*, the Lanczos connection of CG (10.2) and
//!   Sturm sequences (8.4).

use crate::kernel::predicates::orient2d;
use crate::meshing::mesh::Mesh2D;
use crate::{Error, Result};

/// A scalar field of the problem: a function, or its values tabulated at known points (what a
/// caller across a language boundary passes, to evaluate its function in its own loop).
#[derive(Clone, Copy)]
pub enum Field<'a> {
    /// A function of (x, y).
    Function(&'a dyn Fn(f64, f64) -> f64),
    /// Values: for `f` and `g`, one per vertex; for the exact solution, one per vertex and then one
    /// per point of [`error_points`] (in its order).
    Values(&'a [f64]),
}

impl<'a> Field<'a> {
    /// The value at point `index` (see [`Field::Values`]) located at (x, y); non-finite values are
    /// an error naming the field and the point.
    fn at(&self, name: &'static str, index: usize, x: f64, y: f64) -> Result<f64> {
        match self {
            Field::Function(h) => eval(name, *h, x, y),
            Field::Values(v) => match v.get(index) {
                Some(&value) if value.is_finite() => Ok(value),
                Some(&value) => Err(invalid(
                    name,
                    format!("value {value} at index {index} (point ({x}, {y})): expected a finite number"),
                )),
                None => Err(invalid(name, format!("{} values: too few (point {index} is needed)", v.len()))),
            },
        }
    }
}

/// The points (x, y, flat) where the errors are measured, after the vertices: per triangle, in
/// triangle order, the six points of Dunavant's degree-4 rule, then the midpoints of the edges
/// opposite its corners 0, 1, 2. A tabulated exact solution ([`Field::Values`]) gives its values
/// at the vertices, then at these.
pub fn error_points(mesh: &Mesh2D) -> Vec<f64> {
    let v = &mesh.vertices;
    let mut out = Vec::with_capacity(18 * mesh.len());
    for c in mesh.triangles.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| [v[2 * c[k] as usize], v[2 * c[k] as usize + 1]]);
        for &(a, _) in &DUNAVANT4 {
            for k in 0..3 {
                let mut l = [a; 3];
                l[k] = 1.0 - 2.0 * a;
                out.push(l[0] * p[0][0] + l[1] * p[1][0] + l[2] * p[2][0]);
                out.push(l[0] * p[0][1] + l[1] * p[1][1] + l[2] * p[2][1]);
            }
        }
        for (i, j) in [(1, 2), (2, 0), (0, 1)] {
            out.push(0.5 * (p[i][0] + p[j][0]));
            out.push(0.5 * (p[i][1] + p[j][1]));
        }
    }
    out
}

/// The Poisson problem `-lap(u) = f` in the domain, `u = g` on the boundary, with the exact
/// solution when it is known (to measure the error).
#[derive(Clone, Copy)]
pub struct Poisson<'a> {
    /// The right-hand side `f(x, y)`.
    pub f: Field<'a>,
    /// The boundary values `g(x, y)` (asked at boundary vertices only).
    pub g: Field<'a>,
    /// The exact solution, if known: the errors are then measured.
    pub exact: Option<Field<'a>>,
    /// The exact solution's gradient, if known: the H1 error is then measured with it instead of
    /// the P2-interpolant approximation (see the [module docs](self)).
    pub exact_gradient: Option<&'a dyn Fn(f64, f64) -> [f64; 2]>,
}

impl<'a> Poisson<'a> {
    /// The problem with right-hand side `f` and boundary values `g`, no exact solution.
    pub fn new(f: &'a dyn Fn(f64, f64) -> f64, g: &'a dyn Fn(f64, f64) -> f64) -> Poisson<'a> {
        Poisson { f: Field::Function(f), g: Field::Function(g), exact: None, exact_gradient: None }
    }

    /// The problem with `f` and `g` tabulated at the vertices (one value per vertex; `g` is read at
    /// boundary vertices only).
    pub fn tabulated(f: &'a [f64], g: &'a [f64]) -> Poisson<'a> {
        Poisson { f: Field::Values(f), g: Field::Values(g), exact: None, exact_gradient: None }
    }

    /// With the exact solution (the errors are measured).
    pub fn with_exact(mut self, exact: &'a dyn Fn(f64, f64) -> f64) -> Poisson<'a> {
        self.exact = Some(Field::Function(exact));
        self
    }

    /// With the exact solution tabulated: at the vertices, then at the [`error_points`].
    pub fn with_exact_values(mut self, values: &'a [f64]) -> Poisson<'a> {
        self.exact = Some(Field::Values(values));
        self
    }

    /// With the exact gradient (the H1 error is measured with it).
    pub fn with_exact_gradient(mut self, gradient: &'a dyn Fn(f64, f64) -> [f64; 2]) -> Poisson<'a> {
        self.exact_gradient = Some(gradient);
        self
    }
}

/// The preconditioner of conjugate gradients (`"none"`, `"jacobi"`, `"incompleteCholesky"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub enum Preconditioner {
    /// Plain CG.
    None,
    /// The inverse of the diagonal: costs nothing, evens out the scaling of graded meshes.
    Jacobi,
    /// Relaxed modified incomplete Cholesky, IC(0) with the pattern of the matrix and dropped
    /// fill-in moved to the diagonal (times [`SolveOptions::relaxation`]), in the sweep order of the
    /// unknowns. Several times fewer iterations than Jacobi on large meshes, each about twice the
    /// cost. Should the factorization break down (a pivot below [`PIVOT_FLOOR`] times its diagonal
    /// entry: possible on meshes whose matrix is not an M-matrix, i.e. with large angles), plain
    /// IC(0) is tried, then Jacobi; [`PoissonSolution::preconditioner`] says which one ran. The
    /// default: at 100k vertices a twelfth of Jacobi's iterations and a fifth of its time.
    #[default]
    IncompleteCholesky,
}

/// The incomplete Cholesky factorization breaks down at a pivot at most this times the diagonal
/// entry of the matrix it replaces.
pub const PIVOT_FLOOR: f64 = 1e-8;

/// Options of [`solve_poisson`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, rename_all = "camelCase", default))]
pub struct SolveOptions {
    /// CG stops when the relative residual `|r| / |b|` is at most this (default 1e-10; 0 runs to
    /// `max_iterations`).
    pub tolerance: f64,
    /// At most this many CG iterations (default 20,000).
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::count"))]
    pub max_iterations: usize,
    /// Incomplete Cholesky (default), Jacobi or none.
    pub preconditioner: Preconditioner,
    /// The fraction of the dropped fill-in the incomplete Cholesky factor moves to the diagonal, in
    /// [0, 1] (default 0.99: 0 is plain IC(0), 1 the modified MIC(0), which preserves row sums but
    /// can make pivots tiny; at 100k vertices 0 needs 289 iterations, 0.9 181, 0.99 108, 1 91).
    pub relaxation: f64,
    /// Lanczos steps on the unpreconditioned matrix for the condition estimate when a
    /// preconditioner is used (default 200); 0 skips the estimate (its fields are NaN). Without a
    /// preconditioner the estimate comes from CG's coefficients, and any value but 0 means "yes".
    #[cfg_attr(feature = "serde", serde(deserialize_with = "crate::options::count"))]
    pub lanczos_steps: usize,
    /// The Lanczos run stops early when over 10 steps neither extreme eigenvalue estimate moved
    /// by more than this, relatively (default 1e-6; 0: always `lanczos_steps`).
    pub lanczos_tolerance: f64,
}

impl SolveOptions {
    /// Checks the values: `tolerance` finite and at least 0, `relaxation` in [0, 1].
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the option (camelCase).
    pub fn check(&self) -> Result<()> {
        if self.tolerance < 0.0 || !self.tolerance.is_finite() {
            return Err(invalid("tolerance", format!("{}: expected a finite non-negative number", self.tolerance)));
        }
        if !(0.0..=1.0).contains(&self.relaxation) {
            return Err(invalid("relaxation", format!("{}: expected a number in [0, 1]", self.relaxation)));
        }
        Ok(())
    }
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            tolerance: 1e-10,
            max_iterations: 20_000,
            preconditioner: Preconditioner::IncompleteCholesky,
            relaxation: 0.99,
            lanczos_steps: 200,
            lanczos_tolerance: 1e-6,
        }
    }
}

/// The discrete solution and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct PoissonSolution {
    /// `u_h` per vertex (`g` at boundary vertices, 0 at vertices in no triangle).
    pub u: Vec<f64>,
    /// CG iterations done.
    pub iterations: usize,
    /// The preconditioner that ran (the one asked for, unless an incomplete Cholesky factorization
    /// broke down).
    pub preconditioner: Preconditioner,
    /// Whether CG reached the tolerance.
    pub converged: bool,
    /// The final relative residual `|b - A u| / |b|` (0 when there is nothing to solve).
    pub residual: f64,
    /// `sqrt(int (u - u_h)^2)`, when the exact solution is given.
    pub l2_error: Option<f64>,
    /// The largest `|u - u_h|` at the vertices of triangles, when the exact solution is given.
    pub max_error: Option<f64>,
    /// `sqrt(int |grad(u - u_h)|^2)`, when the exact solution is given (see the [module
    /// docs](self) for how `grad u` is obtained without [`Poisson::exact_gradient`]).
    pub h1_error: Option<f64>,
    /// The estimated condition number `lambda_max / lambda_min` of the unpreconditioned stiffness
    /// matrix on the interior unknowns (a lower bound; NaN when not estimated or nothing to solve).
    pub condition: f64,
    /// The estimated smallest eigenvalue of that matrix (an upper bound of the true one).
    pub lambda_min: f64,
    /// The estimated largest eigenvalue (a lower bound of the true one, accurate).
    pub lambda_max: f64,
    /// The condition estimate of the preconditioned matrix, from the CG coefficients (NaN before
    /// two iterations).
    pub preconditioned_condition: f64,
    /// Interior unknowns (the matrix's order).
    pub unknowns: usize,
    /// Boundary vertices (`u = g`).
    pub boundary_vertices: usize,
    /// Stored nonzeros of the matrix.
    pub nonzeros: usize,
}

/// A sparse matrix in compressed sparse rows: row `i`'s entries are `columns[row_starts[i]..
/// row_starts[i + 1]]` (increasing) and the same range of `values`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CsrMatrix {
    /// `rows + 1` offsets into `columns` and `values`.
    pub row_starts: Vec<usize>,
    /// Column of each stored entry.
    pub columns: Vec<u32>,
    /// Value of each stored entry.
    pub values: Vec<f64>,
}

impl CsrMatrix {
    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.row_starts.len().saturating_sub(1)
    }

    /// Number of stored entries.
    pub fn nonzeros(&self) -> usize {
        self.values.len()
    }

    /// `y = A x` (`x` and `y` of length `rows()`; columns must be below it).
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.rows()) {
            let (a, b) = (self.row_starts[i], self.row_starts[i + 1]);
            let mut s = 0.0;
            for (&c, &v) in self.columns[a..b].iter().zip(&self.values[a..b]) {
                s += v * x[c as usize];
            }
            *yi = s;
        }
    }

    /// The diagonal entries (0 where none is stored).
    pub fn diagonal(&self) -> Vec<f64> {
        (0..self.rows())
            .map(|i| {
                let (a, b) = (self.row_starts[i], self.row_starts[i + 1]);
                self.columns[a..b].iter().position(|&c| c as usize == i).map_or(0.0, |k| self.values[a + k])
            })
            .collect()
    }
}

/// Marks a vertex that is not an unknown in [`PoissonSystem::unknown_of_vertex`].
pub const NOT_UNKNOWN: u32 = u32::MAX;

/// The assembled linear system `A x = b` on the interior unknowns.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoissonSystem {
    /// The stiffness matrix on the interior unknowns (symmetric positive definite).
    pub matrix: CsrMatrix,
    /// The load vector, boundary values moved to the right-hand side.
    pub rhs: Vec<f64>,
    /// Per vertex, its unknown's index, or [`NOT_UNKNOWN`] (boundary or in no triangle).
    pub unknown_of_vertex: Vec<u32>,
    /// Per unknown, its vertex.
    pub vertex_of_unknown: Vec<u32>,
    /// Per vertex, `g` at boundary vertices and 0 elsewhere.
    pub boundary_values: Vec<f64>,
    /// Per vertex, whether it is on the boundary.
    pub on_boundary: Vec<bool>,
    /// Per vertex, whether it belongs to a triangle.
    pub used: Vec<bool>,
}

impl PoissonSystem {
    /// The per-vertex solution from the unknowns' values.
    pub fn expand(&self, x: &[f64]) -> Vec<f64> {
        let mut u = self.boundary_values.clone();
        for (k, &v) in self.vertex_of_unknown.iter().enumerate() {
            u[v as usize] = x.get(k).copied().unwrap_or(0.0);
        }
        u
    }
}

fn invalid(argument: &'static str, message: String) -> Error {
    Error::InvalidArgument { argument, message }
}

/// Evaluates a user function, rejecting NaN and infinities with its name and the point.
fn eval(name: &'static str, h: &dyn Fn(f64, f64) -> f64, x: f64, y: f64) -> Result<f64> {
    let v = h(x, y);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(invalid(name, format!("{name}({x}, {y}) returned {v}: expected a finite number")))
    }
}

/// Checks the mesh and computes, per triangle, half the cotangent of each corner's angle (the
/// weight of the opposite edge) and twice the area.
fn element_weights(mesh: &Mesh2D) -> Result<(Vec<[f64; 3]>, Vec<f64>)> {
    let v = &mesh.vertices;
    if v.len() % 2 != 0 {
        return Err(Error::OddLength { argument: "mesh.vertices", len: v.len(), dim: 2 });
    }
    if let Some(i) = v.iter().position(|c| !c.is_finite()) {
        return Err(Error::NonFinite { argument: "mesh.vertices", index: i, value: v[i] });
    }
    if mesh.triangles.len() % 3 != 0 {
        return Err(Error::OddLength { argument: "mesh.triangles", len: mesh.triangles.len(), dim: 3 });
    }
    if mesh.triangles.is_empty() {
        return Err(invalid("mesh", "has no triangles: nothing to solve on".into()));
    }
    let n = v.len() / 2;
    if let Some(i) = mesh.triangles.iter().position(|&t| t as usize >= n) {
        return Err(invalid("mesh", format!("triangles[{i}] = {} is not a vertex (there are {n})", mesh.triangles[i])));
    }
    let p = |i: u32| [v[2 * i as usize], v[2 * i as usize + 1]];
    let mut weights = Vec::with_capacity(mesh.triangles.len() / 3);
    let mut twice_area = Vec::with_capacity(mesh.triangles.len() / 3);
    for (t, c) in mesh.triangles.chunks_exact(3).enumerate() {
        let [a, b, q] = [p(c[0]), p(c[1]), p(c[2])];
        let o = orient2d(a, b, q);
        if o <= 0.0 {
            let what = if o == 0.0 { "has zero area" } else { "is clockwise (inverted)" };
            return Err(invalid(
                "mesh",
                format!(
                    "triangle {t} ({}, {}, {}) {what}: triangles must be counter-clockwise, y up",
                    c[0], c[1], c[2]
                ),
            ));
        }
        let d = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
        let corner = |o: [f64; 2], r: [f64; 2], s: [f64; 2]| {
            ((r[0] - o[0]) * (s[0] - o[0]) + (r[1] - o[1]) * (s[1] - o[1])) / (2.0 * d)
        };
        let w = [corner(a, b, q), corner(b, q, a), corner(q, a, b)];
        if !exceeds(d, 0.0) || !w.iter().all(|x| x.is_finite()) {
            return Err(invalid(
                "mesh",
                format!("triangle {t} ({}, {}, {}) is too flat for floating point", c[0], c[1], c[2]),
            ));
        }
        weights.push(w);
        twice_area.push(d);
    }
    Ok((weights, twice_area))
}

/// For each vertex, the triangles around it as `3 * triangle + corner`, in CSR form.
fn vertex_triangles(triangles: &[u32], n: usize) -> (Vec<usize>, Vec<u32>) {
    let mut starts = vec![0usize; n + 1];
    for &v in triangles {
        starts[v as usize + 1] += 1;
    }
    for i in 0..n {
        starts[i + 1] += starts[i];
    }
    let mut fill = starts.clone();
    let mut slots = vec![0u32; triangles.len()];
    for (k, &v) in triangles.iter().enumerate() {
        slots[fill[v as usize]] = k as u32;
        fill[v as usize] += 1;
    }
    (starts, slots)
}

/// Assembles the P1 system (see the [module docs](self)): checks the mesh, finds the boundary,
/// evaluates `f` at every vertex of a triangle and `g` at the boundary vertices.
pub fn assemble_poisson(mesh: &Mesh2D, problem: &Poisson) -> Result<PoissonSystem> {
    let (weights, twice_area) = element_weights(mesh)?;
    let n = mesh.vertices.len() / 2;
    let tri = &mesh.triangles;
    let (starts, slots) = vertex_triangles(tri, n);
    let used: Vec<bool> = (0..n).map(|i| starts[i + 1] > starts[i]).collect();

    // Boundary: an edge i-j seen from i is "next" in the triangle where it runs i -> j and "prev"
    // where it runs j -> i; an interior edge is seen once each way, a boundary edge once.
    let mut on_boundary = vec![false; n];
    let mut buffer: Vec<(u32, u8)> = Vec::new();
    for i in 0..n {
        buffer.clear();
        for &s in &slots[starts[i]..starts[i + 1]] {
            let (t, k) = (s as usize / 3, s as usize % 3);
            buffer.push((tri[3 * t + (k + 1) % 3], 1));
            buffer.push((tri[3 * t + (k + 2) % 3], 2));
        }
        buffer.sort_unstable_by_key(|e| e.0);
        let mut k = 0;
        while k < buffer.len() {
            let j = buffer[k].0;
            let (mut next, mut prev) = (0, 0);
            while k < buffer.len() && buffer[k].0 == j {
                if buffer[k].1 == 1 {
                    next += 1;
                } else {
                    prev += 1;
                }
                k += 1;
            }
            if next > 1 || prev > 1 {
                return Err(invalid(
                    "mesh",
                    format!("edge ({i}, {j}) is used twice in one direction: overlapping or inconsistently oriented triangles"),
                ));
            }
            if next + prev == 1 {
                on_boundary[i] = true;
            }
        }
    }
    if !on_boundary.iter().any(|&b| b) {
        return Err(invalid("mesh", "has no boundary vertex: the Dirichlet problem needs a boundary".into()));
    }

    let v = &mesh.vertices;
    let mut f_values = vec![0.0; n];
    let mut boundary_values = vec![0.0; n];
    let mut vertex_of_unknown = Vec::new();
    for i in 0..n {
        if !used[i] {
            continue;
        }
        let (x, y) = (v[2 * i], v[2 * i + 1]);
        f_values[i] = problem.f.at("f", i, x, y)?;
        if on_boundary[i] {
            boundary_values[i] = problem.g.at("g", i, x, y)?;
        } else {
            vertex_of_unknown.push(i as u32);
        }
    }
    // Unknowns in a sweep along the longer side of the bounding box: neighbours get nearby numbers
    // (a band of about two fronts), which keeps the matrix-vector product in cache and gives the
    // incomplete Cholesky factor the "natural" ordering it works best with.
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &i in &vertex_of_unknown {
        for d in 0..2 {
            lo[d] = lo[d].min(v[2 * i as usize + d]);
            hi[d] = hi[d].max(v[2 * i as usize + d]);
        }
    }
    let major = if hi[0] - lo[0] >= hi[1] - lo[1] { 0 } else { 1 };
    vertex_of_unknown.sort_unstable_by(|&a, &b| {
        let key = |i: u32| (v[2 * i as usize + major], v[2 * i as usize + 1 - major]);
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1)).then(a.cmp(&b))
    });
    let mut unknown_of_vertex = vec![NOT_UNKNOWN; n];
    for (k, &i) in vertex_of_unknown.iter().enumerate() {
        unknown_of_vertex[i as usize] = k as u32;
    }

    // Rows, one interior vertex at a time: its triangles' contributions sorted by column and merged;
    // boundary neighbours go to the right-hand side.
    let m = vertex_of_unknown.len();
    let mut row_starts = Vec::with_capacity(m + 1);
    row_starts.push(0usize);
    let mut columns = Vec::with_capacity(7 * m);
    let mut values = Vec::with_capacity(7 * m);
    let mut rhs = vec![0.0; m];
    let mut entries: Vec<(u32, f64)> = Vec::new();
    for (row, &vi) in vertex_of_unknown.iter().enumerate() {
        let i = vi as usize;
        entries.clear();
        let mut diagonal = 0.0;
        let mut load = 0.0;
        for &s in &slots[starts[i]..starts[i + 1]] {
            let (t, k) = (s as usize / 3, s as usize % 3);
            let (k1, k2) = ((k + 1) % 3, (k + 2) % 3);
            let (j1, j2) = (tri[3 * t + k1] as usize, tri[3 * t + k2] as usize);
            let w = weights[t];
            // Edge i-j1 is opposite corner k2, edge i-j2 opposite corner k1.
            for (j, a) in [(j1, -w[k2]), (j2, -w[k1])] {
                match unknown_of_vertex[j] {
                    NOT_UNKNOWN => load -= a * boundary_values[j],
                    col => entries.push((col, a)),
                }
            }
            diagonal += w[k1] + w[k2];
            load += twice_area[t] / 24.0 * (2.0 * f_values[i] + f_values[j1] + f_values[j2]);
        }
        entries.push((row as u32, diagonal));
        entries.sort_unstable_by_key(|e| e.0);
        let mut k = 0;
        while k < entries.len() {
            let col = entries[k].0;
            let mut a = 0.0;
            while k < entries.len() && entries[k].0 == col {
                a += entries[k].1;
                k += 1;
            }
            columns.push(col);
            values.push(a);
        }
        rhs[row] = load;
        row_starts.push(columns.len());
    }
    Ok(PoissonSystem {
        matrix: CsrMatrix { row_starts, columns, values },
        rhs,
        unknown_of_vertex,
        vertex_of_unknown,
        boundary_values,
        on_boundary,
        used,
    })
}

/// What conjugate gradients did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CgReport {
    /// Iterations done.
    pub iterations: usize,
    /// Whether the recurrence residual reached the tolerance.
    pub converged: bool,
    /// The relative residual of the recurrence at the end.
    pub residual: f64,
    /// The preconditioner that ran.
    pub preconditioner: Preconditioner,
    /// CG's step lengths, one per iteration (the Lanczos matrix's ingredients).
    pub alphas: Vec<f64>,
    /// CG's `beta`s, one per iteration.
    pub betas: Vec<f64>,
}

/// An incomplete factorization `A ~ L D L^T`, `L` unit lower triangular with the pattern of `A`,
/// stored by columns (column `k` of `L` is row `k` of `upper`).
struct IncompleteCholesky {
    inverse_diagonal: Vec<f64>,
    upper: CsrMatrix,
}

impl IncompleteCholesky {
    /// The factor with the given relaxation, or None at a breakdown.
    fn new(a: &CsrMatrix, relaxation: f64) -> Option<IncompleteCholesky> {
        let n = a.rows();
        let original = a.diagonal();
        let mut d = original.clone();
        let mut upper = CsrMatrix { row_starts: Vec::with_capacity(n + 1), columns: Vec::new(), values: Vec::new() };
        upper.row_starts.push(0);
        for k in 0..n {
            for p in a.row_starts[k]..a.row_starts[k + 1] {
                if a.columns[p] as usize > k {
                    upper.columns.push(a.columns[p]);
                    upper.values.push(a.values[p]);
                }
            }
            upper.row_starts.push(upper.columns.len());
        }
        let CsrMatrix { row_starts: starts, columns, values } = &mut upper;
        for k in 0..n {
            let dk = d[k];
            if !exceeds(dk, PIVOT_FLOOR * original[k]) || !dk.is_finite() {
                return None;
            }
            let (s, e) = (starts[k], starts[k + 1]);
            for p in s..e {
                let i = columns[p] as usize;
                let uki = values[p];
                d[i] -= uki * uki / dk;
                for q in p + 1..e {
                    let j = columns[q];
                    let delta = uki * values[q] / dk;
                    let row = starts[i]..starts[i + 1];
                    match columns[row.clone()].iter().position(|&c| c == j) {
                        Some(at) => values[row.start + at] -= delta,
                        None => {
                            d[i] -= relaxation * delta;
                            d[j as usize] -= relaxation * delta;
                        }
                    }
                }
            }
            for v in &mut values[s..e] {
                *v /= dk;
            }
        }
        Some(IncompleteCholesky { inverse_diagonal: d.iter().map(|x| 1.0 / x).collect(), upper })
    }

    /// `z = (L D L^T)^-1 r`: a forward substitution by columns, the diagonal, a backward one by rows.
    fn apply(&self, r: &[f64], z: &mut [f64]) {
        let u = &self.upper;
        z.copy_from_slice(r);
        for k in 0..z.len() {
            let yk = z[k];
            let (a, b) = (u.row_starts[k], u.row_starts[k + 1]);
            for (&c, &v) in u.columns[a..b].iter().zip(&u.values[a..b]) {
                z[c as usize] -= v * yk;
            }
            z[k] = yk * self.inverse_diagonal[k];
        }
        for k in (0..z.len()).rev() {
            let (a, b) = (u.row_starts[k], u.row_starts[k + 1]);
            let mut s = z[k];
            for (&c, &v) in u.columns[a..b].iter().zip(&u.values[a..b]) {
                s -= v * z[c as usize];
            }
            z[k] = s;
        }
    }
}

/// Preconditioned conjugate gradients for the SPD `a`, from the initial guess in `x` (overwritten
/// by the solution). Stops at `options.tolerance` (relative to `|b|`) or `options.max_iterations`;
/// a breakdown (a non-positive or non-finite curvature, impossible for an SPD matrix but for
/// rounding) ends it unconverged. No allocation inside the iterations.
pub fn conjugate_gradient(a: &CsrMatrix, b: &[f64], x: &mut [f64], options: &SolveOptions) -> CgReport {
    let n = a.rows();
    let mut report = CgReport { preconditioner: options.preconditioner, ..Default::default() };
    let b_norm = dot(b, b).sqrt();
    if n == 0 || b_norm == 0.0 {
        x.iter_mut().for_each(|v| *v = 0.0);
        report.converged = true;
        return report;
    }
    let mut factor = None;
    if options.preconditioner == Preconditioner::IncompleteCholesky {
        let relaxation = options.relaxation.clamp(0.0, 1.0);
        factor = IncompleteCholesky::new(a, relaxation);
        if factor.is_none() && relaxation > 0.0 {
            factor = IncompleteCholesky::new(a, 0.0);
        }
        if factor.is_none() {
            report.preconditioner = Preconditioner::Jacobi;
        }
    }
    let inverse_diagonal: Vec<f64> = match report.preconditioner {
        Preconditioner::Jacobi => a.diagonal().iter().map(|&d| if d > 0.0 { 1.0 / d } else { 1.0 }).collect(),
        _ => Vec::new(),
    };
    let jacobi = !inverse_diagonal.is_empty();
    let mut r = vec![0.0; n];
    let mut q = vec![0.0; n];
    a.mul(x, &mut q);
    for i in 0..n {
        r[i] = b[i] - q[i];
    }
    let mut z = vec![0.0; n];
    let precondition = |r: &[f64], z: &mut [f64]| match &factor {
        Some(f) => f.apply(r, z),
        None if jacobi => z.iter_mut().zip(r.iter().zip(&inverse_diagonal)).for_each(|(z, (r, d))| *z = r * d),
        None => z.copy_from_slice(r),
    };
    precondition(&r, &mut z);
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    let mut rr = dot(&r, &r);
    let capacity = options.max_iterations.min(100_000);
    report.alphas.reserve(capacity);
    report.betas.reserve(capacity);
    report.residual = rr.sqrt() / b_norm;
    if report.residual <= options.tolerance {
        report.converged = true;
        return report;
    }
    while report.iterations < options.max_iterations {
        a.mul(&p, &mut q);
        let pq = dot(&p, &q);
        if !exceeds(pq, 0.0) || !pq.is_finite() {
            break;
        }
        let alpha = rz / pq;
        rr = 0.0;
        let rz_new;
        if jacobi {
            let mut s = 0.0;
            for i in 0..n {
                x[i] += alpha * p[i];
                let ri = r[i] - alpha * q[i];
                r[i] = ri;
                let zi = ri * inverse_diagonal[i];
                z[i] = zi;
                rr += ri * ri;
                s += ri * zi;
            }
            rz_new = s;
        } else {
            for i in 0..n {
                x[i] += alpha * p[i];
                let ri = r[i] - alpha * q[i];
                r[i] = ri;
                rr += ri * ri;
            }
            if factor.is_some() {
                precondition(&r, &mut z);
                rz_new = dot(&r, &z);
            } else {
                rz_new = rr;
            }
        }
        let beta = rz_new / rz;
        rz = rz_new;
        report.iterations += 1;
        report.alphas.push(alpha);
        report.betas.push(beta);
        report.residual = rr.sqrt() / b_norm;
        if report.residual <= options.tolerance {
            report.converged = true;
            break;
        }
        if !report.residual.is_finite() || !exceeds(rz, 0.0) {
            break;
        }
        let source = if factor.is_some() || jacobi { &z } else { &r };
        for i in 0..n {
            p[i] = source[i] + beta * p[i];
        }
    }
    report
}

/// `a > b`, false when either is NaN.
fn exceeds(a: f64, b: f64) -> bool {
    a.partial_cmp(&b) == Some(std::cmp::Ordering::Greater)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The Lanczos tridiagonal matrix (diagonal, off-diagonal) of CG's coefficients: `T[j][j] =
/// 1/alpha_j + beta_{j-1}/alpha_{j-1}`, `T[j][j+1] = sqrt(beta_j)/alpha_j`.
pub fn lanczos_from_cg(alphas: &[f64], betas: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let k = alphas.len();
    let mut diagonal = Vec::with_capacity(k);
    let mut off = Vec::with_capacity(k.saturating_sub(1));
    for j in 0..k {
        let mut d = 1.0 / alphas[j];
        if j > 0 {
            d += betas[j - 1] / alphas[j - 1];
        }
        diagonal.push(d);
        if j + 1 < k {
            off.push(betas[j].max(0.0).sqrt() / alphas[j]);
        }
    }
    (diagonal, off)
}

/// Up to `steps` Lanczos steps on the symmetric `a` from a fixed start vector, no
/// reorthogonalization: the tridiagonal matrix (diagonal, off-diagonal). Stops early at an
/// invariant subspace, or when over the last 10 steps neither extreme Ritz value moved by more than
/// `tolerance` relatively (0: never).
pub fn lanczos(a: &CsrMatrix, steps: usize, tolerance: f64) -> (Vec<f64>, Vec<f64>) {
    let n = a.rows();
    let (mut diagonal, mut off) = (Vec::new(), Vec::new());
    if n == 0 || steps == 0 {
        return (diagonal, off);
    }
    // The start vector: ones (close to the smooth lowest eigenvector, whose Ritz value converges
    // slowly, so a good overlap matters) plus a fixed pseudo-random part (splitmix64) that overlaps
    // every eigenvector, the highest included, reproducibly.
    let mut v: Vec<f64> = (0..n as u64)
        .map(|i| {
            let mut s = i.wrapping_add(0x9E37_79B9_7F4A_7C15).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            s = (s ^ (s >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            s ^= s >> 31;
            1.0 + 0.2 * ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        })
        .collect();
    let norm = dot(&v, &v).sqrt();
    if !exceeds(norm, 0.0) {
        v.iter_mut().for_each(|x| *x = 1.0);
    }
    let norm = dot(&v, &v).sqrt();
    v.iter_mut().for_each(|x| *x /= norm);
    let mut previous = vec![0.0; n];
    let mut w = vec![0.0; n];
    let mut beta = 0.0;
    let scale = a.values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut last = (f64::NAN, f64::NAN);
    for step in 0..steps.min(n) {
        a.mul(&v, &mut w);
        for i in 0..n {
            w[i] -= beta * previous[i];
        }
        let alpha = dot(&w, &v);
        for i in 0..n {
            w[i] -= alpha * v[i];
        }
        diagonal.push(alpha);
        beta = dot(&w, &w).sqrt();
        if step + 1 == steps.min(n) || !exceeds(beta, 1e-12 * scale) || !beta.is_finite() {
            break;
        }
        if tolerance > 0.0 && (step + 1) % 10 == 0 {
            let (lo, hi) = tridiagonal_extremes(&diagonal, &off[..step]);
            // (NaN, at the first check, counts as moved.)
            let moved = |a: f64, b: f64| a.is_nan() || b.is_nan() || (a - b).abs() > tolerance * b.abs();
            if !moved(lo, last.0) && !moved(hi, last.1) {
                break;
            }
            last = (lo, hi);
        }
        off.push(beta);
        for i in 0..n {
            previous[i] = v[i];
            v[i] = w[i] / beta;
        }
    }
    (diagonal, off)
}

/// The smallest and largest eigenvalues of the symmetric tridiagonal matrix (diagonal `d`,
/// off-diagonal `e`, `e.len() + 1 == d.len()`), by bisection on Sturm counts (NaN, NaN when empty).
pub fn tridiagonal_extremes(d: &[f64], e: &[f64]) -> (f64, f64) {
    let k = d.len();
    if k == 0 || e.len() + 1 != k {
        return (f64::NAN, f64::NAN);
    }
    // Gershgorin bounds.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..k {
        let r = if i > 0 { e[i - 1].abs() } else { 0.0 } + if i + 1 < k { e[i].abs() } else { 0.0 };
        lo = lo.min(d[i] - r);
        hi = hi.max(d[i] + r);
    }
    if !lo.is_finite() || !hi.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    let tiny = f64::MIN_POSITIVE.sqrt() * (hi.abs().max(lo.abs())).max(f64::MIN_POSITIVE);
    // Number of eigenvalues below x.
    let below = |x: f64| {
        let mut count = 0;
        let mut q = 1.0;
        for i in 0..k {
            let e2 = if i > 0 { e[i - 1] * e[i - 1] } else { 0.0 };
            q = d[i] - x - if i > 0 { e2 / q } else { 0.0 };
            if q == 0.0 {
                q = -tiny;
            }
            if q < 0.0 {
                count += 1;
            }
        }
        count
    };
    // The j-th smallest eigenvalue (0-based): the smallest x with more than j eigenvalues below.
    let nth = |j: usize| {
        let (mut a, mut b) = (lo, hi);
        for _ in 0..200 {
            let mid = 0.5 * (a + b);
            if mid <= a || mid >= b {
                break;
            }
            if below(mid) > j {
                b = mid;
            } else {
                a = mid;
            }
        }
        0.5 * (a + b)
    };
    (nth(0), nth(k - 1))
}

/// Solves the Poisson problem on the mesh with P1 elements (see the [module docs](self)):
/// assembly, CG, the condition estimate of the stiffness matrix and, with an exact solution, the
/// errors.
pub fn solve_poisson(mesh: &Mesh2D, problem: &Poisson, options: &SolveOptions) -> Result<PoissonSolution> {
    options.check()?;
    let system = assemble_poisson(mesh, problem)?;
    let m = system.rhs.len();
    let mut x = vec![0.0; m];
    let report = conjugate_gradient(&system.matrix, &system.rhs, &mut x, options);

    // The true residual of the result.
    let residual = if m == 0 {
        0.0
    } else {
        let mut ax = vec![0.0; m];
        system.matrix.mul(&x, &mut ax);
        let r: f64 = ax.iter().zip(&system.rhs).map(|(a, b)| (b - a) * (b - a)).sum::<f64>().sqrt();
        let b = dot(&system.rhs, &system.rhs).sqrt();
        if b > 0.0 {
            r / b
        } else {
            r
        }
    };

    let extremes = |(d, e): (Vec<f64>, Vec<f64>)| tridiagonal_extremes(&d, &e);
    let (pre_lo, pre_hi) = if report.alphas.len() >= 2 {
        extremes(lanczos_from_cg(&report.alphas, &report.betas))
    } else {
        (f64::NAN, f64::NAN)
    };
    let (lambda_min, lambda_max) = if m == 0 || options.lanczos_steps == 0 {
        (f64::NAN, f64::NAN)
    } else if report.preconditioner == Preconditioner::None && report.alphas.len() >= 2 {
        (pre_lo, pre_hi)
    } else {
        extremes(lanczos(&system.matrix, options.lanczos_steps, options.lanczos_tolerance))
    };

    let u = system.expand(&x);
    let (l2_error, max_error, h1_error) = match problem.exact {
        Some(exact) => {
            let (l2, max, h1) = errors(mesh, &system, &u, exact, problem.exact_gradient)?;
            (Some(l2), Some(max), Some(h1))
        }
        None => (None, None, None),
    };
    Ok(PoissonSolution {
        u,
        iterations: report.iterations,
        preconditioner: report.preconditioner,
        converged: report.converged,
        residual,
        l2_error,
        max_error,
        h1_error,
        condition: lambda_max / lambda_min,
        lambda_min,
        lambda_max,
        preconditioned_condition: pre_hi / pre_lo,
        unknowns: m,
        boundary_vertices: system.on_boundary.iter().filter(|&&b| b).count(),
        nonzeros: system.matrix.nonzeros(),
    })
}

/// Dunavant's degree-4 rule: barycentric points (a, a, 1 - 2a) and permutations, weights relative
/// to the area.
const DUNAVANT4: [(f64, f64); 2] =
    [(0.445_948_490_915_964_9, 0.223_381_589_678_011_5), (0.091_576_213_509_770_74, 0.109_951_743_655_321_87)];

/// The L2, vertex-max and H1 errors of `u` (per vertex) against `exact`.
fn errors(
    mesh: &Mesh2D,
    system: &PoissonSystem,
    u: &[f64],
    exact: Field,
    gradient: Option<&dyn Fn(f64, f64) -> [f64; 2]>,
) -> Result<(f64, f64, f64)> {
    let v = &mesh.vertices;
    let n = v.len() / 2;
    let mut exact_at = vec![0.0; n];
    let mut max = 0.0f64;
    for i in 0..n {
        if system.used[i] {
            exact_at[i] = exact.at("exact", i, v[2 * i], v[2 * i + 1])?;
            max = max.max((exact_at[i] - u[i]).abs());
        }
    }
    let (mut l2, mut h1) = (0.0, 0.0);
    for (t, c) in mesh.triangles.chunks_exact(3).enumerate() {
        let base = n + 9 * t;
        let ids = [c[0] as usize, c[1] as usize, c[2] as usize];
        let p = ids.map(|i| [v[2 * i], v[2 * i + 1]]);
        let d = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
        let area = 0.5 * d;
        let uh = ids.map(|i| u[i]);
        // Gradients of the barycentric coordinates: (y_j - y_k, x_k - x_j) / d, (i, j, k) cyclic.
        let grad_l: [[f64; 2]; 3] = std::array::from_fn(|i| {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            [(p[j][1] - p[k][1]) / d, (p[k][0] - p[j][0]) / d]
        });
        let combine = |c: [f64; 3]| {
            [
                c[0] * grad_l[0][0] + c[1] * grad_l[1][0] + c[2] * grad_l[2][0],
                c[0] * grad_l[0][1] + c[1] * grad_l[1][1] + c[2] * grad_l[2][1],
            ]
        };
        let grad_uh = combine(uh);
        let mut sum_l2 = 0.0;
        let mut sum_h1 = 0.0;
        for (r, &(a, w)) in DUNAVANT4.iter().enumerate() {
            for k in 0..3 {
                let mut l = [a; 3];
                l[k] = 1.0 - 2.0 * a;
                let x = l[0] * p[0][0] + l[1] * p[1][0] + l[2] * p[2][0];
                let y = l[0] * p[0][1] + l[1] * p[1][1] + l[2] * p[2][1];
                let e = exact.at("exact", base + 3 * r + k, x, y)? - (l[0] * uh[0] + l[1] * uh[1] + l[2] * uh[2]);
                sum_l2 += w * e * e;
                if let Some(g) = gradient {
                    let gv = g(x, y);
                    if !gv[0].is_finite() || !gv[1].is_finite() {
                        return Err(invalid(
                            "exactGradient",
                            format!("exactGradient({x}, {y}) returned [{}, {}]: expected finite numbers", gv[0], gv[1]),
                        ));
                    }
                    let (ex, ey) = (gv[0] - grad_uh[0], gv[1] - grad_uh[1]);
                    sum_h1 += w * (ex * ex + ey * ey);
                }
            }
        }
        l2 += area * sum_l2;
        if gradient.is_some() {
            h1 += area * sum_h1;
        } else {
            // The P2 interpolant's gradient at the edge midpoints (exact rule for its square minus
            // the constant grad u_h: degree 2).
            let ue = ids.map(|i| exact_at[i]);
            let mid = |k: usize, i: usize, j: usize| {
                exact.at("exact", base + 6 + k, 0.5 * (p[i][0] + p[j][0]), 0.5 * (p[i][1] + p[j][1]))
            };
            let m = [mid(0, 1, 2)?, mid(1, 2, 0)?, mid(2, 0, 1)?]; // m[k]: midpoint of the edge opposite k
            let mut s = 0.0;
            for k in 0..3 {
                let (i, j) = ((k + 1) % 3, (k + 2) % 3); // the midpoint of edge i-j
                let mut c = [0.0; 3];
                c[i] = ue[i] + 2.0 * m[k];
                c[j] = ue[j] + 2.0 * m[k];
                c[k] = -ue[k] + 2.0 * m[j] + 2.0 * m[i];
                let g = combine(c);
                let (ex, ey) = (g[0] - grad_uh[0], g[1] - grad_uh[1]);
                s += ex * ex + ey * ey;
            }
            h1 += area / 3.0 * s;
        }
    }
    Ok((l2.sqrt(), max, h1.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unit square split into two triangles along the diagonal, plus a centre vertex: four
    /// triangles, one unknown.
    fn diamond() -> Mesh2D {
        Mesh2D::from_parts(
            vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.5, 0.5],
            vec![0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4],
            vec![],
        )
        .unwrap()
    }

    #[test]
    fn one_unknown_stiffness_and_load() {
        let f = |_: f64, _: f64| 1.0;
        let g = |_: f64, _: f64| 0.0;
        let s = assemble_poisson(&diamond(), &Poisson::new(&f, &g)).unwrap();
        assert_eq!(s.rhs.len(), 1);
        // Four right isosceles triangles at the centre: each gives cot 45 / 2 * 2 = 1.
        assert!((s.matrix.values[0] - 4.0).abs() < 1e-12);
        // Load: sum of area / 12 * (2 + 1 + 1) = 4 * 0.25 / 3.
        assert!((s.rhs[0] - 1.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn sturm_bisection_of_a_known_tridiagonal() {
        // The 1D Laplacian of order 10: 2 - 2 cos(k pi / 11).
        let d = vec![2.0; 10];
        let e = vec![-1.0; 9];
        let (lo, hi) = tridiagonal_extremes(&d, &e);
        let pi = std::f64::consts::PI;
        assert!((lo - (2.0 - 2.0 * (pi / 11.0).cos())).abs() < 1e-12);
        assert!((hi - (2.0 - 2.0 * (10.0 * pi / 11.0).cos())).abs() < 1e-12);
        assert!(tridiagonal_extremes(&[], &[]).0.is_nan());
    }

    #[test]
    fn bad_meshes_are_named() {
        let f = |_: f64, _: f64| 1.0;
        let p = Poisson::new(&f, &f);
        let empty = Mesh2D::default();
        let e = solve_poisson(&empty, &p, &SolveOptions::default()).unwrap_err().to_string();
        assert!(e.starts_with("mesh:") && e.contains("no triangles"), "{e}");
        let mut cw = diamond();
        cw.triangles.swap(1, 2);
        let e = solve_poisson(&cw, &p, &SolveOptions::default()).unwrap_err().to_string();
        assert!(e.contains("triangle 0") && e.contains("clockwise"), "{e}");
    }
}
