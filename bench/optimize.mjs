// `node bench/optimize.mjs`: mesh optimisation and the P1 solver in the npm package (wasm), in one
// Node process.
//
// Table 1: one Lloyd and one ODT iteration on quality meshes of the unit square (refine at 28
// degrees, about 10^4 and 10^5 vertices): the set-up (the call with 0 iterations: copying in,
// checks, the first energy) and the time per iteration (the call with 10 iterations minus the set-up,
// over 10), beside one step of the classic Lloyd relaxation with d3-delaunay on the same points
// (Delaunay.from, voronoi on the unit square, each cell's polygon and centroid: unconstrained,
// clipped by the box only, no re-triangulation of a mesh). Medians of three runs.
// Table 2: solvePoisson on the same meshes (u = xy + sin(pi x) sin(pi y)), with the default
// condition estimate (200 Lanczos steps) and without it (lanczosSteps: 0), median of three runs.

import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import init, { refine, lloyd, odt, solvePoisson } from '../dist/index.js';
import { Delaunay } from 'd3-delaunay';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const version = (name) => JSON.parse(readFileSync(join(root, 'node_modules', name, 'package.json'), 'utf8')).version;
const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];
const time = (f) => {
  const t0 = performance.now();
  const r = f();
  return [r, performance.now() - t0];
};

await init();
const square = { vertices: [0, 0, 1, 0, 1, 1, 0, 1], segments: [0, 1, 1, 2, 2, 3, 3, 0] };

function d3Lloyd(points) {
  const delaunay = Delaunay.from({ length: points.length / 2 }, (_, i) => points[2 * i], (_, i) => points[2 * i + 1]);
  const voronoi = delaunay.voronoi([0, 0, 1, 1]);
  const out = new Float64Array(points.length);
  for (let i = 0; i < points.length / 2; i++) {
    const cell = voronoi.cellPolygon(i);
    if (!cell) continue;
    let [a, cx, cy] = [0, 0, 0];
    for (let k = 0; k + 1 < cell.length; k++) {
      const [x0, y0] = cell[k];
      const [x1, y1] = cell[k + 1];
      const c = x0 * y1 - x1 * y0;
      a += c;
      cx += (x0 + x1) * c;
      cy += (y0 + y1) * c;
    }
    out[2 * i] = cx / (3 * a);
    out[2 * i + 1] = cy / (3 * a);
  }
  return out;
}

console.log(`Node ${process.version}, d3-delaunay ${version('d3-delaunay')}\n`);
console.log('| vertices | Lloyd set-up (ms) | Lloyd per iteration (ms) | ODT set-up (ms) | ODT per iteration (ms) | d3-delaunay Lloyd step (ms) | Lloyd / d3 |');
console.log('| ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
const meshes = [];
for (const maxArea of [1 / 13000, 1 / 130000]) {
  const mesh = refine(square, { minAngle: 28, maxArea });
  meshes.push(mesh);
  const n = new Set(mesh.triangles).size;
  const row = [n];
  let lloydPer = 0;
  for (const smooth of [lloyd, odt]) {
    const setup = [];
    const per = [];
    for (let r = 0; r < 3; r++) {
      const [, t0] = time(() => smooth(mesh, { iterations: 0 }));
      const [out, t10] = time(() => smooth(mesh, { iterations: 10, tolerance: 0 }));
      setup.push(t0);
      per.push((t10 - t0) / Math.max(1, out.history.iterations));
    }
    row.push(median(setup).toFixed(1), median(per).toFixed(1));
    if (smooth === lloyd) lloydPer = median(per);
  }
  const d3 = median([0, 1, 2].map(() => time(() => d3Lloyd(mesh.vertices))[1]));
  row.push(d3.toFixed(1), (lloydPer / d3).toFixed(2));
  console.log(`| ${row.join(' | ')} |`);
}

console.log('\n| vertices | unknowns | solvePoisson (ms) | without the estimate (ms) | CG iterations | condition | L2 error |');
console.log('| ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
const exact = (x, y) => x * y + Math.sin(Math.PI * x) * Math.sin(Math.PI * y);
const problem = { f: (x, y) => 2 * Math.PI * Math.PI * Math.sin(Math.PI * x) * Math.sin(Math.PI * y), g: exact, exact };
for (const mesh of meshes) {
  const full = [0, 1, 2].map(() => time(() => solvePoisson(mesh, problem)));
  const bare = [0, 1, 2].map(() => time(() => solvePoisson(mesh, problem, { lanczosSteps: 0 }))[1]);
  const s = full[0][0];
  console.log(`| ${new Set(mesh.triangles).size} | ${s.unknowns} | ${median(full.map((x) => x[1])).toFixed(0)} | ${median(bare).toFixed(0)} | ${s.iterations} | ${s.condition.toExponential(2)} | ${s.l2Error.toExponential(2)} |`);
}
