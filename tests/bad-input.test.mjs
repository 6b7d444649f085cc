// The bad-input matrix through the packed package (docs/BAD_INPUT.md): every row gives a plain
// Error (never a WebAssembly.RuntimeError) whose message names the problem, or the documented
// result; the caller's arrays are never modified (plain and typed, compared with a copy taken
// before); and the module answers the next call correctly.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, * as cm from 'crustmesh';

await init();
const { triangulate, Delaunator, Delaunay, crust, nnCrust, medialAxis, lfs, epsilonSample, samplingEpsilon, FeatureSize } = cm;
const { refine, constrained, conforming, triangulatePolygon, Refiner, lloyd, odt, optimize, quality, cvtCells } = cm;
const { structuredMesh, advancingFront, quadtreeCells, solvePoisson, parametricCurve, freehandCurve, Scene } = cm;

const SQ = [0, 0, 1, 0, 1, 1, 0, 1];
const SQS = [0, 1, 1, 2, 2, 3, 3, 0];
const canary = triangulate(SQ);
const RANGE = /outside the range of the exact predicates/;

/** Runs one row on a plain-array and a typed-array version of its input. */
function row(name, input, call, expect) {
  for (const typed of [false, true]) {
    const arg = typed ? toTyped(input) : input;
    const before = structuredClone(arg);
    let result;
    let error;
    try {
      result = call(arg);
    } catch (e) {
      error = e;
    }
    const label = `${name} (${typed ? 'typed arrays' : 'plain arrays'})`;
    if (expect instanceof RegExp) {
      assert.ok(error !== undefined, `${label}: expected an error, got ${JSON.stringify(result)?.slice(0, 200)}`);
      assert.ok(!(error instanceof WebAssembly.RuntimeError), `${label}: a RuntimeError: ${error.message}`);
      assert.ok(error instanceof Error, `${label}: an Error`);
      assert.match(error.message, expect, label);
    } else {
      assert.equal(error, undefined, `${label}: unexpected error ${error?.message}`);
      expect(result, label);
    }
    assert.deepStrictEqual(arg, before, `${label}: the input was modified`);
    const next = triangulate(SQ);
    assert.deepEqual(next.triangles, canary.triangles, `${label}: the next call`);
    assert.deepEqual(next.halfedges, canary.halfedges, `${label}: the next call`);
  }
}

/** Numbers arrays become Float64Array (ids: Uint32Array when they fit), recursively. */
function toTyped(v, key = '') {
  if (Array.isArray(v) && v.every((x) => typeof x === 'number')) {
    const ids = ['segments', 'triangles', 'holeIndices'].includes(key);
    return ids && v.every((x) => Number.isInteger(x) && x >= 0) ? Uint32Array.from(v) : Float64Array.from(v);
  }
  if (Array.isArray(v)) return v.map((x) => toTyped(x));
  if (v !== null && typeof v === 'object' && !ArrayBuffer.isView(v)) {
    return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, toTyped(x, k)]));
  }
  return v;
}

const empty = (r, label) => {
  assert.equal(r.triangles.length, 0, `${label}: no triangles`);
};
const noEdges = (r, label) => assert.equal(r.edges.length, 0, `${label}: no edges`);

// ---- point sets ----
const POINTS = {
  'empty input': [[], { tri: (r) => { empty(r); assert.equal(r.hull.length, 0); }, crust: noEdges }],
  '1 point': [[1, 2], { tri: (r) => { empty(r); assert.deepEqual([...r.hull], [0]); }, crust: noEdges }],
  '2 points': [[0, 0, 1, 1], { tri: (r) => { empty(r); assert.deepEqual([...r.hull].sort(), [0, 1]); }, crust: (r) => assert.deepEqual([...r.edges].sort(), [0, 1]) }],
  'all points equal': [[3, 3, 3, 3, 3, 3, 3, 3], { tri: (r) => { empty(r); assert.deepEqual([...r.hull], [0]); }, crust: noEdges }],
  'all collinear': [[0, 0, 2, 2, 1, 1, 3, 3], { tri: (r) => { empty(r); assert.equal(r.hull.length, 4); }, crust: (r) => assert.equal(r.edges.length, 6) }],
  NaN: [[0, 0, 1, 0, NaN, 1], /coords\[4\] is NaN/],
  Infinity: [[0, 0, 1, 0, 0, Infinity], /coords\[5\] is Infinity/],
  '-Infinity': [[0, 0, -Infinity, 0, 0, 1], /coords\[2\] is -Infinity/],
  '1e-300': [[0, 0, 1e-300, 0, 0, 1], /coords\[2\] = 1e-300 is outside the range of the exact predicates/],
  '1e300': [[0, 0, 1, 0, 0, 1e300], /coords\[5\] = 1e300 is outside the range of the exact predicates/],
  'odd length': [[0, 0, 1], /coords: length 3 is not a multiple of 2/],
};
const POINT_FUNCTIONS = {
  triangulate: [(c) => triangulate(c), 'tri'],
  Delaunator: [(c) => new Delaunator(c), 'tri'],
  'Delaunay + voronoi': [(c) => { const d = new Delaunay(c); d.voronoi([-1, -1, 4, 4]); return d; }, 'tri'],
  crust: [(c) => crust(c), 'crust'],
  'crust stages': [(c) => crust(c, { stages: true }), 'crust'],
  nnCrust: [(c) => nnCrust(c), 'crust'],
};
for (const [fname, [call, kind]] of Object.entries(POINT_FUNCTIONS)) {
  test(`${fname}: the bad-input rows of point sets`, () => {
    for (const [rname, [coords, expect]] of Object.entries(POINTS)) {
      let e = expect instanceof RegExp ? expect : expect[kind];
      if (fname.startsWith('Delaunay') && e instanceof RegExp) e = new RegExp(e.source.replace('coords', '(coords|points)'));
      row(`${fname}: ${rname}`, coords, call, e);
    }
    row(`${fname}: a string in a plain array`, [0, 0, 1, 0, '1', 1], call, /\[4\] is the string "1": every coordinate must be a number/);
  });
}

test('triangulatePolygon: the bad-input rows', () => {
  const T = (c) => triangulatePolygon(c);
  row('empty input', [], T, (r) => assert.equal(r.length, 0));
  row('1 point', [1, 2], T, /ring 0 has 1 vertices: a ring needs at least 3/);
  row('2 points', [0, 0, 1, 1], T, /ring 0 has 2 vertices/);
  row('all points equal', [3, 3, 3, 3, 3, 3], T, /segment 0 \(0 - 1\) has length zero/);
  row('all collinear', [0, 0, 1, 1, 2, 2], T, /segments 0 and \d overlap/);
  row('NaN', [0, 0, 1, 0, NaN, 1], T, /coords\[4\] is NaN/);
  row('1e300', [0, 0, 1e300, 0, 0, 1], T, RANGE);
  row('1e-300', [0, 0, 1e-300, 0, 0, 1], T, RANGE);
  row('self-crossing (a bow tie)', [0, 0, 1, 1, 1, 0, 0, 1], T, /segments \d and \d cross/);
  row('a hole index past the end', { c: SQ, h: [7] }, (a) => triangulatePolygon(a.c, a.h), /holeIndices\[0\] = 7/);
  row('a negative hole index', { c: SQ, h: [-1] }, (a) => triangulatePolygon(a.c, a.h), /holeIndices\[0\] is -1/);
});

// ---- curves ----
const curve = (points) => ({ points, closed: true });
const CURVES = {
  'empty input': [curve([]), /0 points: a closed curve needs at least 3/],
  '1 point': [curve([1, 2]), /1 points: a closed curve needs at least 3/],
  '2 points': [curve([0, 0, 1, 1]), /2 points: a closed curve needs at least 3/],
  'all points equal': [curve([3, 3, 3, 3, 3, 3]), /curve vertices 0 and 1 coincide/],
  'all collinear': [curve([0, 0, 1, 1, 2, 2]), /every curve vertex lies on one line/],
  NaN: [curve([0, 0, 1, 0, NaN, 1]), /curve\[4\] is NaN/],
  Infinity: [curve([0, 0, 1, 0, Infinity, 1]), /curve\[4\] is Infinity/],
  '1e300': [curve([0, 0, 1e300, 0, 0, 1]), RANGE],
  '1e-300': [curve([0, 0, 1e-300, 0, 0, 1]), RANGE],
  // (A Float64Array(0) is taken for one curve without `closed`.)
  'no curve': [[], /curves: no curve given|curves\[0\]: expected \{ points, closed \}/],
  'not a curve': [{ points: [0, 0, 1, 0, 0, 1] }, /curves\[0\]: expected \{ points, closed \}/],
};
const CURVE_FUNCTIONS = {
  medialAxis: (c) => medialAxis(c),
  lfs: (c) => lfs(c),
  epsilonSample: (c) => epsilonSample(c, 0.3),
  samplingEpsilon: (c) => samplingEpsilon([0, 0], c),
  FeatureSize: (c) => { const f = new FeatureSize(c); f.free(); },
};
for (const [fname, call] of Object.entries(CURVE_FUNCTIONS)) {
  test(`${fname}: the bad-input rows of curves`, () => {
    for (const [rname, [c, expect]] of Object.entries(CURVES)) row(`${fname}: ${rname}`, c, call, expect);
  });
}

// ---- PSLGs ----
const PSLGS = {
  'empty input': [{ vertices: [], segments: [] }, 'empty'],
  '1 point': [{ vertices: [1, 2], segments: [] }, /the vertices are collinear: the domain has no area/],
  '2 points': [{ vertices: [0, 0, 1, 1], segments: [0, 1] }, /the vertices are collinear: the domain has no area/],
  'all points equal': [{ vertices: [3, 3, 3, 3, 3, 3], segments: [0, 1, 1, 2, 2, 0] }, /segment 0 \(0 - 1\) has length zero/],
  'all collinear': [{ vertices: [0, 0, 1, 1, 2, 2], segments: [0, 1, 1, 2, 2, 0] }, /segments 0 and 2 overlap/],
  NaN: [{ vertices: [0, 0, 1, 0, NaN, 1], segments: [0, 1, 1, 2, 2, 0] }, /vertices\[4\] is NaN/],
  Infinity: [{ vertices: [0, 0, 1, 0, 0, Infinity], segments: [0, 1, 1, 2, 2, 0] }, /vertices\[5\] is Infinity/],
  '1e300': [{ vertices: [0, 0, 1e300, 0, 0, 1], segments: [0, 1, 1, 2, 2, 0] }, /vertices\[2\] = 1e300 is outside the range/],
  '1e-300': [{ vertices: [0, 0, 1e-300, 0, 0, 1], segments: [0, 1, 1, 2, 2, 0] }, /vertices\[2\] = 1e-300 is outside the range/],
  'crossing segments': [{ vertices: SQ, segments: [...SQS, 0, 2, 1, 3] }, /segments 4 and 5 cross/],
  'a segment to a missing vertex': [{ vertices: SQ, segments: [0, 1, 1, 2, 2, 3, 3, 7] }, /segment 3 names vertex 7, but there are 4 vertices/],
  'a zero-length segment': [{ vertices: SQ, segments: [...SQS, 2, 2] }, /segment 4 \(2 - 2\) has length zero/],
  'a T-junction (a vertex inside a segment)': [{ vertices: [0, 0, 2, 0, 2, 2, 0, 2, 1, 0, 1, 1], segments: [...SQS, 4, 5] }, /segments 0 and 4 touch: a vertex of one lies inside the other/],
  'a PSLG of zero area': [{ vertices: [0, 0, 1, 0, 2, 0], segments: [0, 1, 1, 2] }, 'zeroArea'],
  'a negative vertex id': [{ vertices: SQ, segments: [0, 1, 1, 2, 2, 3, 3, -1] }, /segments\[7\] is -1: expected a vertex id/],
  'a fractional vertex id': [{ vertices: SQ, segments: [0, 1, 1, 2, 2, 3, 3, 0.5] }, /segments\[7\] is 0\.5: expected a vertex id/],
  'a misspelt field': [{ vertices: SQ, segments: SQS, hole: [] }, /pslg: unknown field `hole`, expected one of vertices, segments, holes, regions/],
  'a hole seed outside': [{ vertices: SQ, segments: SQS, holes: [5, 5] }, 'holeOutside'],
  'a self-touching polygon (two lobes sharing a vertex)': [{ vertices: [0, 0, 2, 0, 2, 2, 1, 0, 0, 2], segments: [0, 3, 3, 1, 1, 2, 2, 3, 3, 4, 4, 0] }, 'selfTouching'],
};
const MESH = (r, label) => assert.ok(r.triangles.length > 0 && r.triangles.length % 3 === 0, `${label}: a mesh`);
const CELLS = (r, label) => assert.ok(r.length > 0 && r.length % 4 === 0, `${label}: quadtree cells`);
const PSLG_FUNCTIONS = {
  refine: [(p) => refine(p, { minAngle: 25 }), 'unstructured'],
  constrained: [(p) => constrained(p), 'unstructured'],
  conforming: [(p) => conforming(p), 'unstructured'],
  Refiner: [(p) => { const r = new Refiner(p, { minAngle: 25 }); r.run(10000); const m = r.mesh(); r.free(); return m; }, 'unstructured'],
  optimize: [(p) => optimize(p, { refine: { maxArea: 0.2 }, steps: 2, rounds: 2 }), 'unstructured'],
  'structuredMesh grid': [(p) => structuredMesh(p, 'grid', { size: 0.25 }), 'structured'],
  'structuredMesh deformed': [(p) => structuredMesh(p, 'deformed', { size: 0.25 }), 'structured'],
  'structuredMesh advancingFront': [(p) => structuredMesh(p, 'advancingFront', { size: 0.25 }), 'structured'],
  'structuredMesh quadtree': [(p) => structuredMesh(p, 'quadtree', { size: 0.25 }), 'structured'],
  advancingFront: [(p) => advancingFront(p, { size: 0.25 }).mesh, 'structured'],
  quadtreeCells: [(p) => quadtreeCells(p, { size: 0.25 }), 'structured'],
};
const SPECIAL = {
  unstructured: {
    empty,
    zeroArea: /the vertices are collinear: the domain has no area/,
    holeOutside: /hole 0 at \(5, 5\) is outside the domain/,
    selfTouching: MESH,
  },
  structured: {
    empty,
    zeroArea: /vertex 0 is on 1 segments: the segments must form disjoint closed rings/,
    // Documented: the even-odd rule finds the domain; seeds outside it are checked, not used.
    holeOutside: MESH,
    selfTouching: /vertex 3 is on 4 segments: the segments must form disjoint closed rings/,
  },
};
for (const [fname, [call, kind]] of Object.entries(PSLG_FUNCTIONS)) {
  test(`${fname}: the bad-input rows of PSLGs`, () => {
    for (const [rname, [pslg, expect]] of Object.entries(PSLGS)) {
      let e = typeof expect === 'string' ? SPECIAL[kind][expect] : expect;
      if (kind === 'structured' && rname === '1 point') e = /shape: no segments: expected a polygon/;
      if (kind === 'structured' && rname === '2 points') e = /vertex 0 is on 1 segments/;
      if (fname === 'quadtreeCells' && e === MESH) e = CELLS;
      if (fname === 'quadtreeCells' && e === empty) e = (r) => assert.equal(r.length, 0);
      row(`${fname}: ${rname}`, pslg, call, e);
    }
    row(`${fname}: not an object`, 'square', call, /pslg: expected \{ vertices, segments, holes\?, regions\? \}/);
  });
}

// ---- meshes given as arrays ----
const good = refine({ vertices: SQ, segments: SQS }, { maxArea: 0.1 });
const plainGood = { vertices: Array.from(good.vertices), triangles: Array.from(good.triangles), segments: Array.from(good.segments) };
const MESHES = {
  'empty input': [{ vertices: [], triangles: [] }, 'empty'],
  NaN: [{ vertices: [0, 0, 1, 0, NaN, 1], triangles: [0, 2, 1] }, /vertices\[4\] is NaN/],
  Infinity: [{ vertices: [0, 0, 1, 0, 0, Infinity], triangles: [0, 2, 1] }, /vertices\[5\] is Infinity/],
  '1e300': [{ vertices: [0, 0, 1e300, 0, 0, 1], triangles: [0, 2, 1] }, /vertices\[2\] = 1e300 is outside the range/],
  '1e-300': [{ vertices: [0, 0, 1e-300, 0, 0, 1], triangles: [0, 2, 1] }, /vertices\[2\] = 1e-300 is outside the range/],
  'a triangle to a missing vertex': [{ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 2, 5] }, /triangles: id 5 at index 2 is not a vertex \(there are 3\)/],
  'an inverted triangle': [{ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 1, 2] }, /triangle 0 \(0, 1, 2\) is flat or not in Delaunator's order/],
  'a flat triangle (all collinear)': [{ vertices: [0, 0, 1, 0, 2, 0], triangles: [0, 2, 1] }, /triangle 0 \(0, 2, 1\) is flat/],
  'all points equal': [{ vertices: [3, 3, 3, 3, 3, 3], triangles: [0, 2, 1] }, /triangle 0 \(0, 2, 1\) is flat/],
  'odd triangles': [{ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 2] }, /triangles: length 2 is not a multiple of 3/],
  'a negative id': [{ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 2, -1] }, /triangles(\[2\] is -1|: -1 at index 2)/],
  'a segment that is not an edge': [{ ...plainGood, segments: [0, 2] }, /segments/],
};
const MESH_FUNCTIONS = {
  lloyd: [(m) => lloyd(m, { iterations: 2 }), empty],
  odt: [(m) => odt(m, { iterations: 2 }), empty],
  quality: [(m) => quality(m), (r, label) => assert.equal(r.triangles, 0, label)],
  cvtCells: [(m) => cvtCells(m), (r, label) => assert.equal(r.owners.length, 0, label)],
  solvePoisson: [(m) => solvePoisson(m, { f: 1, g: 0 }), /mesh: has no triangles: nothing to solve on/],
};
for (const [fname, [call, onEmpty]] of Object.entries(MESH_FUNCTIONS)) {
  test(`${fname}: the bad-input rows of meshes`, () => {
    for (const [rname, [m, expect]] of Object.entries(MESHES)) {
      if (rname === 'a segment that is not an edge' && (fname === 'quality' || fname === 'solvePoisson')) continue; // segments are not read
      if (rname === 'a triangle to a missing vertex' && fname === 'solvePoisson') {
        row(`${fname}: ${rname}`, m, call, /id 5 at index 2 is not a vertex|triangles/);
        continue;
      }
      row(`${fname}: ${rname}`, m, call, expect === 'empty' ? onEmpty : expect);
    }
  });
}

// ---- 3D point sets (x, y, z per point): delaunay3d, poles, crust3d, cocone ----
const { delaunay3d, poles, crust3d, cocone, surfaceSamples, readSurface, writeSurface } = cm;
const noTets = (r, label) => assert.equal(r.tetrahedra.length, 0, `${label}: no tetrahedra`);
const noSurface = (r, label) => {
  assert.equal(r.triangles.length, 0, `${label}: no triangles`);
  assert.equal(r.report.closed, false, `${label}: not closed`);
};
const noPoles = (r, label) => assert.ok(r.normals.every((v) => v === 0), `${label}: no cell, normal (0, 0, 0)`);
const POINTS3 = {
  'empty input': [[], { tet: noTets, poles: (r) => assert.equal(r.normals.length, 0), surface: noSurface }],
  '3 points': [[0, 0, 0, 1, 0, 0, 0, 1, 0], { tet: noTets, poles: noPoles, surface: noSurface }],
  'all coplanar': [[0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 3, 0], { tet: noTets, poles: noPoles, surface: noSurface }],
  'all points equal': [[1, 2, 3, 1, 2, 3, 1, 2, 3, 1, 2, 3], { tet: noTets, poles: noPoles, surface: noSurface }],
  NaN: [[0, 0, 0, 1, 0, NaN, 0, 1, 0, 0, 0, 1], /coords\[5\] is NaN/],
  Infinity: [[0, 0, 0, 1, 0, 0, Infinity, 1, 0, 0, 0, 1], /coords\[6\] is Infinity/],
  '1e300': [[0, 0, 0, 1e300, 0, 0, 0, 1, 0, 0, 0, 1], /coords\[3\] = 1e300 is outside the range of the exact predicates/],
  '1e-300': [[0, 0, 0, 1, 0, 0, 0, 1e-300, 0, 0, 0, 1], /coords\[7\] = 1e-300 is outside the range/],
  'length not a multiple of 3': [[0, 0, 0, 1], /coords: length 4 is not a multiple of 3 \(expected x, y, z per point\)/],
};
const POINT3_FUNCTIONS = {
  delaunay3d: [(c) => delaunay3d(c), 'tet'],
  poles: [(c) => poles(c), 'poles'],
  crust3d: [(c) => crust3d(c), 'surface'],
  'crust3d stages': [(c) => crust3d(c, { stages: true }), 'surface'],
  cocone: [(c) => cocone(c), 'surface'],
  'cocone stages': [(c) => cocone(c, { stages: true }), 'surface'],
};
for (const [fname, [call, kind]] of Object.entries(POINT3_FUNCTIONS)) {
  test(`${fname}: the bad-input rows of 3D point sets`, () => {
    for (const [rname, [coords, expect]] of Object.entries(POINTS3)) {
      row(`${fname}: ${rname}`, coords, call, expect instanceof RegExp ? expect : expect[kind]);
    }
    row(`${fname}: a string in a plain array`, [0, 0, 0, 1, 0, 0, '1', 1, 0], call, /\[6\] is the string "1": every coordinate must be a number/);
  });
}

test('readSurface and writeSurface: the bad-input rows of files and surfaces', () => {
  const text = (s) => new TextEncoder().encode(s);
  const FILES = [
    ['truncated .off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n', 'off', /line 5/],
    ['.off face id out of range', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n', 'off', /line 6: vertex id 7 is out of range/],
    ['.off NaN', 'OFF\n1 0 0\nNaN 0 0\n', 'off', /line 3/],
    ['.xyz two fields', '0 0 0\n1 2\n', 'xyz', /line 2: expected `x y z` \(3 numbers\), found 2 fields/],
    ['.obj face id out of range', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n', 'obj', /line 4/],
    ['.ply truncated header', 'ply\nformat ascii 1.0\nelement vertex 2\n', 'ply', /line \d+/],
    ['.ply truncated binary body', 'ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n\0\0\0\0', 'ply', /ply: byte offset \d+/],
    ['binary garbage as .off', new Uint8Array(Array.from({ length: 64 }, (_, k) => (k * 167 + 13) & 255)), 'off', /line \d+: not text: invalid UTF-8 at byte \d+/],
    ['binary garbage as .obj', new Uint8Array(Array.from({ length: 64 }, (_, k) => (k * 167 + 13) & 255)), 'obj', /line \d+: not text: invalid UTF-8 at byte \d+/],
  ];
  for (const [name, content, format, expect] of FILES) {
    const bytes = typeof content === 'string' ? text(content) : content;
    row(`readSurface: ${name}`, null, () => readSurface(bytes, format), expect);
  }
  row('readSurface: empty .xyz', null, () => readSurface('', 'xyz'), (r) => assert.equal(r.vertices.length, 0));
  row('readSurface: bytes of the wrong type', null, () => readSurface([1, 2, 3], 'off'), /bytes: expected a Uint8Array or a string/);
  const SURFACES = [
    ['an id out of range', { vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, 1, 3] }, /surface\.triangles: vertex id 3 at index 2 is out of range, there are 3 vertices/],
    ['a negative id', { vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, -1, 2] }, /surface\.triangles\[1\] is -1: expected a vertex id/],
    ['ids not a multiple of 3', { vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, 1] }, /surface\.triangles: length 2 is not a multiple of 3/],
    ['NaN vertex', { vertices: [0, NaN, 0], triangles: [] }, /surface\.vertices\[1\] is NaN/],
    ['Infinity vertex', { vertices: [0, 0, -Infinity], triangles: [] }, /surface\.vertices\[2\] is -Infinity/],
  ];
  for (const [name, surface, expect] of SURFACES) {
    for (const format of ['off', 'ply', 'obj']) row(`writeSurface ${format}: ${name}`, surface, (s) => writeSurface(s, format), expect);
  }
});

test('readTriangle and writeTriangle: bad 2D files and meshes named; what is written reads back', () => {
  const { readTriangle, writeTriangle } = cm;
  const FILES = [
    ['.node truncated', '3 2 0 0\n1 0 0\n2 1 0\n', 'node', /line 4: the file ends after 2 of 3 vertices/],
    ['.node not a number', '3 2 0 0\n1 0 0\n2 1 x\n3 0 1\n', 'node', /line 3: expected y \(a number\), found "x"/],
    ['.node empty', '', 'node', /line 1: empty file: expected a header/],
    ['.poly segment to a missing vertex', '3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n2 2 9\n', 'poly', /line 7: vertex 9 does not exist/],
    ['.poly without segments', '3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n', 'poly', /line 5: the file ends before the segments/],
    ['x y with one field', '0 0\n1\n', 'xy', /line 2: expected `x y` \(2 numbers\), found 1 fields/],
    ['x y NaN', '0 0\nNaN 1\n', 'xy', /line 2: x is "NaN": expected a finite number/],
    ['an unknown format', '0 0\n', 'stl', /format: "stl": expected "node", "poly" or "xy"/],
  ];
  for (const [name, text, format, expect] of FILES) row(`readTriangle: ${name}`, null, () => readTriangle(text, format), expect);
  row('readTriangle: not a string', null, () => readTriangle(new Uint8Array(3), 'xy'), /text: expected a string/);
  const V = [0, 0, 1, 0, 0, 1];
  const MESHES = [
    ['a triangle to a missing vertex', { vertices: V, triangles: [0, 1, 3] }, 'ele', /mesh\.triangles: vertex id 3 at index 2 is out of range, there are 3 vertices/],
    ['a negative segment id', { vertices: V, segments: [0, -1] }, 'poly', /mesh\.segments\[1\] is -1: expected a vertex id/],
    ['NaN vertex', { vertices: [0, NaN] }, 'node', /mesh\.vertices\[1\] is NaN: every coordinate must be a finite number/],
    ['odd vertices', { vertices: [0, 0, 1] }, 'node', /mesh\.vertices: length 3 is not a multiple of 2/],
    ['an unknown format', { vertices: V }, 'svg', /format: "svg": expected "node", "ele" or "poly"/],
  ];
  for (const [name, mesh, format, expect] of MESHES) row(`writeTriangle ${format}: ${name}`, mesh, (m) => writeTriangle(m, format), expect);
  row('writeTriangle: no mesh', null, () => writeTriangle(null, 'node'), /mesh: expected \{ vertices, triangles, segments, holes \}/);
  // Round trips, exact (shortest round-trip decimals), numbered from 1 in the files, 0-based back.
  const mesh = { vertices: [0.1, 0.2, 1 / 3, 0, 0, 1e-7], triangles: [0, 1, 2], segments: [0, 1, 1, 2, 2, 0], holes: [5, 5] };
  const poly = readTriangle(writeTriangle(mesh, 'poly'), 'poly');
  assert.deepEqual([...poly.vertices], mesh.vertices);
  assert.deepEqual([...poly.segments], mesh.segments);
  assert.deepEqual([...poly.holes], mesh.holes);
  assert.deepEqual([...readTriangle(writeTriangle(mesh, 'node'), 'node').vertices], mesh.vertices);
  assert.match(writeTriangle(mesh, 'ele'), /^1  3  0\n1  1  2  3\n/);
});

// ---- closed surfaces (x, y, z per vertex, outward triangles): mesh3d ----
const { mesh3d } = cm;
// The unit cube, outward: 8 vertices, 12 triangles.
const CV = [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1];
const CT = [0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5];
const withVertex = (k, x) => CV.map((v, i) => (i === k ? x : v));
const cubeMesh = (r, label) => {
  assert.equal(r.report.complete, true, `${label}: complete`);
  assert.ok(r.tetrahedra.length >= 4 * 5, `${label}: at least 5 tetrahedra`);
  assert.ok(Math.abs(r.report.quality.totalVolume - 1) < 1e-12, `${label}: volume 1`);
};
const SURFACES3 = {
  'empty input': [{ vertices: [], triangles: [] }, /surface\.triangles: no triangles: a polyhedron has at least four/],
  'points, no triangles': [{ vertices: CV, triangles: [] }, /surface\.triangles: no triangles/],
  NaN: [{ vertices: withVertex(5, NaN), triangles: CT }, /surface\.vertices\[5\] is NaN/],
  Infinity: [{ vertices: withVertex(6, Infinity), triangles: CT }, /surface\.vertices\[6\] is Infinity/],
  '-Infinity': [{ vertices: withVertex(2, -Infinity), triangles: CT }, /surface\.vertices\[2\] is -Infinity/],
  '1e300': [{ vertices: withVertex(3, 1e300), triangles: CT }, /surface\.vertices\[3\] = 1e300 is outside the range of the exact predicates/],
  '1e-300': [{ vertices: withVertex(7, 1e-300), triangles: CT }, /surface\.vertices\[7\] = 1e-300 is outside the range/],
  'vertices not a multiple of 3': [{ vertices: CV.slice(0, 23), triangles: CT }, /surface\.vertices: length 23 is not a multiple of 3 \(expected x, y, z per point\)/],
  'triangles not a multiple of 3': [{ vertices: CV, triangles: CT.slice(0, 34) }, /surface\.triangles: length 34 is not a multiple of 3/],
  'a triangle to a missing vertex': [{ vertices: CV, triangles: [...CT.slice(0, 35), 9] }, /surface\.triangles: triangle 11 \(triangles\[35\]\) uses vertex 9, out of range: there are 8 vertices/],
  'a negative id': [{ vertices: CV, triangles: [...CT.slice(0, 35), -1] }, /surface\.triangles\[35\] is -1: expected a vertex id/],
  'a fractional id': [{ vertices: CV, triangles: [...CT.slice(0, 35), 0.5] }, /surface\.triangles\[35\] is 0\.5: expected a vertex id/],
  'a repeated vertex (degenerate triangle)': [{ vertices: CV, triangles: [0, 0, 3, ...CT.slice(3)] }, /surface\.triangles: triangle 0 \(0 0 3\) repeats vertex 0/],
  'all points equal': [{ vertices: CV.map(() => 2), triangles: CT }, /surface\.triangles: triangle 0 \(0 2 3\) is degenerate: its three vertices are collinear/],
  'a vertex in no triangle': [{ vertices: [...CV, 2, 2, 2], triangles: CT }, /surface\.vertices: vertex 8 is used by no triangle/],
  'an open surface (a triangle missing)': [{ vertices: CV, triangles: CT.slice(3) }, /surface\.triangles: the surface is not closed/],
  'inward (every triangle reversed)': [{ vertices: CV, triangles: CT.map((_, i) => CT[i - (i % 3) + [0, 2, 1][i % 3]]) }, /surface\.triangles: the faces are oriented inward/],
  'one triangle flipped': [{ vertices: CV, triangles: [0, 3, 2, ...CT.slice(3)] }, /surface\.triangles: .*inconsistent orientation/],
  'self-intersecting (a corner pushed through the opposite face)': [{ vertices: withVertex(23, -0.5), triangles: CT }, /surface\.triangles: self-intersection/],
  'a flat closed surface (two triangles back to back)': [{ vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, 1, 2, 0, 2, 1] }, /surface\.triangles: (self-intersection|.*no volume)/],
  'a cube (the documented result)': [{ vertices: CV, triangles: CT }, cubeMesh],
};
test('mesh3d: the bad-input rows of closed surfaces', () => {
  for (const [rname, [surface, expect]] of Object.entries(SURFACES3)) row(`mesh3d: ${rname}`, surface, (s) => mesh3d(s), expect);
  row('mesh3d: a string in a plain array', { vertices: ['0', ...CV.slice(1)], triangles: CT }, (s) => mesh3d(s), /surface\.vertices\[0\] is the string "0": every coordinate must be a number/);
  row('mesh3d: not an object', 'cube', (s) => mesh3d(s), /surface: expected \{ vertices, triangles \}/);
  row('mesh3d: no triangles field', { vertices: CV }, (s) => mesh3d(s), /surface\.triangles: expected an array of vertex ids/);
});

// ---- options: unknown names, wrong types, out-of-range values, for every function with options ----
const P = { vertices: SQ, segments: SQS };
const ellipse = parametricCurve({ kind: 'ellipse', a: 1, b: 0.5 }, 200);
const SQ3 = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
const OPTIONS = [
  ['refine', () => refine(P, { minAngle: 'thirty' }), /options\.minAngle: invalid type: string "thirty"/],
  ['refine', () => refine(P, { minAngel: 30 }), /options: unknown field `minAngel`, expected one of minAngle/],
  ['refine', () => refine(P, { minAngle: 60 }), /minAngle: 60 degrees: expected a number in \[0, 60\)/],
  ['refine', () => refine(P, { minAngle: NaN }), /minAngle: NaN degrees/],
  ['refine', () => refine(P, { maxSteiner: -1 }), /options\.maxSteiner: -1: expected a non-negative integer/],
  ['refine', () => refine(P, { maxSteiner: 1.5 }), /options\.maxSteiner: 1\.5: expected a non-negative integer/],
  ['refine', () => refine(P, { size: 3 }), /options\.size: expected a function/],
  ['refine', () => refine(P, { size: () => NaN }), /options\.size returned NaN/],
  ['refine', () => refine(P, { size: () => { throw new Error('boom'); } }), /options\.size threw: boom/],
  ['refine', () => refine(P, { encroachment: 'disc' }), /options\.encroachment: unknown variant `disc`/],
  ['refine', () => refine(P, { order: 'random' }), /options\.order: unknown variant `random`/],
  ['refine', () => refine(P, 'fast'), /options: expected an object/],
  ['Refiner', () => new Refiner(P, { minAngle: 'thirty' }), /options\.minAngle: invalid type: string "thirty"/],
  ['Refiner', () => new Refiner(P, { minAngel: 30 }), /options: unknown field `minAngel`/],
  ['Refiner', () => { const r = new Refiner(P); r.free(); r.step(); }, /Refiner: used after free\(\)/],
  ['conforming', () => conforming(P, { maxSteinr: 3 }), /options: unknown field `maxSteinr`, expected one of maxSteiner/],
  ['conforming', () => conforming(P, { maxSteiner: 'x' }), /options\.maxSteiner: invalid type: string "x"/],
  ['crust', () => crust(SQ, { stage: true }), /options: unknown field `stage`, expected one of stages/],
  ['crust', () => crust(SQ, { stages: 'yes' }), /options\.stages: invalid type: string "yes"/],
  ['nnCrust', () => nnCrust(SQ, { stages: true }), /options: unknown field `stages`, this function takes no options/],
  ['epsilonSample', () => epsilonSample(ellipse, 0.3, { safty: 1 }), /options: unknown field `safty`, expected one of minSpacing, safety/],
  ['epsilonSample', () => epsilonSample(ellipse, 0.3, { minSpacing: 'a' }), /options\.minSpacing: invalid type: string "a"/],
  ['epsilonSample', () => epsilonSample(ellipse, NaN), /epsilon: NaN is not in \(0, 10\]/],
  ['epsilonSample', () => epsilonSample(ellipse, -1), /epsilon: -1 is not in \(0, 10\]/],
  ['epsilonSample', () => epsilonSample(ellipse, '0.3'), /epsilon: "0\.3": expected a number/],
  ['FeatureSize', () => { const f = new FeatureSize(ellipse); f.free(); f.atVertices(); }, /FeatureSize: used after free\(\)/],
  ['lloyd', () => lloyd(good, { iterations: 'ten' }), /options\.iterations: invalid type: string "ten"/],
  ['lloyd', () => lloyd(good, { iteration: 3 }), /options: unknown field `iteration`, expected one of iterations/],
  ['lloyd', () => lloyd(good, { iterations: -1 }), /options\.iterations: -1: expected a non-negative integer/],
  ['lloyd', () => lloyd(good, { density: 'even' }), /options\.density: unknown variant `even`/],
  ['odt', () => odt(good, { boundary: 'slid' }), /options\.boundary: unknown variant `slid`/],
  ['odt', () => odt(good, { timeLimit: -1 }), /timeLimit: -1: expected a number of milliseconds >= 0/],
  ['odt', () => odt(good, { iteratons: 1 }), /options: unknown field `iteratons`/],
  ['optimize', () => optimize(P, { step: 1 }), /options: unknown field `step`, expected one of refine, smoothing, steps, rounds, smooth/],
  ['optimize', () => optimize(P, { refine: { minAngle: 'thirty' } }), /minAngle: invalid type: string "thirty"/],
  ['optimize', () => optimize(P, { smooth: { iteration: 1 } }), /options\.smooth: unknown field `iteration`/],
  ['optimize', () => optimize(P, { smoothing: 'laplace' }), /options\.smoothing: unknown variant `laplace`/],
  ['quality', () => quality(good, 'x'), /targetArea: expected a number or a function/],
  ['quality', () => quality(good, NaN), /target: value NaN at index 0: expected a positive area/],
  ['quality', () => quality(good, () => -1), /target: value -1 at index 0: expected a positive area/],
  ['cvtCells', () => cvtCells(good, 'unif'), /density: `unif`: expected "meshSize" or "uniform"/],
  ['structuredMesh', () => structuredMesh(P, 'grd'), /kind: "grd": expected "grid", "deformed", "advancingFront" or "quadtree"/],
  ['structuredMesh', () => structuredMesh(P, 'grid', { sze: 1 }), /options: unknown field `sze`, expected one of size, maxTriangles/],
  ['structuredMesh', () => structuredMesh(P, 'grid', { size: 'big' }), /options\.size: invalid type: string "big"/],
  ['structuredMesh', () => structuredMesh(P, 'grid', { size: 1e-9 }), /size: h = 0\.000000001 asks for about \d+ triangles, more than maxTriangles/],
  ['structuredMesh', () => structuredMesh(P, 'grid', { size: Infinity }), /options\.size: Infinity: expected a finite number/],
  ['advancingFront', () => advancingFront(P, { maxTriangle: 1 }), /options: unknown field `maxTriangle`/],
  ['quadtreeCells', () => quadtreeCells(P, { size: 1e-9 }), /more than maxTriangles/],
  ['solvePoisson', () => solvePoisson(good, { f: 1, g: 0 }, { tol: 1 }), /options: unknown field `tol`, expected one of tolerance/],
  ['solvePoisson', () => solvePoisson(good, { f: 1, g: 0 }, { preconditioner: 'ilu' }), /options\.preconditioner: unknown variant `ilu`/],
  ['solvePoisson', () => solvePoisson(good, { F: 1, g: 0 }), /problem: unknown field `F`, expected one of f, g, exact/],
  ['solvePoisson', () => solvePoisson(good, { f: 1, g: 0 }, { maxIterations: -1 }), /options\.maxIterations: -1: expected a non-negative integer/],
  ['solvePoisson', () => solvePoisson(good, { f: () => NaN, g: 0 }), /f\(.*\) returned NaN: expected a finite number/],
  ['parametricCurve', () => parametricCurve({ kind: 'elipse', a: 1, b: 1 }), /shape\.kind: "elipse": expected one of "ellipse"/],
  ['parametricCurve', () => parametricCurve({ kind: 'ellipse', a: 1, c: 1 }), /shape: unknown field `c`, expected one of kind, a, b/],
  ['parametricCurve', () => parametricCurve({ kind: 'ellipse', a: 1, b: -1 }), /shape: b = -1 must be a positive number/],
  ['parametricCurve', () => parametricCurve({ kind: 'ellipse', a: 1, b: 1 }, -1), /n: -1: expected a non-negative integer/],
  ['parametricCurve', () => parametricCurve({ kind: 'ellipse', a: 1, b: 1 }, 1e12), /n: 1000000000000: expected a non-negative integer/],
  ['parametricCurve', () => parametricCurve({ kind: 'ellipse', a: 1, b: 1 }, 2), /n: 2 vertices; between 3 and 1000000/],
  ['freehandCurve', () => freehandCurve([0, 0, 1, 0, 1, 1], { close: true }), /options: unknown field `close`, expected one of closed, passes, n/],
  ['freehandCurve', () => freehandCurve([0, 0, 1, 0, 1, 1], { n: -5 }), /options\.n: -5: expected a non-negative integer/],
  ['freehandCurve', () => freehandCurve([0, 0, 1, 0, 1, 1], { closed: 'yes' }), /options\.closed: "yes": expected a boolean/],
  ['Delaunay.voronoi', () => new Delaunay(SQ).voronoi([0, 0, -1, -1]), /bounds: invalid bounds/],
  ['Delaunay.voronoi', () => new Delaunay(SQ).voronoi([0, 0, NaN, 1]), /bounds: invalid bounds/],
  ['Scene', () => new Scene(NaN, 10), /width: NaN: expected a number of device pixels/],
  ['Scene', () => new Scene(-1, 10), /width: -1: expected a number of device pixels/],
  ['Scene', () => new Scene(1e5, 10), /size: 100000 x 10 device pixels: each side must be between 1 and 16384/],
  ['Scene', () => { const s = new Scene(4, 4); s.free(); s.render(); }, /Scene: used after free\(\)/],
  ['crust3d', () => crust3d(SQ3, { normalangle: 1 }), /options: unknown field `normalangle`, expected one of normalAngle, sharpAngle, closeHoles, stages/],
  ['crust3d', () => crust3d(SQ3, { normalAngle: 'wide' }), /options\.normalAngle: invalid type: string "wide"/],
  ['crust3d', () => crust3d(SQ3, { normalAngle: -1 }), /options\.normalAngle: -1 is not a positive angle in radians/],
  ['crust3d', () => crust3d(SQ3, { normalAngle: Infinity }), /options\.normalAngle: inf is not a positive angle|options\.normalAngle: .*Infinity/],
  ['crust3d', () => crust3d(SQ3, { sharpAngle: Math.PI }), /options\.sharpAngle: 3\.14\d* is not an angle in \(pi, 2 pi\] radians/],
  ['crust3d', () => crust3d(SQ3, { stages: 1 }), /options\.stages: invalid type/],
  ['crust3d', () => crust3d(SQ3, [1]), /options: expected an object/],
  ['cocone', () => cocone(SQ3, { theta: 2 }), /options\.theta: 2 is not an angle in \(0, pi \/ 2\) radians/],
  ['cocone', () => cocone(SQ3, { theta: 0 }), /options\.theta: 0 is not an angle in \(0, pi \/ 2\) radians/],
  ['cocone', () => cocone(SQ3, { theta: NaN }), /options\.theta: NaN is not an angle/],
  ['cocone', () => cocone(SQ3, { theta: '0.3' }), /options\.theta: invalid type: string "0\.3"/],
  ['cocone', () => cocone(SQ3, { normalAngle: 1 }), /options: unknown field `normalAngle`, expected one of theta, sharpAngle, closeHoles, stages/],
  ['cocone', () => cocone(SQ3, { sharpAngle: 7 }), /options\.sharpAngle: 7 is not an angle in \(pi, 2 pi\]/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'cylinder', radius: 1 }, 10), /shape\.kind: "cylinder": expected one of "sphere", "ellipsoid", "torus"/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'ellipsoid', a: 1, b: 1 }, 10), /shape: missing field `c`/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'ellipsoid', a: 1, b: 1, c: 1, d: 1 }, 10), /shape: unknown field `d`, expected one of kind, a, b, c/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'sphere', radius: -1 }, 10), /shape\.radius: -1: expected a positive finite size/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'sphere', radius: NaN }, 10), /shape\.radius: NaN: expected a positive/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'torus', major: 1, minor: 1 }, 10), /shape\.minor: 1: must be below shape\.major \(1\)/],
  ['surfaceSamples', () => surfaceSamples('sphere', 10), /shape: expected an object/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'sphere', radius: 1 }, NaN), /n: NaN: expected a non-negative integer/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'sphere', radius: 1 }, 1e8), /n: 100000000 samples asked for; the limit is 10000000/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'sphere', radius: 1 }, '10'), /n: expected a number/],
  ['surfaceSamples', () => surfaceSamples({ kind: 'sphere', radius: 1 }, 10, 0.5), /seed: 0\.5: expected a non-negative integer/],
  ['readSurface', () => readSurface('0 0 0\n', 'stl'), /format: "stl": expected "xyz", "ply", "off" or "obj"/],
  ['writeSurface', () => writeSurface({ vertices: [0, 0, 0] }, 'xyz'), /format: "xyz": expected "off", "ply" or "obj"/],
  ['writeSurface', () => writeSurface(null, 'off'), /surface: expected \{ vertices, triangles \}/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { radiusedge: 2 }), /options: unknown field `radiusedge`, expected one of radiusEdge, maxVolume, maxSteiner/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { radiusEdge: 'tight' }), /options\.radiusEdge: invalid type: string "tight"/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { radiusEdge: 0.5 }), /options\.radiusEdge: must be at least 1, got 0\.5/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { maxVolume: -1 }), /options\.maxVolume: must be positive, got -1/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { maxVolume: NaN }), /options\.maxVolume: must be positive, got NaN/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { maxSteiner: 1.5 }), /options\.maxSteiner: 1\.5: expected a non-negative integer/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { odtIterations: -1 }), /options\.odtIterations: -1: expected a non-negative integer/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { sliverAngle: -5 }), /options\.sliverAngle: must be in \[0, 70\] degrees/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, { splitEncroachedSubfaces: 'yes' }), /options\.splitEncroachedSubfaces: invalid type: string "yes"/],
  ['mesh3d', () => mesh3d({ vertices: CV, triangles: CT }, 2), /options: expected an object/],
];
test('options: unknown names, wrong types and bad values give an Error naming the option, for every function with options', () => {
  for (const [fname, call, expect] of OPTIONS) row(`${fname} ${call.toString().slice(6, 90)}`, null, call, expect);
  // Documented results rather than errors: a negative maxArea means no bound (as a region's), a
  // size of 0 or less is automatic, free() twice is harmless, find(NaN) finds nothing.
  row('refine maxArea -1', null, () => refine(P, { maxArea: -1 }), (m) => assert.equal(m.triangles.length, 6));
  row('structuredMesh size 0', null, () => structuredMesh(P, 'grid', { size: 0 }), MESH);
  row('free() twice', null, () => { for (const o of [new Refiner(P), new FeatureSize(ellipse), new Scene(2, 2)]) { o.free(); o.free(); } return 1; }, (r) => assert.equal(r, 1));
  row('Delaunay.find(NaN)', null, () => new Delaunay(SQ).find(NaN, 0), (r) => assert.equal(r, -1));
});

test('more points than crustmesh::delaunay::MAX_POINTS: tested in Rust only (10^7 points would put 160 MB into wasm memory for good); the JS error path is the same Error', () => {
  // What can be checked cheaply here: the error of a too-long array comes from the same validation
  // (Rust names the count and the limit: crates/crustmesh/tests/bad_input.rs).
  assert.throws(() => triangulate({ length: 3 }), /coords\[0\] is of type undefined/);
});
