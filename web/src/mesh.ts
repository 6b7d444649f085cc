// Meshing: from shape to good triangles. Ruppert's Delaunay refinement (at once or step by step),
// the constrained and conforming Delaunay triangulations of a PSLG, and polygons in earcut's style.

import { raw } from './raw.js';
import type * as wb from './wasm/crustmesh.js';
import { assertReady } from './init.js';
import { asFloat64, convertible, plain, type Coords } from './coords.js';
import { asIds, mesh, parts } from './mesh-raw.js';

/** A planar straight-line graph, Triangle's .poly (README.md). */
export interface Pslg {
  /** x, y per vertex. */
  vertices: Coords;
  /** Pairs of vertex ids. */
  segments: ArrayLike<number>;
  /** x, y per hole seed: the region around it, bounded by segments, is left out. */
  holes?: Coords;
  /** x, y, attribute, maxArea per region seed (maxArea <= 0: none). */
  regions?: Coords;
}

/** Why a triangle misses the angle bound. */
export type UnfixedReason = 'smallInputAngle' | 'budget' | 'noPlace';

/** What a meshing function did and the quality reached (README.md). */
export interface MeshStats {
  /** False when the Steiner budget ended the work before every bound was met. */
  complete: boolean;
  /** Smallest and largest angle of any triangle, degrees. */
  minAngle: number;
  maxAngle: number;
  /** Angles (three per triangle) per one-degree bin, 180 bins. */
  angleHistogram: Uint32Array;
  /** Vertices added to the input (segment splits included). */
  steinerPoints: number;
  /** Segment splits among them. */
  segmentSplits: number;
  /** Candidates rejected because they encroached a segment. */
  rejected: number;
  /** Triangles (ids into `triangles`) that miss the angle bound. */
  unfixed: Uint32Array;
  /** Why, one per entry of `unfixed`: next to a small input angle (left on purpose, Miller, Pav and
   * Walkington's rule, as Triangle applies it), the budget ran out, or the Steiner point had no
   * place (rare rounding). */
  unfixedReasons: UnfixedReason[];
  /** Three per entry of `unfixed`: for a `'smallInputAngle'` triangle, the input vertex id of the
   * corner and the two input segments (indices into `pslg.segments` pairs) that its shortest
   * edge joins, both ends at the same distance from the corner (within 0.1%, the concentric
   * shells); 2^32 - 1 three times for the other reasons. */
  unfixedCorners: Uint32Array;
}

/** A triangle mesh of a planar domain (README.md). */
export interface Mesh2D {
  /** x, y per vertex: the input vertices with their ids, then the Steiner points. */
  vertices: Float64Array;
  /** Three vertex ids per triangle, Delaunator's order (counter-clockwise on a y-down screen). */
  triangles: Uint32Array;
  /** Mesh edges lying on input segments, pairs of vertex ids. */
  segments: Uint32Array;
  /** For each mesh segment, the input segment it lies on (2^32 - 1 where unknown): lets the
   * smoothers slide split points along their own segment. */
  segmentSources?: Uint32Array;
  /** The region attribute of each triangle (0 where no region seed reached). */
  triangleAttributes: Float64Array;
  stats: MeshStats;
}

/** Options of `refine` and `Refiner`. */
export interface RefineOptions {
  /** The angle bound alpha in degrees, in [0, 60) (default 20). Up to about 33.8 it is met on every
   * test suite; above 34 the budget may end the work. */
  minAngle?: number;
  /** Largest triangle area (0 or absent: none). */
  maxArea?: number;
  /** Ungor's off-centres (default true) or circumcentres as Steiner points. */
  offCenters?: boolean;
  /** At most this many Steiner points (default 1,000,000); `stats.complete` says if it was enough. */
  maxSteiner?: number;
  /** The largest area wanted at a point; smaller bounds win. */
  size?: (x: number, y: number) => number;
  /** Where a vertex encroaches a segment: inside its diametral `'lens'` (default, as Triangle: the
   * angle it sees the segment at exceeds 180 - 2 minAngle degrees) or inside its diametral
   * `'circle'` (above 90 degrees: every subsegment also ends up a Delaunay edge). */
  encroachment?: 'lens' | 'circle';
  /** The order bad triangles are split in: `'shortestEdge'` first (default, as Triangle; fewer
   * points) or `'worstFirst'` (smallest angle first). */
  order?: 'shortestEdge' | 'worstFirst';
}

/** One step of the refiner (vertex ids are those of `mesh()`; triangles in Delaunator's order). */
export type RefineEvent =
  | { type: 'splitSegment'; segment: [number, number]; point: [number, number]; shell: boolean }
  | { type: 'insertCircumcenter'; triangle: [number, number, number]; point: [number, number] }
  | { type: 'insertOffCenter'; triangle: [number, number, number]; point: [number, number] }
  | { type: 'rejectCandidate'; triangle: [number, number, number]; point: [number, number]; encroached: number[] }
  | { type: 'skipTriangle'; triangle: [number, number, number]; reason: UnfixedReason }
  | { type: 'done'; complete: boolean };

/**
 * Ruppert's Delaunay refinement of a PSLG: a constrained Delaunay mesh of the domain (holes and the
 * outside removed, regions labelled) with no angle below `minAngle` except next to small input
 * angles (reported in `stats.unfixed`), no triangle larger than `maxArea` or its region's bound.
 * Encroached segments are split at midpoints or on concentric shells; skinny triangles are fixed
 * worst first with off-centres (or circumcentres). Throws an `Error` naming the problem for bad
 * input: crossing segments, missing vertices, zero-length segments, seeds outside the domain.
 */
export function refine(pslg: Pslg, options?: RefineOptions): Mesh2D {
  assertReady();
  const [v, s, h, r] = parts(pslg);
  return mesh(raw.refine(v, s, h, r, plain(options)));
}

/** The constrained Delaunay triangulation of a PSLG's domain: holes and the outside removed, no new
 * points. */
export function constrained(pslg: Pslg): Mesh2D {
  assertReady();
  const [v, s, h, r] = parts(pslg);
  return mesh(raw.constrained(v, s, h, r));
}

/** A conforming Delaunay triangulation (Triangle's -D): points added on segments only, until every
 * triangle is Delaunay, segments included. */
export function conforming(pslg: Pslg, options?: { maxSteiner?: number }): Mesh2D {
  assertReady();
  const [v, s, h, r] = parts(pslg);
  return mesh(raw.conforming(v, s, h, r, plain(options)));
}

/**
 * Triangles of a polygon with holes in earcut's input style: flat coordinates of the outer ring,
 * then of each hole, and the vertex index where each hole starts. Constrained Delaunay (unlike
 * earcut's ears), the triangles in Delaunator's order as a flat Uint32Array of vertex ids.
 */
export function triangulatePolygon(coords: Coords, holeIndices?: ArrayLike<number>): Uint32Array {
  assertReady();
  const m = raw.triangulatePolygon(asFloat64(coords, 'coords'), asIds(holeIndices ?? [], 'holeIndices'));
  try {
    return m.takeTriangles();
  } finally {
    m.free();
  }
}

/** Ruppert refinement one operation at a time, for lessons and animations. */
export class Refiner {
  #raw: wb.RawRefiner | null;

  constructor(pslg: Pslg, options?: RefineOptions) {
    assertReady();
    const [v, s, h, r] = parts(pslg);
    this.#raw = new raw.RawRefiner(v, s, h, r, plain(options));
  }

  #live(): wb.RawRefiner {
    if (this.#raw == null) throw new Error('Refiner: used after free()');
    return this.#raw;
  }

  /** Performs one operation and says what it was; `{ type: 'done' }` once there is nothing left. */
  step(): RefineEvent {
    return this.#live().step() as RefineEvent;
  }

  /** Runs up to `maxSteps` steps (default: to the end) and returns the last event. */
  run(maxSteps = Infinity): RefineEvent {
    convertible(['maxSteps'], [maxSteps]);
    let e: RefineEvent = { type: 'done', complete: true };
    for (let k = 0; k < maxSteps; k++) {
      e = this.step();
      if (e.type === 'done') break;
    }
    return e;
  }

  /** Whether the work is over. */
  get done(): boolean {
    return this.#live().isDone();
  }

  /** Steiner points added so far. */
  get steinerPoints(): number {
    return this.#live().steinerPoints();
  }

  /** The mesh as it is now (a copy). */
  mesh(): Mesh2D {
    return mesh(this.#live().mesh());
  }

  /** Frees the wasm memory now (otherwise the garbage collector does, eventually). */
  free(): void {
    this.#raw?.free();
    this.#raw = null;
  }
}
