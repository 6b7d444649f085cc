// The exact predicates, in the JS orientation convention (that of npm `robust-predicates` and of
// every JS triangle array: counter-clockwise on a y-down screen).

import { delaunayBackend } from './backend.js';
import { convertible } from './coords.js';

const ABC = ['ax', 'ay', 'bx', 'by', 'cx', 'cy', 'dx', 'dy'];
const ABP = ['ax', 'ay', 'bx', 'by', 'px', 'py'];

/** Exact orientation: positive when a, b, c turn like the JS triangles (counter-clockwise on a
 * y-down screen), negative the other way, zero when collinear. */
export function orient2d(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  const wasm = delaunayBackend();
  convertible(ABC, arguments);
  return wasm.orient2d(ax, ay, bx, by, cx, cy);
}

/** Exact in-circle test: for a, b, c in the JS triangles' order, negative when d is strictly inside
 * their circumcircle, positive outside, zero on it (robust-predicates' convention). */
export function incircle(
  ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number,
): number {
  const wasm = delaunayBackend();
  convertible(ABC, arguments);
  return wasm.incircle(ax, ay, bx, by, cx, cy, dx, dy);
}

/** Exact sign of `(a - p) . (b - p)`: -1 when p lies strictly inside the circle of diameter ab (p
 * encroaches the segment ab: it sees ab at an angle above 90 degrees), 0 on that circle, 1 outside;
 * NaN when a coordinate is not finite. */
export function dotSign(ax: number, ay: number, bx: number, by: number, px: number, py: number): number {
  const wasm = delaunayBackend();
  convertible(ABP, arguments);
  return wasm.dotSign(ax, ay, bx, by, px, py);
}

/** The circumcircle of a triangle. */
export function circumcircle(
  ax: number, ay: number, bx: number, by: number, cx: number, cy: number,
): { x: number; y: number; r: number } {
  const wasm = delaunayBackend();
  convertible(ABC, arguments);
  const c = wasm.circumcircle(ax, ay, bx, by, cx, cy);
  return { x: c[0], y: c[1], r: c[2] };
}
