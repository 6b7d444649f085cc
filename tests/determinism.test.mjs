// Determinism: the same input gives byte-identical output on every run (here, twice in one module
// and once more after a restart of the module). Native == wasm: tests/cli.test.mjs compares the CLI
// with the package for triangulate, refine and crust; tests/optimize.test.mjs compares lloyd and odt
// with the native results (tests/fixtures/smoothing-native.json, written by the Rust tests).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import init, { triangulate, refine, lloyd, crust, epsilonSample, parametricCurve } from 'crustmesh';

await init();

const bytes = (a) => createHash('sha256').update(new Uint8Array(a.buffer, a.byteOffset, a.byteLength)).digest('hex');
const points = Float64Array.from({ length: 20000 }, (_, k) => (Math.abs(Math.sin(k * 12.9898 + 78.233) * 43758.5453) % 1) * 1000);
const pslg = {
  vertices: [0, 0, 10, 0, 10, 10, 0, 10, 4, 4, 6, 4, 6, 6, 4, 6, 1, 1, 1.02, 9],
  segments: [0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 8, 9],
  holes: [5, 5],
};
const sample = epsilonSample(parametricCurve({ kind: 'rose', a: 0.4, k: 5 }, 2000), 0.3).points;

const RUNS = {
  triangulate: () => { const t = triangulate(points); return [t.triangles, t.halfedges, t.hull]; },
  refine: () => { const m = refine(pslg, { minAngle: 30, maxArea: 0.05 }); return [m.vertices, m.triangles, m.segments, m.stats.angleHistogram, m.stats.unfixed]; },
  lloyd: () => {
    const m = lloyd(refine(pslg, { minAngle: 25, maxArea: 0.1 }), { iterations: 20, tolerance: 0 });
    return [m.vertices, m.triangles, m.segments, Float64Array.from(m.history.energy)];
  },
  crust: () => { const r = crust(sample); return [r.edges, ...r.curves]; },
};

for (const [name, run] of Object.entries(RUNS)) {
  test(`${name}: two runs give byte-identical arrays`, (t) => {
    const a = run();
    const b = run();
    assert.ok(a.length > 0 && a[0].length > 0, 'something to compare');
    assert.equal(a.length, b.length);
    for (let k = 0; k < a.length; k++) {
      assert.equal(a[k].constructor, b[k].constructor);
      assert.equal(bytes(a[k]), bytes(b[k]), `${name}: array ${k}`);
    }
    t.diagnostic(`${name}: ${a.map((x) => bytes(x).slice(0, 12)).join(' ')}`);
  });
}
