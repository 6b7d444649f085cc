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

test('a frame after moving one point redraws small regions; an unchanged scene redraws nothing', () => {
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
  const area = scene.regions().reduce((a, r) => a + r.width * r.height, 0);
  assert.ok(moved.width > 0 && area < 0.05 * 900 * 600, `small redrawn regions: ${JSON.stringify(scene.regions())}`);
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

test('changes far apart redraw separate regions, copied one by one; the frame is the frame drawn from scratch', () => {
  const scene = new Scene(600, 400);
  scene.setView({ scale: 1, tx: 0, ty: 0, dpr: 1 });
  const fill = (s, dx) => {
    const pts = [20 + dx, 20, 70, 40, 580 - dx, 380, 540, 350, 300, 200];
    s.clear('edges').clear('points');
    s.segments('edges', pts, [0, 1, 2, 3]);
    s.points('points', pts);
  };
  fill(scene, 0);
  scene.render();
  fill(scene, 8);
  const union = scene.render();
  const regions = scene.regions();
  assert.ok(regions.length >= 2, JSON.stringify(regions));
  const inside = (r, x, y) => x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
  assert.ok(!regions.some((r) => inside(r, 300, 200)), 'the unchanged middle is not redrawn');
  for (let i = 0; i < regions.length; i++) {
    for (let j = i + 1; j < regions.length; j++) {
      const [a, b] = [regions[i], regions[j]];
      const apart = a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y || b.y + b.height <= a.y;
      assert.ok(apart, `regions overlap: ${JSON.stringify([a, b])}`);
    }
  }
  const x0 = Math.min(...regions.map((r) => r.x)), y0 = Math.min(...regions.map((r) => r.y));
  const x1 = Math.max(...regions.map((r) => r.x + r.width)), y1 = Math.max(...regions.map((r) => r.y + r.height));
  assert.deepEqual(union, { x: x0, y: y0, width: x1 - x0, height: y1 - y0 }, 'render returns their bounding rectangle');
  const fresh = new Scene(600, 400);
  fresh.setView({ scale: 1, tx: 0, ty: 0, dpr: 1 });
  fill(fresh, 8);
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
  // Shapes with a corner that is not a number, or beyond what the device can hold, draw nothing
  // (no trap, which render() would throw as an internal error: a fill with a NaN corner once reached
  // tiny-skia's edge list).
  const before = scene.rgba();
  scene.triangles('t', [NaN, 5, 15, 5, 10, 15, 1e300, 2, 3, 4, 5, 6], [0, 1, 2, 3, 4, 5], '#d55e00');
  scene.polygons('v', [2, 2, NaN, 9, 9, 2], Uint32Array.of(0, 3), { fill: '#009e73' });
  scene.arrows('a', [1, 1, Infinity, 4]);
  scene.render();
  assert.deepEqual(scene.rgba(), before, 'nothing drawn');
  scene.free();
  // The fuzzer's case (fuzz/seeds/render/polygon-with-a-nan-corner).
  const small = new Scene(96, 64);
  small.setView({ scale: 1, tx: 0, ty: 0, dpr: 1 });
  small.triangles('t', [NaN, 60.436509803921574, 60.436509803921574, 60.436509803921574, 60.57, 15.103019607843137], Uint32Array.of(0, 1, 2), 0x02000000);
  assert.ok(small.render().width > 0);
  small.free();
});
