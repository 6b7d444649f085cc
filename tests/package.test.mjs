// The packed npm package, imported by name: loading, the Delaunator drop-in, validation.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, * as crustmesh from 'crustmesh';
import { triangulate, Delaunator, orient2d, incircle, circumcircle } from 'crustmesh';
import OriginalDelaunator from 'delaunator';
import * as robust from 'robust-predicates';
import { checkDelaunay } from './helpers.mjs';

test('calls before init() throw a clear error', () => {
  assert.throws(() => triangulate([0, 0, 1, 0, 0, 1]), /call `await init\(\)`/);
});

test('init() loads the module in Node and can be awaited again', async () => {
  await init();
  await crustmesh.init();
  assert.equal(typeof crustmesh.Delaunay, 'function');
});

/** Reproducible uniform points (mulberry32). */
function random(n, seed = 1) {
  let s = seed >>> 0;
  const rand = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return Float64Array.from({ length: 2 * n }, () => rand() * 100);
}

const sgn = (v) => (v > 0 ? 1 : v < 0 ? -1 : 0);
const positions = (coords, ids) => new Set([...ids].map((i) => `${coords[2 * i]},${coords[2 * i + 1]}`));

test('Delaunator drop-in: the same behaviour on 0, 1, 2 points and collinear input', () => {
  const cases = {
    empty: [],
    one: [1, 2],
    two: [3, 4, 1, 2],
    twoEqual: [1, 1, 1, 1],
    collinear: [0, 0, 3, 3, 1, 1, -2, -2, 2, 2],
    vertical: [5, 3, 5, -1, 5, 7, 5, 0],
    collinearUnsorted: [2, 1, 0, 0, 4, 2, 6, 3, -2, -1],
  };
  for (const [name, coords] of Object.entries(cases)) {
    const ours = new Delaunator(Float64Array.from(coords));
    const theirs = new OriginalDelaunator(Float64Array.from(coords));
    assert.deepEqual([...ours.triangles], [...theirs.triangles], `${name}: triangles`);
    assert.deepEqual([...ours.halfedges], [...theirs.halfedges], `${name}: halfedges`);
    assert.deepEqual([...ours.hull], [...theirs.hull], `${name}: hull`);
    assert.equal(ours.trianglesLen, 0);
  }
});

test('Delaunator drop-in: from(), accessors, types, update() after in-place changes', () => {
  const points = [[0, 0], [10, 0], [0, 10], [10, 10], [5, 4]];
  const d = Delaunator.from(points);
  assert.ok(d.coords instanceof Float64Array);
  assert.ok(d.triangles instanceof Uint32Array);
  assert.ok(d.halfedges instanceof Int32Array);
  assert.ok(d.hull instanceof Uint32Array);
  const theirs = OriginalDelaunator.from(points);
  assert.equal(d.trianglesLen, theirs.trianglesLen);
  assert.deepEqual(new Set(d.hull), new Set(theirs.hull));

  const objects = points.map(([x, y]) => ({ x, y }));
  const e = Delaunator.from(objects, (p) => p.x, (p) => p.y);
  assert.deepEqual(e.triangles, d.triangles);

  // Move the inner point out of the square: it joins the hull.
  d.coords[8] = 20;
  d.update();
  assert.equal(checkDelaunay(d.coords, d), null);
  assert.ok([...d.hull].includes(4));
  assert.equal(d.trianglesLen, 9);
});

test('random inputs: the same triangle count and hull as delaunator, and exactly Delaunay', () => {
  for (const n of [3, 10, 100, 1000, 10000]) {
    const coords = random(n, n);
    const ours = new Delaunator(coords);
    const theirs = new OriginalDelaunator(coords);
    assert.equal(checkDelaunay(coords, ours), null, `n = ${n}`);
    assert.equal(ours.trianglesLen, theirs.trianglesLen, `n = ${n}: triangle count`);
    assert.deepEqual(positions(coords, ours.hull), positions(coords, theirs.hull), `n = ${n}: hull`);
  }
});

test('duplicates are kept out of triangles, like Delaunator; near-duplicates are kept', () => {
  const coords = Float64Array.from([0, 0, 1, 0, 0, 1, 1, 0, 1, 1, 0, 0]);
  const t = triangulate(coords);
  const used = new Set(t.triangles);
  assert.equal(used.size, 4);
  assert.ok(!used.has(3) && !used.has(5), 'the copies (larger indices) are not used');
  const near = Float64Array.from([0, 0, 1, 0, 0, 1, 1, 1, 0.5, 0.5, 0.5 + 2 ** -53, 0.5]);
  const u = triangulate(near);
  assert.equal(new Set(u.triangles).size, 6, 'points 2^-53 apart are both vertices');
  assert.equal(checkDelaunay(near, u), null);
});

test('bad input throws an Error naming the problem; the module keeps working; input untouched', () => {
  const cases = [
    [[0, 0, 1, 0, 0], /length 5 is not a multiple of 2/],
    [[0, 0, NaN, 1], /coords\[2\] is NaN/],
    [[0, 0, 1, Infinity], /coords\[3\] is Infinity/],
    [[0, 0, 1, 1e300], /coords\[3\] = 1e300 is outside the range/],
    [[0, 1e-300, 1, 1], /coords\[1\] = 1e-300 is outside the range/],
    [[0, 0, 'a', 1], /coords\[2\] is the string "a"/],
    [[0, 0, null, 1], /coords\[2\] is null/],
  ];
  for (const [coords, message] of cases) {
    const copy = coords.slice();
    assert.throws(() => triangulate(coords), (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && message.test(e.message), String(coords));
    assert.throws(() => new Delaunator(coords), (e) => message.test(e.message));
    assert.deepEqual(coords, copy, 'input not modified');
    // The next call works.
    assert.equal(triangulate([0, 0, 1, 0, 0, 1]).triangles.length, 3);
  }
  assert.throws(() => triangulate(undefined), /coords: expected an array of numbers/);
});

test('exact predicates follow robust-predicates (the JS convention)', () => {
  const samples = random(400, 7);
  for (let i = 0; i + 8 <= samples.length; i += 8) {
    const [ax, ay, bx, by, cx, cy, dx, dy] = samples.subarray(i, i + 8);
    assert.equal(sgn(orient2d(ax, ay, bx, by, cx, cy)), sgn(robust.orient2d(ax, ay, bx, by, cx, cy)));
    assert.equal(sgn(incircle(ax, ay, bx, by, cx, cy, dx, dy)), sgn(robust.incircle(ax, ay, bx, by, cx, cy, dx, dy)));
  }
  // Near-degenerate: points on a line at 2^-50 steps, where naive arithmetic fails.
  const e = 2 ** -50;
  assert.equal(sgn(orient2d(0.5, 0.5, 12, 12, 24, 24)), 0);
  assert.equal(sgn(orient2d(0.5 + e, 0.5, 12, 12, 24, 24)), sgn(robust.orient2d(0.5 + e, 0.5, 12, 12, 24, 24)));
  assert.notEqual(sgn(orient2d(0.5 + e, 0.5, 12, 12, 24, 24)), 0);
  assert.equal(sgn(incircle(0, 0, 1, 0, 0, 1, 1, 1)), 0);
  const c = circumcircle(0, 0, 2, 0, 0, 2);
  assert.deepEqual([c.x, c.y], [1, 1]);
  assert.ok(Math.abs(c.r - Math.SQRT2) < 1e-15);
});
