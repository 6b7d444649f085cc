// Per-triangle measures and the colour map through the packed package: the angles of each triangle
// (summing to 180, in the order of its corners, the smallest as quality() counts it), the viridis
// colour map (its ends, clamping, alpha, the array form, lightness growing), the exact encroachment
// sign against a big-integer evaluation; bad input named.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { triangleAngles, minAngles, colormap, dotSign, refine, quality } from 'crustmesh';
import { exact } from './helpers.mjs';

await init();

test('triangleAngles and minAngles: angles summing to 180, the smallest as quality() counts it', () => {
  const a = triangleAngles([0, 0, 1, 0, 0, 1], [0, 1, 2]);
  assert.ok(Math.abs(a[0] - 90) < 1e-12 && Math.abs(a[1] - 45) < 1e-12 && Math.abs(a[2] - 45) < 1e-12, `${a}`);
  const b = triangleAngles([0, 0, 1, 0, 0, 1], [0, 2, 1]);
  [a[0], a[2], a[1]].forEach((x, i) => assert.ok(Math.abs(b[i] - x) < 1e-12, 'at the corners in the order given, either orientation'));
  assert.deepEqual([...triangleAngles([0, 0, 1, 0, 2, 0], [0, 1, 2])], [0, 180, 0], 'a degenerate triangle: 180 at the middle corner');
  const mesh = refine({ vertices: [0, 0, 3, 0, 3, 1, 1, 2, 0, 1], segments: [0, 1, 1, 2, 2, 3, 3, 4, 4, 0] }, { minAngle: 25 });
  const all = triangleAngles(mesh.vertices, mesh.triangles);
  const mins = minAngles(mesh.vertices, mesh.triangles);
  assert.equal(all.length, mesh.triangles.length);
  for (let t = 0; t < mins.length; t++) {
    const [x, y, z] = all.slice(3 * t, 3 * t + 3);
    assert.ok(Math.abs(x + y + z - 180) < 1e-9);
    assert.equal(mins[t], Math.min(x, y, z));
    assert.ok(mins[t] >= 25 - 1e-9, `triangle ${t}: ${mins[t]} meets the bound`);
  }
  assert.equal(Math.min(...mins), quality(mesh).minAngle);
  assert.throws(() => minAngles([0, 0, 1, 0, 0, 1], [0, 1, 3]), /triangles: vertex id 3 at index 2 is out of range, there are 3 vertices/);
  assert.throws(() => minAngles([0, 0, 1, 0, 0, 1], [0, 1, 1.5]), /triangles\[2\] is 1\.5: expected a vertex id/);
});

test('colormap: viridis from dark purple to yellow, clamped, one colour per value, the alpha given', () => {
  assert.equal(colormap('viridis', 0), 0x440154ff);
  assert.equal(colormap('viridis', 1), 0xfde725ff);
  assert.equal(colormap('viridis', -3), colormap('viridis', 0));
  assert.equal(colormap('viridis', 7), colormap('viridis', 1));
  assert.equal(colormap('viridis', NaN), colormap('viridis', 0));
  assert.equal(colormap('viridis', 0.5, 0.5) & 0xff, 128);
  assert.equal(colormap('viridis', 0.5, 0.5) >>> 8, colormap('viridis', 0.5) >>> 8);
  const values = Array.from({ length: 33 }, (_, i) => i / 32);
  const list = colormap('viridis', values, 0.7);
  assert.ok(list instanceof Uint32Array && list.length === 33);
  values.forEach((t, i) => assert.equal(list[i], colormap('viridis', t, 0.7)));
  // Lightness (the sum of the channels) grows along the map.
  const light = (c) => (c >>> 24) + ((c >>> 16) & 0xff) + ((c >>> 8) & 0xff);
  for (let i = 1; i < list.length; i++) assert.ok(light(list[i]) >= light(list[i - 1]), `lighter at ${values[i]}`);
  assert.throws(() => colormap('jet', 0.5), /name: "jet": expected "viridis"/);
  assert.throws(() => colormap('viridis', 0.5, 2), /alpha: 2: expected a number in \[0, 1\]/);
});

test('dotSign: the exact sign of (a - p) . (b - p), the encroachment test', () => {
  assert.equal(dotSign(0, 0, 2, 0, 1, 0.5), -1, 'inside the diametral circle');
  assert.equal(dotSign(0, 0, 2, 0, 1, 1), 0, 'on it');
  assert.equal(dotSign(0, 0, 2, 0, 1, 1.5), 1, 'outside');
  // Near the circle, where floating point rounds: against exact big-integer arithmetic.
  let seed = 7;
  const rand = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (let k = 0; k < 500; k++) {
    const [ax, ay, bx, by] = [rand(), rand(), 1 + rand(), rand()];
    const t = 2 * Math.PI * rand();
    const [cx, cy, r] = [(ax + bx) / 2, (ay + by) / 2, Math.hypot(bx - ax, by - ay) / 2];
    const [px, py] = [cx + r * Math.cos(t), cy + r * Math.sin(t)];
    const [A, X, B, Y, P, Q] = [ax, ay, bx, by, px, py].map(exact); // each x 2^1074
    const value = (A - P) * (B - P) + (X - Q) * (Y - Q);
    assert.equal(dotSign(ax, ay, bx, by, px, py), value > 0n ? 1 : value < 0n ? -1 : 0, `case ${k}`);
  }
  assert.ok(Number.isNaN(dotSign(0, 0, NaN, 0, 1, 1)));
});
