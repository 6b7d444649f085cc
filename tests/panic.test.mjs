// The wasm boundary never aborts: a Rust panic (a bug, deliberately triggered here through the
// testing-only raw export `__crustmesh_test_panic`, which index.d.ts does not declare) becomes a
// plain Error with the panic's message, the module is re-instantiated, and the next calls work with
// intact memory. The guarded raw bindings are the package's internal dist/raw.js (not exported by
// name: reached by path, as only a test would).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { triangulate, refine, Refiner, Scene, FeatureSize, parametricCurve } from 'crustmesh';

await init();
const dist = new URL('.', import.meta.resolve('crustmesh'));
const { raw, restarts } = await import(new URL('raw.js', dist).href);
const { wasmMemory } = await import(new URL('init.js', dist).href);

const square = { vertices: [0, 0, 4, 0, 4, 4, 0, 4], segments: [0, 1, 1, 2, 2, 3, 3, 0] };
const points = Float64Array.from({ length: 400 }, (_, k) => (Math.abs(Math.sin(k * 12.9898) * 43758.5453) % 1) * 100);

function panic(message) {
  try {
    raw.__crustmesh_test_panic(message);
  } catch (e) {
    return e;
  }
  assert.fail('the test panic did not throw');
}

test('a panic becomes a plain Error naming it; the module restarts and the next calls give the same results', () => {
  const before = { t: triangulate(points), m: refine(square, { minAngle: 30, maxArea: 0.1 }) };
  const n = restarts();
  const memoryBefore = wasmMemory();
  const e = panic('first');
  assert.ok(e instanceof Error, 'an Error');
  assert.ok(!(e instanceof WebAssembly.RuntimeError), 'not a RuntimeError');
  assert.match(e.message, /^crustmesh: internal error: deliberate test panic: first \(at .*lib\.rs:\d+\); the module was restarted$/);
  assert.ok(e.cause instanceof WebAssembly.RuntimeError, 'the trap is the cause');
  assert.equal(restarts(), n + 1, 'one restart');
  assert.notEqual(wasmMemory(), memoryBefore, 'a fresh instance has a fresh memory');

  const after = { t: triangulate(points), m: refine(square, { minAngle: 30, maxArea: 0.1 }) };
  assert.deepEqual(after.t.triangles, before.t.triangles);
  assert.deepEqual(after.t.halfedges, before.t.halfedges);
  assert.deepEqual(after.m.vertices, before.m.vertices);
  assert.deepEqual(after.m.triangles, before.m.triangles);
  assert.ok(after.m.stats.complete && after.m.stats.minAngle >= 30);

  // Many panics in a row: each one restarts, none leaks into the next call.
  for (let k = 0; k < 20; k++) assert.match(panic(`again ${k}`).message, new RegExp(`deliberate test panic: again ${k} `));
  assert.equal(restarts(), n + 21);
  assert.deepEqual(triangulate(points).triangles, before.t.triangles);
});

test('objects of the old instance refuse to work (a clear Error), free() is harmless, new ones work', () => {
  const r = new Refiner(square, { minAngle: 25, maxArea: 0.5 });
  r.step();
  const scene = new Scene(20, 10);
  const fs = new FeatureSize(parametricCurve({ kind: 'ellipse', a: 1, b: 0.5 }, 200));
  panic('with live objects');
  for (const [what, f] of [['Refiner.step', () => r.step()], ['Scene.render', () => scene.render()], ['FeatureSize.atVertices', () => fs.atVertices()]]) {
    assert.throws(f, (e) => !(e instanceof WebAssembly.RuntimeError) && /module instance that was restarted after an internal error; create it again/.test(e.message), what);
  }
  // free() of a stale object must not free its pointer inside the new instance.
  r.free();
  scene.free();
  fs.free();
  const fresh = new Refiner(square, { minAngle: 25, maxArea: 0.5 });
  fresh.run();
  const m = fresh.mesh();
  fresh.free();
  assert.deepEqual(m.triangles, refine(square, { minAngle: 25, maxArea: 0.5 }).triangles);
  const s = new Scene(20, 10);
  s.points('p', [5, 5], { radius: 2 });
  assert.deepEqual(s.render(), { x: 0, y: 0, width: 20, height: 10 });
  s.free();
});

test('a panic inside a callback that wasm is running (a size function) restarts once the outer call is over', () => {
  const n = restarts();
  assert.throws(
    () => refine(square, { minAngle: 20, size: () => { panic('nested'); return 1; } }),
    (e) => !(e instanceof WebAssembly.RuntimeError) && /^crustmesh: internal error: deliberate test panic: nested /.test(e.message),
  );
  assert.equal(restarts(), n + 1, 'restarted once, by the outermost call');
  assert.equal(refine(square, { minAngle: 20, maxArea: 1 }).stats.complete, true);
});
