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
  // A checked Float64Array (the caller's own, or a copy): what was checked is what wasm reads, even
  // from an array-like whose entries or length change between reads.
  const result = wasm.triangulate(asFloat64(coords, argument));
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
 * The hull rotated to start where Delaunator 5's does (Delaunator's start follows its sweep: the hull
 * point before the last point it inserts, the one farthest from its seed triangle's circumcentre,
 * always a hull point; or its first seed when it inserts none). The same cycle, only the start
 * changes; the seeds and the centre are found with Delaunator's own floating-point arithmetic,
 * operation for operation, so its choices are reproduced bit for bit. Left as is where Delaunator's
 * start is decided by a tie (hull points equally far from the centre) or the hull has fewer than 3
 * points. Only for a hull of triangles: collinear input's hull is the line in order, as Delaunator's.
 */
export function delaunatorHull(coords: ArrayLike<number>, hull: Uint32Array): Uint32Array {
  const h = hull.length;
  const n = coords.length >> 1;
  if (h < 3) return hull;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < n; i++) {
    const x = coords[2 * i];
    const y = coords[2 * i + 1];
    if (x < minX) minX = x;
    if (y < minY) minY = y;
    if (x > maxX) maxX = x;
    if (y > maxY) maxY = y;
  }
  const cx = (minX + maxX) / 2;
  const cy = (minY + maxY) / 2;
  // The seed closest to the box's centre, the point closest to it, the third of smallest circumcircle.
  let i0 = 0;
  for (let i = 0, best = Infinity; i < n; i++) {
    const dx = cx - coords[2 * i];
    const dy = cy - coords[2 * i + 1];
    const d = dx * dx + dy * dy;
    if (d < best) {
      i0 = i;
      best = d;
    }
  }
  const ax = coords[2 * i0];
  const ay = coords[2 * i0 + 1];
  let i1 = 0;
  for (let i = 0, best = Infinity; i < n; i++) {
    if (i === i0) continue;
    const dx = ax - coords[2 * i];
    const dy = ay - coords[2 * i + 1];
    const d = dx * dx + dy * dy;
    if (d < best && d > 0) {
      i1 = i;
      best = d;
    }
  }
  let bx = coords[2 * i1];
  let by = coords[2 * i1 + 1];
  let i2 = 0;
  let minRadius = Infinity;
  {
    const dx = bx - ax;
    const dy = by - ay;
    const bl = dx * dx + dy * dy;
    for (let i = 0; i < n; i++) {
      if (i === i0 || i === i1) continue;
      const ex = coords[2 * i] - ax;
      const ey = coords[2 * i + 1] - ay;
      const cl = ex * ex + ey * ey;
      const d = 0.5 / (dx * ey - dy * ex);
      const x = (ey * bl - dy * cl) * d;
      const y = (dx * cl - ex * bl) * d;
      const r = x * x + y * y;
      if (r < minRadius) {
        i2 = i;
        minRadius = r;
      }
    }
  }
  if (minRadius === Infinity) return hull;
  let qx = coords[2 * i2];
  let qy = coords[2 * i2 + 1];
  if ((ay - qy) * (bx - qx) - (ax - qx) * (by - qy) < 0) {
    [i1, i2] = [i2, i1];
    [bx, by, qx, qy] = [qx, qy, bx, by];
  }
  const [dx, dy, ex, ey] = [bx - ax, by - ay, qx - ax, qy - ay];
  const [bl, cl, d] = [dx * dx + dy * dy, ex * ex + ey * ey, 0.5 / (dx * ey - dy * ex)];
  const ox = ax + (ey * bl - dy * cl) * d;
  const oy = ay + (dx * cl - ex * bl) * d;
  const dist = (x: number, y: number): number => (x - ox) * (x - ox) + (y - oy) * (y - oy);
  const seedFar = Math.max(dist(ax, ay), dist(bx, by), dist(qx, qy));
  const isSeed = (x: number, y: number): boolean => (x === ax && y === ay) || (x === bx && y === by) || (x === qx && y === qy);
  // The farthest point from the centre is a hull point: the last Delaunator inserts, unless a seed.
  let far = -1;
  let farD = -Infinity;
  let tie = false;
  for (let k = 0; k < h; k++) {
    const x = coords[2 * hull[k]];
    const y = coords[2 * hull[k] + 1];
    if (isSeed(x, y)) continue;
    const di = dist(x, y);
    if (di > farD) {
      far = k;
      farD = di;
      tie = false;
    } else if (di === farD) {
      tie = true;
    }
  }
  let k: number;
  if (far < 0) {
    k = hull.indexOf(i0); // nothing inserted after the seed triangle: the first seed
  } else {
    if (tie || !(farD > seedFar)) return hull;
    k = (far + h - 1) % h;
  }
  if (k <= 0) return hull;
  const rotated = new Uint32Array(h);
  rotated.set(hull.subarray(k));
  rotated.set(hull.subarray(0, k), h - k);
  return rotated;
}

/**
 * Delaunator's one triangle (three distinct points) starts at its first seed, where its hull starts:
 * given the hull from `delaunatorHull`, the triangle rotated to it (other triangles as they are).
 */
export function delaunatorTriangles(triangles: Uint32Array, hull: Uint32Array): Uint32Array {
  if (triangles.length !== 3 || hull.length !== 3) return triangles;
  const k = triangles.indexOf(hull[0]);
  if (k < 0 || triangles[(k + 1) % 3] !== hull[1] || triangles[(k + 2) % 3] !== hull[2]) return triangles;
  return Uint32Array.from(hull);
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
    this.hull = t.triangles.length > 0 ? delaunatorHull(coords, t.hull) : t.hull;
    this.triangles = delaunatorTriangles(t.triangles, this.hull);
    this.halfedges = t.halfedges;
    this.trianglesLen = t.triangles.length;
  }
}
