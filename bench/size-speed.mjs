// `node bench/size-speed.mjs <old dist> <new dist> [repetitions]`: the same workloads on two builds of
// the package in one Node process, alternating (ABBA), to check that a smaller module is not slower.
// Each row is the crustmesh side of a row of bench/*.mjs (triangulate, reconstruct, refine,
// optimize, space; render's wasm frame, which bench/render.mjs times in Chromium, timed here in
// Node's V8), on the same inputs or inputs of the same kind and size. Prints the median CPU time
// of each build (the process's user + system time: other processes on a shared machine move it
// far less than wall time) and new/old. Example (BENCHMARKS.md, "The npm package's size"):
//   cp -a dist /tmp/dist-old; <change, npm run build>; node bench/size-speed.mjs /tmp/dist-old dist 7
// CRUSTMESH_ROWS=<regex> runs only the rows whose name matches.

import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const [oldDir, newDir, repsArg] = process.argv.slice(2);
if (!oldDir || !newDir) {
  console.error('usage: node bench/size-speed.mjs <old dist> <new dist> [repetitions]');
  process.exit(2);
}
const reps = Number(repsArg ?? 7);
const load = async (dir) => {
  const lib = await import(pathToFileURL(resolve(dir, 'index.js')).href);
  await lib.default();
  return lib;
};
const builds = [await load(oldDir), await load(newDir)];
const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];

function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) >>> 0;
    let t = seed;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const rand = mulberry32(20261212);
const uniform = (n, scale = 1000) => Float64Array.from({ length: 2 * n }, () => rand() * scale);
const grid = (n) => {
  const side = Math.ceil(Math.sqrt(n));
  return Float64Array.from({ length: 2 * n }, (_, k) => (k % 2 === 0 ? Math.floor(k / 2) % side : Math.floor(Math.floor(k / 2) / side)));
};
function segments(n, count) {
  const c = new Float64Array(2 * n);
  const per = Math.ceil(n / count);
  let ends;
  for (let i = 0; i < n; i++) {
    if (i % per === 0) ends = [rand(), rand(), rand(), rand()].map((v) => v * 1000);
    const t = (i % per) / per;
    c[2 * i] = ends[0] + t * (ends[2] - ends[0]);
    c[2 * i + 1] = ends[1] + t * (ends[3] - ends[1]);
  }
  return c;
}
function curve(n) {
  const c = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    const r = 200 + 60 * Math.sin(5 * t);
    c[2 * i] = 450 + r * Math.cos(t);
    c[2 * i + 1] = 300 + r * Math.sin(t);
  }
  return c;
}
/** bench/reconstruct.mjs's input: rotated copies of a 0.25-sample of a rose. */
function tiled(lib, n) {
  const base = lib.epsilonSample(lib.parametricCurve({ kind: 'rose', a: 0.4, k: 5 }, 20000), 0.25).points;
  const per = base.length / 2;
  const copies = Math.ceil(n / per);
  const side = Math.ceil(Math.sqrt(copies));
  const out = new Float64Array(2 * copies * per);
  let k = 0;
  for (let c = 0; c < copies; c++) {
    const [ox, oy, a] = [8 * (c % side), 8 * Math.floor(c / side), c * 0.7];
    const [ca, sa] = [Math.cos(a), Math.sin(a)];
    for (let i = 0; i < base.length; i += 2) {
      out[k++] = ox + ca * base[i] - sa * base[i + 1];
      out[k++] = oy + sa * base[i] + ca * base[i + 1];
    }
  }
  return out.subarray(0, 2 * n);
}
/** bench/refine.mjs's polygon with nine holes, n vertices. */
function polygonWithHoles(n) {
  const h = 9;
  const perHole = Math.round(n / 2 / h);
  const outer = n - h * perHole;
  const coords = new Float64Array(2 * n);
  const seeds = new Float64Array(2 * h);
  const starts = [0];
  let k = 0;
  for (let i = 0; i < outer; i++) {
    const t = (2 * Math.PI * i) / outer;
    const r = 100 * (1 + 0.08 * Math.sin(5 * t) + 0.04 * Math.sin(13 * t + 0.7) + 0.02 * Math.sin(41 * t + 1.3));
    coords[k++] = r * Math.cos(t);
    coords[k++] = r * Math.sin(t);
  }
  for (let j = 0; j < h; j++) {
    const [cx, cy, rr] = [40 * ((j % 3) - 1), 40 * (Math.floor(j / 3) - 1), 12 * (1 - 0.05 * (j % 4))];
    seeds[2 * j] = cx;
    seeds[2 * j + 1] = cy;
    starts.push(k / 2);
    for (let i = 0; i < perHole; i++) {
      const t = 0.37 * j - (2 * Math.PI * i) / perHole;
      coords[k++] = cx + rr * Math.cos(t);
      coords[k++] = cy + rr * Math.sin(t);
    }
  }
  starts.push(n);
  const segs = new Uint32Array(2 * n);
  let s = 0;
  for (let r = 0; r + 1 < starts.length; r++) {
    for (let i = starts[r]; i < starts[r + 1]; i++) {
      segs[s++] = i;
      segs[s++] = i + 1 < starts[r + 1] ? i + 1 : starts[r];
    }
  }
  return { vertices: coords, segments: segs, holes: seeds, holeIndices: starts.slice(1, -1) };
}
function cube(n) {
  return Float64Array.from({ length: 3 * n }, () => rand());
}

const square = { vertices: [0, 0, 1, 0, 1, 1, 0, 1], segments: [0, 1, 1, 2, 2, 3, 3, 0] };
const u100k = uniform(100_000);
const u1m = uniform(1_000_000);
const g1m = grid(1_000_000);
const seg200k = segments(200_000, 100);
const curve50k = curve(50_000);
const roses100k = tiled(builds[0], 100_000);
const holes = polygonWithHoles(100);
const holes100k = polygonWithHoles(100_000);
const optMesh = builds[0].refine(square, { minAngle: 28, maxArea: 1 / 130000 });
const exact = (x, y) => x * y + Math.sin(Math.PI * x) * Math.sin(Math.PI * y);
const problem = { f: (x, y) => 2 * Math.PI * Math.PI * Math.sin(Math.PI * x) * Math.sin(Math.PI * y), g: exact, exact };
const cube100k = cube(100_000);
const bunny = builds[0].readSurface(readFileSync(join(root, 'web/data/points3d/bunny.xyz'), 'utf8'), 'xyz').vertices;
const torus = builds[0].surfaceSamples({ kind: 'torus', major: 1, minor: 0.4 }, 50_000, 2);
const scenePoints = uniform(50_000, 800);

// [bench file: row, repetitions factor (1M rows fewer), job maker (lib => () => work)]
const rows = [
  ['triangulate: 100k uniform', 3, (l) => () => new l.Delaunator(u100k)],
  ['triangulate: 1M uniform', 1, (l) => () => new l.Delaunator(u1m)],
  ['triangulate: 1M grid', 1, (l) => () => new l.Delaunator(g1m)],
  ['triangulate: 200k on 100 segments', 2, (l) => () => new l.Delaunator(seg200k)],
  ['triangulate: 50k on a closed curve', 2, (l) => () => new l.Delaunator(curve50k)],
  ['reconstruct: crust 100k', 2, (l) => () => l.crust(roses100k)],
  ['reconstruct: crust staged 100k', 1, (l) => () => l.crust(roses100k, { stages: true })],
  ['reconstruct: NN-crust 100k', 2, (l) => () => l.nnCrust(roses100k)],
  ['refine: polygon, 9 holes, minAngle 30, ~1e5 triangles', 1, (l) => () => l.refine({ vertices: holes.vertices, segments: holes.segments, holes: holes.holes }, { minAngle: 30, maxArea: 3e4 / 50_000 })],
  ['refine: constrained, 100k vertices', 2, (l) => () => l.constrained({ vertices: holes100k.vertices, segments: holes100k.segments, holes: holes100k.holes })],
  ['refine: triangulatePolygon, 100k vertices', 2, (l) => () => l.triangulatePolygon(holes100k.vertices, holes100k.holeIndices)],
  ['optimize: Lloyd, 10 iterations, 65k vertices', 1, (l) => () => l.lloyd(optMesh, { iterations: 10, tolerance: 0 })],
  ['optimize: ODT, 10 iterations, 65k vertices', 1, (l) => () => l.odt(optMesh, { iterations: 10, tolerance: 0 })],
  ['optimize: solvePoisson, 65k vertices', 1, (l) => () => l.solvePoisson(optMesh, problem)],
  ['space: delaunay3d, 100k in a cube', 1, (l) => () => l.delaunay3d(cube100k)],
  ['space: crust3d, bunny', 2, (l) => () => l.crust3d(bunny)],
  ['space: cocone, bunny', 2, (l) => () => l.cocone(bunny)],
  ['space: View3d frame 960 x 640, torus', 3, (l) => {
    const s = l.cocone(torus);
    const view = new l.View3d(960, 640);
    view.surface(s.vertices, s.triangles, {});
    view.fit();
    return () => {
      view.orbit(3.5, 0);
      view.rgba();
    };
  }],
  ['render: 50k-point Delaunay edges, refill + frame', 3, (l) => {
    const d = new l.Delaunay(scenePoints);
    const scene = new l.Scene(1280, 800);
    scene.setView({ scale: 1, tx: 0, ty: 0, dpr: 1 });
    const edge = l.palette().edge;
    return () => {
      scene.clear('edges').edges('edges', scenePoints, d, { color: edge, width: 1 });
      scene.render(true);
    };
  }],
];

console.log(`old: ${oldDir}, new: ${newDir}; ${reps} repetitions (x the row's factor), ABBA\n`);
console.log('| row | old (CPU ms) | new (CPU ms) | new / old |');
console.log('| --- | ---: | ---: | ---: |');
let worst = 0;
const only = new RegExp(process.env.CRUSTMESH_ROWS ?? '');
for (const [name, factor, make] of rows.filter(([name]) => only.test(name))) {
  const jobs = builds.map(make);
  jobs.forEach((j) => j()); // warm-up
  const times = [[], []];
  for (let r = 0; r < reps * factor; r++) {
    for (const b of r % 2 === 0 ? [0, 1] : [1, 0]) {
      const c0 = process.cpuUsage();
      jobs[b]();
      const c = process.cpuUsage(c0);
      times[b].push((c.user + c.system) / 1000);
    }
  }
  const [a, b] = times.map(median);
  worst = Math.max(worst, b / a);
  console.log(`| ${name} | ${a.toFixed(1)} | ${b.toFixed(1)} | ${(b / a).toFixed(3)} |`);
}
console.log(`\nslowest row: new / old = ${worst.toFixed(3)}`);
