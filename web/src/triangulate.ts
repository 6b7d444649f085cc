// The 2D Delaunay triangulation in Delaunator's data model, and the Delaunator drop-in.

import { delaunayBackend } from './backend.js';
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
  const wasm = delaunayBackend();
  checkNumbers(coords, argument);
  const result = wasm.triangulate(coords as Float64Array);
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
  const points = asFloat64(coords, 'coords');
  return { coords: points, ...compute(points, 'coords') };
}

/**
 * A drop-in replacement for the npm package `delaunator` (v5): same constructor, fields and
 * `update()`. Differences: NaN, Infinity, non-numbers and odd-length input throw (Delaunator
 * accepts them silently), and distinct points closer than 2^-52 are kept (Delaunator drops them),
 * so the result is always a true Delaunay triangulation.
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
    const t = compute(this.coords, 'coords');
    this.triangles = t.triangles;
    this.halfedges = t.halfedges;
    this.hull = t.hull;
    this.trianglesLen = t.triangles.length;
  }
}
