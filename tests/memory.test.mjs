// Memory: after a warm-up, 10,000 create/free cycles of each kind of object that holds wasm memory
// leave the module's memory exactly where it was (wasm memory never shrinks, so a leak shows as
// growth: the allocator reuses what each cycle freed). The memory is the
// instance's own (the package's internal dist/init.js `wasmMemory`, reached by path: not public
// API). Objects dropped without free() are reclaimed by the FinalizationRegistry safety net.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import init, { Delaunator, refine, Refiner, Scene, FeatureSize, parametricCurve } from 'crustmesh';

await init();
const dist = new URL('.', import.meta.resolve('crustmesh'));
const { wasmMemory } = await import(new URL('init.js', dist).href);
setFlagsFromString('--expose-gc');
const gc = runInNewContext('gc');

const MiB = 1024 * 1024;
const CYCLES = 10_000;
// Dropped objects are reclaimed when the collector and the finalizers run, so some are still alive
// at the end: a bound, 64 of the 256 KiB Scenes (10,000 leaked ones would be 2.5 GiB).
const DROPPED_BOUND = 16 * MiB;
const coords = Float64Array.from({ length: 400 }, (_, k) => (Math.abs(Math.sin(k * 12.9898) * 43758.5453) % 1) * 100);
const square = { vertices: [0, 0, 4, 0, 4, 4, 0, 4], segments: [0, 1, 1, 2, 2, 3, 3, 0] };
const ellipse = parametricCurve({ kind: 'ellipse', a: 1, b: 0.5 }, 100);

function measure(t, name, once) {
  for (let k = 0; k < 200; k++) once(k); // warm-up: the allocator reaches its working size
  const before = wasmMemory().buffer.byteLength;
  for (let k = 0; k < CYCLES; k++) once(k);
  const after = wasmMemory().buffer.byteLength;
  t.diagnostic(`${name}: wasm memory ${(before / MiB).toFixed(2)} MiB -> ${(after / MiB).toFixed(2)} MiB after ${CYCLES} cycles`);
  assert.equal(after, before, `${name}: grew by ${((after - before) / MiB).toFixed(2)} MiB`);
  return after - before;
}

test('10,000 triangulations (Delaunator), refined meshes, Refiners, Scenes and FeatureSizes: wasm memory stays where it was', (t) => {
  measure(t, 'Delaunator', () => assert.equal(new Delaunator(coords).triangles.length % 3, 0));
  measure(t, 'refine', () => assert.ok(refine(square, { minAngle: 30, maxArea: 0.5 }).triangles.length > 0));
  measure(t, 'Refiner + free()', () => {
    const r = new Refiner(square, { minAngle: 30, maxArea: 0.5 });
    r.step();
    r.mesh();
    r.free();
  });
  measure(t, 'Scene + free()', () => {
    const s = new Scene(64, 48);
    s.points('p', coords.subarray(0, 40), { radius: 2 });
    s.render();
    s.free();
  });
  measure(t, 'FeatureSize + free()', () => {
    const f = new FeatureSize(ellipse);
    f.atVertices();
    f.free();
  });
});

test('without free(), the FinalizationRegistry reclaims Refiners and Scenes (memory grows by less than 16 MiB)', async (t) => {
  const drop = async (name, make) => {
    const warm = () => { for (let k = 0; k < 500; k++) make(); };
    warm();
    gc();
    await new Promise((r) => setTimeout(r, 10));
    const before = wasmMemory().buffer.byteLength;
    for (let round = 0; round < 20; round++) {
      for (let k = 0; k < 500; k++) make();
      gc();
      await new Promise((r) => setTimeout(r, 10)); // finalizers run between tasks
    }
    const after = wasmMemory().buffer.byteLength;
    t.diagnostic(`${name} (dropped, 10,000): ${(before / MiB).toFixed(2)} MiB -> ${(after / MiB).toFixed(2)} MiB`);
    assert.ok(after - before < DROPPED_BOUND, `${name}: grew by ${((after - before) / MiB).toFixed(2)} MiB`);
  };
  // 256 x 256 pixels are 256 KiB each: 10,000 leaked Scenes would be 2.5 GiB.
  await drop('Scene', () => new Scene(256, 256));
  await drop('Refiner', () => new Refiner(square, { minAngle: 30, maxArea: 0.05 }));
});
