// d3-delaunay's Delaunay (v6) over crustmesh's exact triangulation: find, neighbors, render, voronoi.

import { triangulate, checkLength, delaunatorHull, delaunatorTriangles, type Triangulation } from './triangulate.js';
import { asFloat64, type Coords } from './coords.js';
import { Path, Polygon, type PathContext } from './path.js';
import { Voronoi, type Bounds } from './voronoi.js';

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- d3 calls fx.call(that, p, i, points)
type Accessor<P> = (this: any, p: P, i: number, points: any) => number;

const pointX = (p: unknown): number => (p as ArrayLike<number>)[0];
const pointY = (p: unknown): number => (p as ArrayLike<number>)[1];

/**
 * A drop-in for d3-delaunay 6's `Delaunay`: the same members, arguments and return forms, on an
 * exact Delaunay triangulation. Differences on purpose (README, "Differences from Delaunator and
 * d3-delaunay"): collinear input is never jittered and the caller's array is never modified
 * (collinear points have no triangles, and their neighbours are along the line); one or two points
 * have no triangles (d3 makes a placeholder triangle with -1 entries); exact duplicates keep the
 * smallest index; odd-length or non-finite input throws.
 */
export class Delaunay<T extends Coords = Float64Array> {
  /** The coordinates x0, y0, x1, y1, ...: the array given to the constructor (a Float64Array made
   * by `from`), never modified; `update()` re-reads it after in-place edits. */
  points: T;
  /** Three point ids per triangle (Delaunator's order). */
  triangles!: Uint32Array;
  /** Opposite halfedge per halfedge, -1 on the hull. */
  halfedges!: Int32Array;
  /** Convex hull point ids. */
  hull!: Uint32Array;
  /** For each point, an incoming halfedge (the hull one for hull points), or -1 if the point is in
   * no triangle (a duplicate, or triangle-free input: fewer than three distinct or collinear points). */
  inedges!: Int32Array;
  /** Present when the distinct points (three or more) are collinear: every point id, sorted by x then
   * y (d3-delaunay's `collinear`). */
  collinear?: Int32Array;
  /** For each point, its position in `hull`, or -1 (d3-delaunay's `_hullIndex`). */
  _hullIndex!: Int32Array;
  /** The checked Float64Array the triangulation was computed from (`points` itself when it is one);
   * internal, for `Voronoi`. */
  _coords!: Float64Array;

  /**
   * Builds from points with accessors (`[x, y]` by default), called as `fx.call(that, p, i, points)`;
   * `points` is an array-like or any iterable.
   */
  static from<P>(
    points: ArrayLike<P> | Iterable<P>,
    fx: Accessor<P> = pointX,
    fy: Accessor<P> = pointY,
    that?: unknown,
  ): Delaunay<Float64Array> {
    if (points == null || typeof points !== 'object') throw new Error('points: expected an array or an iterable of points');
    if (typeof fx !== 'function' || typeof fy !== 'function') throw new Error('fx, fy: expected functions');
    let coords: Float64Array;
    if ('length' in points) {
      const list = points as ArrayLike<P>;
      checkLength(list as unknown as Coords, 'points');
      coords = new Float64Array(list.length * 2);
      for (let i = 0; i < list.length; i++) {
        const p = list[i];
        coords[2 * i] = fx.call(that, p, i, points);
        coords[2 * i + 1] = fy.call(that, p, i, points);
      }
    } else {
      const flat: number[] = [];
      let i = 0;
      for (const p of points as Iterable<P>) {
        flat.push(fx.call(that, p, i, points), fy.call(that, p, i, points));
        i++;
      }
      coords = Float64Array.from(flat);
    }
    return new Delaunay(coords);
  }

  /** Builds from flat coordinates x0, y0, x1, y1, ... */
  constructor(points: T) {
    this.points = points;
    this.update();
  }

  /** Recomputes everything after `points` were changed in place; returns this. */
  update(): this {
    checkLength(this.points, 'points');
    this.#init(triangulate(asFloat64(this.points, 'points')));
    return this;
  }

  #init(t: Triangulation): void {
    this._coords = t.coords;
    this.hull = t.triangles.length > 0 ? delaunatorHull(t.coords, t.hull) : t.hull;
    this.triangles = delaunatorTriangles(t.triangles, this.hull);
    this.halfedges = t.halfedges;
    const n = t.coords.length / 2;
    if (this.inedges?.length !== n) {
      this.inedges = new Int32Array(n);
      this._hullIndex = new Int32Array(n);
    }
    const inedges = this.inedges.fill(-1);
    const hullIndex = this._hullIndex.fill(-1);
    const { triangles, halfedges } = this;
    for (let e = 0; e < halfedges.length; e++) {
      const p = triangles[e % 3 === 2 ? e - 2 : e + 1];
      if (halfedges[e] === -1 || inedges[p] === -1) inedges[p] = e;
    }
    for (let i = 0; i < this.hull.length; i++) hullIndex[this.hull[i]] = i;
    if (triangles.length === 0 && this.hull.length > 2) {
      const c = t.coords;
      this.collinear = Int32Array.from({ length: n }, (_, i) => i).sort((i, j) => c[2 * i] - c[2 * j] || c[2 * i + 1] - c[2 * j + 1]);
    } else {
      delete this.collinear;
    }
  }

  /** The Delaunay neighbours of point i (for triangle-free input: its neighbours along the line;
   * none for a duplicate). */
  *neighbors(i: number): Generator<number> {
    const { inedges, hull, _hullIndex: hullIndex, halfedges, triangles } = this;
    if (triangles.length === 0) {
      const l = hullIndex[i];
      if (l === undefined || l < 0) return;
      if (l > 0) yield hull[l - 1];
      if (l < hull.length - 1) yield hull[l + 1];
      return;
    }
    const e0 = inedges[i];
    if (e0 === undefined || e0 === -1) return; // a duplicate point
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

  /** The index of the input point nearest to (x, y), walking from point `i` (d3's walk); -1 when
   * there are no points or the query is not a number. */
  find(x: number, y: number, i = 0): number {
    x = +x;
    y = +y;
    const n = this._coords.length >> 1;
    if (x !== x || y !== y || n === 0) return -1;
    i = +i;
    if (!(Number.isInteger(i) && i >= 0 && i < n)) i = 0;
    const i0 = i;
    let c;
    while ((c = this._step(i, x, y)) >= 0 && c !== i && c !== i0) i = c;
    return c;
  }

  /** One step of `find`: point i, or its neighbour strictly nearer to (x, y) (the first of the
   * nearest); the next point after a point without neighbours (d3-delaunay's `_step`). */
  _step(i: number, x: number, y: number): number {
    const { _coords: coords, inedges, _hullIndex: hullIndex, triangles } = this;
    const n = coords.length >> 1;
    if (n === 0) return -1;
    if (inedges[i] === -1 && !(triangles.length === 0 && hullIndex[i] >= 0)) return (i + 1) % n;
    let c = i;
    let dc = (x - coords[2 * i]) ** 2 + (y - coords[2 * i + 1]) ** 2;
    for (const j of this.neighbors(i)) {
      const d = (x - coords[2 * j]) ** 2 + (y - coords[2 * j + 1]) ** 2;
      if (d < dc) {
        dc = d;
        c = j;
      }
    }
    return c;
  }

  /** Draws every Delaunay edge once, then the hull; returns an SVG path string when no context is given. */
  render(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { halfedges, triangles, _coords: points } = this;
    for (let e = 0; e < halfedges.length; e++) {
      const j = halfedges[e];
      if (j < e) continue; // each interior edge once; hull edges (-1) are the hull's
      const a = triangles[e] * 2;
      const b = triangles[j] * 2;
      context.moveTo(points[a], points[a + 1]);
      context.lineTo(points[b], points[b + 1]);
    }
    this.renderHull(context);
    return buffer && buffer.value();
  }

  /**
   * Draws the points as circles of radius r (default 2): `renderPoints(context, r)`, or without a
   * context `renderPoints()`, `renderPoints(null, r)`, `renderPoints(r)`, which return an SVG path string.
   */
  renderPoints(context?: PathContext | number | null, r?: number): string | null | undefined {
    if (r === undefined && (context == null || typeof (context as PathContext).moveTo !== 'function')) {
      r = context as number | undefined;
      context = null;
    }
    const radius = r == undefined ? 2 : +r;
    const buffer = context == null ? (context = new Path()) : undefined;
    const ctx = context as PathContext;
    const points = this._coords;
    for (let i = 0; i < points.length; i += 2) {
      const x = points[i];
      const y = points[i + 1];
      ctx.moveTo(x + radius, y);
      if (ctx.arc) ctx.arc(x, y, radius, 0, 2 * Math.PI);
    }
    return buffer && buffer.value();
  }

  /** Draws the convex hull as a closed polygon (for collinear points: the line, there and back; for
   * one point: that point); nothing when there are no points. */
  renderHull(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { hull, _coords: points } = this;
    if (hull.length > 0) {
      context.moveTo(points[2 * hull[0]], points[2 * hull[0] + 1]);
      for (let k = 1; k < hull.length; k++) context.lineTo(points[2 * hull[k]], points[2 * hull[k] + 1]);
      context.closePath();
    }
    return buffer && buffer.value();
  }

  /** Draws triangle i as a closed polygon. */
  renderTriangle(i: number, context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { _coords: points, triangles } = this;
    const [a, b, c] = [triangles[3 * i] * 2, triangles[3 * i + 1] * 2, triangles[3 * i + 2] * 2];
    context.moveTo(points[a], points[a + 1]);
    context.lineTo(points[b], points[b + 1]);
    context.lineTo(points[c], points[c + 1]);
    context.closePath();
    return buffer && buffer.value();
  }

  /** The hull as a closed ring of [x, y] (the first point repeated at the end); [] without points. */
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
