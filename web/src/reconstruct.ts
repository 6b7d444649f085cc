// Reconstruction: from points to shape. Crust, NN-crust, the medial axis, local feature size,
// epsilon-samples, and the course's curves.

import { raw } from './raw.js';
import type * as wb from './wasm/crustmesh.js';
import { assertReady } from './init.js';
import { asFloat64, checkLength, plain, show, type Coords } from './coords.js';
import type { Triangulation } from './triangulate.js';

/** A smooth curve, given densely as a polyline (README.md). */
export interface Curve {
  points: Float64Array;
  closed: boolean;
}

/** One curve or several (a shape with several components). */
export type Curves = Curve | readonly Curve[];

/** A reconstruction: edges over the samples and the curves they form (`CrustResult`, README.md). */
export interface CrustResult {
  /** Pairs of sample ids, each edge once (smaller id first), sorted. */
  edges: Uint32Array;
  /** One ordered chain of sample ids per component. */
  curves: Uint32Array[];
  /** Per component: a closed loop. */
  closed: boolean[];
  /** Per component: every sample of degree 2 (1 at the ends of an open chain). */
  manifold: boolean[];
  /** With `{ stages: true }`: the steps of the two-step crust. */
  stages?: CrustStages;
  /** With `{ delaunay: true }`: the samples' Delaunay triangulation the crust was computed from
   * (Delaunator's order, as `triangulate` gives it), without a second triangulation. */
  delaunay?: Triangulation;
  /** With `{ delaunay: true }`: its Voronoi vertices (the circumcentres of its triangles within
   * the exact predicates' range, as `stages.voronoiVertices`), x, y per vertex. */
  voronoiVertices?: Float64Array;
}

/** Options of `crust`. */
export interface CrustOptions {
  /** Compute the two-step crust through Del(S u V) and return its stages (slower). */
  stages?: boolean;
  /** Return Del(S) and its Voronoi vertices as well (what a picture of the crust draws). */
  delaunay?: boolean;
}

/** The stages of the crust: Voronoi vertices, Del(S u V), the edges kept and dropped. */
export interface CrustStages {
  /** The Voronoi vertices of the samples, x, y per vertex. */
  voronoiVertices: Float64Array;
  /** The Delaunay triangulation of samples and Voronoi vertices (points: samples first). */
  combined: Triangulation;
  /** Edges of Del(S u V) between two samples: the crust. */
  kept: Uint32Array;
  /** Delaunay edges of the samples the crust drops. */
  discarded: Uint32Array;
}

/** The approximate medial axis: Voronoi vertices of a dense sample and the Voronoi edges between. */
export interface MedialAxis {
  vertices: Float64Array;
  /** Pairs of vertex ids. */
  edges: Uint32Array;
  /** 1 for a vertex inside the closed curves. */
  inner: Uint8Array;
  /** The radius of each vertex's empty disk. */
  radius: Float64Array;
}

/** An epsilon-sample. */
export interface Sample {
  /** x, y per sample, in order along each curve. */
  points: Float64Array;
  /** The curve each sample lies on. */
  curve: Uint32Array;
  /** The curve vertex each sample is. */
  vertex: Uint32Array;
  /** False when `minSpacing` kept the bound from holding somewhere. */
  complete: boolean;
}

/** Options of `epsilonSample`. */
export interface SampleOptions {
  /** Samples never closer than this along a curve (where it binds, `complete` is false). */
  minSpacing?: number;
  /** The walk aims at `safety * epsilon` at the polyline's vertices (default 0.97). */
  safety?: number;
}

function flatCurves(curves: Curves): [Float64Array, Uint32Array, Uint8Array] {
  const list: readonly Curve[] = Array.isArray(curves) ? (curves as readonly Curve[]) : [curves as Curve];
  if (list.length === 0) throw new Error('curves: no curve given');
  // Each curve's points checked (and copied) before the total is allocated: a `points` claiming a
  // huge length is refused by the check, not allocated.
  checkLength(list.length, 'curves', 'curves');
  const arrays: Float64Array[] = [];
  for (let k = 0; k < list.length; k++) {
    const c = list[k];
    if (c == null || c.points == null || typeof c.closed !== 'boolean') throw new Error(`curves[${k}]: expected { points, closed }`);
    arrays.push(asFloat64(c.points, `curves[${k}].points`));
  }
  const total = arrays.reduce((n, p) => n + p.length, 0);
  const points = new Float64Array(total);
  const offsets = new Uint32Array(list.length + 1);
  const closed = new Uint8Array(list.length);
  let at = 0;
  arrays.forEach((p, k) => {
    points.set(p, at);
    at += p.length;
    offsets[k + 1] = at / 2;
    closed[k] = list[k].closed ? 1 : 0;
  });
  return [points, offsets, closed];
}

function reconstruction(r: wb.RawReconstruction, coords?: Float64Array): CrustResult {
  try {
    const ids = r.chainIds();
    const offsets = r.chainOffsets();
    const curves: Uint32Array[] = [];
    for (let k = 0; k + 1 < offsets.length; k++) curves.push(ids.slice(offsets[k], offsets[k + 1]));
    const result: CrustResult = {
      edges: r.edges(),
      curves,
      closed: Array.from(r.closed(), (v) => v === 1),
      manifold: Array.from(r.manifold(), (v) => v === 1),
    };
    if (r.hasStages()) {
      result.stages = {
        voronoiVertices: r.voronoiVertices(),
        combined: { coords: r.combinedPoints(), triangles: r.combinedTriangles(), halfedges: r.combinedHalfedges(), hull: r.combinedHull() },
        kept: result.edges,
        discarded: r.discarded(),
      };
    }
    if (coords && r.hasDelaunay()) {
      result.delaunay = { coords, triangles: r.delaunayTriangles(), halfedges: r.delaunayHalfedges(), hull: r.delaunayHull() };
      result.voronoiVertices = r.delaunayVoronoiVertices();
    }
    return result;
  } finally {
    r.free();
  }
}

/**
 * The crust (Amenta, Bern, Eppstein) of samples x0, y0, x1, y1, ...: for an epsilon-sample of smooth
 * closed curves, exactly the polygons through the samples when epsilon <= 0.25, and containing every
 * curve edge when epsilon <= 0.4. Computed from the samples' Delaunay triangulation alone; with
 * `{ stages: true }` through Del(S u V), returning every stage; with `{ delaunay: true }` the
 * triangulation and Voronoi vertices it used as well.
 */
export function crust(coords: Coords, options?: CrustOptions): CrustResult {
  assertReady();
  const c = asFloat64(coords, 'coords');
  return reconstruction(raw.crust(c, plain(options)), c);
}

/** NN-crust (Dey, Kumar): nearest neighbours and half-neighbours; exact for epsilon < 1/3. */
export function nnCrust(coords: Coords, options?: Record<string, never>): CrustResult {
  assertReady();
  return reconstruction(raw.nnCrust(asFloat64(coords, 'coords'), plain(options)));
}

/**
 * The local feature size of curves given densely as polylines (and their medial axis), kept for
 * many questions: lfs at points, epsilon-samples at several epsilons, the epsilon a sample
 * achieves. Holds wasm memory: `free()` it (a FinalizationRegistry does otherwise).
 */
export class FeatureSize {
  #raw: wb.RawFeatureSize | null;

  constructor(curves: Curves) {
    assertReady();
    this.#raw = new raw.RawFeatureSize(...flatCurves(curves));
  }

  #live(): wb.RawFeatureSize {
    if (this.#raw == null) throw new Error('FeatureSize: used after free()');
    return this.#raw;
  }

  /** lfs at each point (x, y pairs). */
  at(points: Coords): Float64Array {
    return this.#live().at(asFloat64(points, 'points'));
  }

  /** lfs at every curve vertex, curve after curve. */
  atVertices(): Float64Array {
    return this.#live().atVertices();
  }

  /** An epsilon-sample of the curves. */
  sample(epsilon: number, options?: SampleOptions): Sample {
    // wasm-bindgen would turn '0.3' into 0.3 and null into 0.
    if (typeof epsilon !== 'number') throw new Error(`epsilon: ${show(epsilon)}: expected a number`);
    const s = this.#live().sample(epsilon, plain(options));
    try {
      return { points: s.points(), curve: s.curve(), vertex: s.vertex(), complete: s.complete() };
    } finally {
      s.free();
    }
  }

  /** The smallest epsilon for which `points` is an epsilon-sample of the curves. */
  samplingEpsilon(points: Coords): number {
    return this.#live().samplingEpsilon(asFloat64(points, 'points'));
  }

  /** The approximate medial axis. */
  medialAxis(): MedialAxis {
    const m = this.#live().medialAxis();
    try {
      return { vertices: m.vertices(), edges: m.edges(), inner: m.inner(), radius: m.radius() };
    } finally {
      m.free();
    }
  }

  /** Frees the wasm memory now (a FinalizationRegistry does otherwise); later calls throw. */
  free(): void {
    this.#raw?.free();
    this.#raw = null;
  }
}

function once<T>(curves: Curves, f: (fs: FeatureSize) => T): T {
  const fs = new FeatureSize(curves);
  try {
    return f(fs);
  } finally {
    fs.free();
  }
}

/** The approximate medial axis of dense curves (inner and outer parts). */
export function medialAxis(curves: Curves): MedialAxis {
  return once(curves, (f) => f.medialAxis());
}

/** lfs at the given points, or at every curve vertex when no points are given. */
export function lfs(curves: Curves, points?: Coords): Float64Array {
  return once(curves, (f) => (points === undefined ? f.atVertices() : f.at(points)));
}

/** An epsilon-sample of the curves: every curve point has a sample within epsilon * lfs. */
export function epsilonSample(curves: Curves, epsilon: number, options?: SampleOptions): Sample {
  return once(curves, (f) => f.sample(epsilon, options));
}

/** The smallest epsilon for which `points` is an epsilon-sample of the curves. */
export function samplingEpsilon(points: Coords, curves: Curves): number {
  return once(curves, (f) => f.samplingEpsilon(points));
}

/** A count for a u32 argument: wasm-bindgen would wrap -1 to 4294967295 and truncate 1.5 (the
 * range itself is checked in Rust). */
function count(value: unknown, argument: string): void {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < 0 || value > 0xffffffff) {
    throw new Error(`${argument}: ${show(value)}: expected a non-negative integer`);
  }
}

/** The course's parametric curves. */
export type ShapeSpec =
  | { kind: 'ellipse'; a: number; b: number }
  | { kind: 'superellipse'; a: number; b: number; p: number }
  | { kind: 'rose'; a: number; k: number }
  | { kind: 'spiralBand'; turns: number; width: number }
  | { kind: 'neck'; neck: number };

/** `n` vertices, evenly spaced by arc length, of a parametric curve of the course. */
export function parametricCurve(shape: ShapeSpec, n = 2000): Curve {
  assertReady();
  count(n, 'n');
  return { points: raw.parametricCurve(plain(shape), n), closed: true };
}

/** A freehand stroke (pointer positions), smoothed and resampled to `n` evenly spaced vertices. */
export function freehandCurve(points: Coords, options: { closed?: boolean; passes?: number; n?: number } = {}): Curve {
  assertReady();
  if (options === null || typeof options !== 'object') throw new Error('options: expected an object');
  const known = new Set(['closed', 'passes', 'n']);
  for (const key of Object.keys(options)) if (!known.has(key)) throw new Error(`options: unknown field \`${key}\`, expected one of closed, passes, n`);
  const closed = options.closed ?? true;
  if (typeof closed !== 'boolean') throw new Error(`options.closed: ${show(closed)}: expected a boolean`);
  if (options.passes !== undefined) count(options.passes, 'options.passes');
  if (options.n !== undefined) count(options.n, 'options.n');
  return { points: raw.freehandCurve(asFloat64(points, 'points'), closed, options.passes ?? 8, options.n ?? 1000), closed };
}
