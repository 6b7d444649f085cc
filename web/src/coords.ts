// Checking and converting coordinate arrays at the JS boundary.

/** Flat coordinates: x0, y0, x1, y1, ... (3D: x, y, z per point). */
export type Coords = Float64Array | ArrayLike<number>;

/**
 * Checks what the wasm side cannot see: entries of a plain array that are not numbers (a typed
 * array would silently turn `null` into 0 and `'1'` into 1), a `length` no array has (negative,
 * fractional, NaN, beyond 2^32 - 1: it would reach the wasm allocator), and the BigInt typed arrays.
 * Finite values, ranges and the length's parity are checked in Rust, which names the first
 * offending index.
 */
export function checkNumbers(coords: Coords, argument: string): void {
  if (coords == null || typeof (coords as ArrayLike<number>).length !== 'number') {
    throw new Error(`${argument}: expected an array of numbers`);
  }
  checkLength(coords.length, argument, 'numbers');
  if (ArrayBuffer.isView(coords)) {
    const view: unknown = coords;
    if (view instanceof BigInt64Array || view instanceof BigUint64Array) {
      throw new Error(`${argument}: a ${view.constructor.name} holds BigInts: expected an array of numbers`);
    }
    return;
  }
  for (let i = 0; i < coords.length; i++) {
    if (typeof coords[i] !== 'number') {
      throw new Error(`${argument}[${i}] is ${describe(coords[i])}: every coordinate must be a number`);
    }
  }
}

/** Refuses a `length` that no array has: what an array-like such as `{ length: -1 }` claims. */
export function checkLength(length: number, argument: string, what: string): void {
  if (!Number.isInteger(length) || length < 0 || length > 0xffffffff) {
    throw new Error(`${argument}: length ${String(length)} is not an array length: expected an array of ${what}`);
  }
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (typeof value === 'string') return `the string ${JSON.stringify(value)}`;
  return `of type ${typeof value}`;
}

/** `value` when it is a string (a name, a format, a kind); wasm-bindgen would read another value's
 * `length` and allocate by it. */
export function asString(value: unknown, argument: string): string {
  if (typeof value !== 'string') throw new Error(`${argument}: ${show(value)}: expected a string`);
  return value;
}

/** Signed integers as an Int32Array (halfedges: -1 on the hull): the array itself when it is one. */
export function asInt32(values: ArrayLike<number>, argument: string): Int32Array {
  if (isView(values, Int32Array)) return values;
  checkNumbers(values, argument);
  return Int32Array.from(values);
}

/**
 * An options or shape object as wasm reads it: its own enumerable fields copied, in JS, into a
 * plain object (field values that are objects copied the same way, two levels deep). A throwing
 * getter or Proxy trap of the caller throws here, as it is, and never inside wasm: there a JS
 * exception would unwind Rust frames without restoring the shadow stack, and after enough of them
 * the module traps. Anything but a non-array object (undefined, null, a number, an array) is
 * returned as it is, for the core to name.
 */
export function plain<T>(value: T): T {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) return value;
  return copyFields(value, 2) as T;
}

function copyFields(value: object, depth: number): object {
  const out: Record<string, unknown> = Array.isArray(value) ? ([] as unknown as Record<string, unknown>) : {};
  for (const key of Object.keys(value)) {
    const v = (value as Record<string, unknown>)[key];
    out[key] = v !== null && typeof v === 'object' && depth > 0 ? copyFields(v, depth - 1) : v;
  }
  return out;
}

/** Refuses what no conversion makes a number, BigInt and Symbol, before a wasm call converts it
 * (the engine's TypeError would not name the argument); `names[i]` names `values[i]`. Other
 * values are converted as before (`null` is 0, `'1'` is 1). */
export function convertible(names: readonly string[], values: ArrayLike<unknown>): void {
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (typeof v === 'bigint' || typeof v === 'symbol') throw new Error(`${names[i] ?? `argument ${i}`}: ${show(v)}: expected a number`);
  }
}

/** A value as an error message shows it: JSON where it has one, else `String`, never a throw
 * (BigInt, Symbol, cyclic objects, throwing `toJSON` or `toString`). */
export function show(value: unknown): string {
  if (typeof value === 'bigint') return `${value}n`;
  if (typeof value === 'function') return 'a function';
  if (typeof value === 'symbol') return String(value);
  if (typeof value === 'number') return String(value);
  try {
    const json = JSON.stringify(value);
    if (json !== undefined) return json;
  } catch {
    // fall through
  }
  try {
    return String(value);
  } catch {
    return `a value of type ${typeof value}`;
  }
}

/** Whether `value` is a real typed array of that type: a Proxy around one passes `instanceof`, but
 * its `length` may lie, so it is copied entry by entry like any array-like. */
export function isView<C extends abstract new (...args: never[]) => ArrayBufferView>(value: unknown, type: C): value is InstanceType<C> {
  return ArrayBuffer.isView(value) && value instanceof type;
}

/** A Float64Array view of the coordinates: the array itself when it already is one, else a copy. */
export function asFloat64(coords: Coords, argument: string): Float64Array {
  checkNumbers(coords, argument);
  return isView(coords, Float64Array) ? coords : Float64Array.from(coords as ArrayLike<number>);
}

/** Flattens points with accessor functions (d3's and Delaunator's `from`). An iterable is read
 * through its iterator, an array-like up to its `length` (checked: `{ length: 2 ** 31 }` is refused
 * or ends at its first missing point, and the copy grows with the points read, so a length that
 * lies allocates nothing). */
export function flatten<P>(
  points: ArrayLike<P> | Iterable<P>,
  fx: (p: P, i: number, points: unknown) => number,
  fy: (p: P, i: number, points: unknown) => number,
): Float64Array {
  if (points == null || (typeof points !== 'object' && typeof points !== 'function')) {
    throw new Error('points: expected an array or an iterable of points');
  }
  if (typeof fx !== 'function') throw new Error('fx: expected a function (point, i, points) => x');
  if (typeof fy !== 'function') throw new Error('fy: expected a function (point, i, points) => y');
  const iterable = typeof (points as Iterable<P>)[Symbol.iterator] === 'function';
  const list = Array.isArray(points) || ArrayBuffer.isView(points) || !iterable ? (points as ArrayLike<P>) : Array.from(points as Iterable<P>);
  if (typeof list.length !== 'number') throw new Error('points: expected an array or an iterable of points');
  checkLength(list.length, 'points', 'points');
  const n = list.length;
  let coords = new Float64Array(Math.min(2 * n, 1 << 17));
  for (let i = 0; i < n; i++) {
    if (2 * i === coords.length) {
      const grown = new Float64Array(Math.min(2 * n, 2 * coords.length));
      grown.set(coords);
      coords = grown;
    }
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

const ID = 'a vertex id (a non-negative integer)';

/** Non-negative integer ids as a Uint32Array (a plain array is checked entry by entry: a typed
 * array conversion would silently turn -1 into 4294967295 and 1.5 into 1). The copy grows with
 * the entries checked, so an array-like claiming a huge length allocates nothing. */
export function asIds(ids: ArrayLike<number>, argument: string, expected = ID): Uint32Array {
  if (isView(ids, Uint32Array)) return ids;
  if (ids == null || typeof ids.length !== 'number') throw new Error(`${argument}: expected an array of ${expected === ID ? 'vertex ids' : 'numbers'}`);
  checkLength(ids.length, argument, expected === ID ? 'vertex ids' : 'numbers');
  const n = ids.length;
  let out = new Uint32Array(Math.min(n, 1 << 16));
  for (let i = 0; i < n; i++) {
    const v = ids[i];
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 0xffffffff) {
      throw new Error(`${argument}[${i}] is ${show(v)}: expected ${expected}`);
    }
    if (i === out.length) {
      const grown = new Uint32Array(Math.min(n, 2 * out.length));
      grown.set(out);
      out = grown;
    }
    out[i] = v;
  }
  return out;
}
