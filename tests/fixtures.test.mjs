// Delaunator's regression fixtures through the packed npm package, checked exactly (BigInt).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { triangulate, Delaunator } from 'crustmesh';
import OriginalDelaunator from 'delaunator';
import { fixtures, checkDelaunay, exactAreas, distinctCount } from './helpers.mjs';

await init();

for (const { name, coords } of fixtures()) {
  test(`fixture ${name}: exact Delaunay triangulation in Delaunator's data model`, () => {
    const before = Float64Array.from(coords);
    const t = triangulate(coords);
    assert.deepEqual(coords, before, 'the input is not modified');
    assert.equal(checkDelaunay(coords, t), null);

    const { hullArea, sumTriangles } = exactAreas(coords, t);
    assert.equal(sumTriangles, hullArea, 'hull area equals the sum of triangle areas, exactly');
    assert.ok(hullArea < 0n, "Delaunator's order: clockwise with y up (positive shoelace over (x_i - x_(i-1))(y_i + y_(i-1)))");

    // Every distinct input point is a vertex; Euler's formula.
    const used = new Set([...t.triangles]);
    assert.equal(used.size, distinctCount(coords), 'every distinct point is a vertex');
    assert.equal(t.triangles.length / 3, 2 * used.size - 2 - t.hull.length, "Euler's formula");

    // The Delaunator class gives the same arrays.
    const d = new Delaunator(coords);
    assert.deepEqual(d.triangles, t.triangles);
    assert.deepEqual(d.halfedges, t.halfedges);
    // The same hull cycle, from Delaunator's first point (where its sweep's hull starts).
    const k = [...t.hull].indexOf(d.hull[0]);
    assert.deepEqual([...d.hull], [...t.hull.subarray(k), ...t.hull.subarray(0, k)], 'the hull, rotated');
    assert.equal(d.trianglesLen, t.triangles.length);
  });
}

test('the exact checker catches the errors Delaunator itself makes on its own fixtures', () => {
  // Delaunator uses exact orientation but a floating-point in-circle test and drops points closer
  // than 2^-52: on these fixtures its output fails the exact check, which shows the check can fail.
  const failing = [];
  for (const { name, coords } of fixtures()) {
    const d = new OriginalDelaunator(coords);
    const problem = checkDelaunay(coords, d);
    const dropped = distinctCount(coords) - new Set([...d.triangles]).size;
    if (problem || dropped > 0) failing.push(name);
  }
  for (const name of ['issue13', 'robustness1', 'robustness2', 'robustness3']) {
    assert.ok(failing.some((f) => f === name || f.startsWith(`${name} `)), `delaunator fails ${name}: ${failing}`);
  }
});
