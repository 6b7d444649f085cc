//! Binding of the finite-element lesson: the P1 Poisson solver of `crustmesh::fem` on a mesh given
//! as flat arrays (triangles in Delaunator's order), `f`, `g` and the exact solution as JS
//! functions of (x, y).
//!
//! The JS functions are called from inside the solver (f once per vertex, g once per boundary
//! vertex, the exact solution at the vertices and quadrature points). A call that throws or returns
//! a non-number records the first failure and returns NaN, which stops the core at once; the
//! recorded message (naming `f`, `g` or `exact` and the point) is then the error.

use crate::{js_error, option_error, options};
use crustmesh::fem::{Poisson, PoissonSolution, SolveOptions};
use crustmesh::mesh::Mesh2D;
use wasm_bindgen::prelude::*;

/// The solution of a Poisson problem for JS.
#[wasm_bindgen]
pub struct RawPoisson {
    solution: PoissonSolution,
}

#[wasm_bindgen]
impl RawPoisson {
    /// u_h per vertex.
    #[wasm_bindgen(js_name = takeU)]
    pub fn take_u(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.solution.u)
    }
    /// L2 error (undefined without an exact solution).
    #[wasm_bindgen(js_name = l2Error)]
    pub fn l2_error(&self) -> Option<f64> {
        self.solution.l2_error
    }
    /// Largest error at the vertices.
    #[wasm_bindgen(js_name = maxError)]
    pub fn max_error(&self) -> Option<f64> {
        self.solution.max_error
    }
    /// H1 seminorm error.
    #[wasm_bindgen(js_name = h1Error)]
    pub fn h1_error(&self) -> Option<f64> {
        self.solution.h1_error
    }
    /// The preconditioner that ran: 'incompleteCholesky', 'jacobi' or 'none'.
    pub fn preconditioner(&self) -> Result<JsValue, JsError> {
        crate::to_js(&self.solution.preconditioner)
    }
}

gets!(RawPoisson.solution {
    /// CG iterations.
    iterations iterations: u32;
    /// Whether CG reached the tolerance.
    converged converged: bool;
    /// Final relative residual.
    residual residual: f64;
    /// Condition estimate of the stiffness matrix.
    condition condition: f64;
    /// Smallest eigenvalue estimate.
    lambdaMin lambda_min: f64;
    /// Largest eigenvalue estimate.
    lambdaMax lambda_max: f64;
    /// Condition estimate of the preconditioned matrix.
    preconditionedCondition preconditioned_condition: f64;
    /// Interior unknowns.
    unknowns unknowns: u32;
    /// Boundary vertices.
    boundaryVertices boundary_vertices: u32;
    /// Stored nonzeros of the matrix.
    nonzeros nonzeros: u32;
});

fn mesh(vertices: &[f64], triangles: &[u32]) -> Result<Mesh2D, JsError> {
    Mesh2D::from_parts_in(vertices.to_vec(), triangles.to_vec(), Vec::new(), crustmesh::Orientation::Clockwise)
        .map_err(js_error)
}

/// P1 finite elements for -lap(u) = f, u = g on the boundary, on a mesh whose triangles are in
/// Delaunator's order. `f` and `g` hold one value per vertex; `exact` is empty, or the exact
/// solution at the vertices and then at `poissonErrorPoints` (the TypeScript wrapper evaluates the
/// user's functions in JS: one call into wasm, not one per point).
#[wasm_bindgen(js_name = solvePoisson)]
pub fn solve_poisson(
    vertices: &[f64],
    triangles: &[u32],
    f: &[f64],
    g: &[f64],
    exact: &[f64],
    options_value: JsValue,
) -> Result<RawPoisson, JsError> {
    let o: SolveOptions = options(options_value, "options", &[])?;
    let mesh = mesh(vertices, triangles)?;
    let mut problem = Poisson::tabulated(f, g);
    if !exact.is_empty() {
        problem = problem.with_exact_values(exact);
    }
    let solution =
        crustmesh::fem::solve_poisson(&mesh, &problem, &o).map_err(option_error::<SolveOptions>("options"))?;
    Ok(RawPoisson { solution })
}

/// Where the errors are measured, after the vertices (x, y flat; see `crustmesh::fem::error_points`).
#[wasm_bindgen(js_name = poissonErrorPoints)]
pub fn poisson_error_points(vertices: &[f64], triangles: &[u32]) -> Result<Vec<f64>, JsError> {
    Ok(crustmesh::fem::error_points(&mesh(vertices, triangles)?))
}
