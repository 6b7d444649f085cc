// 3D meshing through the packed package: mesh3d on a box, an icosphere and a torus (built in
// tests/mesh3d-helpers.mjs), checked independently of the library: every tetrahedron positively
// oriented (exact, robust-predicates), the volume and the boundary of the surface (the boundary
// faces tile each input triangle), symmetric neighbours, the surface's vertices kept; the report
// against measures recomputed here; budgets; options and bad surfaces giving plain Errors naming
// the problem; inputs never modified.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { mesh3d, crust3d, surfaceSamples, writeTetMesh } from 'crustmesh';
import { box, icosphere, torus, reversed, checkMesh3d, surfaceVolume, dihedralAngles } from './mesh3d-helpers.mjs';

await init();

const CASES = [
  // name, surface, options
  ['the unit cube', box(1), undefined],
  ['a box 1.5 x 1 x 0.75 away from the origin, maxVolume 0.01', box(1.5, 1, 0.75, [1e3, -20, 7]), { maxVolume: 0.01 }],
  ['an icosphere (320 triangles)', icosphere(1, 2), {}],
  ['a torus 12 x 6 (genus 1, not convex)', torus(1, 0.4, 12, 6), { radiusEdge: 2 }],
];

for (const [name, surface, options] of CASES) {
  test(`mesh3d on ${name}: positive tetrahedra filling the surface exactly, symmetric neighbours, the report of this mesh`, () => {
    const before = { vertices: surface.vertices.slice(), triangles: surface.triangles.slice() };
    const m = mesh3d(surface, options);
    assert.deepEqual(surface, before, 'the input was modified');
    assert.equal(m.report.complete, true, `complete: ${JSON.stringify(m.report.conform)} ${JSON.stringify(m.report.refine)}`);
    const measured = checkMesh3d(surface, m, name);

    // The report describes this mesh.
    const r = m.report;
    const q = r.quality;
    assert.ok(r.stages.length >= 1, 'stages');
    assert.equal(r.stages[0].stage, 'delaunay refinement');
    for (const s of r.stages) {
      assert.equal(typeof s.stage, 'string');
      assert.ok(s.tetrahedra > 0 && s.minDihedral > 0 && s.maxDihedral < 180 && s.maxRadiusEdge > 0, `stage ${s.stage}: ${JSON.stringify(s)}`);
      assert.equal(s.histogram.length, 18);
      assert.equal(s.histogram.reduce((a, b) => a + b, 0), 6 * s.tetrahedra, `stage ${s.stage}: six angles per tetrahedron in the histogram`);
      assert.ok(Math.abs(s.totalVolume - measured.surfaceVolume) <= 1e-9 * measured.surfaceVolume, `stage ${s.stage}: total volume ${s.totalVolume}`);
    }
    // Sliver removal never lowers the smallest dihedral angle (documented in mesh3d::slivers).
    for (let k = 1; k < r.stages.length; k++) {
      assert.ok(r.stages[k].minDihedral >= r.stages[k - 1].minDihedral, `${r.stages[k].stage}: min dihedral ${r.stages[k].minDihedral} < ${r.stages[k - 1].minDihedral} before`);
    }
    // Delaunay refinement met the radius-edge bound (sliver removal trades it for dihedral angles).
    const bound = options?.radiusEdge ?? 2;
    assert.ok(r.stages[0].maxRadiusEdge <= bound * (1 + 1e-12), `after refinement: radius-edge ${r.stages[0].maxRadiusEdge} > ${bound}`);
    assert.equal(q.tetrahedra, measured.tetrahedra);
    assert.ok(q.minDihedral > 0, `minDihedral ${q.minDihedral}`);
    assert.ok(Math.abs(q.minDihedral - measured.minDihedral) < 1e-9, `minDihedral ${q.minDihedral}, measured ${measured.minDihedral}`);
    assert.ok(Math.abs(q.maxDihedral - measured.maxDihedral) < 1e-9, `maxDihedral ${q.maxDihedral}, measured ${measured.maxDihedral}`);
    assert.ok(Math.abs(q.totalVolume - measured.volume) <= 1e-12 * measured.volume, 'quality.totalVolume');
    const last = { ...r.stages.at(-1) };
    delete last.stage;
    assert.deepEqual(q, last, 'the final quality is the last stage\'s');
    assert.equal(r.conform.complete, true);
    assert.equal(r.refine.complete, true);
    assert.equal(r.refine.badLeft, 0);
    assert.ok(r.conform.edgePoints + r.conform.facePoints <= r.steinerPoints, 'boundary points are Steiner points');
    if (options?.maxVolume !== undefined) {
      assert.ok(r.stages[0].tetrahedra >= measured.volume / options.maxVolume, 'enough tetrahedra for maxVolume');
    }
  });
}

test('mesh3d: the same surface gives the same mesh (deterministic), as plain arrays or typed arrays', () => {
  const s = box(1.5, 1, 0.75, [1e3, -20, 7]);
  const a = mesh3d(s, { maxVolume: 0.01 });
  const plain = { vertices: Array.from(s.vertices), triangles: Array.from(s.triangles) };
  const copy = structuredClone(plain);
  const b = mesh3d(plain, { maxVolume: 0.01 });
  assert.deepEqual(plain, copy, 'the plain input was modified');
  assert.deepEqual(b, a);
  checkMesh3d(s, a, 'box');
});

test('mesh3d: options change the mesh as documented (a volume bound, a tighter radius-edge bound, no sliver removal)', () => {
  const s = box(2);
  const coarse = mesh3d(s);
  const fine = mesh3d(s, { maxVolume: 0.01 });
  checkMesh3d(s, fine, 'maxVolume 0.01');
  assert.ok(fine.tetrahedra.length / 4 >= 800, `at least 8 / 0.01 tetrahedra: ${fine.tetrahedra.length / 4}`);
  assert.ok(fine.tetrahedra.length > coarse.tetrahedra.length);
  const tight = mesh3d(s, { radiusEdge: 1.3, maxVolume: 0.05 });
  checkMesh3d(s, tight, 'radiusEdge 1.3');
  assert.ok(tight.report.stages[0].maxRadiusEdge <= 1.3 * (1 + 1e-12), `radius-edge ${tight.report.stages[0].maxRadiusEdge}`);
  const none = mesh3d(s, { maxVolume: 0.05, odtIterations: 0, perturbationRounds: 0, exudationRounds: 0 });
  checkMesh3d(s, none, 'no sliver removal');
  // Without smoothing, perturbation or exudation the Steiner points stay where refinement put them.
  const first = none.report.stages[0];
  assert.equal(none.report.quality.minDihedral, first.minDihedral);
  // sliverAngle only changes what is counted.
  const counted = mesh3d(s, { maxVolume: 0.05, odtIterations: 0, perturbationRounds: 0, exudationRounds: 0, sliverAngle: 70 });
  assert.deepEqual(counted.tetrahedra, none.tetrahedra);
  let below70 = 0;
  for (let t = 0; t < none.tetrahedra.length / 4; t++) {
    const p = [0, 1, 2, 3].map((j) => {
      const i = none.tetrahedra[4 * t + j];
      return [none.vertices[3 * i], none.vertices[3 * i + 1], none.vertices[3 * i + 2]];
    });
    if (Math.min(...dihedralAngles(p)) < 70) below70++;
  }
  assert.equal(counted.report.quality.slivers, below70, 'slivers below 70 degrees, counted here');
});

test('mesh3d: exudation gives weights within their bound, moves no vertex and never lowers the smallest angle', () => {
  const s = torus(1, 0.4, 12, 6);
  const base = { maxVolume: 0.004, odtIterations: 0, perturbationRounds: 0 };
  const none = mesh3d(s, { ...base, exudationRounds: 0 });
  const ex = mesh3d(s, base);
  checkMesh3d(s, ex, 'exudation alone');
  assert.deepEqual(ex.vertices, none.vertices, 'no vertex moved');
  assert.deepEqual(ex.boundary, none.boundary, 'the same boundary faces');
  assert.ok(none.weights.every((w) => w === 0), 'no exudation, no weights');
  assert.deepEqual(ex.report.stages.map((q) => q.stage), ['delaunay refinement', 'exudation']);
  const [before, after] = ex.report.stages;
  assert.ok(after.minDihedral > before.minDihedral, `smallest dihedral ${before.minDihedral} -> ${after.minDihedral}`);
  assert.ok(after.slivers < before.slivers, `slivers ${before.slivers} -> ${after.slivers}`);
  assert.ok(ex.report.exudation.weighted > 0 && ex.report.exudation.pumped >= ex.report.exudation.weighted, JSON.stringify(ex.report.exudation));
  // Each weight is at most (0.45 N)^2, N the shortest edge at the vertex before exudation.
  const V = none.vertices;
  const nearest = new Float64Array(V.length / 3).fill(Infinity);
  for (let t = 0; t < none.tetrahedra.length / 4; t++) {
    for (let i = 0; i < 4; i++) {
      for (let j = 0; j < 4; j++) {
        const [a, b] = [none.tetrahedra[4 * t + i], none.tetrahedra[4 * t + j]];
        if (a !== b) nearest[a] = Math.min(nearest[a], Math.hypot(V[3 * a] - V[3 * b], V[3 * a + 1] - V[3 * b + 1], V[3 * a + 2] - V[3 * b + 2]));
      }
    }
  }
  ex.weights.forEach((w, v) => assert.ok(w >= 0 && w <= (0.45 * nearest[v]) ** 2 * (1 + 1e-12), `weight ${w} of vertex ${v}, nearest ${nearest[v]}`));
  // A smaller ratio bounds the weights tighter.
  const small = mesh3d(s, { ...base, exudationWeightRatio: 0.1 });
  small.weights.forEach((w, v) => assert.ok(w <= (0.1 * nearest[v]) ** 2 * (1 + 1e-12), `ratio 0.1: weight ${w} of vertex ${v}`));
  assert.throws(() => mesh3d(s, { exudationWeightRatio: 0.5 }), /options\.exudationWeightRatio: must be in \(0, 0\.5\), got 0\.5/);
  assert.throws(() => mesh3d(s, { exudationRounds: -1 }), /options\.exudationRounds: -1: expected a non-negative integer/);
});

test('mesh3d: onProgress sees every stage in order with counts below their budgets, and changes nothing', () => {
  const s = torus(1, 0.4, 12, 6);
  const seen = [];
  const options = { maxVolume: 0.01, onProgress: (p) => seen.push(p) };
  const m = mesh3d(s, options);
  assert.equal(typeof options.onProgress, 'function', 'the options object is not modified');
  const plain = mesh3d(s, { maxVolume: 0.01 });
  assert.deepEqual(m.tetrahedra, plain.tetrahedra, 'the same mesh with or without onProgress');
  const order = ['boundary recovery', 'delaunay refinement', 'odt', 'perturbation', 'exudation'];
  const stages = [...new Set(seen.map((p) => p.stage))];
  assert.deepEqual(stages, order.filter((x) => stages.includes(x)), `stages in order: ${stages}`);
  for (const x of ['boundary recovery', 'delaunay refinement', 'odt']) assert.ok(stages.includes(x), `${x} reported`);
  for (const p of seen) assert.ok(Number.isInteger(p.done) && p.done >= 0 && p.done < p.total, JSON.stringify(p));
  const passes = seen.filter((p) => p.stage === 'delaunay refinement');
  assert.equal(passes.length, m.report.refine.passes, 'one call per refinement pass');
  assert.ok(passes.every((p, k) => p.done === k && p.total === 200), 'passes counted from 0, of at most maxPasses');
  // A throwing callback: its error comes out; a non-function is named.
  assert.throws(() => mesh3d(s, { maxVolume: 0.01, onProgress: () => { throw new Error('stop here'); } }), /stop here/);
  assert.throws(() => mesh3d(s, { onProgress: 3 }), /options\.onProgress: expected a function/);
});

test('mesh3d: a Steiner budget too small gives an incomplete mesh, still of positive tetrahedra with symmetric neighbours, never more points than the budget', () => {
  const s = torus(1, 0.4, 12, 6);
  for (const maxSteiner of [0, 5, 40]) {
    const m = mesh3d(s, { maxSteiner });
    assert.equal(m.report.complete, false, `maxSteiner ${maxSteiner}: complete`);
    assert.ok(m.report.steinerPoints <= maxSteiner, `maxSteiner ${maxSteiner}: ${m.report.steinerPoints} Steiner points`);
    assert.ok(m.vertices.length / 3 <= s.vertices.length / 3 + maxSteiner, `maxSteiner ${maxSteiner}: ${m.vertices.length / 3} vertices`);
    checkMesh3d(s, m, `maxSteiner ${maxSteiner}`, { complete: false, keepsVertices: false });
  }
});

test('mesh3d: an incomplete mesh keeps the surface\'s vertices with their ids (Mesh3d::vertices documents "same ids")', () => {
  const s = torus(1, 0.4, 12, 6);
  for (const maxSteiner of [0, 5]) checkMesh3d(s, mesh3d(s, { maxSteiner }), `maxSteiner ${maxSteiner}`, { complete: false });
});

test('mesh3d: an icosphere (80 triangles) with maxVolume 0.005 completes', () => {
  const s = icosphere(1, 1);
  const m = mesh3d(s, { maxVolume: 0.005 });
  assert.equal(m.report.complete, true, JSON.stringify(m.report.conform));
  checkMesh3d(s, m, 'icosphere, maxVolume 0.005');
});

test('mesh3d accepts a reconstruction (extra fields are ignored): it meshes what crust3d made of sphere samples', () => {
  const samples = surfaceSamples({ kind: 'sphere', radius: 1 }, 80, 3);
  const r = crust3d(samples);
  assert.equal(r.report.closed, true);
  assert.equal(r.unused.length, 0, 'every sample on the surface (mesh3d wants every vertex used)');
  const m = mesh3d(r);
  assert.equal(m.report.complete, true);
  const measured = checkMesh3d(r, m, 'crust3d of 80 sphere samples');
  // Inscribed in the unit sphere, and not far inside it.
  assert.ok(measured.volume < (4 / 3) * Math.PI && measured.volume > 0.8 * (4 / 3) * Math.PI, `volume ${measured.volume}`);
});

const CUBE = box(1);
const opts = (o) => () => mesh3d(CUBE, o);
test('mesh3d options: unknown names, wrong types and out-of-range values throw a plain Error naming the option', () => {
  const rows = [
    [{ radiusedge: 2 }, /options: unknown field `radiusedge`, expected one of radiusEdge, maxVolume/],
    [{ minAngle: 20 }, /options: unknown field `minAngle`/],
    [{ radiusEdge: '2' }, /options\.radiusEdge: invalid type: string "2"/],
    [{ radiusEdge: 0.9 }, /options\.radiusEdge: must be at least 1, got 0\.9/],
    [{ radiusEdge: NaN }, /options\.radiusEdge: must be at least 1, got NaN/],
    [{ maxVolume: -1 }, /options\.maxVolume: must be positive, got -1/],
    [{ maxVolume: 0 }, /options\.maxVolume: must be positive, got 0/],
    [{ maxSteiner: -1 }, /options\.maxSteiner: -1: expected a non-negative integer/],
    [{ maxSteiner: 2.5 }, /options\.maxSteiner: 2\.5: expected a non-negative integer/],
    [{ maxPasses: NaN }, /options\.maxPasses: NaN: expected a non-negative integer/],
    [{ odtIterations: -3 }, /options\.odtIterations: -3: expected a non-negative integer/],
    [{ perturbationRounds: 0.5 }, /options\.perturbationRounds: 0\.5: expected a non-negative integer/],
    [{ sliverAngle: 80 }, /options\.sliverAngle: must be in \[0, 70\] degrees, got 80/],
    [{ protectBelowDegrees: 200 }, /options\.protectBelowDegrees: must be in \[0, 180\], got 200/],
    [{ encroachmentMargin: 0.5 }, /options\.encroachmentMargin: must be in \[0, 0\.5\), got 0\.5/],
    [{ splitEncroachedSubfaces: 1 }, /options\.splitEncroachedSubfaces: invalid type/],
    ['fine', /options: expected an object/],
    [[2], /options: expected an object/],
  ];
  for (const [o, expect] of rows) {
    assert.throws(opts(o), (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && expect.test(e.message), `${JSON.stringify(o)} -> ${expect}`);
  }
  // null and undefined are the defaults; Infinity is "no limit" for counts and bounds.
  assert.deepEqual(mesh3d(CUBE, null).tetrahedra, mesh3d(CUBE).tetrahedra);
  assert.deepEqual(mesh3d(CUBE, { maxSteiner: Infinity, maxVolume: Infinity }).tetrahedra, mesh3d(CUBE).tetrahedra);
});

test('mesh3d: bad surfaces throw a plain Error naming the problem (and the triangles), the input untouched', () => {
  const c = box(1);
  const v = Array.from(c.vertices);
  const t = Array.from(c.triangles);
  // Two boxes overlapping, one surface with separate vertex ids: a self-intersection.
  const other = box(1, 1, 1, [0.5, 0.5, 0.5]);
  const overlapping = { vertices: [...v, ...other.vertices], triangles: [...t, ...Array.from(other.triangles, (i) => i + 8)] };
  // The top corner pushed through the bottom face: folded, self-intersecting.
  const pushed = { vertices: v.map((x, k) => (k === 23 ? -0.5 : x)), triangles: t };
  const flipped = t.slice();
  [flipped[1], flipped[2]] = [flipped[2], flipped[1]];
  const rows = [
    ['open (a triangle missing)', { vertices: v, triangles: t.slice(3) }, /surface\.triangles: the surface is not closed/],
    ['inward', reversed(c), /surface\.triangles: the faces are oriented inward \(signed volume -1 < 0\)/],
    ['one triangle flipped', { vertices: v, triangles: flipped }, /surface\.triangles: .*inconsistent orientation/],
    ['two overlapping boxes', overlapping, /surface\.triangles: self-intersection: triangles \d+ \(.*\) and \d+ \(.*\) intersect/],
    ['a corner pushed through the opposite face', pushed, /surface\.triangles: self-intersection/],
    ['NaN', { vertices: v.map((x, k) => (k === 4 ? NaN : x)), triangles: t }, /surface\.vertices\[4\] is NaN/],
    ['Infinity', { vertices: v.map((x, k) => (k === 7 ? Infinity : x)), triangles: t }, /surface\.vertices\[7\] is Infinity/],
    ['no triangles', { vertices: v, triangles: [] }, /surface\.triangles: no triangles/],
    ['an id out of range', { vertices: v, triangles: [...t.slice(0, 35), 8] }, /surface\.triangles: triangle 11 \(triangles\[35\]\) uses vertex 8, out of range/],
    ['a vertex in no triangle', { vertices: [...v, 5, 5, 5], triangles: t }, /surface\.vertices: vertex 8 is used by no triangle/],
    ['not an object', 'cube', /surface: expected \{ vertices, triangles \}/],
    ['no triangles field', { vertices: v }, /surface\.triangles: expected an array of vertex ids/],
    ['a negative id', { vertices: v, triangles: [-1, ...t.slice(1)] }, /surface\.triangles\[0\] is -1: expected a vertex id/],
    ['a string coordinate', { vertices: ['0', ...v.slice(1)], triangles: t }, /surface\.vertices\[0\] is the string "0"/],
  ];
  for (const [name, s, expect] of rows) {
    const before = structuredClone(s);
    assert.throws(() => mesh3d(s), (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && expect.test(e.message), `${name} -> ${expect}`);
    assert.deepEqual(s, before, `${name}: the input was modified`);
  }
  // The module still answers.
  checkMesh3d(c, mesh3d(c), 'after the errors');
});

test('mesh3d: an option set to undefined is an option left out (TypeScript optional fields)', () => {
  const s = box(1);
  const a = mesh3d(s, { maxVolume: undefined, radiusEdge: undefined });
  const b = mesh3d(s, {});
  assert.deepEqual(a.tetrahedra, b.tetrahedra);
  assert.deepEqual(a.vertices, b.vertices);
  assert.throws(() => mesh3d(s, { maxVolume: null }), /options\.maxVolume/);
});

test('writeTetMesh: Medit .mesh and TetGen .node/.ele hold the mesh exactly, 1-based; bad meshes are named', () => {
  const m = mesh3d(box(1), { maxVolume: 0.05 });
  const lines = (text) => text.split('\n').map((l) => l.trim()).filter((l) => l.length && !l.startsWith('#'));
  // Medit: sections of a count and its rows, ids from 1, a reference last.
  const medit = lines(writeTetMesh(m, 'mesh'));
  const section = (name, per) => {
    const at = medit.indexOf(name);
    assert.ok(at >= 0, `${name} section`);
    const count = Number(medit[at + 1]);
    return medit.slice(at + 2, at + 2 + count).flatMap((row) => row.split(/\s+/).slice(0, per).map(Number));
  };
  assert.deepEqual(section('Vertices', 3), [...m.vertices], 'vertices to the last bit');
  assert.deepEqual(section('Tetrahedra', 4), [...m.tetrahedra].map((v) => v + 1));
  assert.deepEqual(section('Triangles', 3), [...m.boundary].map((v) => v + 1));
  assert.equal(medit.at(-1), 'End');
  // TetGen: a header, then numbered rows.
  const node = lines(writeTetMesh(m, 'node'));
  assert.deepEqual(node[0].split(/\s+/).map(Number), [m.vertices.length / 3, 3, 0, 0]);
  assert.deepEqual(node.slice(1).flatMap((r) => r.split(/\s+/).slice(1).map(Number)), [...m.vertices]);
  const ele = lines(writeTetMesh(m, 'ele'));
  assert.deepEqual(ele[0].split(/\s+/).map(Number), [m.tetrahedra.length / 4, 4, 0]);
  assert.deepEqual(ele.slice(1).flatMap((r) => r.split(/\s+/).slice(1).map(Number)), [...m.tetrahedra].map((v) => v + 1));
  const before = Float64Array.from(m.vertices);
  assert.throws(() => writeTetMesh({ vertices: [0, 0, 0, 1], tetrahedra: [] }, 'mesh'), /mesh\.vertices: length 4 is not a multiple of 3/);
  assert.throws(() => writeTetMesh({ vertices: m.vertices, tetrahedra: [0, 1, 2, m.vertices.length] }, 'ele'), /mesh\.tetrahedra: vertex id \d+ at index 3 is out of range/);
  assert.throws(() => writeTetMesh({ vertices: m.vertices, tetrahedra: [0, 1, 2, -1] }, 'ele'), /mesh\.tetrahedra\[3\] is -1/);
  assert.throws(() => writeTetMesh({ vertices: [0, 0, NaN], tetrahedra: [] }, 'node'), /mesh\.vertices\[2\] is NaN/);
  assert.throws(() => writeTetMesh(m, 'vtk'), /format: "vtk": expected "mesh", "node" or "ele"/);
  assert.deepEqual(m.vertices, before, 'the input is not modified');
});
