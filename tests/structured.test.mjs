// Structured meshes through the packed package: a grid, a deformed grid, an advancing front and an
// adaptive quadtree grid, each checked here with exact predicates (robust-predicates) and shoelace
// areas: orientation, each directed edge used once, the boundary, the area, and the quality report.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { structuredMesh, advancingFront, quadtreeCells, quality } from 'crustmesh';
import { orient2d } from 'robust-predicates';
import { domain, inRing } from './mesh-helpers.mjs';

await init();

const circle = (n, r, sign = 1) => Array.from({ length: 2 * n }, (_, i) => 0.5 + r * (i % 2 ? Math.sin : Math.cos)((sign * 2 * Math.PI * (i >> 1)) / n));
const shapes = [
  domain('square', [0, 0, 1, 0, 1, 1, 0, 1]),
  domain('disk', circle(64, 0.5)),
  domain('holed', [0, 0, 1, 0, 1, 1, 0, 1], [circle(12, 0.2, -1)], [0.5, 0.5]),
];

/** Delaunator's order, each directed edge once, and the directed edges used once (the boundary). */
function topology(mesh, where) {
  const { vertices: v, triangles: t } = mesh;
  const edges = new Map();
  for (let k = 0; k < t.length; k += 3) {
    const [a, b, c] = [t[k], t[k + 1], t[k + 2]];
    assert.ok(orient2d(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], v[2 * c], v[2 * c + 1]) > 0, `${where}: triangle ${k / 3} not in Delaunator's order`);
    for (const [p, q] of [[a, b], [b, c], [c, a]]) {
      const key = `${p},${q}`;
      assert.ok(!edges.has(key), `${where}: directed edge ${key} used twice`);
      edges.set(key, true);
    }
  }
  return [...edges.keys()].filter((k) => !edges.has(k.split(',').reverse().join(',')));
}

const area = (m) => {
  let s = 0;
  for (let k = 0; k < m.triangles.length; k += 3) {
    const [a, b, c] = [m.triangles[k], m.triangles[k + 1], m.triangles[k + 2]].map((i) => [m.vertices[2 * i], m.vertices[2 * i + 1]]);
    s += Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
  }
  return s;
};

for (const dom of shapes) {
  for (const kind of ['grid', 'deformed', 'advancingFront', 'quadtree']) {
    if (kind === 'deformed' && dom.holes.length) continue;
    test(`${kind} on ${dom.name}: oriented, conforming, the right area, stats agree with quality()`, () => {
      const mesh = structuredMesh(dom.pslg, kind, { size: 0.08 });
      const boundary = topology(mesh, `${kind} ${dom.name}`);
      const q = quality(mesh);
      assert.ok(Math.abs(q.minAngle - mesh.stats.minAngle) < 1e-9 && Math.abs(q.maxAngle - mesh.stats.maxAngle) < 1e-9);
      for (let k = 0; k < mesh.triangles.length; k += 3) {
        const c = [0, 1].map((d) => (mesh.vertices[2 * mesh.triangles[k] + d] + mesh.vertices[2 * mesh.triangles[k + 1] + d] + mesh.vertices[2 * mesh.triangles[k + 2] + d]) / 3);
        const inside = inRing(dom.outer, ...c) && !dom.holes.some((h) => inRing(h, ...c));
        assert.ok(inside, `${kind} ${dom.name}: triangle ${k / 3} outside the domain`);
      }
      if (kind === 'grid') {
        // A staircase: within a band of one cell diagonal around the boundary.
        const perimeter = dom.name === 'disk' ? Math.PI : 4;
        assert.ok(Math.abs(area(mesh) - dom.area) < perimeter * 0.08 * Math.SQRT2, `grid ${dom.name}: area ${area(mesh)}`);
        assert.equal(q.minAngle > 44.99 && q.maxAngle < 90.01, true);
        return;
      }
      assert.ok(Math.abs(area(mesh) - dom.area) < 1e-9 * dom.area, `${kind} ${dom.name}: area ${area(mesh)} vs ${dom.area}`);
      // The boundary is exactly the segments, and the input vertices keep their ids.
      const segs = new Set();
      for (let s = 0; s < mesh.segments.length; s += 2) segs.add(`${Math.min(mesh.segments[s], mesh.segments[s + 1])},${Math.max(mesh.segments[s], mesh.segments[s + 1])}`);
      assert.equal(boundary.length, segs.size, `${kind} ${dom.name}: boundary edges vs segments`);
      for (const e of boundary) {
        const [a, b] = e.split(',').map(Number);
        assert.ok(segs.has(`${Math.min(a, b)},${Math.max(a, b)}`), `${kind} ${dom.name}: boundary edge ${e} is not a segment`);
      }
      const n = dom.pslg.vertices.length;
      assert.deepEqual([...mesh.vertices.subarray(0, n)], [...dom.pslg.vertices]);
    });
  }
}

test('the advancing front replays triangle by triangle, and the front closes', () => {
  const dom = shapes[2];
  const { mesh, triangles, apex } = advancingFront(dom.pslg, { size: 0.1 });
  assert.equal(apex.length, triangles.length / 3);
  assert.deepEqual([...triangles], [...mesh.triangles]);
  const front = new Set();
  for (let s = 0; s < mesh.segments.length; s += 2) front.add(`${mesh.segments[s]},${mesh.segments[s + 1]}`);
  const initial = front.size;
  for (let k = 0; k < triangles.length; k += 3) {
    const [a, b, c] = [triangles[k], triangles[k + 1], triangles[k + 2]];
    for (const [u, v] of [[a, b], [b, c], [c, a]]) {
      // The front runs with the domain on its left (y up); a triangle in Delaunator's order runs
      // the other way, so its edge u -> v closes the front edge v -> u, or opens u -> v.
      if (front.has(`${v},${u}`)) front.delete(`${v},${u}`);
      else front.add(`${u},${v}`);
    }
  }
  assert.ok(initial > 0);
  assert.equal(front.size, 0, 'the front is empty at the end');
  assert.ok(apex.includes('new') && apex.includes('existing'));
});

test('quadtree cells are 2:1 balanced and at most `size` at the boundary', () => {
  const dom = shapes[1];
  const size = 0.05;
  const cells = quadtreeCells(dom.pslg, { size });
  assert.equal(cells.length % 4, 0);
  const n = cells.length / 4;
  const w = (i) => cells[4 * i + 2] - cells[4 * i];
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const touch = cells[4 * i] <= cells[4 * j + 2] && cells[4 * j] <= cells[4 * i + 2] && cells[4 * i + 1] <= cells[4 * j + 3] && cells[4 * j + 1] <= cells[4 * i + 3];
      const share = touch && (Math.min(cells[4 * i + 2], cells[4 * j + 2]) - Math.max(cells[4 * i], cells[4 * j]) > 0 || Math.min(cells[4 * i + 3], cells[4 * j + 3]) - Math.max(cells[4 * i + 1], cells[4 * j + 1]) > 0);
      if (share) assert.ok(w(i) <= 2 * w(j) + 1e-12, `cells ${i} and ${j} share an edge: sizes ${w(i)}, ${w(j)}`);
    }
  }
  assert.ok(Math.min(...Array.from({ length: n }, (_, i) => w(i))) <= size);
});

test('bad shapes and options are Errors naming the problem', () => {
  const cases = [
    [() => structuredMesh(shapes[0].pslg, 'hexagonal'), /kind/],
    [() => structuredMesh(shapes[2].pslg, 'deformed'), /shape/],
    [() => structuredMesh(shapes[0].pslg, 'grid', { size: 1e-6 }), /size/],
    [() => structuredMesh(shapes[0].pslg, 'grid', { sise: 0.1 }), /unknown field `sise`/],
    [() => structuredMesh({ vertices: [0, 0, 1, 0, NaN, 1], segments: [0, 1, 1, 2, 2, 0] }, 'quadtree'), /vertices/],
  ];
  for (const [call, message] of cases) {
    assert.throws(call, (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && message.test(e.message), String(call));
  }
});
