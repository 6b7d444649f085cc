// Golden hashes of the npm package: every exported function, run on a fixed, seeded corpus of small
// inputs through the packed package, each result hashed (FNV-1a 64 over a canonical serialization)
// and compared with tests/fixtures/golden-npm.json (name -> hash). Any change of any result (a
// coordinate's last bit, an order, a field, an error message) shows as a differing name; the test
// lists every differing, missing and new name.
//
// The canonical serialization: a tag per type; numbers by their float64 bits (every NaN as one
// NaN); typed arrays by their type name and element bytes; arrays element by element; plain
// objects by their keys sorted (keys whose value is undefined are left out). Error cases are named
// `error:...` and hash the message.
//
// CRUSTMESH_BLESS=1 rewrites the JSON (`CRUSTMESH_BLESS=1 bash scripts/test-js.sh
// tests/golden.test.mjs`); CRUSTMESH_GOLDEN_DUMP=dir writes the canonical JSON-ish text of each
// case into dir, to diff two runs where a hash differs.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import init, * as cm from 'crustmesh';

await init();

const repo = process.env.CRUSTMESH_REPO ?? join(dirname(fileURLToPath(import.meta.url)), '..');
const GOLDEN = join(repo, 'tests/fixtures/golden-npm.json');

// ---------------------------------------------------------------------------------------------
// FNV-1a 64 over bytes, in four 16-bit limbs (no BigInt in the loop).

class Fnv {
  constructor() {
    // 0xcbf29ce484222325
    this.h = [0x2325, 0x8422, 0x9ce4, 0xcbf2];
  }

  byte(b) {
    const h = this.h;
    h[0] ^= b & 0xff;
    // times the prime 0x100000001b3 = 2^40 + 0x1b3
    let r0 = h[0] * 0x1b3;
    let r1 = h[1] * 0x1b3;
    let r2 = h[2] * 0x1b3 + h[0] * 0x100;
    let r3 = h[3] * 0x1b3 + h[1] * 0x100;
    r1 += r0 >>> 16;
    r2 += r1 >>> 16;
    r3 += r2 >>> 16;
    h[0] = r0 & 0xffff;
    h[1] = r1 & 0xffff;
    h[2] = r2 & 0xffff;
    h[3] = r3 & 0xffff;
  }

  bytes(u8) {
    for (let i = 0; i < u8.length; i++) this.byte(u8[i]);
  }

  text(s) {
    this.bytes(new TextEncoder().encode(s));
  }

  hex() {
    return this.h.slice().reverse().map((x) => x.toString(16).padStart(4, '0')).join('');
  }
}

const f64 = new DataView(new ArrayBuffer(8));

function number(h, x) {
  if (x !== x) {
    h.text('#NaN');
    return;
  }
  f64.setFloat64(0, x, true);
  h.text('#');
  h.bytes(new Uint8Array(f64.buffer));
}

/** Feeds a canonical serialization of `v` to `h` (and, when `dump` is an array, a readable text). */
function canon(h, v, dump) {
  const out = (s) => dump?.push(s);
  if (v === null) {
    h.text('N');
    out('null');
  } else if (v === undefined) {
    h.text('U');
    out('undefined');
  } else if (typeof v === 'boolean') {
    h.text(v ? 'T' : 'F');
    out(String(v));
  } else if (typeof v === 'number') {
    number(h, v);
    out(Object.is(v, -0) ? '-0' : String(v));
  } else if (typeof v === 'string') {
    h.text(`s${v.length}:`);
    h.text(v);
    out(JSON.stringify(v));
  } else if (typeof v === 'bigint') {
    h.text(`b${v}`);
    out(`${v}n`);
  } else if (ArrayBuffer.isView(v)) {
    const name = v.constructor.name;
    h.text(`A${name}:${v.length}:`);
    let data = v;
    if (v instanceof Float64Array || v instanceof Float32Array) {
      // One NaN: arithmetic NaNs' sign and payload are not specified by WebAssembly.
      if (v.some((x) => x !== x)) data = v.map((x) => (x !== x ? NaN : x));
    }
    h.bytes(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
    out(`${name}[${Array.from(v, (x) => (Object.is(x, -0) ? '-0' : String(x))).join(',')}]`);
  } else if (Array.isArray(v)) {
    h.text(`a${v.length}[`);
    out('[');
    v.forEach((x, i) => {
      if (i) out(',');
      canon(h, x, dump);
    });
    h.text(']');
    out(']');
  } else if (typeof v === 'object') {
    const keys = Object.keys(v).filter((k) => v[k] !== undefined).sort();
    h.text(`o${keys.length}{`);
    out('{');
    keys.forEach((k, i) => {
      if (i) out(',');
      h.text(`k${k.length}:${k}=`);
      out(`${JSON.stringify(k)}:`);
      canon(h, v[k], dump);
    });
    h.text('}');
    out('}');
  } else {
    throw new Error(`golden: cannot hash a ${typeof v}`);
  }
}

const cases = new Map();
const dumpDir = process.env.CRUSTMESH_GOLDEN_DUMP;
const surprises = [];

function put(name, value) {
  assert.ok(!cases.has(name), `duplicate case name ${name}`);
  const h = new Fnv();
  const dump = dumpDir ? [] : undefined;
  canon(h, value, dump);
  cases.set(name, h.hex());
  if (dumpDir) {
    mkdirSync(dumpDir, { recursive: true });
    writeFileSync(join(dumpDir, name.replaceAll('/', '__')), dump.join(''));
  }
}

/** A case: the value `f` returns; an unexpected throw is hashed too (so it shows as a change). */
function run(name, f) {
  let value;
  try {
    value = f();
  } catch (e) {
    surprises.push(`${name}: unexpected error: ${e?.message ?? e}`);
    value = { unexpectedError: String(e?.message ?? e) };
  }
  put(name, value);
}

/** An error case, `error:name`: the message of what `f` throws. */
function err(name, f) {
  let value;
  try {
    const r = f();
    surprises.push(`error:${name}: unexpected success`);
    value = { unexpectedSuccess: r === undefined ? 'undefined' : typeof r };
  } catch (e) {
    value = e instanceof Error ? e.message : `thrown non-Error: ${String(e)}`;
  }
  put(`error:${name}`, value);
}

// ---------------------------------------------------------------------------------------------
// The corpus.

/** xorshift32: the corpus's own reproducible stream, uniform in [0, 1). */
function stream(seed) {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s / 4294967296;
  };
}

function randomPoints(next, n, dim, lo, hi) {
  const out = new Float64Array(n * dim);
  for (let i = 0; i < out.length; i++) out[i] = lo + (hi - lo) * next();
  return out;
}

function pointSets() {
  const next = stream(0x9e3779b9);
  const random = randomPoints(next, 60, 2, 0, 10);
  const grid = Float64Array.from({ length: 72 }, (_, k) => (k % 2 === 0 ? (k / 2) % 6 : Math.floor(k / 12)));
  const circle = new Float64Array(48);
  for (let i = 0; i < 24; i++) {
    const t = (2 * Math.PI * i) / 24;
    circle[2 * i] = 3 * Math.cos(t);
    circle[2 * i + 1] = 3 * Math.sin(t);
  }
  const lattice = Float64Array.of(5, 0, 4, 3, 3, 4, 0, 5, -3, 4, -4, 3, -5, 0, -4, -3, -3, -4, 0, -5, 3, -4, 4, -3, 0, 0);
  const collinear = Float64Array.from({ length: 16 }, (_, k) => (k % 2 === 0 ? (k / 2) * 0.5 : ((k - 1) / 2) * 0.25 + 1));
  const dupes = [...randomPoints(next, 12, 2, -1, 1)];
  dupes.push(...dupes.slice(0, 8), 0, 0, 0, 0);
  const tiny = [0, 0, 1, 0, 0, 1];
  for (let k = 1; k <= 10; k++) tiny.push(0.25 + k * Number.EPSILON, 0.25 - k * Number.EPSILON * 0.5);
  return {
    random60: random,
    grid6x6: grid,
    circle24: circle,
    'lattice-circle': lattice,
    collinear,
    duplicates: Float64Array.from(dupes),
    'ulp-cluster': Float64Array.from(tiny),
    'plain-array': [0, 0, 4, 0, 4, 3, 0, 3, 2, 1.5, 1, 2],
    'one-point': [1, 2],
    empty: [],
  };
}

const SQUARE = { vertices: [0, 0, 1, 0, 1, 1, 0, 1], segments: [0, 1, 1, 2, 2, 3, 3, 0] };
const LSHAPE = { vertices: [0, 0, 2, 0, 2, 1, 1, 1, 1, 2, 0, 2], segments: [0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 0] };

function holed() {
  const vertices = [0, 0, 2, 0, 2, 2, 0, 2];
  const segments = [0, 1, 1, 2, 2, 3, 3, 0];
  for (let k = 0; k < 8; k++) {
    const t = (2 * Math.PI * k) / 8;
    vertices.push(1 + 0.4 * Math.cos(t), 1 + 0.4 * Math.sin(t));
    segments.push(4 + k, 4 + ((k + 1) % 8));
  }
  return { vertices: Float64Array.from(vertices), segments: Uint32Array.from(segments), holes: [1, 1] };
}

function wedgeRegions() {
  const a = (15 * Math.PI) / 180;
  return {
    vertices: [0, 0, 3, 0, 3 * Math.cos(a), 3 * Math.sin(a), 1.5, 0.05, 2.5, 0.1],
    segments: [0, 1, 1, 2, 2, 0, 3, 4],
    regions: [2, 0.2, 7, 0.05],
  };
}

function disk(n = 24) {
  const vertices = [];
  const segments = [];
  for (let k = 0; k < n; k++) {
    const t = (2 * Math.PI * k) / n;
    vertices.push(Math.cos(t), Math.sin(t));
    segments.push(k, (k + 1) % n);
  }
  return { vertices, segments };
}

function domains() {
  return { square: SQUARE, 'l-shape': LSHAPE, holed: holed(), 'wedge-regions': wedgeRegions() };
}

/** The unit cube's surface, outward. */
function box(a = 1) {
  const vertices = [];
  for (let i = 0; i < 8; i++) vertices.push((i & 1) * a, ((i >> 1) & 1) * a, ((i >> 2) & 1) * a);
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  return { vertices: Float64Array.from(vertices), triangles: Uint32Array.from(quads.flatMap((q) => [q[0], q[1], q[2], q[0], q[2], q[3]])) };
}

function octahedron(r = 1) {
  const vertices = [r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r];
  const triangles = [0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5];
  return { vertices: Float64Array.from(vertices), triangles: Uint32Array.from(triangles) };
}

function icosahedron(r = 1) {
  const t = (1 + Math.sqrt(5)) / 2;
  const V = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]];
  const F = [0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1];
  const vertices = V.flatMap((p) => {
    const s = r / Math.hypot(p[0], p[1], p[2]);
    return [p[0] * s, p[1] * s, p[2] * s];
  });
  return { vertices: Float64Array.from(vertices), triangles: Uint32Array.from(F) };
}

/** A triangulation's arrays (the coords are the input). */
const tri = (t) => ({ triangles: t.triangles, halfedges: t.halfedges, hull: t.hull });

// ---------------------------------------------------------------------------------------------
// The sections.

function predicates() {
  const next = stream(7);
  const pool = [];
  for (let i = 0; i < 40; i++) pool.push([4 * next() - 2, 4 * next() - 2]);
  for (let i = 0; i < 16; i++) pool.push([i % 4, Math.floor(i / 4)]);
  pool.push([5, 0], [4, 3], [3, 4], [0, 5], [-3, -4], [-5, 0], [0, -5], [4, -3]);
  const ulp = Number.EPSILON / 2;
  for (let i = 0; i < 12; i++) pool.push([0.5 + (i % 4) * ulp, 0.5 + Math.floor(i / 4) * ulp]);
  pool.push([12, 12], [24, 24], [1e-30, 1e-30], [1e30, 1e30]);
  const pick = () => pool[Math.floor(next() * pool.length)];
  const o = [];
  const ic = [];
  const cc = [];
  for (let k = 0; k < 400; k++) {
    const [a, b, c, d] = [pick(), pick(), pick(), pick()];
    o.push(Math.sign(cm.orient2d(...a, ...b, ...c)));
    ic.push(Math.sign(cm.incircle(...a, ...b, ...c, ...d)));
    if (k < 150) cc.push(cm.circumcircle(...a, ...b, ...c));
  }
  const near = [];
  for (let i = 0; i < 16; i++) {
    for (let j = 0; j < 16; j++) {
      near.push(Math.sign(cm.orient2d(0.5 + i * ulp, 0.5 + j * ulp, 12, 12, 24, 24)));
      near.push(Math.sign(cm.incircle(0, 0, 1, 0, 0, 1, 1 + i * ulp, 1 - j * ulp)));
    }
  }
  put('predicates/orient2d', o);
  put('predicates/incircle', ic);
  put('predicates/circumcircle', cc);
  put('predicates/near-degenerate', near);
  put('predicates/magnitudes', [cm.orient2d(0, 0, 1, 0, 0, 1), cm.incircle(0, 0, 1, 0, 0, 1, 0.2, 0.2), cm.orient2d(0, 0, 1, 1, 2, 2)]);
}

function delaunay() {
  for (const [name, coords] of Object.entries(pointSets())) {
    run(`triangulate/${name}`, () => tri(cm.triangulate(coords)));
    run(`Delaunator/${name}`, () => {
      const d = new cm.Delaunator(Float64Array.from(coords));
      return { ...tri(d), trianglesLen: d.trianglesLen };
    });
    run(`Delaunay/${name}`, () => {
      const d = new cm.Delaunay(coords);
      const n = d.points.length / 2;
      const neighbors = Array.from({ length: n }, (_, i) => Array.from(d.neighbors(i)));
      const probes = [[0.3, 0.3], [5, 5], [-3, 2], [9.9, 0.1], [NaN, 1]];
      const find = probes.flatMap(([x, y]) => [d.find(x, y), d.find(x, y, n - 1)]);
      return {
        ...tri(d),
        points: d.points,
        inedges: d.inedges,
        neighbors,
        find,
        render: d.render(),
        renderPoints: d.renderPoints(),
        renderPoints5: d.renderPoints(undefined, 5),
        renderHull: d.renderHull(),
        renderTriangle0: d.triangles.length ? d.renderTriangle(0) : null,
        hullPolygon: d.hullPolygon(),
        trianglePolygons: Array.from(d.trianglePolygons()),
      };
    });
    run(`Voronoi/${name}`, () => {
      const d = new cm.Delaunay(coords);
      const v = d.voronoi([-1, -1, 11, 11]);
      const n = d.points.length / 2;
      return {
        circumcenters: v.circumcenters,
        cellCoords: v.cellCoords,
        offsets: v.offsets,
        box: [v.xmin, v.ymin, v.xmax, v.ymax],
        cellPolygons: Array.from(v.cellPolygons(), (c) => ({ index: c.index, ring: Array.from(c) })),
        cellPolygon: [v.cellPolygon(0), v.cellPolygon(-1), v.cellPolygon(n)],
        renderCell0: n ? v.renderCell(0) : null,
        render: v.render(),
        renderBounds: v.renderBounds(),
        contains: Array.from({ length: Math.min(n, 12) }, (_, i) => [v.contains(i, 5, 5), v.contains(i, d.points[2 * i], d.points[2 * i + 1])]),
      };
    });
  }
  run('Delaunator/from', () => tri(cm.Delaunator.from([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.4]])));
  run('Delaunator/from/accessors', () => tri(cm.Delaunator.from([{ x: 0, y: 0 }, { x: 2, y: 0 }, { x: 1, y: 3 }, { x: 1, y: 1 }], (p) => p.x, (p) => p.y)));
  run('Delaunator/update', () => {
    const coords = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5);
    const d = new cm.Delaunator(coords);
    coords[8] = 0.9;
    coords[9] = 0.2;
    d.update();
    return tri(d);
  });
  run('Delaunay/from/update', () => {
    const d = cm.Delaunay.from([[0, 0], [3, 0], [3, 2], [0, 2], [1, 1]]);
    const before = tri(d);
    d.points[8] = 2.5;
    d.update();
    const v = d.voronoi();
    const v2 = d.voronoi([0, 0, 3, 2]);
    d.points[9] = 1.5;
    v2.update();
    return { before, after: tri(d), inedges: d.inedges, voronoiDefault: v.cellCoords, updated: v2.cellCoords, trianglePolygon: d.trianglePolygon(1) };
  });
  run('Path/Polygon', () => {
    const p = new cm.Path();
    p.moveTo(0, 0);
    p.lineTo(1, 2);
    p.arc(3, 3, 1);
    p.rect(1, 1, 2, 3);
    p.closePath();
    const q = new cm.Polygon();
    q.moveTo(0, 0);
    q.lineTo(1, 0);
    q.lineTo(0, 1);
    q.closePath();
    return { path: p.value(), empty: new cm.Path().value(), polygon: q.value(), emptyPolygon: new cm.Polygon().value() };
  });
}

function curves() {
  return {
    ellipse: cm.parametricCurve({ kind: 'ellipse', a: 2, b: 1 }, 60),
    superellipse: cm.parametricCurve({ kind: 'superellipse', a: 1.5, b: 1, p: 4 }, 70),
    rose: cm.parametricCurve({ kind: 'rose', a: 0.4, k: 5 }, 120),
    spiral: cm.parametricCurve({ kind: 'spiralBand', turns: 1.5, width: 0.3 }, 160),
    neck: cm.parametricCurve({ kind: 'neck', neck: 0.3 }, 100),
    'two-curves': [
      cm.parametricCurve({ kind: 'ellipse', a: 1, b: 1 }, 40),
      { points: Float64Array.from({ length: 40 }, (_, k) => (k % 2 === 0 ? 3 + 0.1 * (k / 2) : Math.sin(0.3 * ((k - 1) / 2)))), closed: false },
    ],
  };
}

function reconstruction() {
  const sets = { ...pointSets() };
  for (const [name, c] of Object.entries(curves())) {
    const list = Array.isArray(c) ? c : [c];
    sets[`curve-${name}`] = Float64Array.from(list.flatMap((x) => [...x.points]));
    put(`parametricCurve/${name}`, list);
  }
  run('parametricCurve/default-n', () => cm.parametricCurve({ kind: 'rose', a: 0.3, k: 3 }));
  const strip = (r) => {
    const out = { ...r };
    if (out.delaunay) out.delaunay = tri(out.delaunay);
    if (out.stages) out.stages = { ...out.stages, combined: { ...tri(out.stages.combined), coords: out.stages.combined.coords } };
    return out;
  };
  for (const [name, coords] of Object.entries(sets)) {
    run(`crust/${name}`, () => cm.crust(coords));
    run(`crust/${name}/stages`, () => strip(cm.crust(coords, { stages: true })));
    run(`crust/${name}/delaunay`, () => strip(cm.crust(coords, { delaunay: true })));
    run(`crust/${name}/stages+delaunay`, () => strip(cm.crust(coords, { stages: true, delaunay: true })));
    run(`nnCrust/${name}`, () => cm.nnCrust(coords));
  }
  const probes = Float64Array.from({ length: 50 }, (_, k) => (k % 2 === 0 ? ((k / 2) % 5) * 0.5 - 1 : Math.floor(k / 10) * 0.4 - 0.8));
  for (const [name, c] of Object.entries(curves())) {
    run(`medialAxis/${name}`, () => cm.medialAxis(c));
    run(`lfs/${name}`, () => cm.lfs(c));
    run(`lfs/${name}/points`, () => cm.lfs(c, probes));
    for (const [eps, opts] of [[0.5, undefined], [0.25, {}], [0.4, { minSpacing: 0.05, safety: 0.9 }]]) {
      const tag = `${eps}-${JSON.stringify(opts ?? null)}`;
      run(`epsilonSample/${name}/${tag}`, () => {
        const s = cm.epsilonSample(c, eps, opts);
        return { ...s, samplingEpsilon: cm.samplingEpsilon(s.points, c) };
      });
    }
    run(`FeatureSize/${name}`, () => {
      const f = new cm.FeatureSize(c);
      try {
        const s = f.sample(0.3);
        return { at: f.at(probes), atVertices: f.atVertices(), sample: s, samplingEpsilon: f.samplingEpsilon(s.points), medialAxis: f.medialAxis() };
      } finally {
        f.free();
      }
    });
  }
  const next = stream(17);
  const drawn = [];
  for (let i = 0; i < 80; i++) {
    const t = (2 * Math.PI * i) / 80;
    const r = 1 + 0.03 * (next() - 0.5);
    drawn.push(r * Math.cos(t), r * Math.sin(t));
  }
  for (const o of [{}, { closed: false, passes: 0, n: 30 }, { closed: true, passes: 5, n: 64 }, { n: 50 }]) {
    run(`freehandCurve/${JSON.stringify(o)}`, () => cm.freehandCurve(drawn, o));
  }
  run('freehandCurve/no-options', () => cm.freehandCurve(Float64Array.from(drawn)));
}

function refineOptions() {
  return {
    default: undefined,
    a30: { minAngle: 30 },
    a33: { minAngle: 33 },
    'a0-area': { minAngle: 0, maxArea: 0.02 },
    'a25-area': { minAngle: 25, maxArea: 0.05 },
    circumcenters: { minAngle: 30, offCenters: false },
    circle: { minAngle: 30, encroachment: 'circle' },
    lens: { minAngle: 30, encroachment: 'lens' },
    'worst-first': { minAngle: 30, order: 'worstFirst' },
    'shortest-edge': { minAngle: 28, order: 'shortestEdge', offCenters: false },
    size: { size: (x, y) => 0.002 + 0.05 * (x * x + y * y) },
    budget: { minAngle: 33, maxSteiner: 7 },
  };
}

function meshing() {
  for (const [dname, pslg] of Object.entries(domains())) {
    run(`constrained/${dname}`, () => cm.constrained(pslg));
    run(`conforming/${dname}`, () => cm.conforming(pslg));
    run(`conforming/${dname}/budget3`, () => cm.conforming(pslg, { maxSteiner: 3 }));
    for (const [oname, o] of Object.entries(refineOptions())) {
      run(`refine/${dname}/${oname}`, () => {
        const m = cm.refine(pslg, o);
        return { mesh: m, quality: cm.quality(m) };
      });
    }
  }
  for (const [dname, pslg] of [['holed', holed()], ['wedge-regions', wedgeRegions()], ['l-shape', LSHAPE]]) {
    for (const [oname, o] of [['a30', { minAngle: 30 }], ['cc-circle', { minAngle: 25, offCenters: false, encroachment: 'circle' }]]) {
      run(`Refiner/${dname}/${oname}`, () => {
        const r = new cm.Refiner(pslg, o);
        try {
          const events = [];
          const counts = [];
          let midway = null;
          while (!r.done) {
            events.push(r.step());
            counts.push(r.steinerPoints);
            if (events.length === 10) midway = r.mesh();
            assert.ok(events.length < 100000, 'the refiner ends');
          }
          events.push(r.step());
          return { events, counts, midway, final: r.mesh() };
        } finally {
          r.free();
        }
      });
    }
  }
  run('Refiner/holed/run', () => {
    const r = new cm.Refiner(holed(), { maxArea: 0.05 });
    const first = r.run(5);
    const last = r.run();
    const out = { first, last, done: r.done, steinerPoints: r.steinerPoints, mesh: r.mesh() };
    r.free();
    return out;
  });
  const outer = [0, 0, 4, 0, 4, 3, 2, 4, 0, 3];
  const holes2 = [...outer, 1, 1, 1, 2, 2, 2, 2, 1, 2.5, 1, 3.5, 1, 3, 2];
  run('triangulatePolygon/house-two-holes', () => cm.triangulatePolygon(holes2, [5, 9]));
  run('triangulatePolygon/house', () => cm.triangulatePolygon(Float64Array.from(outer)));
  run('triangulatePolygon/typed-holes', () => cm.triangulatePolygon(Float64Array.from(holes2), Uint32Array.of(5, 9)));
}

function smoothing() {
  const base = cm.refine(holed(), { maxArea: 0.03 });
  const wedge = cm.refine(wedgeRegions());
  const sets = {
    default5: { iterations: 5 },
    'slide-uniform': { iterations: 4, boundary: 'slide', density: 'uniform' },
    'free-angles': { iterations: 3, keepAngleRange: false, tolerance: 0 },
    converge: { iterations: 60, tolerance: 1e-3 },
    fixed: { iterations: 2, boundary: 'fixed', density: 'meshSize', collinearTolerance: 1e-10, timeLimit: 0 },
  };
  for (const [mname, mesh] of [['holed', base], ['wedge-regions', wedge]]) {
    for (const [oname, o] of Object.entries(sets)) {
      run(`lloyd/${mname}/${oname}`, () => cm.lloyd(mesh, o));
      run(`odt/${mname}/${oname}`, () => cm.odt(mesh, o));
    }
    run(`lloyd/${mname}/no-options`, () => cm.lloyd(mesh));
    run(`cvtCells/${mname}/default`, () => cm.cvtCells(mesh));
    run(`cvtCells/${mname}/uniform`, () => cm.cvtCells(mesh, 'uniform'));
    run(`cvtCells/${mname}/meshSize`, () => cm.cvtCells(mesh, 'meshSize'));
    run(`quality/${mname}`, () => cm.quality(mesh));
    run(`quality/${mname}/target-number`, () => cm.quality(mesh, 0.02));
    run(`quality/${mname}/target-function`, () => cm.quality(mesh, (x, y) => 0.01 + 0.01 * x + 0.001 * y));
  }
  const bare = { vertices: [...base.vertices], triangles: [...base.triangles] };
  run('lloyd/plain-arrays', () => cm.lloyd(bare, { iterations: 3 }));
  run('lloyd/arrays-with-segments', () => cm.lloyd({ vertices: base.vertices, triangles: base.triangles, segments: base.segments }, { iterations: 3, boundary: 'slide' }));
  run('quality/plain-arrays', () => cm.quality(bare));
  for (const [name, pslg, o] of [
    ['l-shape/lloyd', LSHAPE, { rounds: 2, steps: 3, refine: { maxArea: 0.05 } }],
    ['holed/odt', holed(), { smoothing: 'odt', rounds: 2, steps: 4, refine: { minAngle: 28 } }],
    ['square/default', SQUARE, { refine: { maxArea: 0.02 } }],
    ['wedge/smooth-options', wedgeRegions(), { smoothing: 'lloyd', rounds: 3, steps: 2, smooth: { boundary: 'slide', density: 'uniform' } }],
    ['square/no-options', SQUARE, undefined],
  ]) {
    run(`optimize/${name}`, () => cm.optimize(pslg, o));
  }
}

function structured() {
  const tri3 = { vertices: [0, 0, 2, 0, 0.7, 1.5], segments: [0, 1, 1, 2, 2, 0] };
  const shapes = [['square', SQUARE, 0.15], ['l-shape', LSHAPE, 0.2], ['holed', holed(), 0.25], ['disk', disk(), 0.2], ['triangle', tri3, 0.2]];
  for (const [sname, shape, size] of shapes) {
    for (const kind of ['grid', 'deformed', 'advancingFront', 'quadtree']) {
      if (kind === 'deformed' && (sname === 'l-shape' || sname === 'holed')) continue; // errors, below
      run(`structuredMesh/${sname}/${kind}`, () => cm.structuredMesh(shape, kind, { size }));
    }
    run(`structuredMesh/${sname}/grid/auto`, () => cm.structuredMesh(shape, 'grid'));
    run(`advancingFront/${sname}`, () => cm.advancingFront(shape, { size }));
    run(`quadtreeCells/${sname}`, () => cm.quadtreeCells(shape, { size, maxTriangles: 100000 }));
  }
}

function fem() {
  const { PI, sin, cos } = Math;
  const exact = (x, y) => sin(PI * x) * sin(PI * y) + x * y;
  const rhs = (x, y) => 2 * PI * PI * sin(PI * x) * sin(PI * y);
  const square = cm.refine(SQUARE, { maxArea: 0.01 });
  const hole = cm.refine(holed(), { maxArea: 0.05 });
  for (const [mname, mesh] of [['square', square], ['holed', hole]]) {
    for (const [oname, o] of [
      ['default', undefined],
      ['jacobi', { preconditioner: 'jacobi' }],
      ['none', { preconditioner: 'none', lanczosSteps: 30 }],
      ['ic-relax0', { preconditioner: 'incompleteCholesky', relaxation: 0, lanczosSteps: 0, tolerance: 1e-6 }],
      ['capped', { maxIterations: 3, lanczosTolerance: 0 }],
    ]) {
      run(`solvePoisson/${mname}/${oname}`, () => cm.solvePoisson(mesh, { f: rhs, g: exact, exact }, o));
    }
    run(`solvePoisson/${mname}/constants`, () => cm.solvePoisson(mesh, { f: 1, g: 0 }));
    run(`solvePoisson/${mname}/linear`, () => cm.solvePoisson(mesh, { f: 0, g: (x, y) => 2 * x - y, exact: (x, y) => 2 * x - y + cos(0) - 1 }));
  }
  run('solvePoisson/plain-arrays', () => cm.solvePoisson({ vertices: [...square.vertices], triangles: [...square.triangles] }, { f: 1, g: (x) => x }));
}

function space() {
  const next = stream(0x12345678);
  const sets = {
    random120: randomPoints(next, 120, 3, -1, 1),
    grid4: Float64Array.from({ length: 192 }, (_, k) => {
      const i = Math.floor(k / 3);
      return [i % 4, Math.floor(i / 4) % 4, Math.floor(i / 16)][k % 3];
    }),
    coplanar: Float64Array.from({ length: 30 }, (_, k) => {
      const i = Math.floor(k / 3);
      return [i * 0.3, i * i * 0.1, 0][k % 3];
    }),
    sphere: cm.surfaceSamples({ kind: 'sphere', radius: 1 }, 150, 1),
    empty: [],
  };
  for (const [name, coords] of Object.entries(sets)) {
    run(`delaunay3d/${name}`, () => cm.delaunay3d(coords));
    run(`poles/${name}`, () => cm.poles(coords));
  }
  const samples = {
    sphere: cm.surfaceSamples({ kind: 'sphere', radius: 1.5 }, 200, 3),
    ellipsoid: cm.surfaceSamples({ kind: 'ellipsoid', a: 2, b: 1, c: 0.7 }, 250, 4),
    torus: cm.surfaceSamples({ kind: 'torus', major: 2, minor: 0.7 }, 400, 5),
  };
  for (const [sname, coords] of Object.entries(samples)) {
    put(`surfaceSamples/${sname}`, coords);
    for (const [oname, o] of [['default', undefined], ['stages', { stages: true }], ['loose', { normalAngle: 1.6, closeHoles: 0, sharpAngle: 6, stages: true }]]) {
      run(`crust3d/${sname}/${oname}`, () => cm.crust3d(coords, o));
    }
    for (const [oname, o] of [['default', undefined], ['stages', { stages: true }], ['wide', { theta: 0.6, closeHoles: 8, stages: true }]]) {
      run(`cocone/${sname}/${oname}`, () => cm.cocone(coords, o));
    }
  }
  run('surfaceSamples/sphere/default-seed', () => cm.surfaceSamples({ kind: 'sphere', radius: 1 }, 60));

  const ico = icosahedron(1);
  for (const format of ['off', 'ply', 'obj']) {
    run(`writeSurface/${format}`, () => cm.writeSurface(ico, format));
    run(`readSurface/${format}`, () => cm.readSurface(cm.writeSurface(ico, format), format));
    run(`readSurface/${format}/bytes`, () => cm.readSurface(new TextEncoder().encode(cm.writeSurface(ico, format)), format));
  }
  run('writeSurface/point-cloud', () => cm.writeSurface({ vertices: [0, 0, 0, 1, 2, 3] }, 'off'));
  run('writeSurface/plain-triangles', () => cm.writeSurface({ vertices: [...ico.vertices], triangles: [...ico.triangles] }, 'obj'));
  run('readSurface/xyz', () => cm.readSurface('0 0 0\n1 2 3 # c\n\n-1.5e2 4 5 0.1 0.2 0.3\n', 'xyz'));
  run('readSurface/off-quad', () => cm.readSurface('OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 2 1\n', 'off'));
  run('readSurface/obj-slashes', () => cm.readSurface('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1/1 3/1 4/1\nf -4 -1 -3\n', 'obj'));
  run('readSurface/ply-binary', () => {
    const header = 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n';
    const body = new DataView(new ArrayBuffer(9 * 4 + 1 + 12));
    [0, 0, 0, 1, 0, 0, 0, 1.5, 0.25].forEach((v, i) => body.setFloat32(4 * i, v, true));
    body.setUint8(36, 3);
    [0, 1, 2].forEach((v, i) => body.setInt32(37 + 4 * i, v, true));
    const h = new TextEncoder().encode(header);
    const bytes = new Uint8Array(h.length + body.byteLength);
    bytes.set(h);
    bytes.set(new Uint8Array(body.buffer), h.length);
    return cm.readSurface(bytes, 'ply');
  });
}

function files() {
  const m = cm.refine(wedgeRegions());
  for (const format of ['node', 'ele', 'poly']) run(`writeTriangle/refined/${format}`, () => cm.writeTriangle(m, format));
  const h = holed();
  run('writeTriangle/pslg/poly', () => cm.writeTriangle(h, 'poly'));
  run('writeTriangle/plain/node', () => cm.writeTriangle({ vertices: [0, 0, 1.5, 2, -3, 1e-7] }, 'node'));
  run('readTriangle/poly', () => cm.readTriangle(cm.writeTriangle(h, 'poly'), 'poly'));
  run('readTriangle/node', () => cm.readTriangle(cm.writeTriangle(m, 'node'), 'node'));
  run('readTriangle/node-attributes', () => cm.readTriangle('4 2 1 1\n1 0 0 5.5 1\n2 1 0 6.5 1\n3 1 1 7.5 0\n4 0 1 8.5 2 # comment\n', 'node'));
  run('readTriangle/poly-regions', () => cm.readTriangle('4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n1\n0 0.5 0.5\n1\n0 0.2 0.2 3 0.1\n', 'poly'));
  run('readTriangle/xy', () => cm.readTriangle('0 0\n1, 2\n# c\n3.5 -4e-3\n', 'xy'));
  const m3 = cm.mesh3d(box(1));
  for (const format of ['mesh', 'node', 'ele']) run(`writeTetMesh/box/${format}`, () => cm.writeTetMesh(m3, format));
  run('writeTetMesh/no-boundary/mesh', () => cm.writeTetMesh({ vertices: m3.vertices, tetrahedra: m3.tetrahedra }, 'mesh'));
}

function mesh3d() {
  const runs = [
    ['box/default', box(1), undefined],
    ['box/vol0.02', box(1), { maxVolume: 0.02 }],
    ['box/vol0.02-no-slivers', box(1), { maxVolume: 0.02, odtIterations: 0, perturbationRounds: 0, exudationRounds: 0 }],
    ['box/vol0.005-perturb5', box(1), { maxVolume: 0.005, odtIterations: 0, perturbationRounds: 5, exudationRounds: 0, targetAngle: 12 }],
    ['octahedron/re1.5', octahedron(1), { radiusEdge: 1.5 }],
    ['icosahedron/vol0.01', icosahedron(1), { maxVolume: 0.01, sliverAngle: 20 }],
    ['icosahedron/exude', icosahedron(1), { maxVolume: 0.01, odtIterations: 0, perturbationRounds: 0, exudationRounds: 10, exudationWeightRatio: 0.4 }],
    ['box/no-quality', box(2), { radiusEdge: Infinity, boundarySliverAngle: 0 }],
    ['box/budget', box(1), { maxSteiner: 20, maxVolume: 0.01 }],
    ['box/missing-only', box(1), { splitEncroachedSubfaces: false, mergeCoplanar: false, protectBelowDegrees: 0, encroachmentMargin: 1e-9, maxPasses: 5 }],
  ];
  for (const [name, surface, o] of runs) {
    run(`mesh3d/${name}`, () => cm.mesh3d(surface, o));
    run(`mesh3d/${name}/progress`, () => {
      const events = [];
      const m = cm.mesh3d(surface, { ...(o ?? {}), onProgress: (p) => events.push(p) });
      return { events, tetrahedra: m.tetrahedra };
    });
  }
}

function rendering() {
  put('palette', cm.palette());
  put('rgba', [cm.rgba('#fff'), cm.rgba('#123456'), cm.rgba('#12345678'), cm.rgba(0x11223344), cm.fade('#ff0000', 0.5), cm.fade(0x000000ff, 2), cm.fade('#00ff00', -1)]);
  run('Scene/small', () => {
    const s = new cm.Scene(64, 48);
    try {
      const coords = Float64Array.of(5, 5, 50, 8, 30, 40, 10, 30);
      const t = cm.triangulate(coords);
      s.setView({ scale: 1, tx: 2, ty: 1, dpr: 1 });
      s.setBackground('#ffffff');
      s.triangles('fill', coords, t.triangles, 0x88aaff80);
      s.edges('edges', coords, t, { color: '#000000', width: 1.5 });
      s.points('points', coords, { color: 0xff0000ff, radius: 2, state: 'highlight' });
      s.segments('seg', coords, [0, 2], { color: '#00aa00' });
      s.circles('circles', Float64Array.of(30, 20, 8), { color: '#0000ff' });
      s.polygons('poly', Float64Array.of(40, 30, 60, 30, 60, 45), Uint32Array.of(0, 3), { fill: '#ffcc0080', stroke: '#333333', width: 1 });
      s.polyline('line', Float64Array.of(0, 47, 20, 40, 40, 47), false, { color: '#aa00aa' });
      s.arrows('arrows', Float64Array.of(5, 40, 15, 35), { color: '#222222' });
      s.order('fill', 'edges', 'points');
      const first = s.render(true);
      const pixels1 = s.rgba();
      s.clear('points');
      s.setVisible('circles', false);
      const second = s.render();
      return { first, second, regions: s.regions(), pixels1, pixels2: s.rgba(), part: s.rgba({ x: 10, y: 10, width: 8, height: 6 }) };
    } finally {
      s.free();
    }
  });
  run('View3d/small', () => {
    const v = new cm.View3d(48, 40);
    try {
      const ico = icosahedron(1);
      const m = cm.mesh3d(octahedron(1));
      v.setBackground('#ffffff');
      const ids = [
        v.surface(ico.vertices, ico.triangles, { color: '#88aaff', wireframe: '#000000' }),
        v.points(Float64Array.of(0, 0, 0, 1, 1, 1), { color: '#ff0000', radius: 2 }),
        v.segments(Float64Array.of(0, 0, 0, 1, 0, 0), [0, 1], { color: '#00ff00' }),
        v.vectors(Float64Array.of(0, 0, 0), Float64Array.of(0, 0, 1), 0.5, { color: '#0000ff' }),
        v.tetrahedra(m.vertices, m.tetrahedra, { explode: 0.3 }),
      ];
      const fit = v.fit();
      const a = v.rgba();
      v.orbit(10, 5).zoom(1).pan(3, 2);
      v.setVisible(ids[0], false);
      return { ids, fit, a, b: v.rgba() };
    } finally {
      v.free();
    }
  });
}

function errors() {
  err('triangulate/nan', () => cm.triangulate([0, 0, 1, 0, NaN, 1]));
  err('triangulate/infinity', () => cm.triangulate([0, 0, 1, 0, 0, Infinity]));
  err('triangulate/odd-length', () => cm.triangulate([0, 0, 1]));
  err('triangulate/1e300', () => cm.triangulate([0, 0, 1, 0, 0, 1e300]));
  err('triangulate/not-a-number', () => cm.triangulate([0, 0, 1, 0, '1', 1]));
  err('Delaunator/nan', () => new cm.Delaunator(Float64Array.of(0, 0, 1, NaN)));
  err('Voronoi/bad-bounds', () => new cm.Delaunay([0, 0, 1, 0, 0, 1]).voronoi([1, 1, 0, 0]));
  err('Voronoi/short-bounds', () => new cm.Delaunay([0, 0, 1, 0, 0, 1]).voronoi([0, 0, 1]));
  err('crust/nan', () => cm.crust([0, 0, NaN, 1, 2, 2]));
  err('crust/unknown-option', () => cm.crust([0, 0, 1, 0, 0, 1], { stage: true }));
  err('nnCrust/unknown-option', () => cm.nnCrust([0, 0, 1, 0, 0, 1], { stages: true }));
  err('parametricCurve/unknown-kind', () => cm.parametricCurve({ kind: 'heart' }, 10));
  err('parametricCurve/n-negative', () => cm.parametricCurve({ kind: 'ellipse', a: 1, b: 1 }, -1));
  err('parametricCurve/missing-field', () => cm.parametricCurve({ kind: 'ellipse', a: 1 }, 10));
  err('freehandCurve/unknown-option', () => cm.freehandCurve([0, 0, 1, 1, 2, 0], { smooth: 2 }));
  err('freehandCurve/too-few', () => cm.freehandCurve([0, 0, 1, 1], { n: 10 }));
  const ellipse = cm.parametricCurve({ kind: 'ellipse', a: 2, b: 1 }, 60);
  err('epsilonSample/epsilon0', () => cm.epsilonSample(ellipse, 0));
  err('epsilonSample/epsilon-string', () => cm.epsilonSample(ellipse, '0.3'));
  err('epsilonSample/safety2', () => cm.epsilonSample(ellipse, 0.3, { safety: 2 }));
  err('epsilonSample/unknown-option', () => cm.epsilonSample(ellipse, 0.3, { spacing: 1 }));
  err('medialAxis/no-curve', () => cm.medialAxis([]));
  err('medialAxis/not-a-curve', () => cm.medialAxis([{ points: [0, 0, 1, 1] }]));
  err('medialAxis/crossing', () => cm.medialAxis([{ points: [0, 0, 10, 0], closed: false }, { points: [5, -1, 5, 1], closed: false }]));
  err('FeatureSize/after-free', () => {
    const f = new cm.FeatureSize(ellipse);
    f.free();
    return f.atVertices();
  });
  err('refine/min-angle60', () => cm.refine(SQUARE, { minAngle: 60 }));
  err('refine/min-angle-string', () => cm.refine(SQUARE, { minAngle: '20' }));
  err('refine/unknown-option', () => cm.refine(SQUARE, { minangle: 20 }));
  err('refine/encroachment', () => cm.refine(SQUARE, { encroachment: 'square' }));
  err('refine/order', () => cm.refine(SQUARE, { order: 'random' }));
  err('refine/max-steiner-negative', () => cm.refine(SQUARE, { maxSteiner: -1 }));
  err('refine/size-not-function', () => cm.refine(SQUARE, { size: 3 }));
  err('refine/size-nan', () => cm.refine(SQUARE, { size: () => NaN }));
  err('refine/nan-vertex', () => cm.refine({ vertices: [0, 0, 1, 0, NaN, 1], segments: [0, 1, 1, 2, 2, 0] }));
  err('refine/segment-out-of-range', () => cm.refine({ vertices: SQUARE.vertices, segments: [0, 1, 1, 9] }));
  err('refine/crossing', () => cm.constrained({ vertices: SQUARE.vertices, segments: [0, 1, 1, 2, 2, 3, 3, 0, 0, 2, 1, 3] }));
  err('refine/hole-outside', () => cm.refine({ ...SQUARE, holes: [5, 5] }));
  err('refine/odd-regions', () => cm.constrained({ ...SQUARE, regions: [0.5, 0.5, 1] }));
  err('refine/no-segments-field', () => cm.refine({ vertices: SQUARE.vertices }));
  err('conforming/unknown-option', () => cm.conforming(SQUARE, { budget: 3 }));
  err('triangulatePolygon/hole-index', () => cm.triangulatePolygon([0, 0, 1, 0, 0, 1], [7]));
  err('triangulatePolygon/nan', () => cm.triangulatePolygon([0, 0, 1, NaN, 0, 1]));
  err('Refiner/bad-option', () => new cm.Refiner(SQUARE, { minAngle: -5 }));
  err('Refiner/after-free', () => {
    const r = new cm.Refiner(SQUARE);
    r.free();
    return r.step();
  });
  const mesh = cm.refine(SQUARE, { maxArea: 0.1 });
  err('lloyd/boundary', () => cm.lloyd(mesh, { boundary: 'sliding' }));
  err('lloyd/tolerance-negative', () => cm.lloyd(mesh, { tolerance: -1 }));
  err('lloyd/unknown-option', () => cm.lloyd(mesh, { steps: 3 }));
  err('lloyd/not-a-mesh', () => cm.lloyd(null));
  err('odt/collinear-tolerance', () => cm.odt(mesh, { collinearTolerance: 2 }));
  err('odt/time-limit-nan', () => cm.odt(mesh, { timeLimit: NaN }));
  err('cvtCells/density', () => cm.cvtCells(mesh, 'heavy'));
  err('quality/target', () => cm.quality(mesh, 'x'));
  err('quality/bad-triangle-id', () => cm.quality({ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 1, 5] }));
  err('optimize/smoothing', () => cm.optimize(SQUARE, { smoothing: 'fast' }));
  err('optimize/refine-option', () => cm.optimize(SQUARE, { refine: { minAngle: 70 } }));
  err('optimize/unknown-option', () => cm.optimize(SQUARE, { iterations: 3 }));
  err('solvePoisson/nan-rhs', () => cm.solvePoisson(mesh, { f: (x) => (x > 0.5 ? NaN : 0), g: 0 }));
  err('solvePoisson/throwing-g', () => cm.solvePoisson(mesh, { f: 0, g: () => { throw new Error('boom'); } }));
  err('solvePoisson/unknown-field', () => cm.solvePoisson(mesh, { f: 0, g: 0, h: 1 }));
  err('solvePoisson/tolerance-negative', () => cm.solvePoisson(mesh, { f: 1, g: 0 }, { tolerance: -1 }));
  err('solvePoisson/relaxation2', () => cm.solvePoisson(mesh, { f: 1, g: 0 }, { relaxation: 2 }));
  err('solvePoisson/preconditioner', () => cm.solvePoisson(mesh, { f: 1, g: 0 }, { preconditioner: 'ilu' }));
  err('solvePoisson/unknown-option', () => cm.solvePoisson(mesh, { f: 1, g: 0 }, { iterations: 3 }));
  err('solvePoisson/empty-mesh', () => cm.solvePoisson({ vertices: [], triangles: [] }, { f: 1, g: 0 }));
  err('structuredMesh/kind', () => cm.structuredMesh(SQUARE, 'hexagons'));
  err('structuredMesh/size-nan', () => cm.structuredMesh(SQUARE, 'grid', { size: NaN }));
  err('structuredMesh/size-tiny', () => cm.structuredMesh(SQUARE, 'quadtree', { size: 1e-6 }));
  err('structuredMesh/max-triangles0', () => cm.structuredMesh(SQUARE, 'advancingFront', { size: 0.1, maxTriangles: 0 }));
  err('structuredMesh/deformed-l-shape', () => cm.structuredMesh(LSHAPE, 'deformed', { size: 0.1 }));
  err('structuredMesh/deformed-holed', () => cm.structuredMesh(holed(), 'deformed', { size: 0.1 }));
  err('structuredMesh/open', () => cm.structuredMesh({ vertices: SQUARE.vertices, segments: [0, 1, 1, 2] }, 'grid'));
  err('structuredMesh/unknown-option', () => cm.structuredMesh(SQUARE, 'grid', { h: 0.1 }));
  err('advancingFront/size-nan', () => cm.advancingFront(SQUARE, { size: NaN }));
  err('quadtreeCells/size-tiny', () => cm.quadtreeCells(SQUARE, { size: 1e-7 }));
  err('delaunay3d/nan', () => cm.delaunay3d([0, 0, 0, 1, NaN, 0]));
  err('delaunay3d/odd-length', () => cm.delaunay3d([0, 0, 0, 1]));
  err('poles/infinity', () => cm.poles([0, 0, 0, Infinity, 0, 0]));
  const cube = box(1).vertices;
  err('crust3d/normal-angle0', () => cm.crust3d(cube, { normalAngle: 0 }));
  err('crust3d/sharp-angle7', () => cm.crust3d(cube, { sharpAngle: 7 }));
  err('crust3d/unknown-option', () => cm.crust3d(cube, { theta: 0.3 }));
  err('crust3d/close-holes-negative', () => cm.crust3d(cube, { closeHoles: -1 }));
  err('cocone/theta2', () => cm.cocone(cube, { theta: 2 }));
  err('cocone/sharp-pi', () => cm.cocone(cube, { sharpAngle: 3 }));
  err('cocone/stages-string', () => cm.cocone(cube, { stages: 'yes' }));
  err('surfaceSamples/torus-minor', () => cm.surfaceSamples({ kind: 'torus', major: 1, minor: 2 }, 100));
  err('surfaceSamples/unknown-kind', () => cm.surfaceSamples({ kind: 'cube', size: 1 }, 100));
  err('surfaceSamples/radius0', () => cm.surfaceSamples({ kind: 'sphere', radius: 0 }, 100));
  err('surfaceSamples/n-fraction', () => cm.surfaceSamples({ kind: 'sphere', radius: 1 }, 10.5));
  err('surfaceSamples/seed-string', () => cm.surfaceSamples({ kind: 'sphere', radius: 1 }, 10, '1'));
  err('readSurface/format', () => cm.readSurface('0 0 0', 'stl'));
  err('readSurface/off-bad-header', () => cm.readSurface('FOO\n', 'off'));
  err('readSurface/ply-truncated', () => cm.readSurface('ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n', 'ply'));
  err('readSurface/obj-bad-index', () => cm.readSurface('v 0 0 0\nf 1 2 3\n', 'obj'));
  err('readSurface/xyz-two-fields', () => cm.readSurface('1 2\n', 'xyz'));
  err('readSurface/not-bytes', () => cm.readSurface(42, 'xyz'));
  err('writeSurface/format', () => cm.writeSurface(box(1), 'stl'));
  err('writeSurface/bad-id', () => cm.writeSurface({ vertices: [0, 0, 0], triangles: [0, 0, 5] }, 'off'));
  err('writeSurface/nan', () => cm.writeSurface({ vertices: [0, NaN, 0] }, 'ply'));
  err('readTriangle/empty', () => cm.readTriangle('', 'node'));
  err('readTriangle/not-a-number', () => cm.readTriangle('1 2 0 0\n1 x 0\n', 'node'));
  err('readTriangle/truncated', () => cm.readTriangle('3 2 0 0\n1 0 0\n', 'node'));
  err('readTriangle/poly-no-nodes', () => cm.readTriangle('0 2 0 0\n0 0\n0\n', 'poly'));
  err('readTriangle/format', () => cm.readTriangle('0 0\n', 'ele'));
  err('readTriangle/not-text', () => cm.readTriangle(3, 'xy'));
  err('writeTriangle/format', () => cm.writeTriangle(SQUARE, 'svg'));
  err('writeTriangle/bad-id', () => cm.writeTriangle({ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 1, 7] }, 'ele'));
  err('writeTriangle/negative-id', () => cm.writeTriangle({ vertices: [0, 0, 1, 0], segments: [0, -1] }, 'poly'));
  err('writeTetMesh/bad-id', () => cm.writeTetMesh({ vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], tetrahedra: [0, 1, 2, 9] }, 'mesh'));
  err('writeTetMesh/format', () => cm.writeTetMesh({ vertices: [], tetrahedra: [] }, 'vtk'));
  const b = box(1);
  const inward = { vertices: b.vertices, triangles: Uint32Array.from(b.triangles, (v, k) => b.triangles[k - (k % 3) + [0, 2, 1][k % 3]]) };
  err('mesh3d/inward', () => cm.mesh3d(inward));
  err('mesh3d/open', () => cm.mesh3d({ vertices: b.vertices, triangles: b.triangles.slice(3) }));
  err('mesh3d/radius-edge0.5', () => cm.mesh3d(b, { radiusEdge: 0.5 }));
  err('mesh3d/max-volume-negative', () => cm.mesh3d(b, { maxVolume: -1 }));
  err('mesh3d/sliver-angle-nan', () => cm.mesh3d(b, { sliverAngle: NaN }));
  err('mesh3d/boundary-sliver-angle40', () => cm.mesh3d(b, { boundarySliverAngle: 40 }));
  err('mesh3d/encroachment-margin', () => cm.mesh3d(b, { encroachmentMargin: 0.7 }));
  err('mesh3d/protect200', () => cm.mesh3d(b, { protectBelowDegrees: 200 }));
  err('mesh3d/exudation-ratio', () => cm.mesh3d(b, { exudationWeightRatio: 0.7 }));
  err('mesh3d/unknown-option', () => cm.mesh3d(b, { quality: 2 }));
  err('mesh3d/on-progress-not-function', () => cm.mesh3d(b, { onProgress: 3 }));
  err('mesh3d/on-progress-throws', () => cm.mesh3d(b, { onProgress: () => { throw new Error('stop'); } }));
  err('mesh3d/nan-vertex', () => cm.mesh3d({ vertices: Float64Array.of(...b.vertices.slice(0, 3), NaN, ...b.vertices.slice(4)), triangles: b.triangles }));
  err('Scene/size', () => new cm.Scene(-1, 10));
  err('Scene/state', () => {
    const s = new cm.Scene(4, 4);
    try {
      s.points('p', [1, 1], { state: 'glowing' });
    } finally {
      s.free();
    }
  });
  err('rgba/bad', () => cm.rgba('red'));
  err('View3d/size', () => new cm.View3d(NaN, 10));
}

// ---------------------------------------------------------------------------------------------

test('every exported function of the package matches its golden hash', () => {
  const started = performance.now();
  predicates();
  delaunay();
  reconstruction();
  meshing();
  smoothing();
  structured();
  fem();
  space();
  files();
  mesh3d();
  rendering();
  errors();
  const seconds = ((performance.now() - started) / 1000).toFixed(2);
  for (const s of surprises) console.log(`golden: ${s}`);
  const sorted = Object.fromEntries([...cases.entries()].sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0)));
  if (process.env.CRUSTMESH_BLESS === '1') {
    writeFileSync(GOLDEN, `${JSON.stringify(sorted, null, 1)}\n`);
    console.log(`golden: wrote ${cases.size} cases to ${GOLDEN} (${seconds} s)`);
    return;
  }
  const expected = JSON.parse(readFileSync(GOLDEN, 'utf8'));
  const report = [];
  for (const [name, hash] of Object.entries(sorted)) {
    if (!(name in expected)) report.push(`  new:     ${name} ${hash}`);
    else if (expected[name] !== hash) report.push(`  differs: ${name} (golden ${expected[name]}, now ${hash})`);
  }
  for (const name of Object.keys(expected)) if (!cases.has(name)) report.push(`  missing: ${name}`);
  assert.ok(
    report.length === 0,
    `${report.length} of ${Object.keys(expected).length} golden cases changed:\n${report.join('\n')}\n` +
      `(CRUSTMESH_BLESS=1 bash scripts/test-js.sh tests/golden.test.mjs rewrites ${GOLDEN} when a change is intended)`,
  );
  console.log(`golden: ${cases.size} cases match (${seconds} s)`);
});
