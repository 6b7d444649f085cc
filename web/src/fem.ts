// Finite elements: linear (P1) elements for the Poisson problem on a mesh, to show why mesh quality
// matters (large angles spoil the error, small angles the conditioning).

import { raw } from './raw.js';
import { assertReady } from './init.js';
import { asFloat64, plain, show, type Coords } from './coords.js';
import { asIds } from './mesh-raw.js';

/** A function of the position. */
export type Field = (x: number, y: number) => number;

/** -lap(u) = f in the domain of the mesh, u = g on its boundary (the vertices of edges of one
 * triangle). A number stands for the constant function. */
export interface PoissonProblem {
  /** The right-hand side. */
  f: number | Field;
  /** The boundary values (asked at boundary vertices only). */
  g: number | Field;
  /** The exact solution, if known: the errors are then measured. */
  exact?: Field;
}

/** The preconditioner of conjugate gradients. */
export type Preconditioner = 'incompleteCholesky' | 'jacobi' | 'none';

/** Options of `solvePoisson` (checked strictly: an unknown field is an error). */
export interface SolveOptions {
  /** CG stops at this relative residual |r| / |b| (default 1e-10; 0: runs to maxIterations). */
  tolerance?: number;
  /** At most this many CG iterations (default 20000); `converged` says if they were enough. */
  maxIterations?: number;
  /** `'incompleteCholesky'` (default: relaxed modified IC(0), about a tenth of Jacobi's iterations
   * on large meshes), `'jacobi'` (the diagonal) or `'none'`. */
  preconditioner?: Preconditioner;
  /** The fraction of dropped fill-in the incomplete Cholesky factor moves to its diagonal, in
   * [0, 1] (default 0.99; 0 is plain IC(0)). */
  relaxation?: number;
  /** Lanczos steps on the stiffness matrix for the condition estimate (default 200; 0: no
   * estimate, its fields NaN). Each costs one matrix-vector product. */
  lanczosSteps?: number;
  /** The Lanczos run stops early once, over 10 steps, neither eigenvalue estimate moved by more than
   * this, relatively (default 1e-6). */
  lanczosTolerance?: number;
}

/** The discrete solution and what it cost. */
export interface PoissonSolution {
  /** u_h per vertex (g at boundary vertices, 0 at vertices in no triangle). */
  u: Float64Array;
  /** CG iterations done. */
  iterations: number;
  /** Whether CG reached the tolerance (not converging is reported, not thrown). */
  converged: boolean;
  /** The final relative residual |b - A u| / |b|. */
  residual: number;
  /** sqrt(int (u - u_h)^2), with `exact`. */
  l2Error?: number;
  /** The largest |u - u_h| at the vertices, with `exact`. */
  maxError?: number;
  /** sqrt(int |grad(u - u_h)|^2), with `exact` (grad u from the quadratic interpolant of `exact` on
   * each triangle: an approximation of higher order than the error it measures). */
  h1Error?: number;
  /** Estimated condition number lambdaMax / lambdaMin of the stiffness matrix on the interior
   * unknowns, unpreconditioned (Lanczos: a lower bound, accurate on small and medium meshes). */
  condition: number;
  /** Estimated smallest eigenvalue (an upper bound; converges slowly on large meshes). */
  lambdaMin: number;
  /** Estimated largest eigenvalue (a lower bound; converges fast). */
  lambdaMax: number;
  /** Condition estimate of the preconditioned matrix, from CG's coefficients. */
  preconditionedCondition: number;
  /** The preconditioner that ran (incomplete Cholesky falls back to Jacobi if it breaks down). */
  preconditioner: Preconditioner;
  /** Interior unknowns (the matrix's order). */
  unknowns: number;
  /** Boundary vertices (u = g there). */
  boundaryVertices: number;
  /** Stored nonzeros of the matrix. */
  nonzeros: number;
}

function field(value: unknown, argument: string): Field {
  if (typeof value === 'number') return () => value;
  if (typeof value === 'function') return value as Field;
  throw new Error(`problem.${argument}: expected a number or a function (x, y) => number`);
}

/**
 * Solves -lap(u) = f in the domain of `mesh`, u = g on its boundary, with linear finite elements:
 * the cotangent stiffness matrix on the interior unknowns, conjugate gradients, the condition
 * estimate of the matrix and, with `exact`, the L2, vertex and H1 errors. The mesh is any `Mesh2D`
 * of the package (triangles in Delaunator's order; only `vertices` and `triangles` are read).
 * Throws an `Error` naming the problem for bad input: an empty or inverted mesh, a function that
 * throws or returns NaN (named, with the point), unknown options.
 */
export function solvePoisson(
  mesh: MeshLike,
  problem: PoissonProblem,
  options?: SolveOptions,
): PoissonSolution {
  assertReady();
  if (mesh == null || typeof mesh !== 'object') throw new Error('mesh: expected { vertices, triangles }');
  if (problem == null || typeof problem !== 'object') throw new Error('problem: expected { f, g, exact? }');
  for (const key of Object.keys(problem)) {
    if (!['f', 'g', 'exact'].includes(key)) {
      throw new Error(`problem: unknown field \`${key}\`, expected one of f, g, exact`);
    }
  }
  const f = field(problem.f, 'f');
  const g = field(problem.g, 'g');
  if (problem.exact !== undefined && typeof problem.exact !== 'function') {
    throw new Error('problem.exact: expected a function (x, y) => number or undefined');
  }
  const vertices = asFloat64(mesh.vertices, 'mesh.vertices');
  const triangles = asIds(mesh.triangles, 'mesh.triangles');
  // The user's functions run here, in JS, over flat arrays: one call into wasm instead of one call
  // out of it per point.
  const n = vertices.length >> 1;
  const tabulate = (h: Field, name: string, xy: Float64Array, into: Float64Array, at = 0) => {
    for (let i = 0; i < xy.length >> 1; i++) {
      const [x, y] = [xy[2 * i], xy[2 * i + 1]];
      let v: unknown;
      try {
        v = h(x, y);
      } catch (e) {
        throw new Error(`${name}(${x}, ${y}) threw: ${e instanceof Error ? e.message : String(e)}`);
      }
      if (typeof v !== 'number') throw new Error(`${name}(${x}, ${y}) returned ${show(v)}: expected a number`);
      if (!Number.isFinite(v)) throw new Error(`${name}(${x}, ${y}) returned ${v}: expected a finite number`);
      into[at + i] = v;
    }
    return into;
  };
  const fv = tabulate(f, 'f', vertices, new Float64Array(n));
  const gv = tabulate(g, 'g', vertices, new Float64Array(n));
  let exact = new Float64Array(0);
  if (problem.exact !== undefined) {
    const points = raw.poissonErrorPoints(vertices, triangles);
    exact = new Float64Array(n + (points.length >> 1));
    tabulate(problem.exact, 'exact', vertices, exact);
    tabulate(problem.exact, 'exact', points, exact, n);
  }
  const s = raw.solvePoisson(vertices, triangles, fv, gv, exact, plain(options));
  try {
    return {
      u: s.takeU(),
      iterations: s.iterations(),
      converged: s.converged(),
      residual: s.residual(),
      l2Error: s.l2Error(),
      maxError: s.maxError(),
      h1Error: s.h1Error(),
      condition: s.condition(),
      lambdaMin: s.lambdaMin(),
      lambdaMax: s.lambdaMax(),
      preconditionedCondition: s.preconditionedCondition(),
      preconditioner: s.preconditioner() as Preconditioner,
      unknowns: s.unknowns(),
      boundaryVertices: s.boundaryVertices(),
      nonzeros: s.nonzeros(),
    };
  } finally {
    s.free();
  }
}

/** What `solvePoisson` reads of a mesh: any `Mesh2D`, or plain arrays. */
export interface MeshLike {
  vertices: Coords;
  triangles: ArrayLike<number>;
}
