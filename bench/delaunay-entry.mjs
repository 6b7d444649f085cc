// The small entry 'crustmesh/delaunay' beside the full module, in one Node process: both modules
// instantiated side by side, the same inputs, the runs alternating so that drift on a noisy
// machine hits both alike; median of several runs, in CPU time of the process (the machine is shared:
// wall time would count the other processes' turns). Each side is timed through its guarded raw
// bindings (dist/raw.js, dist/raw-delaunay.js), what the shared public wrappers call: the
// typed-array transfer in and out included, the JS around it being the same code for both.
//
// `node bench/delaunay-entry.mjs [dir ...]`: each dir holds another build of the small module
// (crustmesh_delaunay.js and crustmesh_delaunay_bg.wasm, e.g. from scripts/size-delaunay.sh),
// timed in the same alternation and shown as one more column.

import { readFileSync } from 'node:fs';
import { basename, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import init from '../dist/index.js';
import initSmall from '../dist/delaunay-entry.js';
import { raw as full } from '../dist/raw.js';
import { raw as small } from '../dist/raw-delaunay.js';

await init();
await initSmall();

const sides = [['full', full], ['small', small]];
for (const dir of process.argv.slice(2)) {
  const glue = await import(pathToFileURL(resolve(dir, 'crustmesh_delaunay.js')).href);
  await glue.default({ module_or_path: readFileSync(resolve(dir, 'crustmesh_delaunay_bg.wasm')) });
  sides.push([basename(dir), glue]);
}

function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) >>> 0;
    let t = seed;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const rand = mulberry32(20261225);
const uniform = (n) => Float64Array.from({ length: 2 * n }, () => rand() * 1000);
const grid = (n) => {
  const side = Math.ceil(Math.sqrt(n));
  return Float64Array.from({ length: 2 * n }, (_, k) => (k % 2 === 0 ? Math.floor(k / 2) % side : Math.floor(Math.floor(k / 2) / side)));
};

function triangulate(g, coords) {
  const t = g.triangulate(coords);
  const out = { triangles: t.takeTriangles(), halfedges: t.takeHalfedges(), hull: t.takeHull() };
  t.free();
  return out;
}

const u100k = uniform(100_000);
const t100k = triangulate(full, u100k);
const quads = uniform(400_000);

const cases = [
  ['triangulate 100k uniform', 15, (g) => triangulate(g, u100k)],
  ['triangulate 1M uniform', 9, ((c) => (g) => triangulate(g, c))(uniform(1_000_000))],
  ['triangulate 1M grid', 9, ((c) => (g) => triangulate(g, c))(grid(1_000_000))],
  ['voronoi 100k (cells clipped to the box)', 31, (g) => {
    const v = g.voronoi(u100k, t100k.triangles, t100k.halfedges, t100k.hull, Float64Array.of(0, 0, 1000, 1000));
    v.takeCellCoords();
    v.free();
  }],
  ['incircle, 100k calls', 31, (g) => {
    let s = 0;
    for (let i = 0; i + 8 <= quads.length; i += 4) {
      s += g.incircle(quads[i], quads[i + 1], quads[i + 2], quads[i + 3], quads[i + 4], quads[i + 5], quads[i + 6], quads[i + 7]) > 0;
    }
    return s;
  }],
];

const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];
const names = sides.map(([n]) => n);
console.log(`| case | ${names.map((n) => `${n} (ms CPU)`).join(' | ')} | ${names.slice(1).map((n) => `${n} / full`).join(' | ')} |`);
console.log(`| --- | ${names.map(() => '---:').join(' | ')} | ${names.slice(1).map(() => '---:').join(' | ')} |`);
for (const [name, runs, call] of cases) {
  const times = sides.map(() => []);
  for (const [, g] of sides) call(g); // one warm-up each
  for (let r = 0; r < runs; r++) {
    // Rotate the order each run.
    for (let k = 0; k < sides.length; k++) {
      const i = (k + r) % sides.length;
      const t = process.cpuUsage();
      call(sides[i][1]);
      const d = process.cpuUsage(t);
      times[i].push((d.user + d.system) / 1000);
    }
  }
  const m = times.map(median);
  console.log(`| ${name} | ${m.map((x) => x.toFixed(1)).join(' | ')} | ${m.slice(1).map((x) => (x / m[0]).toFixed(3)).join(' | ')} |`);
}
