// Pictures through the packed package: the Scene drawn by crustmesh-render in wasm.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import init, { Scene, Delaunay, palette, rgba } from 'crustmesh';
import { repoRoot, decodePng } from './helpers.mjs';

await init();

test('wasm draws exactly what the native renderer drew into its golden image', async () => {
  // The scene of crates/crustmesh-render/tests/render.rs, golden_points_and_states.
  const scene = new Scene(160, 60);
  scene.setView({ scale: 1, tx: 0, ty: 0, dpr: 1 });
  const p = palette();
  ['normal', 'highlight', 'muted', 'selected'].forEach((state, k) => {
    const x = 20 + 40 * k;
    scene.points('points', [x, 20, x + 7.3, 42.6], { color: p.point, radius: 3, state });
  });
  scene.render();
  const golden = await decodePng(readFileSync(join(repoRoot, 'crates/crustmesh-render/tests/golden/points.png')));
  assert.deepEqual([golden.width, golden.height], [160, 60]);
  assert.deepEqual(scene.rgba(), new Uint8ClampedArray(golden.data), 'native and wasm pixels are identical');
  const png = await decodePng(scene.png());
  assert.deepEqual(png.data, golden.data);
  scene.free();
});

test('a frame after moving one point redraws a small rectangle; an unchanged scene redraws nothing', () => {
  const coords = Float64Array.from({ length: 4000 }, (_, k) => (Math.abs(Math.sin(k * 12.9898) * 43758.5453) % 1) * (k % 2 ? 600 : 900));
  const scene = new Scene(900, 600);
  scene.setView({ scale: 1, tx: 0, ty: 0, dpr: 1 });
  const draw = () => {
    const d = new Delaunay(coords);
    scene.clear('edges').clear('points');
    scene.edges('edges', coords, d);
    scene.points('points', coords);
    return scene.render();
  };
  const first = draw();
  assert.deepEqual(first, { x: 0, y: 0, width: 900, height: 600 });
  assert.equal(scene.render().width, 0);
  coords[0] += 4;
  coords[1] += 3;
  const moved = draw();
  assert.ok(moved.width > 0 && moved.width * moved.height < 0.05 * 900 * 600, `small dirty rectangle: ${JSON.stringify(moved)}`);
  // And the picture equals a scene drawn from scratch.
  const fresh = new Scene(900, 600);
  fresh.setView({ scale: 1, tx: 0, ty: 0, dpr: 1 });
  fresh.edges('edges', coords, new Delaunay(coords));
  fresh.points('points', coords);
  fresh.render();
  assert.deepEqual(scene.rgba(), fresh.rgba());
  scene.free();
  fresh.free();
});

test('colours, straight alpha, layers', () => {
  assert.equal(rgba('#0072b2'), 0x0072b2ff);
  assert.equal(rgba('#fff'), 0xffffffff);
  assert.equal(rgba(0x11223344), 0x11223344);
  assert.throws(() => rgba('blue'), /color: "blue" is not/);
  const scene = new Scene(10, 10);
  scene.setBackground(0x00000000);
  scene.points('p', [5, 5], { color: 0xc8643280, radius: 3 });
  scene.render();
  const px = scene.rgba({ x: 5, y: 5, width: 1, height: 1 });
  assert.equal(px[3], 128);
  assert.ok(Math.abs(px[0] - 0xc8) <= 2 && Math.abs(px[1] - 0x64) <= 2, `straight, not premultiplied: ${px}`);
  scene.setVisible('p', false);
  const r = scene.render();
  assert.ok(r.width > 0);
  assert.deepEqual([...scene.rgba({ x: 5, y: 5, width: 1, height: 1 })], [0, 0, 0, 0]);
  scene.free();
});

test('bad input throws an Error naming it, and the module keeps working', () => {
  const scene = new Scene(20, 20);
  assert.throws(() => new Scene(0, 5), (e) => e instanceof Error && /each side must be between 1 and/.test(e.message));
  assert.throws(() => scene.segments('s', [0, 0, 1, 1], [0, 7]), /ids\[1\] = 7 is not a point id/);
  assert.throws(() => scene.points('p', [0, 0, 1]), /length 3 is not a multiple of 2/);
  assert.throws(() => scene.points('p', [0, 0], { state: 'shiny' }), /state: "shiny" is not one of/);
  assert.throws(() => scene.points('p', [0, 0], { radius: -1 }), /radius: -1 is not a non-negative number/);
  assert.throws(() => scene.setView({ scale: 0, tx: 0, ty: 0, dpr: 1 }), /scale and dpr must be positive/);
  scene.points('p', [10, 10]);
  assert.ok(scene.render().width > 0);
  scene.free();
});
