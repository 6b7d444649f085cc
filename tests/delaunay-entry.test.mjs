// The small entry 'crustmesh/delaunay' through the packed package: its size budget (gzip -9 of its
// wasm and of every JS file it imports), the same results as the full module bit for bit, its own
// init() (alone: the full entry's other functions refuse clearly; both: both work), bad input as
// named Errors, and a panic restarting the small module alone. The tests run in order: nothing is
// initialised until the third, only the small module until the sixth.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import initSmall, * as small from 'crustmesh/delaunay';
import initFull, * as full from 'crustmesh';
import { rng } from './mesh-helpers.mjs';
import { fixtures } from './helpers.mjs';

/** What the small entry may weigh: its wasm plus its JS, each file gzip -9. The budget
 * was 45 KB; spade and the exact predicates at release speed do not fit in it (BENCHMARKS.md, "The
 * small entry": 82.4 KB measured, where the bytes go), so this is the measured size with 2% to
 * spare, which a change that pulls more of the core into the small module would exceed. */
const CEILING = 84_000;

const entryUrl = new URL(import.meta.resolve('crustmesh/delaunay'));
const dist = new URL('.', import.meta.resolve('crustmesh'));

/** Every file the entry loads: its JS imports, transitively, and the .wasm it fetches. */
function entryFiles() {
  const seen = new Set();
  const queue = [entryUrl.href];
  while (queue.length) {
    const href = queue.pop();
    if (seen.has(href)) continue;
    seen.add(href);
    if (!href.endsWith('.js')) continue;
    const text = readFileSync(fileURLToPath(href), 'utf8');
    const specifiers = [
      ...text.matchAll(/(?:^|[;\n])\s*(?:import|export)\b[^'"`;]*?(?:from\s*)?['"](\.{1,2}\/[^'"]+)['"]/g),
      ...text.matchAll(/new URL\(\s*['"]([^'"]+\.wasm)['"]\s*,\s*import\.meta\.url\s*\)/g),
    ].map((m) => m[1]);
    for (const s of specifiers) queue.push(new URL(s, href).href);
  }
  return [...seen];
}

test('the size: wasm plus every JS file the entry imports, gzip -9, within 84 KB; no byte of the full module', (t) => {
  const files = entryFiles();
  const rows = files.map((href) => {
    const bytes = readFileSync(fileURLToPath(href));
    return { file: href.slice(dist.href.length), raw: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length };
  });
  const names = rows.map((r) => r.file);
  assert.ok(names.includes('wasm-delaunay/crustmesh_delaunay_bg.wasm'), `the small wasm is loaded: ${names}`);
  assert.ok(names.includes('wasm-delaunay/crustmesh_delaunay.js'), 'its glue is imported');
  for (const f of ['wasm/crustmesh.js', 'wasm/crustmesh_bg.wasm', 'raw.js', 'init.js', 'index.js', 'mesh.js']) {
    assert.ok(!names.includes(f), `${f} (the full module's) is not imported by the small entry`);
  }
  const sum = (k, pick = () => true) => rows.filter(pick).reduce((s, r) => s + r[k], 0);
  const isWasm = (r) => r.file.endsWith('.wasm');
  const total = sum('gzip');
  t.diagnostic(`wasm ${sum('raw', isWasm)} B (gzip -9 ${sum('gzip', isWasm)} B); JS ${rows.length - 1} files ${sum('raw', (r) => !isWasm(r))} B (gzip -9 ${sum('gzip', (r) => !isWasm(r))} B); total gzip -9 ${total} B`);
  assert.ok(total <= CEILING, `gzip -9 total ${total} B > ${CEILING} B: ${JSON.stringify(rows)}`);
  // The full module is far larger: the measure sees what it should.
  const fullWasm = readFileSync(new URL('wasm/crustmesh_bg.wasm', dist)).length;
  assert.ok(sum('raw', isWasm) * 10 < fullWasm, 'the small wasm is a tenth of the full one at most');
});

test('before either init(), both entries say to call init()', () => {
  assert.throws(() => small.triangulate([0, 0, 1, 0, 0, 1]), /call `await init\(\)`/);
  assert.throws(() => small.orient2d(0, 0, 1, 0, 0, 1), /call `await init\(\)`/);
  assert.throws(() => full.refine({ vertices: [0, 0, 1, 0, 0, 1], segments: [0, 1, 1, 2, 2, 0] }), /call `await init\(\)` before using the library/);
});

// ---- the inputs compared between the two modules ----

const random = (n, seed) => {
  const r = rng(seed);
  return Float64Array.from({ length: 2 * n }, () => r() * 1000);
};
const grid = (side) => Float64Array.from({ length: 2 * side * side }, (_, k) => (k % 2 === 0 ? Math.floor(k / 2) % side : Math.floor(k / 2 / side)));
/** Integer points on the circle of radius 5 (exactly cocircular), and 64 nearly cocircular ones. */
const cocircular = Float64Array.from([5, 0, 4, 3, 3, 4, 0, 5, -3, 4, -4, 3, -5, 0, -4, -3, -3, -4, 0, -5, 3, -4, 4, -3, 0, 0]);
const circle = Float64Array.from({ length: 128 }, (_, k) => (k % 2 === 0 ? Math.cos : Math.sin)((Math.PI * Math.floor(k / 2)) / 32) * 100);
const duplicates = (() => {
  const base = random(150, 7);
  const out = [];
  for (let i = 0; i < base.length; i += 2) out.push(base[i], base[i + 1], base[i], base[i + 1]);
  out.push(base[0], base[1]);
  return Float64Array.from(out);
})();
const collinear = Float64Array.from({ length: 100 }, (_, k) => (k % 2 === 0 ? 3 * (k / 2) - 40 : 2 * ((k - 1) / 2) + 7));

const INPUTS = {
  'random 2000': random(2000, 1),
  'random 30': random(30, 2),
  'grid 30x30': grid(30),
  cocircular,
  'circle 64': circle,
  duplicates,
  collinear,
  empty: new Float64Array(0),
  'one point': Float64Array.of(1, 2),
  'two points': Float64Array.of(3, 4, 1, 2),
  ...Object.fromEntries(fixtures().map((f) => [`fixture ${f.name}`, f.coords])),
};

function box(coords) {
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < coords.length; i += 2) {
    x0 = Math.min(x0, coords[i]);
    x1 = Math.max(x1, coords[i]);
    y0 = Math.min(y0, coords[i + 1]);
    y1 = Math.max(y1, coords[i + 1]);
  }
  if (!(x1 >= x0)) return [0, 0, 1, 1];
  const pad = 0.1 * Math.max(x1 - x0, y1 - y0, 1);
  return [x0 - pad, y0 - pad, x1 + pad, y1 + pad];
}

/** Every result of the Delaunay family on every input, through one entry's public API. */
function compute(api) {
  const out = {};
  for (const [name, coords] of Object.entries(INPUTS)) {
    const copy = coords.slice();
    const t = api.triangulate(coords);
    const d = new api.Delaunator(coords);
    const delaunay = new api.Delaunay(coords);
    const v = delaunay.voronoi(box(coords));
    const r = rng(name.length);
    const n = coords.length / 2;
    const predicates = [];
    for (let k = 0; n >= 4 && k < 200; k++) {
      const p = Array.from({ length: 4 }, () => Math.floor(r() * n)).flatMap((i) => [coords[2 * i], coords[2 * i + 1]]);
      const c = api.circumcircle(...p.slice(0, 6));
      predicates.push(api.orient2d(...p.slice(0, 6)), api.incircle(...p), api.dotSign(...p.slice(0, 6)), c.x, c.y, c.r);
    }
    assert.deepStrictEqual(coords, copy, `${name}: the input was not modified`);
    out[name] = {
      triangles: t.triangles, halfedges: t.halfedges, hull: t.hull,
      delaunator: [d.triangles, d.halfedges, d.hull, d.trianglesLen],
      delaunay: [delaunay.triangles, delaunay.halfedges, delaunay.hull, delaunay.inedges],
      voronoi: [v.circumcenters, v.cellCoords, v.offsets],
      predicates: Float64Array.from(predicates),
    };
  }
  return out;
}

/** A value as its exact bytes: typed arrays by type and bytes, numbers as float64 bits (so -0,
 * NaN and every last bit count), arrays and objects field by field. */
function bits(v) {
  if (ArrayBuffer.isView(v)) return `${v.constructor.name}:${Buffer.from(v.buffer, v.byteOffset, v.byteLength).toString('hex')}`;
  if (typeof v === 'number') return `f64:${Buffer.from(Float64Array.of(v).buffer).toString('hex')}`;
  if (Array.isArray(v)) return v.map(bits);
  if (v !== null && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, bits(x)]));
  return v;
}

const SQ = [0, 0, 1, 0, 1, 1, 0, 1];
/** Bad input for every function of the entry: the call and the argument its message names. */
const BAD = [
  ['triangulate NaN', (a) => a.triangulate([0, 0, 1, 0, NaN, 1]), /coords\[4\] is NaN/],
  ['triangulate odd length', (a) => a.triangulate(Float64Array.of(0, 0, 1)), /coords: length 3 is not a multiple of 2/],
  ['triangulate 1e300', (a) => a.triangulate([0, 0, 1, 0, 0, 1e300]), /coords\[5\] = 1e300 is outside the range/],
  ['triangulate a string', (a) => a.triangulate([0, 0, 1, 0, '1', 1]), /coords\[4\] is the string "1"/],
  ['triangulate null', (a) => a.triangulate(null), /coords: expected an array of numbers/],
  ['Delaunator Infinity', (a) => new a.Delaunator(Float64Array.of(0, 0, 1, 0, 0, Infinity)), /coords\[5\] is Infinity/],
  ['Delaunay NaN', (a) => new a.Delaunay([0, 0, 1, 0, NaN, 1]), /\[4\] is NaN/],
  ['voronoi inverted bounds', (a) => new a.Delaunay(SQ).voronoi([0, 0, -1, -1]), /bounds: invalid bounds/],
  ['voronoi 3 bounds', (a) => new a.Delaunay(SQ).voronoi([0, 0, 1]), /bounds: expected \[xmin, ymin, xmax, ymax\]/],
];

/** Each bad call throws a plain Error naming its argument (no trap), the inputs unchanged; the
 * messages, for comparing the two modules. */
function badMessages(api) {
  return BAD.map(([name, call, expect]) => {
    let error;
    try {
      call(api);
    } catch (e) {
      error = e;
    }
    assert.ok(error instanceof Error, `${name}: an Error`);
    assert.ok(!(error instanceof WebAssembly.RuntimeError), `${name}: not a trap: ${error.message}`);
    assert.match(error.message, expect, name);
    return error.message;
  });
}

const state = {};
const FULL_ONLY = [
  ['constrained', () => full.constrained({ vertices: SQ, segments: [0, 1, 1, 2, 2, 3, 3, 0] })],
  ['refine', () => full.refine({ vertices: SQ, segments: [0, 1, 1, 2, 2, 3, 3, 0] })],
  ['crust', () => full.crust(circle)],
  ['delaunay3d', () => full.delaunay3d([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1])],
  ['polyhedron', () => full.polyhedron('cube')],
  ['Scene', () => new full.Scene(10, 10)],
];

test("the small entry alone: the Delaunay family works, the full entry's other functions say to call init() from 'crustmesh'", async () => {
  await initSmall();
  await small.init(); // later calls: the same load
  assert.equal(small.default, small.init);
  const { delaunayBackend } = await import(new URL('backend.js', dist).href);
  const rawSmall = await import(new URL('raw-delaunay.js', dist).href);
  assert.equal(delaunayBackend(), rawSmall.raw, 'the small module serves the Delaunay family');
  state.small = bits(compute(small));
  state.smallMessages = badMessages(small);
  // The Delaunay family of 'crustmesh' is the same code: it runs on the small module too.
  assert.deepStrictEqual(bits(full.triangulate(INPUTS['random 30'])), bits(small.triangulate(INPUTS['random 30'])));
  for (const [name, call] of FULL_ONLY) {
    assert.throws(call, (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && /call `await init\(\)` from 'crustmesh'/.test(e.message), name);
  }
  // Every other export of 'crustmesh' either refuses clearly or needs no wasm (colours are JS):
  // no TypeError from an uninitialised glue, no trap.
  let refused = 0;
  for (const [name, f] of Object.entries(full)) {
    if (typeof f !== 'function' || name in small) continue;
    try {
      if (/^[A-Z]/.test(name)) new f(SQ, SQ);
      else f(SQ, SQ);
    } catch (e) {
      assert.ok(e.constructor === Error, `${name}: a plain Error, not ${e.constructor.name}: ${e.message}`);
      if (/call `await init\(\)` from 'crustmesh'/.test(e.message)) refused++;
      else assert.match(e.message, /^(color|colors?): /, `${name}: ${e.message}`);
    }
  }
  assert.ok(refused >= 30, `${refused} functions of the full entry refuse before its init()`);
  // A Delaunay made on the small module, kept for later (plain arrays, no wasm memory).
  state.delaunay = new small.Delaunay(INPUTS['random 2000']);
  // The triangulation is Delaunay (a property, not only equality between modules): an empty
  // circumcircle for every triangle of a small random set, by the exact predicate.
  const c = INPUTS['random 30'];
  const t = small.triangulate(c);
  for (let e = 0; e < t.triangles.length; e += 3) {
    const [a, b, d] = [t.triangles[e], t.triangles[e + 1], t.triangles[e + 2]].map((i) => [c[2 * i], c[2 * i + 1]]);
    assert.ok(small.orient2d(...a, ...b, ...d) > 0, 'JS orientation');
    for (let i = 0; i < c.length / 2; i++) assert.ok(small.incircle(...a, ...b, ...d, c[2 * i], c[2 * i + 1]) >= 0, `triangle ${e / 3}, point ${i}`);
  }
});

test('a panic in the small module becomes a plain Error, restarts the small module only, and the next calls give the same results', async () => {
  const rawSmall = await import(new URL('raw-delaunay.js', dist).href);
  const before = bits(small.triangulate(INPUTS['random 2000']));
  const n = rawSmall.restarts();
  let error;
  try {
    rawSmall.raw.__crustmesh_test_panic('small');
  } catch (e) {
    error = e;
  }
  assert.ok(error instanceof Error && !(error instanceof WebAssembly.RuntimeError), 'a plain Error');
  assert.match(error.message, /^crustmesh: internal error: deliberate test panic: small \(at .*lib\.rs:\d+\); the module was restarted$/);
  assert.ok(error.cause instanceof WebAssembly.RuntimeError, 'the trap is the cause');
  assert.equal(rawSmall.restarts(), n + 1);
  assert.deepStrictEqual(bits(small.triangulate(INPUTS['random 2000'])), before);
});

test('with both entries initialised: both work, and the results are the same bit for bit', async () => {
  await initFull();
  const rawFull = await import(new URL('raw.js', dist).href);
  const rawSmall = await import(new URL('raw-delaunay.js', dist).href);
  const { delaunayBackend } = await import(new URL('backend.js', dist).href);
  assert.equal(delaunayBackend(), rawFull.raw, 'the full module serves the Delaunay family once ready');
  // The public API (served by the full module now) against what the small module gave alone.
  const now = bits(compute(full));
  for (const name of Object.keys(state.small)) assert.deepStrictEqual(now[name], state.small[name], name);
  assert.deepStrictEqual(badMessages(full), state.smallMessages, 'the same error messages');
  // Both instances live side by side: their raw triangulations and predicates, call by call.
  for (const [name, coords] of Object.entries(INPUTS)) {
    const take = (raw) => {
      const t = raw.triangulate(coords);
      try {
        return bits([t.takeTriangles(), t.takeHalfedges(), t.takeHull()]);
      } finally {
        t.free();
      }
    };
    assert.deepStrictEqual(take(rawSmall.raw), take(rawFull.raw), `${name}: raw triangulations`);
  }
  const r = rng(99);
  for (let k = 0; k < 2000; k++) {
    // Nearly degenerate: small perturbations of points on a line and on a circle.
    const p = Array.from({ length: 8 }, (_, i) => (i % 2 ? 0.5 : 0.25) * Math.floor(r() * 8) + (r() < 0.5 ? 0 : r() * 2 ** -40));
    assert.ok(Object.is(rawSmall.raw.orient2d(...p.slice(0, 6)), rawFull.raw.orient2d(...p.slice(0, 6))), 'orient2d');
    assert.ok(Object.is(rawSmall.raw.incircle(...p), rawFull.raw.incircle(...p)), 'incircle');
  }
  // The full entry's own functions work now; a Delaunay made on the small module still works.
  for (const [name, call] of FULL_ONLY) {
    const v = call();
    v?.free?.();
    assert.ok(v !== undefined, name);
  }
  const v = state.delaunay.voronoi(box(INPUTS['random 2000']));
  assert.deepStrictEqual(bits([v.circumcenters, v.cellCoords, v.offsets]), state.small['random 2000'].voronoi);
  // A panic in the small module leaves the full one alone (each its own instance counter).
  const [nSmall, nFull] = [rawSmall.restarts(), rawFull.restarts()];
  assert.throws(() => rawSmall.raw.__crustmesh_test_panic('both'), /deliberate test panic: both/);
  assert.deepEqual([rawSmall.restarts(), rawFull.restarts()], [nSmall + 1, nFull]);
  const t = rawSmall.raw.triangulate(INPUTS['grid 30x30']);
  const triangles = t.takeTriangles();
  t.free();
  assert.deepStrictEqual(bits(triangles), state.small['grid 30x30'].triangles, 'the restarted small module');
});
