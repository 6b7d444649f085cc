// The P1 finite-element Poisson solver through the packed package: exactness on linear solutions,
// second-order convergence in L2 on refined meshes, a worse answer on a mesh of near-flat triangles,
// and errors that name the problem.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { refine, constrained, solvePoisson } from 'crustmesh';

await init();

const square = { vertices: [0, 0, 1, 0, 1, 1, 0, 1], segments: [0, 1, 1, 2, 2, 3, 3, 0] };
const { sin, PI } = Math;
const smooth = {
  f: (x, y) => 2 * PI * PI * sin(PI * x) * sin(PI * y),
  g: (x, y) => x * y,
  exact: (x, y) => sin(PI * x) * sin(PI * y) + x * y,
};

test('a linear solution is reproduced at every vertex', () => {
  const mesh = refine(square, { minAngle: 25, maxArea: 0.005 });
  const u = (x, y) => 1 + 2 * x - 3 * y;
  const s = solvePoisson(mesh, { f: 0, g: u, exact: u });
  assert.equal(s.converged, true);
  for (let v = 0; v < mesh.vertices.length / 2; v++) {
    assert.ok(Math.abs(s.u[v] - u(mesh.vertices[2 * v], mesh.vertices[2 * v + 1])) < 1e-9, `vertex ${v}`);
  }
  assert.ok(s.maxError < 1e-9);
});

test('the L2 error falls at second order as the mesh is refined', () => {
  const h = [];
  const e = [];
  for (const maxArea of [0.004, 0.001, 0.00025]) {
    const mesh = refine(square, { minAngle: 25, maxArea });
    const s = solvePoisson(mesh, smooth);
    assert.equal(s.converged, true);
    h.push(Math.sqrt(1 / (mesh.triangles.length / 3)));
    e.push(s.l2Error);
  }
  // Least squares slope of log e against log h.
  const lx = h.map(Math.log);
  const ly = e.map(Math.log);
  const mx = lx.reduce((a, b) => a + b) / lx.length;
  const my = ly.reduce((a, b) => a + b) / ly.length;
  const slope = lx.reduce((s, x, i) => s + (x - mx) * (ly[i] - my), 0) / lx.reduce((s, x) => s + (x - mx) ** 2, 0);
  assert.ok(slope > 1.8 && slope < 2.2, `observed order ${slope} (errors ${e})`);
});

test('triangles with angles near 180 degrees spoil the answer', () => {
  // A strip whose long bottom side is finely divided and whose top side is one segment: its
  // constrained triangulation fans out into needles with angles near 180 degrees. Refined, the
  // same domain gives well-shaped triangles.
  const height = 0.02;
  const k = 40;
  const vertices = [];
  for (let i = 0; i <= k; i++) vertices.push(i / k, 0);
  vertices.push(1, height, 0, height);
  const n = vertices.length / 2;
  const segments = [];
  for (let i = 0; i < n; i++) segments.push(i, (i + 1) % n);
  const strip = { vertices, segments };
  const w = PI / height;
  const problem = { f: (x, y) => (PI * PI + w * w) * sin(PI * x) * sin(w * y), g: 0, exact: (x, y) => sin(PI * x) * sin(w * y) };
  const flat = constrained(strip);
  const good = refine(strip, { minAngle: 30, maxArea: height / 80 });
  assert.ok(flat.stats.maxAngle > 170, `the fan has needles: ${flat.stats.maxAngle}`);
  assert.ok(good.stats.maxAngle < 120);
  const [sf, sg] = [solvePoisson(flat, problem), solvePoisson(good, problem)];
  assert.ok(sf.converged && sg.converged);
  assert.ok(sg.l2Error < 0.75 * sf.l2Error, `refined ${sg.l2Error} vs needles ${sf.l2Error}`);
});

test('bad input gives Errors naming the problem', () => {
  const mesh = refine(square, { minAngle: 25, maxArea: 0.05 });
  const cases = [
    [() => solvePoisson(mesh, { f: () => NaN, g: 0 }), /\bf\b/],
    [() => solvePoisson(mesh, { f: 0, g: () => { throw new Error('boom'); } }), /\bg\b.*boom/],
    [() => solvePoisson(mesh, { f: 0, g: 0, h: 1 }), /unknown field `h`/],
    [() => solvePoisson(mesh, { f: 0, g: 0 }, { tolerance: 'tiny' }), /tolerance/],
    [() => solvePoisson({ vertices: [0, 0, 1, 0, 0, 1], triangles: [0, 1, 2] }, { f: 0, g: 0 }), /triangle 0/],
  ];
  for (const [call, message] of cases) {
    assert.throws(call, (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && message.test(e.message), String(call));
  }
  assert.equal(solvePoisson(mesh, { f: 0, g: 1 }).u.every((x) => Math.abs(x - 1) < 1e-9), true, 'the module still works');
});
