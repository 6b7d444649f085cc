// Checking and converting coordinate arrays at the JS boundary.

/** Flat coordinates: x0, y0, x1, y1, ... (3D: x, y, z per point). */
export type Coords = Float64Array | ArrayLike<number>;

/**
 * Checks what the wasm side cannot see: entries of a plain array that are not numbers (a typed
 * array would silently turn `null` into 0 and `'1'` into 1). Finite values, ranges and the length
 * are checked in Rust, which names the first offending index.
 */
export function checkNumbers(coords: Coords, argument: string): void {
  if (coords == null || typeof (coords as ArrayLike<number>).length !== 'number') {
    throw new Error(`${argument}: expected an array of numbers`);
  }
  if (ArrayBuffer.isView(coords)) return;
  for (let i = 0; i < coords.length; i++) {
    if (typeof coords[i] !== 'number') {
      throw new Error(`${argument}[${i}] is ${describe(coords[i])}: every coordinate must be a number`);
    }
  }
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (typeof value === 'string') return `the string ${JSON.stringify(value)}`;
  return `of type ${typeof value}`;
}

/** A Float64Array view of the coordinates: the array itself when it already is one, else a copy. */
export function asFloat64(coords: Coords, argument: string): Float64Array {
  checkNumbers(coords, argument);
  return coords instanceof Float64Array ? coords : Float64Array.from(coords as ArrayLike<number>);
}

/** Flattens points with accessor functions (d3's and Delaunator's `from`). */
export function flatten<P>(
  points: ArrayLike<P> | Iterable<P>,
  fx: (p: P, i: number, points: unknown) => number,
  fy: (p: P, i: number, points: unknown) => number,
): Float64Array {
  const list = Array.isArray(points) || ArrayBuffer.isView(points) ? (points as ArrayLike<P>) : Array.from(points as Iterable<P>);
  const coords = new Float64Array(list.length * 2);
  for (let i = 0; i < list.length; i++) {
    const p = list[i];
    coords[2 * i] = fx(p, i, list);
    coords[2 * i + 1] = fy(p, i, list);
  }
  return coords;
}

export function defaultX(p: unknown): number {
  return (p as ArrayLike<number>)[0];
}

export function defaultY(p: unknown): number {
  return (p as ArrayLike<number>)[1];
}
