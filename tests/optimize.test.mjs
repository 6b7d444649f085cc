// Mesh optimisation through the packed package: lloyd, odt, optimize, quality, cvtCells. Each result
// is checked with the independent mesh checker of tests/mesh-helpers.mjs (exact predicates from
// robust-predicates, angles by atan2, areas by the shoelace formula) and against its own input.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { refine, lloyd, odt, optimize, quality, cvtCells } from 'crustmesh';
import { checkMesh, domain, measure, randomDomain, triangleAngles } from './mesh-helpers.mjs';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { repoRoot } from './helpers.mjs';

await init();

const square = domain('square', [0, 0, 1, 0, 1, 1, 0, 1]);
const annulus = (() => {
  const ring = (n, r, sign) => Array.from({ length: 2 * n }, (_, i) => 0.5 + r * (i % 2 ? Math.sin : Math.cos)((sign * 2 * Math.PI * (i >> 1)) / n));
  return domain('annulus', ring(48, 0.5, 1), [ring(16, 0.15, -1)], [0.5, 0.5]);
})();

function angleRange(mesh) {
  let lo = 180;
  let hi = 0;
  const v = mesh.vertices;
  for (let t = 0; t < mesh.triangles.length; t += 3) {
    const [a, b, c] = [mesh.triangles[t], mesh.triangles[t + 1], mesh.triangles[t + 2]];
    for (const x of triangleAngles(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], v[2 * c], v[2 * c + 1])) {
      lo = Math.min(lo, x);
      hi = Math.max(hi, x);
    }
  }
  return [lo, hi];
}

const copy = (m) => ({ vertices: m.vertices.slice(), triangles: m.triangles.slice(), segments: m.segments.slice() });

for (const dom of [square, annulus, randomDomain(5)]) {
  for (const [name, smooth] of [['lloyd', lloyd], ['odt', odt]]) {
    test(`${name} on ${dom.name}: a valid mesh of the same domain, same vertex ids and segments, angle range kept, input untouched`, () => {
      const mesh = refine(dom.pslg, { minAngle: 28, maxArea: dom.area / 700, encroachment: 'circle' });
      const before = copy(mesh);
      const out = smooth(mesh, { iterations: 40 });
      assert.deepEqual(copy(mesh), before, 'the input mesh was modified');
      checkMesh(out, dom);
      assert.equal(out.vertices.length, mesh.vertices.length);
      assert.deepEqual([...out.segments], [...mesh.segments]);
      // Fixed boundary (the default): every vertex on a segment stays.
      for (const v of mesh.segments) assert.deepEqual([out.vertices[2 * v], out.vertices[2 * v + 1]], [mesh.vertices[2 * v], mesh.vertices[2 * v + 1]]);
      const [lo, hi] = angleRange(mesh);
      const [lo2, hi2] = angleRange(out);
      assert.ok(lo2 >= lo - 1e-9 && hi2 <= hi + 1e-9, `angle range [${lo}, ${hi}] -> [${lo2}, ${hi2}]`);
      const h = out.history;
      assert.equal(h.energy.length, h.iterations + 1);
      if (name === 'odt') assert.ok(h.energy.at(-1) < h.energy[0], 'ODT energy lowered');
      assert.ok(Math.abs(h.maxAngle.at(-1) - hi2) < 1e-6 && Math.abs(out.stats.maxAngle - hi2) < 1e-6);
    });
  }
}

test('on the square refined at 28 degrees (diametral circles), lloyd and odt lower the largest angle by 5 degrees and never lower the smallest', () => {
  const mesh = refine(square.pslg, { minAngle: 28, maxArea: 0.001, encroachment: 'circle' });
  const [lo, hi] = angleRange(mesh);
  for (const smooth of [lloyd, odt]) {
    const [lo2, hi2] = angleRange(smooth(mesh, { iterations: 100 }));
    assert.ok(lo2 >= lo && hi2 <= hi - 5, `${smooth.name}: [${lo}, ${hi}] -> [${lo2}, ${hi2}]`);
  }
});

test('lloyd with a uniform density lowers the CVT energy at every iteration; sliding keeps boundary vertices on their segments', () => {
  const dom = randomDomain(8);
  const mesh = refine(dom.pslg, { minAngle: 25, maxArea: dom.area / 400 });
  const out = lloyd(mesh, { iterations: 25, tolerance: 0, density: 'uniform', boundary: 'slide' });
  const e = out.history.energy;
  for (let k = 1; k < e.length; k++) assert.ok(e[k] <= e[k - 1] * (1 + 1e-12), `energy rose at ${k}: ${e[k - 1]} -> ${e[k]}`);
  checkMesh(out, dom);
  let slid = 0;
  for (let s = 0; s < out.segments.length; s += 2) for (const v of [out.segments[s], out.segments[s + 1]]) slid += out.vertices[2 * v] !== mesh.vertices[2 * v] ? 1 : 0;
  assert.ok(slid > 0, 'no boundary vertex slid');
});

test('optimize alternates refinement and smoothing and ends with every bound met', () => {
  const maxArea = annulus.area / 500;
  const out = optimize(annulus.pslg, { refine: { minAngle: 30, maxArea }, smoothing: 'odt', steps: 5, rounds: 3, smooth: { keepAngleRange: false } });
  checkMesh(out, annulus, { minAngle: 30, maxArea });
  const p = out.phases;
  assert.equal(p.kind[0], 'refine');
  assert.equal(p.kind.at(-1), 'refine');
  assert.ok(p.kind.includes('smooth'));
  assert.equal(p.angleHistograms.length, 180 * p.kind.length);
  for (let k = 0; k < p.kind.length; k++) {
    const bins = p.angleHistograms.subarray(180 * k, 180 * k + 180).reduce((a, b) => a + b, 0);
    assert.equal(bins, 3 * p.triangles[k], `phase ${k}: three angles per triangle`);
  }
  assert.equal(p.triangles.at(-1), out.triangles.length / 3);
});

test('quality agrees with a direct computation', () => {
  const dom = randomDomain(3);
  const mesh = refine(dom.pslg, { minAngle: 25, maxArea: dom.area / 300 });
  const q = quality(mesh, (x, y) => dom.area / 300);
  const per = measure(mesh.vertices, mesh.triangles);
  const [lo, hi] = angleRange(mesh);
  assert.equal(q.triangles, per.length);
  assert.ok(Math.abs(q.minAngle - lo) < 1e-9 && Math.abs(q.maxAngle - hi) < 1e-9);
  assert.equal(q.angleHistogram.reduce((a, b) => a + b, 0), 3 * per.length);
  const worst = Math.min(...per.map((p) => p.minAngle));
  assert.ok(Math.abs(q.radiusEdge.max - 1 / (2 * Math.sin((worst * Math.PI) / 180))) < 1e-9);
  const areas = per.map((p) => p.area);
  assert.ok(Math.abs(q.area.max - Math.max(...areas)) < 1e-15 && q.size.max <= 1 + 1e-12);
  assert.equal(quality(mesh).size, undefined);
});

test('cvtCells: the clipped cells cover the domain, each piece inside it', () => {
  const mesh = refine(annulus.pslg, { minAngle: 25, maxArea: annulus.area / 300, encroachment: 'circle' });
  const c = cvtCells(mesh, 'uniform');
  const total = c.areas.reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(total - annulus.area) < 1e-9 * annulus.area, `cells cover ${total} of ${annulus.area}`);
  assert.equal(c.offsets.length, c.owners.length + 1);
  assert.equal(c.centroids.length, mesh.vertices.length);
  for (let k = 0; k < c.owners.length; k++) {
    let [x, y] = [0, 0];
    const n = c.offsets[k + 1] - c.offsets[k];
    for (let i = c.offsets[k]; i < c.offsets[k + 1]; i++) [x, y] = [x + c.coords[2 * i] / n, y + c.coords[2 * i + 1] / n];
    const r = Math.hypot(x - 0.5, y - 0.5);
    assert.ok(r < 0.5 + 1e-12 && r > 0.15 * Math.cos(Math.PI / 16) - 1e-12, `piece ${k} outside the annulus (r = ${r})`);
  }
});

test('bad meshes and options are Errors that name the problem; the module works afterwards', () => {
  const mesh = refine(square.pslg, { minAngle: 25, maxArea: 0.01 });
  const cases = [
    [() => lloyd(mesh, { iterations: 'ten' }), /iterations/],
    [() => odt(mesh, { iteratons: 3 }), /unknown field `iteratons`/],
    [() => lloyd(mesh, { boundary: 'free' }), /boundary/],
    [() => lloyd(mesh, { tolerance: -1 }), /tolerance/],
    [() => lloyd({ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 1, 2], segments: [] }), /triangle 0 \(0, 1, 2\).*Delaunator's order/],
    [() => lloyd({ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 2, 9], segments: [] }), /triangles: id 9/],
    [() => lloyd({ vertices: [0, 0, 1, 0, NaN, 1], triangles: [0, 2, 1], segments: [] }), /vertices/],
    [() => optimize(square.pslg, { smoothing: 'cvt' }), /smoothing/],
    [() => optimize(square.pslg, { refine: { minAngle: 'thirty' } }), /minAngle/],
    [() => quality(mesh, -1), /target/],
    [() => cvtCells(mesh, 'dense'), /density/],
  ];
  for (const [call, message] of cases) {
    assert.throws(call, (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && message.test(e.message), String(call));
  }
  const out = lloyd(mesh, { iterations: 3 });
  assert.equal(out.vertices.length, mesh.vertices.length);
});

// Relative difference allowed between the native and the wasm statistics' angles (a few ulps).
const ANGLE_TOLERANCE = 1e-14;

// FNV-1a (64 bits) of an array's little-endian bytes: the fingerprint the native test writes.
function fnv1a(array) {
  const bytes = new Uint8Array(array.buffer, array.byteOffset, array.byteLength);
  let h = 0xcbf29ce484222325n;
  for (const b of bytes) h = BigInt.asUintN(64, (h ^ BigInt(b)) * 0x100000001b3n);
  return h.toString(16).padStart(16, '0');
}

test('lloyd and odt in the package give the native positions, triangles and energies bit for bit (tests/fixtures/smoothing-native.json)', (t) => {
  // Written by crates/crustmesh/tests/optimize.rs from the native crate; the input is the same mesh.
  const fixture = JSON.parse(readFileSync(join(repoRoot, 'tests/fixtures/smoothing-native.json'), 'utf8'));
  const { input } = fixture;
  // The package takes triangles in Delaunator's order: each native (counter-clockwise, y up) one reversed.
  const flip = (tri) => Uint32Array.from(tri, (_, k) => tri[k - (k % 3) + [0, 2, 1][k % 3]]);
  const mesh = {
    vertices: Float64Array.from(input.vertices),
    triangles: flip(input.triangles),
    segments: Uint32Array.from(input.segments),
    segmentSources: Uint32Array.from(input.segmentSources),
  };
  assert.ok(fixture.runs.length >= 4, 'runs of both smoothers');
  for (const run of fixture.runs) {
    const name = `${run.smoother} ${JSON.stringify(run.options)}`;
    const m = (run.smoother === 'lloyd' ? lloyd : odt)(mesh, run.options);
    assert.equal(m.vertices.length / 2, run.vertexCount, `${name}: vertices`);
    assert.equal(m.triangles.length / 3, run.triangleCount, `${name}: triangles`);
    assert.equal(fnv1a(m.vertices), run.vertices, `${name}: the same positions, bit for bit`);
    assert.equal(fnv1a(flip(m.triangles)), run.triangles, `${name}: the same triangles`);
    assert.deepEqual(Array.from(m.history.energy), run.energy, `${name}: the same energies`);
    // The statistics' angles come from the platform's atan2 (native libm, or the wasm build's), which
    // may round differently: the same mesh, the angles to a few ulps.
    assert.ok(Math.abs(m.stats.minAngle - run.minAngle) <= ANGLE_TOLERANCE * run.minAngle, `${name}: smallest angle ${m.stats.minAngle}`);
    assert.ok(Math.abs(m.stats.maxAngle - run.maxAngle) <= ANGLE_TOLERANCE * run.maxAngle, `${name}: largest angle ${m.stats.maxAngle}`);
    t.diagnostic(`${name}: ${run.vertices} ${run.triangles}, angles [${run.minAngle}, ${run.maxAngle}]`);
  }
  // The comparison can fail: a different input moves the vertices elsewhere.
  const moved = { ...mesh, vertices: mesh.vertices.map((x, k) => (k === mesh.vertices.length - 2 ? x + 1e-9 : x)) };
  assert.notEqual(fnv1a(lloyd(moved, fixture.runs[0].options).vertices), fixture.runs[0].vertices);
});
