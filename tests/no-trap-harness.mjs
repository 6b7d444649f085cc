// No trap for any argument: calls every export of a module namespace (functions, constructors,
// static methods, and the methods and accessors of a validly constructed instance) with arbitrary
// values from fast-check, and checks that each call returns or throws a plain `Error` with a
// message: never a `WebAssembly.RuntimeError`, never the package's "internal error ... the module
// was restarted" (a trap caught by web/src/raw.ts), never a wasm-bindgen pointer error. A throw
// of the caller's own getter or callback (`Marker`) may come out as it is.
//
// `noTrapSuite(name, namespace, table)` is data-driven: `table` has one entry per export, each
// `{ valid: () => [arguments of a valid call], instance?: () => an instance for the methods,
// extra?: fc arbitrary of argument tuples }`, or `{ skip: 'why' }` for an export that is not
// callable. The arguments tried are: random tuples of garbage; the valid call with one argument
// replaced by garbage; the valid call with one field (or one field of a field) of an object
// argument replaced by garbage; the valid call with an argument behind a Proxy whose traps throw
// or lie. The plain arrays among the arguments are checked unmodified after each call, and the
// valid call must still succeed after each export's runs (the module was not left broken).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { types } from 'node:util';
import fc from 'fast-check';

/** What a throwing getter, trap or callback of the caller throws: allowed to propagate. */
export class Marker extends Error {
  constructor() {
    super('marker: thrown by the caller');
  }
}

const thrower = () => {
  throw new Marker();
};

/** A hostile value is made only inside the property: fast-check itself inspects what it generates
 * (`in`, clone checks), and a Proxy that throws on every trap would throw there. */
class Lazy {
  constructor(make) {
    this.make = make;
  }

  [fc.toStringMethod]() {
    return `lazy(${String(this.make).replace(/\s+/g, ' ')})`;
  }
}

const lazy = (makers) => fc.constantFrom(...makers).map((make) => new Lazy(make));

/** Replaces every Lazy among the arguments (and their fields, two levels) by its value. */
function materialize(v, depth = 0) {
  if (v instanceof Lazy) return v.make();
  if (depth > 2 || v === null || typeof v !== 'object' || ArrayBuffer.isView(v)) return v;
  if (Array.isArray(v) && v.length > 1000) return v; // a long sparse array: no Lazy inside
  if (Array.isArray(v)) return v.some((x) => x instanceof Lazy || (x !== null && typeof x === 'object')) ? v.map((x) => materialize(x, depth + 1)) : v;
  if (Object.getPrototypeOf(v) !== Object.prototype) return v;
  let changed = false;
  const out = {};
  for (const [k, x] of Object.entries(v)) {
    out[k] = materialize(x, depth + 1);
    changed ||= out[k] !== x;
  }
  return changed ? out : v;
}

const TYPED = [Int8Array, Uint8Array, Uint8ClampedArray, Int16Array, Uint16Array, Int32Array, Uint32Array, Float32Array, Float64Array];
if (typeof globalThis.Float16Array === 'function') TYPED.push(globalThis.Float16Array);
const BIG_TYPED = [BigInt64Array, BigUint64Array];

/** Lengths no array of that length could hold (or none at all), and small honest ones. */
const badLength = fc.constantFrom(-1, -0, -0.5, 0.5, 1.5, NaN, Infinity, -Infinity, 2 ** 31 - 1, 2 ** 31, 2 ** 32 - 1, 2 ** 32, 2 ** 53, 1e300, Number.MAX_VALUE);
const lengthValue = fc.oneof(badLength, fc.integer({ min: 0, max: 8 }), fc.constantFrom('3', null, undefined, 3n, true, {}, [], Symbol('length')));

const number = fc.oneof(
  fc.double(),
  fc.integer({ min: -10, max: 10 }),
  fc.constantFrom(0, -0, 1, -1, 0.5, 2, 3, 4, NaN, Infinity, -Infinity, 1e300, -1e300, 1e-300, 2 ** 32, 2 ** 32 - 1, 2 ** 31, 2 ** 53, Number.MAX_VALUE, Number.MIN_VALUE),
);

/** `{ length: n, 0: x, ... }` with lengths that lie. */
const arrayLike = fc.tuple(lengthValue, fc.array(number, { maxLength: 6 })).map(([length, xs]) => Object.assign({ ...xs }, { length }));

/** Arrays with holes: small ones from fast-check, and long ones with a few entries. */
const sparse = fc.oneof(
  fc.sparseArray(number, { maxLength: 12, maxNumElements: 6 }),
  fc.tuple(fc.constantFrom(7, 1000, 2 ** 20), fc.array(number, { maxLength: 4 })).map(([n, xs]) => {
    const a = [...xs];
    a.length = n;
    return a;
  }),
);

const typedArray = fc.oneof(
  fc.tuple(fc.constantFrom(...TYPED), fc.array(fc.integer({ min: -3, max: 12 }), { maxLength: 12 })).map(([C, xs]) => C.from(xs)),
  fc.tuple(fc.constantFrom(...TYPED), fc.array(fc.double(), { maxLength: 12 })).map(([C, xs]) => C.from(xs)),
  fc.tuple(fc.constantFrom(...BIG_TYPED), fc.array(fc.bigInt({ min: 0n, max: 12n }), { maxLength: 12 })).map(([C, xs]) => C.from(xs)),
  fc.constantFrom(new DataView(new ArrayBuffer(16)), new ArrayBuffer(16), new Float64Array(new ArrayBuffer(64), 8, 4)),
  fc.constantFrom(...TYPED).map((C) => new C(new SharedArrayBuffer(4 * C.BYTES_PER_ELEMENT))),
);

const functions = fc.constantFrom(
  () => 1,
  () => NaN,
  () => 'x',
  () => undefined,
  () => ({}),
  thrower,
  function named(x) {
    return x;
  },
  class Klass {},
  async () => 1,
  function* gen() {
    yield 1;
  },
  Math.max,
);

const HOSTILE = { get: thrower, has: thrower, ownKeys: thrower, getOwnPropertyDescriptor: thrower, getPrototypeOf: thrower };

const symbols = fc.constantFrom(Symbol('s'), Symbol.iterator, Symbol.for('crustmesh'));

/** Objects whose getters, `toString`/`valueOf`, iterator or length throw. */
const hostile = lazy([
  () => ({ get length() { return thrower(); } }),
  () => ({ length: 3, get 0() { return thrower(); }, 1: 0, 2: 0 }),
  () => ({ valueOf: thrower, toString: thrower, [Symbol.toPrimitive]: thrower }),
  () => ({ [Symbol.iterator]: thrower, length: 2, 0: 1, 1: 2 }),
  () => Object.create(null),
  () => Object.defineProperty([1, 2, 3, 4], 1, { get: thrower }),
  () => { const a = [0, 0, 1, 0, 1, 1]; Object.defineProperty(a, 'length', { value: 6, writable: false }); return a; },
  () => new Proxy({}, { get: thrower, has: thrower, ownKeys: thrower, getOwnPropertyDescriptor: thrower, getPrototypeOf: thrower }),
  () => lying([0, 0, 1, 0, 1, 1], 2 ** 32 - 1),
  () => lying([0, 0, 1, 0, 1, 1], -1),
  () => lying(new Float64Array(6), 1e9),
  () => { const p = Proxy.revocable({}, {}); p.revoke(); return p.proxy; },
  () => { const p = Proxy.revocable([1, 2], {}); p.revoke(); return p.proxy; },
  () => new Map([[0, 1]]),
  () => new Set([1, 2]),
  () => new Date(0),
  () => /re/g,
  () => new WeakMap(),
  () => Promise.resolve(1),
  () => new Error('an error object'),
  () => 'a string with length',
  () => new String('boxed'),
  () => new Number(3),
  () => [[0, 0], [1, 0], [1, 1]],
  () => [0, '1', 2, 3],
  () => [0, null, 2, 3],
  () => [0, 1n, 2, 3],
  () => [0, Symbol('x'), 2, 3],
  () => [0, {}, 2, 3],
  () => [0, [1], 2, 3],
]);

/** A Proxy claiming `length` (a huge one too), whose entries past the real ones throw a Marker
 * (so that a join or a loop over the claimed length ends at once). */
function lying(target, length) {
  return new Proxy(target, {
    get: (t, k) => (k === 'length' ? length : typeof k === 'symbol' || k in t ? Reflect.get(t, k) : thrower()),
  });
}

/** A Proxy around a valid value: throwing on some traps, or lying about `length`. */
function proxied(value) {
  if (value === null || (typeof value !== 'object' && typeof value !== 'function')) return fc.constant(value);
  return lazy([
    () => new Proxy(value, {}),
    () => new Proxy(value, { get: thrower }),
    () => lying(value, -1),
    () => lying(value, 2 ** 32),
    () => lying(value, 2 ** 31),
    () => lying(value, NaN),
    () => new Proxy(value, { ownKeys: thrower }),
    () => new Proxy(value, { getOwnPropertyDescriptor: thrower }),
    () => new Proxy(value, { getPrototypeOf: thrower }),
    () => new Proxy(value, { has: thrower }),
  ]);
}

/** Garbage of every kind; `pool` adds the valid shapes of other exports (a Pslg given to mesh3d). */
export function garbage(pool = []) {
  // Weighted towards what reaches the wasm allocator: lengths that lie, hostile objects, typed arrays.
  const pieces = [
    { weight: 2, arbitrary: fc.anything({ maxDepth: 2, maxKeys: 4, withBigInt: true, withBoxedValues: true, withMap: true, withSet: true, withNullPrototype: true, withTypedArray: true, withSparseArray: true, withDate: true }) },
    { weight: 1, arbitrary: number },
    { weight: 3, arbitrary: arrayLike },
    { weight: 1, arbitrary: sparse },
    { weight: 2, arbitrary: typedArray },
    { weight: 1, arbitrary: functions },
    { weight: 1, arbitrary: symbols },
    { weight: 2, arbitrary: hostile },
    { weight: 1, arbitrary: fc.bigInt() },
    { weight: 1, arbitrary: fc.constantFrom(undefined, null, true, false, '', 'node', 'sphere', 'viridis', 'grid', 'mesh', 'off') },
  ];
  if (pool.length > 0) pieces.push({ weight: 1, arbitrary: fc.constantFrom(...pool) });
  return fc.oneof(...pieces);
}

/** Makes a fresh copy of the valid arguments with the value at `path` replaced. */
function replaceAt(args, path, value) {
  const copy = (v) => (Array.isArray(v) ? [...v] : ArrayBuffer.isView(v) ? v : { ...v });
  const out = [...args];
  let parent = out;
  for (let k = 0; k < path.length - 1; k++) {
    parent[path[k]] = copy(parent[path[k]]);
    parent = parent[path[k]];
  }
  parent[path[path.length - 1]] = value;
  return out;
}

function isPlainObject(v) {
  return v !== null && typeof v === 'object' && !Array.isArray(v) && !ArrayBuffer.isView(v);
}

/** Paths to every argument, every field of an object argument, and every field of those. */
function paths(args) {
  const out = [];
  args.forEach((a, i) => {
    out.push([i]);
    if (isPlainObject(a)) {
      for (const [k, v] of Object.entries(a)) {
        out.push([i, k]);
        if (isPlainObject(v)) for (const k2 of Object.keys(v)) out.push([i, k, k2]);
      }
    }
  });
  return out;
}

/** Argument tuples for a call whose valid arguments are `valid` (a function making them). */
function argumentTuples(valid, junk, extra) {
  const base = valid();
  const ps = paths(base);
  const tuples = [
    fc.array(junk, { maxLength: 4 }),
    ...(ps.length > 0
      ? [
          fc.tuple(fc.constantFrom(...ps), junk).map(([p, v]) => replaceAt(valid(), p, v)),
          fc.tuple(fc.constantFrom(...ps), junk).map(([p, v]) => replaceAt(valid(), p, v)),
          fc.constantFrom(...ps).chain((p) => proxied(p.reduce((v, k) => v[k], valid())).map((v) => replaceAt(valid(), p, v))),
          // Missing trailing arguments, and one too many.
          fc.integer({ min: 0, max: base.length }).map((n) => valid().slice(0, n)),
          junk.map((v) => [...valid(), v]),
        ]
      : []),
  ];
  if (extra) tuples.push(extra);
  return fc.oneof(...tuples);
}

const BAD_MESSAGE = /internal error|module was restarted|unreachable|memory access out of bounds|null pointer passed to rust|recursive use of an object|stale object/i;

/** Reads a result the way a caller would: iterators a little, promises quietly. */
function consume(result) {
  if (result != null && typeof result.then === 'function') {
    result.then(undefined, () => {});
  } else if (result != null && typeof result === 'object' && typeof result.next === 'function' && typeof result[Symbol.iterator] === 'function') {
    let k = 0;
    for (const _ of result) if (++k > 1000) break;
  }
}

/** The property: the call returns, or throws a Marker, or an Error with a message that is no trap. */
export function callsCleanly(label, call) {
  try {
    consume(call());
  } catch (e) {
    if (e instanceof Marker) return;
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${label}: a WebAssembly.RuntimeError: ${e.message}`);
    assert.ok(e instanceof Error, `${label}: threw a non-Error: ${typeof e === 'symbol' ? String(e) : typeof e}`);
    assert.ok(typeof e.message === 'string' && e.message.length > 0, `${label}: an Error without a message`);
    assert.doesNotMatch(e.message, BAD_MESSAGE, `${label}: a trap or a binding error`);
  }
}

function isClass(v) {
  return typeof v === 'function' && /^class\b/.test(Function.prototype.toString.call(v));
}

/** Own and inherited method and accessor names of an instance (up to Object.prototype). */
function members(proto) {
  const out = new Map();
  for (let p = proto; p && p !== Object.prototype; p = Object.getPrototypeOf(p)) {
    for (const key of Object.getOwnPropertyNames(p)) {
      if (key === 'constructor' || out.has(key)) continue;
      out.set(key, Object.getOwnPropertyDescriptor(p, key));
    }
  }
  return out;
}

/** The plain data among the arguments (arrays of numbers, typed arrays, one level into plain
 * objects), copied, to check that no call modified them. Proxies and accessors are left out. */
function dataOf(args) {
  const data = (v) =>
    v !== null && typeof v === 'object' && !types.isProxy(v) &&
    ((ArrayBuffer.isView(v) && !(v instanceof DataView)) ||
      (Array.isArray(v) && v.length <= 1000 && Object.values(Object.getOwnPropertyDescriptors(v)).every((d) => 'value' in d && typeof d.value === 'number')));
  const out = [];
  args.forEach((a, i) => {
    if (data(a)) out.push([[i], a, structuredClone(a)]);
    else if (a !== null && typeof a === 'object' && !types.isProxy(a) && isPlainObject(a)) {
      for (const [k, d] of Object.entries(Object.getOwnPropertyDescriptors(a))) {
        if ('value' in d && data(d.value)) out.push([[i, k], d.value, structuredClone(d.value)]);
      }
    }
  });
  return out;
}

/**
 * One node:test test per export of `namespace` (and per method of its classes). `options.runs` runs
 * per callable, `options.seed` fixed; every function or class export must have a `table` entry;
 * `options.canary` checks a fixed call's answer after each callable's runs. An entry's `todo`
 * (label -> reason) marks a known trap as node:test's todo: run and reported, not failing.
 */
export function noTrapSuite(name, namespace, table, { runs = 200, seed = 20261225, canary = () => {} } = {}) {
  // A longer or different exploration: NOTRAP_RUNS=2000 NOTRAP_SEED=7 (the suite's own run is fixed).
  runs = Number(process.env.NOTRAP_RUNS ?? runs);
  seed = Number(process.env.NOTRAP_SEED ?? seed);
  const exports = Object.keys(namespace).sort();
  const pool = [];
  for (const key of exports) {
    const entry = table[key];
    if (entry?.valid) for (const a of entry.valid()) if (a !== null && typeof a === 'object') pool.push(a);
  }
  const junk = garbage(pool);
  const params = { seed, numRuns: runs, endOnFailure: true, includeErrorInReport: true };

  test(`${name}: every callable export has an entry in the table`, () => {
    const callable = exports.filter((k) => typeof namespace[k] === 'function');
    const missing = callable.filter((k) => !(k in table));
    assert.deepEqual(missing, [], `exports without an entry: ${missing.join(', ')}`);
    const stale = Object.keys(table).filter((k) => !(k in namespace));
    assert.deepEqual(stale, [], `entries without an export: ${stale.join(', ')}`);
  });

  for (const key of exports) {
    const value = namespace[key];
    const entry = table[key];
    if (typeof value !== 'function' || entry === undefined || entry.skip) continue;
    const valid = entry.valid;
    const targets = [];
    if (isClass(value)) {
      targets.push([`new ${key}`, valid, (args) => new value(...args), true]);
      for (const s of Object.getOwnPropertyNames(value)) {
        if (['length', 'name', 'prototype'].includes(s) || typeof value[s] !== 'function') continue;
        const sv = entry.statics?.[s];
        targets.push([`${key}.${s}`, sv ?? (() => []), (args) => value[s](...args), sv !== undefined]);
      }
      const make = entry.instance ?? (() => new value(...valid()));
      for (const [m, d] of members(value.prototype)) {
        const mv = entry.methods?.[m];
        const known = mv !== undefined;
        if (typeof d.value === 'function') {
          targets.push([`${key}#${m}`, mv ?? (() => []), (args) => withInstance(make, (o) => o[m](...args)), known]);
        }
        if (d.get) targets.push([`${key}#${m} (get)`, () => [], () => withInstance(make, (o) => o[m]), true]);
        if (d.set) targets.push([`${key}#${m} (set)`, mv ?? (() => []), (args) => withInstance(make, (o) => { o[m] = args[0]; }), known]);
      }
    } else {
      targets.push([key, valid, (args) => value(...args), true]);
    }
    for (const [label, validArgs, call, validKnown] of targets) {
      // A trap known in a file another change fixes: the test runs and reports, as a todo.
      const todo = entry.todo?.[label];
      test(`${name}: ${label} never traps`, todo ? { todo } : {}, () => {
        const property = (recipe) => {
          const args = materialize(recipe);
          const before = dataOf(args);
          callsCleanly(label, () => call(args));
          for (const [path, now, copy] of before) assert.deepStrictEqual(now, copy, `${label}: argument ${path.join('.')} was modified`);
        };
        fc.assert(fc.property(argumentTuples(validArgs, junk, entry.extra), property), params);
        // A JS exception thrown inside wasm (a caller's trap run by the bindings) unwinds Rust
        // frames without restoring wasm's stack pointer: a few hundred in a row trap the module.
        // So each object argument, and each field of one, 1000 times in a row behind a Proxy whose
        // traps all throw.
        const objects = paths(validArgs()).filter((p) => {
          const v = p.reduce((o, k) => o[k], validArgs());
          return p.length <= 2 && v !== null && typeof v === 'object' && !ArrayBuffer.isView(v);
        });
        for (const p of objects) {
          for (let k = 0; k < 1000; k++) {
            const args = replaceAt(validArgs(), p, new Proxy(p.reduce((o, key) => o[key], validArgs()), HOSTILE));
            callsCleanly(`${label}, ${p.join('.')} a throwing Proxy (call ${k})`, () => call(args));
          }
        }
        // The module still answers: the valid call (where the table gives one), and the canary.
        if (validKnown) consume(call(validArgs()));
        canary();
      });
    }
  }
}

function withInstance(make, f) {
  const o = make();
  try {
    return f(o);
  } finally {
    o.free?.();
  }
}
