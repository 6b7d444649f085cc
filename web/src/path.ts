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

/** Accumulates an SVG path string. */
export class Path implements PathContext {
  private d = '';
  moveTo(x: number, y: number): void {
    this.d += `M${+x},${+y}`;
  }
  lineTo(x: number, y: number): void {
    this.d += `L${+x},${+y}`;
  }
  arc(x: number, y: number, r: number): void {
    // A full circle as two half arcs from angle 0, where the caller's moveTo(x + r, y) left us.
    this.d += `A${r},${r},0,1,1,${x - r},${y}A${r},${r},0,1,1,${x + r},${y}`;
  }
  rect(x: number, y: number, w: number, h: number): void {
    this.d += `M${+x},${+y}h${+w}v${+h}h${-w}Z`;
  }
  closePath(): void {
    if (this.d) this.d += 'Z';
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
