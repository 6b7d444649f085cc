// Mesh optimisation: Lloyd's centroidal Voronoi iteration, ODT smoothing, alternating refinement and
// smoothing, quality statistics, and the clipped Voronoi cells Lloyd moves vertices into.

import { raw } from './raw.js';
import type * as wb from './wasm/crustmesh.js';
import { assertReady } from './init.js';
import { asIds, meshFromRaw, pslgParts } from './mesh-raw.js';
import { asFloat64, asString, plain, type Coords } from './coords.js';
import type { Mesh2D, Pslg, RefineOptions } from './mesh.js';

/** Options of `lloyd` and `odt`. */
export interface SmoothOptions {
  /** At most this many iterations (default 100). */
  iterations?: number;
  /** Stop when the energy changes by less than this fraction in one iteration (default 1e-7; 0: run
   * every iteration). */
  tolerance?: number;
  /** Vertices on segments stay (`'fixed'`, the default) or those inside an input segment slide
   * along it (`'slide'`); input corners never move. */
  boundary?: 'fixed' | 'slide';
  /** Take back the moves that would put an angle outside the input's range (default true): the
   * smallest angle never drops and the largest never grows. */
  keepAngleRange?: boolean;
  /** A vertex of a mesh without `segmentSources` slides only where its two segment neighbours and
   * itself are collinear up to this (|orient2d| over the squared neighbour distance; default
   * 1e-12). */
  collinearTolerance?: number;
  /** Lloyd's density: `'meshSize'` (default: rho = h^-4 from the input's edge lengths, so a graded
   * mesh keeps its grading) or `'uniform'` (equal cells). ODT ignores it. */
  density?: 'meshSize' | 'uniform';
  /** Stop after this many milliseconds (0: no limit); `history.complete` is then false. */
  timeLimit?: number;
}

/** What a smoothing run did: one entry for the input, then one per iteration. */
export interface SmoothHistory {
  /** The CVT energy (Lloyd, with its density) or the ODT energy. */
  energy: Float64Array;
  minAngle: Float64Array;
  maxAngle: Float64Array;
  iterations: number;
  /** Moves taken back by the angle guard. */
  reverted: number;
  /** The energy change fell below `tolerance`, or nothing could move. */
  converged: boolean;
  /** False when `timeLimit` stopped the run. */
  complete: boolean;
}

/** A smoothed mesh: the same vertex ids and segments, moved vertices, new triangles. */
export interface SmoothedMesh extends Mesh2D {
  history: SmoothHistory;
}

/** What the optimisation functions read of a mesh: any `Mesh2D`, or plain arrays (triangles in
 * Delaunator's order; `segments` and `segmentSources` optional). */
export type MeshInput = Pick<Mesh2D, 'vertices' | 'triangles'> & Partial<Pick<Mesh2D, 'segments' | 'segmentSources' | 'triangleAttributes'>>;

function meshArgs(mesh: MeshInput, what = 'mesh'): [Float64Array, Uint32Array, Uint32Array, Uint32Array, Float64Array] {
  if (mesh === null || typeof mesh !== 'object') throw new Error(`${what}: expected a Mesh2D object`);
  // Any array-like of numbers, checked entry by entry (a typed-array conversion would turn -1 into
  // 4294967295 and a string into NaN): the errors name the field and the first offending index.
  const f64 = (a: unknown, name: string): Float64Array => asFloat64(a as Coords, `${what}.${name}`);
  const u32 = (a: unknown, name: string): Uint32Array => (a === undefined ? new Uint32Array(0) : asIds(a as ArrayLike<number>, `${what}.${name}`));
  const attributes = mesh.triangleAttributes === undefined ? new Float64Array(0) : f64(mesh.triangleAttributes, 'triangleAttributes');
  return [f64(mesh.vertices, 'vertices'), u32(mesh.triangles, 'triangles'), u32(mesh.segments, 'segments'), u32(mesh.segmentSources, 'segmentSources'), attributes];
}

function smoothed(r: wb.RawSmoothed): SmoothedMesh {
  try {
    const m = r.takeMesh();
    if (!m) throw new Error('smoothing returned no mesh');
    const history: SmoothHistory = {
      energy: r.takeEnergy(),
      minAngle: r.takeMinAngles(),
      maxAngle: r.takeMaxAngles(),
      iterations: r.iterations(),
      reverted: r.reverted(),
      converged: r.converged(),
      complete: r.complete(),
    };
    return { ...meshFromRaw(m), history };
  } finally {
    r.free();
  }
}

/**
 * Lloyd's algorithm: each free vertex moves to the centroid of its Voronoi cell clipped by the
 * domain (boundary and holes), then the mesh is re-triangulated (constrained Delaunay), until
 * `iterations`, `tolerance` or `timeLimit`. The CVT energy decreases at every iteration (with
 * `density: 'uniform'`). The input is not modified.
 */
export function lloyd(mesh: MeshInput, options?: SmoothOptions): SmoothedMesh {
  assertReady();
  return smoothed(raw.lloyd(...meshArgs(mesh), plain(options)));
}

/**
 * ODT smoothing (Chen and Xu): each free vertex moves to the area-weighted average of its
 * triangles' circumcentres (a centroid where a boundary triangle's circumcentre falls outside),
 * then the mesh is re-triangulated; `history.energy` is the ODT energy.
 */
export function odt(mesh: MeshInput, options?: SmoothOptions): SmoothedMesh {
  assertReady();
  return smoothed(raw.odt(...meshArgs(mesh), plain(options)));
}

/** Options of `optimize`. */
export interface OptimizeOptions {
  /** The refinement's bounds (as `refine`). */
  refine?: RefineOptions;
  /** The smoother of each round (default `'lloyd'`). */
  smoothing?: 'lloyd' | 'odt';
  /** Smoothing iterations per round (default 10). */
  steps?: number;
  /** At most this many refine-smooth rounds (default 5). */
  rounds?: number;
  /** The smoother's options (`iterations` is replaced by one per step). */
  smooth?: SmoothOptions;
}

/** The quality after each phase of `optimize`. */
export interface OptimizePhases {
  /** `'refine'` or `'smooth'` per phase. */
  kind: ('refine' | 'smooth')[];
  round: Uint32Array;
  minAngle: Float64Array;
  maxAngle: Float64Array;
  vertices: Uint32Array;
  triangles: Uint32Array;
  /** 180 one-degree bins per phase, concatenated. */
  angleHistograms: Uint32Array;
}

/**
 * Delaunay refinement alternating with smoothing: refine, `steps` smoothing iterations, refine
 * again where a bound broke, until a round adds no point or `rounds` run out. Returns the final
 * mesh with the quality after every phase (`phases`), for a live histogram.
 */
export function optimize(pslg: Pslg, options?: OptimizeOptions): Mesh2D & { phases: OptimizePhases } {
  assertReady();
  const [v, s, h, r] = pslgParts(pslg);
  const { refine, smooth, ...rest } = options ?? {};
  const o = raw.optimize(v, s, h, r, plain(rest), plain(refine), plain(smooth));
  try {
    const m = o.takeMesh();
    if (!m) throw new Error('optimize returned no mesh');
    const phases: OptimizePhases = {
      kind: Array.from(o.kinds(), (k) => (k === 1 ? 'smooth' : 'refine')),
      round: o.rounds(),
      minAngle: o.minAngles(),
      maxAngle: o.maxAngles(),
      vertices: o.vertices(),
      triangles: o.triangles(),
      angleHistograms: o.histograms(),
    };
    return { ...meshFromRaw(m), phases };
  } finally {
    o.free();
  }
}

/** Minimum, maximum, mean and standard deviation. */
export interface Spread { min: number; max: number; mean: number; std: number }

/** The quality report of a mesh (`quality`). */
export interface Quality {
  triangles: number;
  /** Vertices used by a triangle. */
  vertices: number;
  /** Degrees. */
  minAngle: number;
  maxAngle: number;
  /** 180 one-degree bins, three angles per triangle. */
  angleHistogram: Uint32Array;
  /** The smallest angle of each triangle, over the triangles. */
  triangleMinAngle: Spread;
  /** Circumradius over shortest edge: 1/sqrt(3) for the equilateral triangle, 1/(2 sin theta_min). */
  radiusEdge: Spread;
  area: Spread;
  edgeLength: Spread;
  /** Area over the target area, when a target was given. */
  size?: Spread;
  /** Triangles with an angle below 20 degrees, and above 120. */
  below20: number;
  above120: number;
}

/**
 * Quality statistics of any mesh (from refine, smoothing, structured meshes or your own arrays):
 * angles and their histogram, radius-edge ratios, areas, edge lengths and, given a target area (a
 * number, or a function of the triangle's centroid), how far the areas are from it.
 */
export function quality(mesh: MeshInput, targetArea?: number | ((x: number, y: number) => number)): Quality {
  assertReady();
  const [v, t] = meshArgs(mesh);
  let target = new Float64Array(0);
  if (typeof targetArea === 'number') target = Float64Array.of(targetArea);
  else if (typeof targetArea === 'function') {
    target = new Float64Array(t.length / 3);
    for (let k = 0; k < target.length; k++) {
      const [a, b, c] = [t[3 * k], t[3 * k + 1], t[3 * k + 2]];
      const x = (v[2 * a] + v[2 * b] + v[2 * c]) / 3;
      const y = (v[2 * a + 1] + v[2 * b + 1] + v[2 * c + 1]) / 3;
      target[k] = Number(targetArea(x, y));
    }
  } else if (targetArea !== undefined) throw new Error('targetArea: expected a number or a function (x, y) => area');
  const [report, histogram] = raw.quality(v, t, target) as [Omit<Quality, 'angleHistogram'> & { size?: Spread | null }, Uint32Array];
  const q: Quality = { ...report, angleHistogram: histogram };
  if (report.size === null || report.size === undefined) delete q.size;
  return q;
}

/** Lloyd's clipped Voronoi cells of a mesh, flat (as `cvtCells` returns them). */
export interface CvtCells {
  /** Piece k has its corners at coords[2 offsets[k] .. 2 offsets[k + 1]]. */
  offsets: Uint32Array;
  /** The vertex each piece belongs to. */
  owners: Uint32Array;
  coords: Float64Array;
  /** x, y of each vertex's centroid (the vertex itself where it has no cell). */
  centroids: Float64Array;
  /** Each vertex's cell area. */
  areas: Float64Array;
}

/**
 * The cell Lloyd's iteration gives each vertex: its Voronoi cell clipped by the domain, as convex
 * pieces (one per triangle it meets), with the centroid the vertex moves to.
 */
export function cvtCells(mesh: MeshInput, density: 'meshSize' | 'uniform' = 'meshSize'): CvtCells {
  assertReady();
  const [v, t, s] = meshArgs(mesh);
  const c = raw.cvtCells(v, t, s, asString(density, 'density'));
  try {
    return { offsets: c.takeOffsets(), owners: c.takeOwners(), coords: c.takeCoords(), centroids: c.takeCentroids(), areas: c.takeAreas() };
  } finally {
    c.free();
  }
}
