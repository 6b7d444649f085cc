// Reconstruction through the packed package: crust, NN-crust, lfs, epsilon-samples, curves.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { crust, nnCrust, medialAxis, lfs, epsilonSample, samplingEpsilon, parametricCurve, freehandCurve, FeatureSize, triangulate } from 'crustmesh';
import { checkDelaunay } from './helpers.mjs';

await init();

/** Each sample joined to its neighbours along the (single, closed) curve. */
function polygonEdges(n) {
  const edges = [];
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    edges.push([Math.min(i, j), Math.max(i, j)]);
  }
  return edges.sort((a, b) => a[0] - b[0] || a[1] - b[1]).flat();
}

const shapes = [
  { kind: 'ellipse', a: 2, b: 1 },
  { kind: 'superellipse', a: 1, b: 1, p: 4 },
  { kind: 'rose', a: 0.4, k: 5 },
  { kind: 'spiralBand', turns: 2, width: 0.35 },
  { kind: 'neck', neck: 0.2 },
];

for (const shape of shapes) {
  test(`${shape.kind}: the crust and NN-crust of a 0.2-sample are exactly the curve's polygon`, () => {
    const curve = parametricCurve(shape, 3000);
    const s = epsilonSample(curve, 0.2);
    const achieved = samplingEpsilon(s.points, curve);
    assert.ok(achieved <= 0.2 && achieved >= 0.16, `achieved ${achieved}`);
    const expected = polygonEdges(s.points.length / 2);
    for (const r of [crust(s.points), nnCrust(s.points)]) {
      assert.deepEqual([...r.edges], expected);
      assert.equal(r.curves.length, 1);
      assert.deepEqual([r.closed[0], r.manifold[0]], [true, true]);
      assert.equal(r.curves[0].length, s.points.length / 2);
    }
  });
}

test('crust stages: Voronoi vertices, Del(S u V), kept and discarded edges agree with the result', () => {
  const curve = parametricCurve({ kind: 'rose', a: 0.3, k: 4 }, 2000);
  const s = epsilonSample(curve, 0.3);
  const r = crust(s.points, { stages: true });
  const { voronoiVertices, combined, kept, discarded } = r.stages;
  const n = s.points.length / 2;
  assert.equal(combined.coords.length, s.points.length + voronoiVertices.length);
  assert.equal(checkDelaunay(combined.coords, combined), null, 'Del(S u V) is exactly Delaunay');
  assert.deepEqual([...kept], [...crust(s.points).edges], 'the one-step crust gives the same edges');
  const t = triangulate(s.points);
  assert.equal(kept.length / 2 + discarded.length / 2, (t.triangles.length + t.hull.length) / 2, 'kept + discarded = Del(S)');
  for (let i = 0; i < combined.triangles.length; i += 3) {
    // Every sample-sample edge of Del(S u V) is kept.
    for (let k = 0; k < 3; k++) {
      const [a, b] = [combined.triangles[i + k], combined.triangles[i + (k + 1) % 3]];
      if (a < n && b < n) {
        const found = [...Array(kept.length / 2).keys()].some((e) => kept[2 * e] === Math.min(a, b) && kept[2 * e + 1] === Math.max(a, b));
        assert.ok(found, `edge ${a}-${b}`);
      }
    }
  }
});

test('crust with { delaunay: true } returns the Del(S) and Voronoi vertices it used, the same edges', () => {
  const curve = parametricCurve({ kind: 'rose', a: 0.3, k: 4 }, 2000);
  const s = epsilonSample(curve, 0.3);
  const plain = crust(s.points);
  const r = crust(s.points, { delaunay: true });
  assert.deepEqual([...r.edges], [...plain.edges]);
  assert.equal(plain.delaunay, undefined, 'only when asked for');
  const t = triangulate(s.points);
  assert.deepEqual([...r.delaunay.triangles], [...t.triangles], 'the triangulation triangulate gives');
  assert.deepEqual([...r.delaunay.halfedges], [...t.halfedges]);
  assert.deepEqual([...r.delaunay.hull], [...t.hull]);
  assert.equal(checkDelaunay(s.points, r.delaunay), null);
  // Its Voronoi vertices are the staged crust's, and each is the circumcentre of its triangle.
  const staged = crust(s.points, { stages: true, delaunay: true });
  assert.deepEqual([...r.voronoiVertices], [...staged.stages.voronoiVertices]);
  assert.deepEqual([...staged.voronoiVertices], [...r.voronoiVertices]);
  assert.equal(r.voronoiVertices.length, (2 * t.triangles.length) / 3, 'no triangle of this sample is flat');
  const p = s.points;
  for (let k = 0; k < t.triangles.length / 3; k++) {
    const [cx, cy] = [r.voronoiVertices[2 * k], r.voronoiVertices[2 * k + 1]];
    const d = [0, 1, 2].map((j) => Math.hypot(p[2 * t.triangles[3 * k + j]] - cx, p[2 * t.triangles[3 * k + j] + 1] - cy));
    assert.ok(Math.abs(d[0] - d[1]) <= 1e-9 * d[0] && Math.abs(d[0] - d[2]) <= 1e-9 * d[0], `triangle ${k}: ${d}`);
  }
  assert.throws(() => crust(s.points, { delaunay: true, voronoi: true }), /voronoi/);
});

test('the medial axis of an ellipse lies on its major axis between the centres of curvature; lfs matches', () => {
  const [a, b] = [2, 1];
  const curve = parametricCurve({ kind: 'ellipse', a, b }, 2000);
  const ma = medialAxis(curve);
  const end = a - (b * b) / a;
  for (let i = 0; i < ma.vertices.length / 2; i++) {
    assert.equal(ma.inner[i], 1);
    assert.ok(Math.abs(ma.vertices[2 * i + 1]) < 0.02 && Math.abs(ma.vertices[2 * i]) < end + 0.02);
  }
  const values = lfs(curve);
  for (let i = 0; i < values.length; i++) {
    const [x, y] = [curve.points[2 * i], curve.points[2 * i + 1]];
    const truth = Math.hypot(x - Math.max(-end, Math.min(end, x)), y);
    assert.ok(Math.abs(values[i] - truth) < 0.01 * (b * b) / a, `lfs at vertex ${i}`);
  }
  const f = new FeatureSize(curve);
  assert.ok(Math.abs(f.at([0, 1])[0] - 1) < 1e-3, 'lfs at the top is b');
  f.free();
});

test('several components, a freehand stroke, and bad input', () => {
  const blob = freehandCurve([0, 0, 4, -1, 6, 2, 3, 5, -1, 3], { closed: true, passes: 20, n: 1500 });
  const ellipse = parametricCurve({ kind: 'ellipse', a: 1, b: 0.6 }, 1500);
  const moved = { points: ellipse.points.map((v, i) => (i % 2 === 0 ? v + 12 : v)), closed: true };
  const s = epsilonSample([blob, moved], 0.2);
  assert.equal(new Set(s.curve).size, 2);
  const r = crust(s.points);
  assert.equal(r.curves.length, 2);
  assert.ok(r.closed.every((c) => c) && r.manifold.every((m) => m));
  assert.throws(() => crust([0, 0, NaN, 1]), /coords\[2\] is NaN/);
  assert.throws(() => crust([0, 0, 1, 1], { stages: 'yes' }), /options\.stages: invalid type/);
  assert.throws(() => crust([0, 0, 1, 1], { stage: true }), /unknown field `stage`/);
  assert.throws(() => nnCrust([0, 0, 1, 1], { k: 2 }), /unknown field `k`/);
  assert.throws(() => epsilonSample(ellipse, 0), /epsilon: 0 is not in \(0, 10\]/);
  assert.throws(() => epsilonSample(ellipse, 0.2, { minSpacing: -1 }), /minSpacing/);
  assert.throws(() => parametricCurve({ kind: 'rose', a: 1.5, k: 3 }), /0 <= a < 1/);
  assert.throws(() => parametricCurve({ kind: 'ellipse', a: 1, b: 1, c: 2 }), /unknown field `c`/);
  assert.throws(() => medialAxis({ points: new Float64Array([0, 0, 1, 1]), closed: true }), /needs at least 3/);
  assert.throws(() => freehandCurve([0, 0, 1, 1, 2, 0], { smooth: 3 }), /unknown field `smooth`/);
  assert.equal(crust([]).edges.length, 0);
  assert.deepEqual([...crust([0, 0, 2, 0, 1, 0]).curves[0]], [0, 2, 1]);
});
