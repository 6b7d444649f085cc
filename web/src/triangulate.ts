// The 2D Delaunay triangulation in Delaunator's data model, and the Delaunator drop-in.

import { raw } from './raw.js';
import { assertReady } from './init.js';
import { asFloat64, checkNumbers, flatten, defaultX, defaultY, type Coords } from './coords.js';

/** Delaunator's data model (`Triangulation`, README.md). */
export interface Triangulation {
  /** The input coordinates, x0, y0, x1, y1, ... */
  coords: Float64Array;
  /** Three point ids per triangle, in Delaunator's order (counter-clockwise on a y-down screen). */
  triangles: Uint32Array;
  /** The opposite halfedge of each halfedge, -1 on the hull. Halfedge e belongs to triangle
   * floor(e / 3) and goes from triangles[e] to triangles[next(e)], next(e) = e - e % 3 + (e + 1) % 3. */
  halfedges: Int32Array;
  /** Convex hull point ids, in the triangles' rotational sense. */
  hull: Uint32Array;
}

function compute(coords: Coords, argument: string): { triangles: Uint32Array; halfedges: Int32Array; hull: Uint32Array } {
  assertReady();
  checkNumbers(coords, argument);
  const result = raw.triangulate(coords as Float64Array);
  try {
    return { triangles: result.takeTriangles(), halfedges: result.takeHalfedges(), hull: result.takeHull() };
  } finally {
    result.free();
  }
}

/**
 * The Delaunay triangulation of `coords` (x0, y0, x1, y1, ...), decided with exact predicates.
 * Exact duplicates appear once (the smallest index); collinear or fewer than three distinct points
 * give no triangles and the points in order along the line as `hull`. Throws an `Error` naming the
 * first bad value for odd lengths, non-numbers, NaN, Infinity, or magnitudes beyond 2^201 (or
 * nonzero below 2^-142). The input is not modified.
 */
export function triangulate(coords: Coords): Triangulation {
  checkLength(coords, 'coords');
  const points = asFloat64(coords, 'coords');
  return { coords: points, ...compute(points, 'coords') };
}

/**
 * Refuses a `length` that is not an array length before anything is allocated or passed to wasm,
 * with the RangeError Delaunator 5 throws (its typed arrays refuse it): `{ length: -1 }`, `2.5`,
 * `2 ** 40`.
 */
export function checkLength(coords: Coords, argument: string): void {
  const length = coords == null ? undefined : (coords as ArrayLike<number>).length;
  if (typeof length === 'number' && !(Number.isInteger(length) && length >= 0 && length <= 2 ** 32 - 1)) {
    throw new RangeError(`Invalid typed array length: ${length} (${argument}.length must be a non-negative integer)`);
  }
}

/**
 * A drop-in replacement for the npm package `delaunator` (v5): same constructor, fields,
 * `update()`, `trianglesLen`, and the same errors where Delaunator throws ("Expected coords to
 * contain numbers." when the first coordinate is not a number, a RangeError for a length that is
 * not an array length). Differences: NaN, Infinity, non-numbers anywhere and odd-length input
 * throw (Delaunator accepts them silently), and distinct points closer than 2^-52 are kept
 * (Delaunator drops them), so the result is always a true Delaunay triangulation.
 */
export class Delaunator<T extends Coords = Coords> {
  /** The coordinates, as given (never modified by crustmesh). */
  coords: T;
  /** Three point ids per triangle. */
  triangles!: Uint32Array;
  /** Opposite halfedge per halfedge, -1 on the hull. */
  halfedges!: Int32Array;
  /** Convex hull point ids. */
  hull!: Uint32Array;
  /** Number of entries of `triangles` (three per triangle). */
  trianglesLen = 0;

  /** Builds the triangulation of an array of points, `[x, y]` by default. */
  static from<P>(
    points: ArrayLike<P> | Iterable<P>,
    getX: (p: P, i: number, points: unknown) => number = defaultX,
    getY: (p: P, i: number, points: unknown) => number = defaultY,
  ): Delaunator<Float64Array> {
    return new Delaunator(flatten(points, getX, getY));
  }

  /** Builds the triangulation of flat coordinates x0, y0, x1, y1, ... */
  constructor(coords: T) {
    this.coords = coords;
    this.update();
  }

  /** Recomputes the triangulation after `coords` were changed in place. */
  update(): void {
    const coords = this.coords;
    checkLength(coords, 'coords');
    if (coords != null && !ArrayBuffer.isView(coords) && coords.length >= 2 && typeof coords[0] !== 'number') {
      // Delaunator's own check and message, then crustmesh's (which names the value).
      try {
        checkNumbers(coords, 'coords');
      } catch (e) {
        throw new Error(`Expected coords to contain numbers. ${(e as Error).message}`);
      }
    }
    const t = compute(coords, 'coords');
    this.triangles = t.triangles;
    this.halfedges = t.halfedges;
    this.hull = t.hull;
    this.trianglesLen = t.triangles.length;
  }
}
