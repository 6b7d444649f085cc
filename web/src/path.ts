// Drawing sinks: anything with moveTo/lineTo/arc/closePath (a canvas context, d3-path), or the
// built-in SVG path string builder used when no context is given (d3-delaunay's convention).

/** What `render` draws into: a CanvasRenderingContext2D, a d3-path, or any object like them. */
export interface PathContext {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  arc?(x: number, y: number, r: number, a0: number, a1: number): void;
  rect?(x: number, y: number, w: number, h: number): void;
  closePath(): void;
}

/** How far the pen may be from a circle's start before `arc` draws a line to it (d3's 1e-6). */
const ARC_EPSILON = 1e-6;

/**
 * Accumulates an SVG path string, the same string as d3-delaunay's (d3-path's) for the same calls:
 * `arc` draws a full circle from angle 0 (two half arcs), first a line to its start when the pen is
 * elsewhere; radius 0 draws no arc; a negative radius throws.
 */
export class Path implements PathContext {
  private d = '';
  // Start and end of the current subpath (null before the first moveTo).
  private x0: number | null = null;
  private y0: number | null = null;
  private x1: number | null = null;
  private y1: number | null = null;
  moveTo(x: number, y: number): void {
    this.d += `M${(this.x0 = this.x1 = +x)},${(this.y0 = this.y1 = +y)}`;
  }
  lineTo(x: number, y: number): void {
    this.d += `L${(this.x1 = +x)},${(this.y1 = +y)}`;
  }
  arc(x: number, y: number, r: number): void {
    x = +x;
    y = +y;
    r = +r;
    const sx = x + r;
    const sy = y;
    if (r < 0) throw new Error(`arc: radius ${r} is negative`);
    if (this.x1 === null) this.d += `M${sx},${sy}`;
    else if (Math.abs(this.x1 - sx) > ARC_EPSILON || Math.abs((this.y1 as number) - sy) > ARC_EPSILON) this.d += `L${sx},${sy}`;
    if (!r) return;
    this.d += `A${r},${r},0,1,1,${x - r},${y}A${r},${r},0,1,1,${(this.x1 = sx)},${(this.y1 = sy)}`;
  }
  rect(x: number, y: number, w: number, h: number): void {
    this.d += `M${(this.x0 = this.x1 = +x)},${(this.y0 = this.y1 = +y)}h${+w}v${+h}h${-w}Z`;
  }
  closePath(): void {
    if (this.x1 !== null) {
      this.x1 = this.x0;
      this.y1 = this.y0;
      this.d += 'Z';
    }
  }
  value(): string | null {
    return this.d || null;
  }
}

/** Collects one polygon as [x, y] pairs; closePath repeats the first point (d3's rings). */
export class Polygon implements PathContext {
  readonly points: [number, number][] = [];
  moveTo(x: number, y: number): void {
    this.points.push([x, y]);
  }
  lineTo(x: number, y: number): void {
    this.points.push([x, y]);
  }
  closePath(): void {
    if (this.points.length) this.points.push([this.points[0][0], this.points[0][1]]);
  }
  value(): [number, number][] | null {
    return this.points.length ? this.points : null;
  }
}
