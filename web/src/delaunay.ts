// d3-delaunay-style helpers over the triangulation: find, neighbors, render, voronoi.

import { triangulate, type Triangulation } from './triangulate.js';
import { asFloat64, flatten, defaultX, defaultY, type Coords } from './coords.js';
import { Path, Polygon, type PathContext } from './path.js';
import { Voronoi, type Bounds } from './voronoi.js';

/**
 * The Delaunay triangulation with d3-delaunay's conveniences. Unlike d3-delaunay, collinear input
 * is never jittered and the caller's array is never modified: triangle-free input simply has no
 * triangles, and neighbours along the line.
 */
export class Delaunay {
  /** The coordinates, x0, y0, x1, y1, ... (the caller's Float64Array, or a copy of a plain array). */
  points: Float64Array;
  /** Three point ids per triangle (Delaunator's order). */
  triangles!: Uint32Array;
  /** Opposite halfedge per halfedge, -1 on the hull. */
  halfedges!: Int32Array;
  /** Convex hull point ids. */
  hull!: Uint32Array;
  /** For each point, an incoming halfedge (the hull one for hull points), or -1 if the point is in
   * no triangle (a duplicate, or triangle-free input). */
  inedges!: Int32Array;
  private hullIndex!: Int32Array;

  /** Builds from an array of points with accessors (`[x, y]` by default). */
  static from<P>(
    points: ArrayLike<P> | Iterable<P>,
    fx: (p: P, i: number, points: unknown) => number = defaultX,
    fy: (p: P, i: number, points: unknown) => number = defaultY,
  ): Delaunay {
    return new Delaunay(flatten(points, fx, fy));
  }

  /** Builds from flat coordinates. */
  constructor(points: Coords) {
    this.points = asFloat64(points, 'points');
    this.init(triangulate(this.points));
  }

  /** Recomputes after `points` were changed in place. */
  update(): this {
    this.init(triangulate(this.points));
    return this;
  }

  private init(t: Triangulation): void {
    this.triangles = t.triangles;
    this.halfedges = t.halfedges;
    this.hull = t.hull;
    const n = this.points.length / 2;
    const inedges = (this.inedges = new Int32Array(n).fill(-1));
    const hullIndex = (this.hullIndex = new Int32Array(n).fill(-1));
    const { triangles, halfedges } = this;
    for (let e = 0; e < halfedges.length; e++) {
      const p = triangles[e % 3 === 2 ? e - 2 : e + 1];
      if (halfedges[e] === -1 || inedges[p] === -1) inedges[p] = e;
    }
    for (let i = 0; i < t.hull.length; i++) hullIndex[t.hull[i]] = i;
  }

  /** The Delaunay neighbours of point i (for triangle-free input: its neighbours along the line). */
  *neighbors(i: number): Generator<number> {
    const { inedges, hull, hullIndex, halfedges, triangles } = this;
    if (triangles.length === 0) {
      const l = hullIndex[i];
      if (l < 0) return;
      if (l > 0) yield hull[l - 1];
      if (l < hull.length - 1) yield hull[l + 1];
      return;
    }
    const e0 = inedges[i];
    if (e0 === -1) return; // a duplicate point
    let e = e0;
    let p0 = -1;
    do {
      yield (p0 = triangles[e]);
      e = e % 3 === 2 ? e - 2 : e + 1;
      e = halfedges[e];
      if (e === -1) {
        const p = hull[(hullIndex[i] + 1) % hull.length];
        if (p !== p0) yield p;
        return;
      }
    } while (e !== e0);
  }

  /** The index of the input point nearest to (x, y), walking from point `i`; -1 when there are
   * no points or the query is not a number. */
  find(x: number, y: number, i = 0): number {
    x = +x;
    y = +y;
    const n = this.points.length / 2;
    if (x !== x || y !== y || n === 0) return -1;
    if (!(i >= 0 && i < n)) i = 0;
    if (this.triangles.length === 0) return this.nearestOnHull(x, y);
    if (this.inedges[i] === -1) i = this.triangles[0];
    const { points } = this;
    for (;;) {
      let best = i;
      let bestD = (x - points[2 * i]) ** 2 + (y - points[2 * i + 1]) ** 2;
      for (const j of this.neighbors(i)) {
        const d = (x - points[2 * j]) ** 2 + (y - points[2 * j + 1]) ** 2;
        if (d < bestD) {
          bestD = d;
          best = j;
        }
      }
      if (best === i) return i;
      i = best;
    }
  }

  private nearestOnHull(x: number, y: number): number {
    const { points, hull } = this;
    let best = -1;
    let bestD = Infinity;
    for (const j of hull) {
      const d = (x - points[2 * j]) ** 2 + (y - points[2 * j + 1]) ** 2;
      if (d < bestD) {
        bestD = d;
        best = j;
      }
    }
    return best;
  }

  /** Draws every Delaunay edge once; returns an SVG path string when no context is given. */
  render(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { halfedges, triangles, points, hull } = this;
    for (let e = 0; e < halfedges.length; e++) {
      const j = halfedges[e];
      if (j < e) continue; // each interior edge once; hull edges (-1) below
      const a = triangles[e] * 2;
      const b = triangles[e % 3 === 2 ? e - 2 : e + 1] * 2;
      context.moveTo(points[a], points[a + 1]);
      context.lineTo(points[b], points[b + 1]);
    }
    this.renderHull(context);
    if (triangles.length === 0 && hull.length > 1) {
      // a line: its pieces are the edges
      for (let k = 1; k < hull.length; k++) {
        context.moveTo(points[2 * hull[k - 1]], points[2 * hull[k - 1] + 1]);
        context.lineTo(points[2 * hull[k]], points[2 * hull[k] + 1]);
      }
    }
    return buffer && buffer.value();
  }

  /** Draws the points as circles of radius r (default 2). */
  renderPoints(context?: PathContext, r = 2): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { points } = this;
    for (let i = 0; i < points.length; i += 2) {
      const x = points[i];
      const y = points[i + 1];
      context.moveTo(x + r, y);
      if (context.arc) context.arc(x, y, r, 0, 2 * Math.PI);
    }
    return buffer && buffer.value();
  }

  /** Draws the convex hull as a closed polygon. */
  renderHull(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { hull, points, triangles } = this;
    if (hull.length > 0 && triangles.length > 0) {
      context.moveTo(points[2 * hull[0]], points[2 * hull[0] + 1]);
      for (let k = 1; k < hull.length; k++) context.lineTo(points[2 * hull[k]], points[2 * hull[k] + 1]);
      context.closePath();
    }
    return buffer && buffer.value();
  }

  /** Draws triangle i as a closed polygon. */
  renderTriangle(i: number, context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { points, triangles } = this;
    const [a, b, c] = [triangles[3 * i] * 2, triangles[3 * i + 1] * 2, triangles[3 * i + 2] * 2];
    context.moveTo(points[a], points[a + 1]);
    context.lineTo(points[b], points[b + 1]);
    context.lineTo(points[c], points[c + 1]);
    context.closePath();
    return buffer && buffer.value();
  }

  /** The hull as a closed ring of [x, y] (the first point repeated at the end). */
  hullPolygon(): [number, number][] {
    const polygon = new Polygon();
    this.renderHull(polygon);
    return polygon.value() ?? [];
  }

  /** Triangle i as a closed ring of [x, y]. */
  trianglePolygon(i: number): [number, number][] {
    const polygon = new Polygon();
    this.renderTriangle(i, polygon);
    return polygon.value() ?? [];
  }

  /** Every triangle as a closed ring. */
  *trianglePolygons(): Generator<[number, number][]> {
    for (let i = 0; i < this.triangles.length / 3; i++) yield this.trianglePolygon(i);
  }

  /** The Voronoi diagram clipped to bounds [xmin, ymin, xmax, ymax] (default [0, 0, 960, 500]). */
  voronoi(bounds?: Bounds): Voronoi {
    return new Voronoi(this, bounds);
  }
}
