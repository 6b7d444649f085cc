// The Voronoi diagram clipped to a box, d3-delaunay's `voronoi(bounds)`.

import { delaunayBackend } from './backend.js';
import { Path, type PathContext } from './path.js';
import type { Delaunay } from './delaunay.js';
import { Polygon } from './path.js';
import { asFloat64, asIds, asInt32, type Coords } from './coords.js';

/** [xmin, ymin, xmax, ymax] */
export type Bounds = [number, number, number, number] | ArrayLike<number>;

/** A cell ring with the index of its point, as `cellPolygons()` yields it. */
export type CellPolygon = [number, number][] & { index: number };

/** Two corners of different cells closer than this fraction of the box diagonal are the same
 * Voronoi vertex (`neighbors`): each cell's corners are computed on their own, in floating point. */
const SHARED_CORNER = 1e-9;

/**
 * Voronoi cells clipped to `bounds`, computed in Rust from the Delaunay neighbours of each point:
 * every cell is convex, the cells tile the box, and hull cells are clipped like the others. A point
 * outside the box, or a duplicate, has no cell (`cellPolygon` returns null). Cells wind as
 * d3-delaunay's (positive shoelace area: clockwise on a y-down screen).
 */
export class Voronoi {
  readonly delaunay: Delaunay<Coords>;
  /** x, y of the circumcentre of each Delaunay triangle (the Voronoi vertices). */
  circumcenters!: Float64Array;
  /** For each hull point i, at 4i: the outward directions of the rays of its cell, perpendicular to
   * the hull edge into i (4i, 4i + 1) and out of i (4i + 2, 4i + 3); zeros for other points
   * (d3-delaunay's `vectors`). */
  vectors!: Float64Array;
  /** The corners of every cell, flat; cell i owns corners offsets[i] .. offsets[i + 1]. */
  cellCoords!: Float64Array;
  /** Corner offsets per cell (n + 1 entries). */
  offsets!: Uint32Array;
  xmin: number;
  ymin: number;
  xmax: number;
  ymax: number;

  constructor(delaunay: Delaunay<Coords>, bounds: Bounds = [0, 0, 960, 500]) {
    if (bounds == null || bounds.length !== 4) throw new Error('bounds: expected [xmin, ymin, xmax, ymax]');
    const [xmin, ymin, xmax, ymax] = Array.from(bounds, Number);
    if (!(xmax >= xmin) || !(ymax >= ymin)) throw new Error('bounds: invalid bounds, expected xmin <= xmax and ymin <= ymax');
    this.delaunay = delaunay;
    this.xmin = xmin;
    this.ymin = ymin;
    this.xmax = xmax;
    this.ymax = ymax;
    this.#init();
  }

  /** Recomputes after the Delaunay's points changed (calls `delaunay.update()`); returns this. */
  update(): this {
    this.delaunay.update();
    this.#init();
    return this;
  }

  #init(): void {
    // Checked and copied where they are not the typed arrays a Delaunay holds: an object of another
    // shape is refused here, before wasm reads it.
    const d = this.delaunay;
    if (d == null || typeof d !== 'object') throw new Error('delaunay: expected a Delaunay');
    const points = asFloat64(d._coords, 'delaunay.points');
    const triangles = asIds(d.triangles, 'delaunay.triangles');
    const halfedges = asInt32(d.halfedges, 'delaunay.halfedges');
    const hull = asIds(d.hull, 'delaunay.hull');
    const v = delaunayBackend().voronoi(points, triangles, halfedges, hull, new Float64Array([this.xmin, this.ymin, this.xmax, this.ymax]));
    try {
      this.circumcenters = v.takeCircumcenters();
      this.cellCoords = v.takeCellCoords();
      this.offsets = v.takeOffsets();
    } finally {
      v.free();
    }
    const { cellCoords, offsets, xmin, ymin, xmax, ymax } = this;
    // The core lists corners in the triangles' sense; d3's cells wind the other way: reverse each
    // ring, keeping its first corner.
    for (let i = 0; i + 1 < offsets.length; i++) {
      for (let a = offsets[i] + 1, b = offsets[i + 1] - 1; a < b; a++, b--) {
        const [x, y] = [cellCoords[2 * a], cellCoords[2 * a + 1]];
        cellCoords[2 * a] = cellCoords[2 * b];
        cellCoords[2 * a + 1] = cellCoords[2 * b + 1];
        cellCoords[2 * b] = x;
        cellCoords[2 * b + 1] = y;
      }
    }
    // A hull cell starts where d3's does, a rule that does not depend on the triangles' order: at
    // the corner after the point where the cell's outgoing ray meets the box.
    for (const i of hull) this.#startAfterRay(offsets[i], offsets[i + 1]);
    if (hull.length === 2 && triangles.length === 0) this.#insertMidpoint(hull[0], hull[1]);
    if (hull.length === 1 && offsets[hull[0] + 1] - offsets[hull[0]] === 4) {
      // One distinct point: its cell is the box, from d3's corner (xmax, ymin).
      cellCoords.set([xmax, ymin, xmax, ymax, xmin, ymax, xmin, ymin], 2 * offsets[hull[0]]);
    }
    // d3's rays: for hull edge h0 -> h1, the outward normal (y0 - y1, x1 - x0).
    const vectors = (this.vectors = new Float64Array(points.length * 2));
    if (hull.length > 0) {
      let h = hull[hull.length - 1];
      let p1 = h * 4;
      let x1 = points[2 * h];
      let y1 = points[2 * h + 1];
      for (let k = 0; k < hull.length; k++) {
        h = hull[k];
        const [p0, x0, y0] = [p1, x1, y1];
        [p1, x1, y1] = [h * 4, points[2 * h], points[2 * h + 1]];
        vectors[p0 + 2] = vectors[p1] = y0 - y1;
        vectors[p0 + 3] = vectors[p1 + 1] = x1 - x0;
      }
    }
  }

  /**
   * Two distinct points: d3-delaunay's cells keep the midpoint of the two points as a corner on
   * their shared side (unless that side is horizontal or vertical); so do these, when the midpoint is
   * inside the box. The shared side is each ring's last (after `startAfterRay`).
   */
  #insertMidpoint(a: number, b: number): void {
    const p = this.delaunay._coords;
    const [dx, dy] = [p[2 * b] - p[2 * a], p[2 * b + 1] - p[2 * a + 1]];
    const x = (p[2 * a] + p[2 * b]) / 2;
    const y = (p[2 * a + 1] + p[2 * b + 1]) / 2;
    if (dx === 0 || dy === 0 || !(x > this.xmin && x < this.xmax && y > this.ymin && y < this.ymax)) return;
    const { cellCoords, offsets } = this;
    const coords: number[] = [];
    const next = new Uint32Array(offsets.length);
    for (let i = 0; i + 1 < offsets.length; i++) {
      const [s, e] = [offsets[i], offsets[i + 1]];
      for (let k = s; k < e; k++) {
        if ((i === a || i === b) && e - s >= 3 && k === e - 1) coords.push(x, y);
        coords.push(cellCoords[2 * k], cellCoords[2 * k + 1]);
      }
      next[i + 1] = coords.length / 2;
    }
    this.cellCoords = Float64Array.from(coords);
    this.offsets = next;
  }

  /**
   * Rotates the ring of corners a .. b to start after its only corner on the box that is entered by
   * a side not along the box (where d3-delaunay's ring of a hull cell starts: the first box corner
   * after its last ray, or the first ray's end). Rings with no such corner, or several, stay.
   */
  #startAfterRay(a: number, b: number): void {
    const c = this.cellCoords;
    const n = b - a;
    if (n < 3) return;
    const { xmin, ymin, xmax, ymax } = this;
    const onBox = (k: number): boolean => c[2 * k] === xmin || c[2 * k] === xmax || c[2 * k + 1] === ymin || c[2 * k + 1] === ymax;
    const alongBox = (k: number, l: number): boolean =>
      (c[2 * k] === c[2 * l] && (c[2 * k] === xmin || c[2 * k] === xmax)) ||
      (c[2 * k + 1] === c[2 * l + 1] && (c[2 * k + 1] === ymin || c[2 * k + 1] === ymax));
    let found = -1;
    for (let m = 0; m < n; m++) {
      const k = a + m;
      const prev = a + ((m + n - 1) % n);
      if (onBox(k) && !alongBox(prev, k)) {
        if (found >= 0) return;
        found = m;
      }
    }
    if (found < 0) return;
    const shift = (found + 1) % n;
    if (shift === 0) return;
    const ring = c.slice(2 * a, 2 * b);
    c.set(ring.subarray(2 * shift), 2 * a);
    c.set(ring.subarray(0, 2 * shift), 2 * (a + n - shift));
  }

  /** Cell i as a closed ring [[x0, y0], ..., [x0, y0]], or null when the point has no cell. */
  cellPolygon(i: number): [number, number][] | null {
    const polygon = new Polygon();
    this.renderCell(i, polygon);
    return polygon.value();
  }

  /** Every non-empty cell, with its point index as `index`. */
  *cellPolygons(): Generator<CellPolygon> {
    for (let i = 0; i < this.offsets.length - 1; i++) {
      const cell = this.cellPolygon(i) as CellPolygon | null;
      if (cell) {
        cell.index = i;
        yield cell;
      }
    }
  }

  /** Draws cell i as a closed polygon (repeated corners once); undefined when it has no cell. */
  renderCell(i: number, context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { offsets, cellCoords: c } = this;
    const a = offsets[i];
    let b = offsets[i + 1];
    if (a === undefined || b === undefined || !(b > a)) return undefined;
    while (b - 1 > a && c[2 * (b - 1)] === c[2 * a] && c[2 * (b - 1) + 1] === c[2 * a + 1]) b--;
    context.moveTo(c[2 * a], c[2 * a + 1]);
    for (let k = a + 1; k < b; k++) {
      if (c[2 * k] !== c[2 * k - 2] || c[2 * k + 1] !== c[2 * k - 1]) context.lineTo(c[2 * k], c[2 * k + 1]);
    }
    context.closePath();
    return buffer && buffer.value();
  }

  /**
   * Draws every Voronoi edge once, clipped to the box, as d3-delaunay does: between the
   * circumcentres of adjacent triangles, then the rays of the hull cells; for points without
   * triangles (two, or collinear), each bisector as two rays from its midpoint. Null for fewer than
   * two distinct points.
   */
  render(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { delaunay: { halfedges, inedges, hull, triangles, _coords: points }, circumcenters, vectors } = this;
    if (hull.length <= 1) return null;
    if (triangles.length === 0) {
      for (let k = 0; k + 1 < hull.length; k++) {
        const [a, b] = [hull[k], hull[k + 1]];
        const x = (points[2 * a] + points[2 * b]) / 2;
        const y = (points[2 * a + 1] + points[2 * b + 1]) / 2;
        const [dx, dy] = [points[2 * b] - points[2 * a], points[2 * b + 1] - points[2 * a + 1]];
        for (const [vx, vy] of [[dy, -dx], [-dy, dx]]) {
          const p = this.#project(x, y, vx, vy);
          if (p) this.#renderSegment(x, y, p[0], p[1], context);
        }
      }
      return buffer && buffer.value();
    }
    for (let e = 0; e < halfedges.length; e++) {
      const j = halfedges[e];
      if (j < e) continue;
      const ti = Math.floor(e / 3) * 2;
      const tj = Math.floor(j / 3) * 2;
      this.#renderSegment(circumcenters[ti], circumcenters[ti + 1], circumcenters[tj], circumcenters[tj + 1], context);
    }
    let h1 = hull[hull.length - 1];
    for (let k = 0; k < hull.length; k++) {
      const h0 = h1;
      h1 = hull[k];
      const t = Math.floor(inedges[h1] / 3) * 2;
      const x = circumcenters[t];
      const y = circumcenters[t + 1];
      const p = this.#project(x, y, vectors[h0 * 4 + 2], vectors[h0 * 4 + 3]);
      if (p) this.#renderSegment(x, y, p[0], p[1], context);
    }
    return buffer && buffer.value();
  }

  /** Draws the box (a `rect` when the context has one). */
  renderBounds(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { xmin, ymin, xmax, ymax } = this;
    if (context.rect) {
      context.rect(xmin, ymin, xmax - xmin, ymax - ymin);
    } else {
      context.moveTo(xmin, ymin);
      context.lineTo(xmax, ymin);
      context.lineTo(xmax, ymax);
      context.lineTo(xmin, ymax);
      context.closePath();
    }
    return buffer && buffer.value();
  }

  /** True when (x, y) is in the (unclipped) cell of point i: no Delaunay neighbour of i is strictly
   * nearer (d3-delaunay's rule); false for a duplicate or an index out of range. */
  contains(i: number, x: number, y: number): boolean {
    x = +x;
    y = +y;
    if (x !== x || y !== y) return false;
    if (!(Number.isInteger(i) && i >= 0 && i < this.offsets.length - 1)) return false;
    return this.delaunay._step(i, x, y) === i;
  }

  /** The points whose cells share an edge with cell i inside the box (d3-delaunay's
   * `voronoi.neighbors`), in the order of `delaunay.neighbors(i)`. */
  *neighbors(i: number): Generator<number> {
    const { offsets, cellCoords: c } = this;
    if (!(Number.isInteger(i) && i >= 0 && i < offsets.length - 1) || offsets[i + 1] === offsets[i]) return;
    const tol = SHARED_CORNER * Math.hypot(this.xmax - this.xmin, this.ymax - this.ymin);
    const [a, b] = [offsets[i], offsets[i + 1]];
    for (const j of this.delaunay.neighbors(i)) {
      const [p, q] = [offsets[j], offsets[j + 1]];
      if (p === q) continue;
      const onJ = (k: number): boolean => {
        for (let m = p; m < q; m++) if (Math.abs(c[2 * m] - c[2 * k]) <= tol && Math.abs(c[2 * m + 1] - c[2 * k + 1]) <= tol) return true;
        return false;
      };
      for (let k = a; k < b; k++) {
        const l = k + 1 < b ? k + 1 : a;
        if (Math.hypot(c[2 * l] - c[2 * k], c[2 * l + 1] - c[2 * k + 1]) > tol && onJ(k) && onJ(l)) {
          yield j;
          break;
        }
      }
    }
  }

  #renderSegment(x0: number, y0: number, x1: number, y1: number, context: PathContext): void {
    const c0 = this.#regionCode(x0, y0);
    const c1 = this.#regionCode(x1, y1);
    if (c0 === 0 && c1 === 0) {
      context.moveTo(x0, y0);
      context.lineTo(x1, y1);
    } else {
      const s = this.#clipSegment(x0, y0, x1, y1, c0, c1);
      if (s) {
        context.moveTo(s[0], s[1]);
        context.lineTo(s[2], s[3]);
      }
    }
  }

  /** Cohen-Sutherland clipping of a segment to the box, d3's arithmetic. */
  #clipSegment(x0: number, y0: number, x1: number, y1: number, c0: number, c1: number): number[] | null {
    const flip = c0 < c1;
    if (flip) [x0, y0, x1, y1, c0, c1] = [x1, y1, x0, y0, c1, c0];
    // Each pass moves one end onto a side of the box: four passes suffice for numbers (NaN would
    // never settle: it is no segment).
    for (let pass = 0; pass < 8; pass++) {
      if (c0 === 0 && c1 === 0) return flip ? [x1, y1, x0, y0] : [x0, y0, x1, y1];
      if (c0 & c1) return null;
      let x: number;
      let y: number;
      const c = c0 || c1;
      if (c & 0b1000) (x = x0 + ((x1 - x0) * (this.ymax - y0)) / (y1 - y0)), (y = this.ymax);
      else if (c & 0b0100) (x = x0 + ((x1 - x0) * (this.ymin - y0)) / (y1 - y0)), (y = this.ymin);
      else if (c & 0b0010) (y = y0 + ((y1 - y0) * (this.xmax - x0)) / (x1 - x0)), (x = this.xmax);
      else (y = y0 + ((y1 - y0) * (this.xmin - x0)) / (x1 - x0)), (x = this.xmin);
      if (c0) (x0 = x), (y0 = y), (c0 = this.#regionCode(x0, y0));
      else (x1 = x), (y1 = y), (c1 = this.#regionCode(x1, y1));
    }
    return null;
  }

  /** Where the ray from (x0, y0) along (vx, vy) leaves the box, or null if it starts beyond it. */
  #project(x0: number, y0: number, vx: number, vy: number): [number, number] | null {
    let t = Infinity;
    let c: number;
    let x: number | undefined;
    let y: number | undefined;
    if (vy < 0) {
      if (y0 <= this.ymin) return null;
      if ((c = (this.ymin - y0) / vy) < t) (y = this.ymin), (x = x0 + (t = c) * vx);
    } else if (vy > 0) {
      if (y0 >= this.ymax) return null;
      if ((c = (this.ymax - y0) / vy) < t) (y = this.ymax), (x = x0 + (t = c) * vx);
    }
    if (vx > 0) {
      if (x0 >= this.xmax) return null;
      if ((c = (this.xmax - x0) / vx) < t) (x = this.xmax), (y = y0 + (t = c) * vy);
    } else if (vx < 0) {
      if (x0 <= this.xmin) return null;
      if ((c = (this.xmin - x0) / vx) < t) (x = this.xmin), (y = y0 + (t = c) * vy);
    }
    return x === undefined || y === undefined ? null : [x, y];
  }

  #regionCode(x: number, y: number): number {
    return (
      (x < this.xmin ? 0b0001 : x > this.xmax ? 0b0010 : 0b0000) | (y < this.ymin ? 0b0100 : y > this.ymax ? 0b1000 : 0b0000)
    );
  }
}
