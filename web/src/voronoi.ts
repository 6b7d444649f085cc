// The Voronoi diagram clipped to a box, d3-delaunay's `voronoi(bounds)`.

import { delaunayBackend } from './backend.js';
import { Path, type PathContext } from './path.js';
import type { Delaunay } from './delaunay.js';

/** [xmin, ymin, xmax, ymax] */
export type Bounds = [number, number, number, number] | ArrayLike<number>;

/** A cell ring with the index of its point, as `cellPolygons()` yields it. */
export type CellPolygon = [number, number][] & { index: number };

/**
 * Voronoi cells clipped to `bounds`, computed in Rust from the Delaunay neighbours of each point:
 * every cell is convex, the cells tile the box, and hull cells are clipped like the others. A point
 * outside the box, or a duplicate, has no cell (`cellPolygon` returns null).
 */
export class Voronoi {
  readonly delaunay: Delaunay;
  /** x, y of the circumcentre of each Delaunay triangle (the Voronoi vertices). */
  circumcenters!: Float64Array;
  /** The corners of every cell, flat; cell i owns corners offsets[i] .. offsets[i + 1]. */
  cellCoords!: Float64Array;
  /** Corner offsets per cell (n + 1 entries). */
  offsets!: Uint32Array;
  xmin: number;
  ymin: number;
  xmax: number;
  ymax: number;

  constructor(delaunay: Delaunay, bounds: Bounds = [0, 0, 960, 500]) {
    if (bounds == null || bounds.length !== 4) throw new Error('bounds: expected [xmin, ymin, xmax, ymax]');
    const [xmin, ymin, xmax, ymax] = Array.from(bounds, Number);
    if (!(xmax >= xmin) || !(ymax >= ymin)) throw new Error('bounds: invalid bounds, expected xmin <= xmax and ymin <= ymax');
    this.delaunay = delaunay;
    this.xmin = xmin;
    this.ymin = ymin;
    this.xmax = xmax;
    this.ymax = ymax;
    this.init();
  }

  /** Recomputes after the Delaunay's points changed (calls `delaunay.update()`). */
  update(): this {
    this.delaunay.update();
    this.init();
    return this;
  }

  private init(): void {
    const { points, triangles, halfedges, hull } = this.delaunay;
    const v = delaunayBackend().voronoi(points, triangles, halfedges, hull, new Float64Array([this.xmin, this.ymin, this.xmax, this.ymax]));
    try {
      this.circumcenters = v.takeCircumcenters();
      this.cellCoords = v.takeCellCoords();
      this.offsets = v.takeOffsets();
    } finally {
      v.free();
    }
  }

  /** Cell i as a closed ring [[x0, y0], ..., [x0, y0]], or null when the point has no cell. */
  cellPolygon(i: number): [number, number][] | null {
    const { offsets, cellCoords } = this;
    if (!(i >= 0 && i < offsets.length - 1)) return null;
    const a = offsets[i];
    const b = offsets[i + 1];
    if (a === b) return null;
    const ring: [number, number][] = [];
    for (let k = a; k < b; k++) ring.push([cellCoords[2 * k], cellCoords[2 * k + 1]]);
    ring.push([cellCoords[2 * a], cellCoords[2 * a + 1]]);
    return ring;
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

  /** Draws cell i as a closed polygon. */
  renderCell(i: number, context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { offsets, cellCoords } = this;
    const a = offsets[i];
    const b = offsets[i + 1];
    if (a !== undefined && b !== undefined && b > a) {
      context.moveTo(cellCoords[2 * a], cellCoords[2 * a + 1]);
      for (let k = a + 1; k < b; k++) context.lineTo(cellCoords[2 * k], cellCoords[2 * k + 1]);
      context.closePath();
    }
    return buffer && buffer.value();
  }

  /** Draws the Voronoi edges inside the box (cell sides that do not run along the box). */
  render(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { offsets, cellCoords } = this;
    for (let i = 0; i < offsets.length - 1; i++) {
      const a = offsets[i];
      const b = offsets[i + 1];
      for (let k = a; k < b; k++) {
        const l = k + 1 < b ? k + 1 : a;
        const x0 = cellCoords[2 * k], y0 = cellCoords[2 * k + 1];
        const x1 = cellCoords[2 * l], y1 = cellCoords[2 * l + 1];
        if (this.alongBox(x0, y0, x1, y1)) continue;
        context.moveTo(x0, y0);
        context.lineTo(x1, y1);
      }
    }
    return buffer && buffer.value();
  }

  /** Draws the box. */
  renderBounds(context?: PathContext): string | null | undefined {
    const buffer = context == null ? (context = new Path()) : undefined;
    const { xmin, ymin, xmax, ymax } = this;
    context.moveTo(xmin, ymin);
    context.lineTo(xmax, ymin);
    context.lineTo(xmax, ymax);
    context.lineTo(xmin, ymax);
    context.closePath();
    return buffer && buffer.value();
  }

  /** True when (x, y) is in the cell of point i (its nearest input point is i). */
  contains(i: number, x: number, y: number): boolean {
    x = +x;
    y = +y;
    if (x !== x || y !== y) return false;
    return this.delaunay.find(x, y, i) === i;
  }

  private alongBox(x0: number, y0: number, x1: number, y1: number): boolean {
    const { xmin, ymin, xmax, ymax } = this;
    return (x0 === x1 && (x0 === xmin || x0 === xmax)) || (y0 === y1 && (y0 === ymin || y0 === ymax));
  }
}
