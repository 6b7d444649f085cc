// `node bench/refine.mjs`: the npm package's quality meshing in one Node process (wasm).
//
// Table 1: refine() on the inputs of the native benchmark (`cargo bench -p crustmesh --bench refine`
// writes them to target/bench-poly/*.poly) at minAngle 20, 30 and 33: Steiner points, the smallest
// angle reached, time. Table 2: refine() at minAngle 30 with maxArea = domain area / 5e4 (~1e5
// triangles), the setting of the native benchmark's time table.
// Table 3: constrained() and triangulatePolygon() against cdt2d and earcut on polygons with holes
// (a wiggly outer ring and nine round holes) of about 1k, 10k and 100k vertices, the jobs
// alternating. crustmesh's times include copying the input into wasm and the results out (what a
// user pays); cdt2d and earcut get their inputs ready-made in their own formats. cdt2d's first run
// at each size is made in a worker thread and stopped after CDT2D_LIMIT_S seconds (default 60: it
// needs minutes at 100k); when it is slow it gets fewer runs.
// Medians of several runs.

import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import init, { refine, constrained, triangulatePolygon } from '../dist/index.js';
import cdt2d from 'cdt2d';
import earcut from 'earcut';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const polyDir = join(root, 'target', 'bench-poly');
const version = (name) => JSON.parse(readFileSync(join(root, 'node_modules', name, 'package.json'), 'utf8')).version;

const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];
const time = (f) => {
  const t0 = performance.now();
  const r = f();
  return [r, performance.now() - t0];
};

/** Triangle's .poly (vertices in the file, not in a separate .node): a Pslg. */
function parsePoly(text) {
  const lines = text
    .split('\n')
    .map((l) => l.replace(/#.*/, '').trim())
    .filter((l) => l !== '')
    .map((l) => l.split(/\s+/).map(Number));
  let at = 0;
  const next = () => {
    if (at >= lines.length) throw new Error('.poly: unexpected end of file');
    return lines[at++];
  };
  const [nv, dim, nattr, nmark] = next();
  if (nv === 0) throw new Error('.poly: vertices in a separate .node file are not supported here');
  if (dim !== 2) throw new Error(`.poly: dimension ${dim}`);
  const vertices = new Float64Array(2 * nv);
  let first = 0;
  for (let i = 0; i < nv; i++) {
    const l = next();
    if (i === 0) first = l[0];
    vertices[2 * i] = l[1];
    vertices[2 * i + 1] = l[2];
  }
  void nattr;
  void nmark;
  const [ns] = next();
  const segments = new Uint32Array(2 * ns);
  for (let i = 0; i < ns; i++) {
    const l = next();
    segments[2 * i] = l[1] - first;
    segments[2 * i + 1] = l[2] - first;
  }
  const [nh] = next();
  const holes = new Float64Array(2 * nh);
  for (let i = 0; i < nh; i++) {
    const l = next();
    holes[2 * i] = l[1];
    holes[2 * i + 1] = l[2];
  }
  const pslg = { vertices, segments, holes };
  if (at < lines.length) {
    const [nr] = next();
    const regions = new Float64Array(4 * nr);
    for (let i = 0; i < nr; i++) regions.set(next().slice(1, 5), 4 * i);
    if (nr > 0) pslg.regions = regions;
  }
  return pslg;
}

/** Total area of a mesh's triangles. */
function area({ vertices: v, triangles: t }) {
  let a = 0;
  for (let i = 0; i < t.length; i += 3) {
    const [p, q, r] = [2 * t[i], 2 * t[i + 1], 2 * t[i + 2]];
    a += Math.abs((v[q] - v[p]) * (v[r + 1] - v[p + 1]) - (v[q + 1] - v[p + 1]) * (v[r] - v[p]));
  }
  return a / 2;
}

/**
 * A polygon with nine round holes and n vertices in all: a wiggly star-shaped outer ring (radius a
 * sum of sines: simple) with half of them, counter-clockwise, and a 3 x 3 grid of circles with the
 * rest, clockwise. Flat coordinates, earcut's hole indices, PSLG segments and hole seeds.
 */
function polygonWithHoles(n) {
  const h = 9;
  const perHole = Math.round(n / 2 / h);
  const outer = n - h * perHole;
  const coords = new Float64Array(2 * n);
  const holeIndices = [];
  const seeds = new Float64Array(2 * h);
  const R = 100;
  let k = 0;
  for (let i = 0; i < outer; i++) {
    const t = (2 * Math.PI * i) / outer;
    const r = R * (1 + 0.08 * Math.sin(5 * t) + 0.04 * Math.sin(13 * t + 0.7) + 0.02 * Math.sin(41 * t + 1.3));
    coords[k++] = r * Math.cos(t);
    coords[k++] = r * Math.sin(t);
  }
  for (let j = 0; j < h; j++) {
    const [cx, cy] = [0.4 * R * ((j % 3) - 1), 0.4 * R * (Math.floor(j / 3) - 1)];
    const rr = 0.12 * R * (1 - 0.05 * (j % 4));
    seeds[2 * j] = cx;
    seeds[2 * j + 1] = cy;
    holeIndices.push(k / 2);
    for (let i = 0; i < perHole; i++) {
      const t = 0.37 * j - (2 * Math.PI * i) / perHole;
      coords[k++] = cx + rr * Math.cos(t);
      coords[k++] = cy + rr * Math.sin(t);
    }
  }
  const starts = [0, ...holeIndices, n];
  const segments = new Uint32Array(2 * n);
  let s = 0;
  for (let r = 0; r + 1 < starts.length; r++) {
    for (let i = starts[r]; i < starts[r + 1]; i++) {
      segments[s++] = i;
      segments[s++] = i + 1 < starts[r + 1] ? i + 1 : starts[r];
    }
  }
  return { coords, holeIndices, segments, seeds, h, perHole };
}

/** cdt2d's input format: arrays of points and of edges. */
function cdt2dInput({ coords, segments }) {
  const n = coords.length / 2;
  const points = Array.from({ length: n }, (_, i) => [coords[2 * i], coords[2 * i + 1]]);
  const edges = Array.from({ length: segments.length / 2 }, (_, i) => [segments[2 * i], segments[2 * i + 1]]);
  return { points, edges };
}

/** The worker: one timed cdt2d run on the polygon of `workerData.n` vertices. */
function cdt2dWorker() {
  const { points, edges } = cdt2dInput(polygonWithHoles(workerData.n));
  const [cells, ms] = time(() => cdt2d(points, edges, { exterior: false }));
  parentPort.postMessage({ count: cells.length, ms });
}

/** One cdt2d run in a worker thread, stopped after `limitMs`: { count, ms } or null. */
function cdt2dGuarded(n, limitMs) {
  return new Promise((resolve, reject) => {
    const w = new Worker(new URL(import.meta.url), { workerData: { n } });
    const timer = setTimeout(() => w.terminate().then(() => resolve(null)), limitMs);
    w.once('message', (m) => {
      clearTimeout(timer);
      w.terminate().then(() => resolve(m));
    });
    w.once('error', (e) => {
      clearTimeout(timer);
      reject(e);
    });
  });
}

const ratio = (x) => (x >= 0.1 ? x.toFixed(2) : x.toPrecision(2));
const ms = (t) => (t >= 100 ? t.toFixed(0) : t.toFixed(1));

/** Tables 1 and 2: refine() on the native benchmark's inputs. */
function refineTables() {
  // The native benchmark's order.
  const order = ['square-with-holes', 'lake', 'gear', '5-degree-cut', 'strip-10-x-0-01', 'la-poly'];
  const inputs = existsSync(polyDir)
    ? readdirSync(polyDir)
        // Not Triangle's outputs (name.1.poly), which the native benchmark also leaves there.
        .filter((f) => f.endsWith('.poly') && !/\.\d+\.poly$/.test(f))
        .map((f) => f.slice(0, -5))
        .sort((a, b) => (order.indexOf(a) + 1 || 99) - (order.indexOf(b) + 1 || 99) || a.localeCompare(b))
        .map((name) => [name.replace(/-/g, ' '), parsePoly(readFileSync(join(polyDir, `${name}.poly`), 'utf8'))])
    : [];

  if (inputs.length === 0) {
    console.log(`(no .poly inputs in ${polyDir}: run \`cargo bench -p crustmesh --bench refine\` first, it writes them; skipping tables 1 and 2)`);
  } else {
    console.log('### refine() in wasm: Steiner points, smallest angle reached, time (off-centres, the defaults)\n');
    console.log('| input (vertices) | minAngle | Steiner points | smallest angle | time (ms) |');
    console.log('| --- | ---: | ---: | ---: | ---: |');
    for (const [name, pslg] of inputs) {
      const n = pslg.vertices.length / 2;
      for (const minAngle of [20, 30, 33]) {
        const [first, t0] = time(() => refine(pslg, { minAngle }));
        // The first run is a warm-up (not counted) and decides how many runs follow: more when short.
        const runs = t0 < 50 ? 9 : t0 < 500 ? 5 : 3;
        const ts = [];
        for (let r = 0; r < runs; r++) ts.push(time(() => refine(pslg, { minAngle }))[1]);
        const s = first.stats;
        const angle = `${s.minAngle.toFixed(1)}${s.complete ? '' : ', budget'}`;
        const unfixed = s.unfixed.length > 0 ? ` (${s.unfixed.length} unfixed: ${[...new Set(s.unfixedReasons)].join(', ')})` : '';
        console.log(`| ${name} (${n}) | ${minAngle} | ${s.steinerPoints} | ${angle}${unfixed} | ${median(ts).toFixed(1)} |`);
      }
    }

    console.log('\n### refine() in wasm with an area bound (minAngle 30, maxArea = domain area / 5e4, ~1e5 triangles)\n');
    console.log('| input | max area | time (ms) | triangles | Steiner points | smallest angle |');
    console.log('| --- | ---: | ---: | ---: | ---: | ---: |');
    for (const [name, pslg] of inputs) {
      const maxArea = area(constrained(pslg)) / 50_000;
      const options = { minAngle: 30, maxArea };
      const [m] = time(() => refine(pslg, options)); // warm-up
      const ts = [];
      for (let r = 0; r < 5; r++) ts.push(time(() => refine(pslg, options))[1]);
      const s = m.stats;
      console.log(
        `| ${name} | ${maxArea.toExponential(3)} | ${median(ts).toFixed(1)} | ${m.triangles.length / 3} | ${s.steinerPoints} | ${s.minAngle.toFixed(1)} |`,
      );
    }
    console.log();
  }

  // ---- Table 3: polygons with holes, against cdt2d and earcut ----
}

/** Table 3: polygons with holes, against cdt2d and earcut. */
async function polygonTable() {
  const limitS = Number(process.env.CDT2D_LIMIT_S ?? 60);
  const names = ['constrained', 'triangulatePolygon', 'cdt2d', 'earcut'];
  console.log(`### Polygons with holes: crustmesh (wasm) against cdt2d ${version('cdt2d')} and earcut ${version('earcut')}\n`);
  console.log(
    '| vertices (holes) | crustmesh constrained (ms) | crustmesh triangulatePolygon (ms) | cdt2d (ms) | earcut (ms) | constrained / cdt2d | triangulatePolygon / earcut | triangles: constrained / triangulatePolygon / cdt2d / earcut (n + 2h - 2) |',
  );
  console.log('| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
  const notes = [];
  for (const n of [1_000, 10_000, 100_000]) {
    const polygon = polygonWithHoles(n);
    const { coords, holeIndices, segments, seeds, h, perHole } = polygon;
    const pslg = { vertices: coords, segments, holes: seeds };
    const { points, edges } = cdt2dInput(polygon);
    const jobs = [
      () => constrained(pslg).triangles.length / 3,
      () => triangulatePolygon(coords, holeIndices).length / 3,
      () => cdt2d(points, edges, { exterior: false }).length,
      () => earcut(coords, holeIndices).length / 3,
    ];
    const runs = n >= 100_000 ? 5 : n >= 10_000 ? 11 : 21;
    // cdt2d's first run, in a worker with a time limit: it decides how many runs cdt2d gets.
    const guarded = await cdt2dGuarded(n, 1000 * limitS);
    const cdtRuns = guarded == null ? 0 : guarded.ms < 1000 ? runs : Math.min(runs, Math.floor(20_000 / guarded.ms));
    // Warm-up, one each (cdt2d only if it runs again); it gives the triangle counts.
    const counts = jobs.map((job, j) => (j === 2 && cdtRuns === 0 ? guarded?.count ?? '-' : job()));
    const times = jobs.map(() => []);
    for (let r = 0; r < runs; r++) {
      for (let k = 0; k < 4; k++) {
        const j = (k + r) % 4;
        if (j === 2 && r >= cdtRuns) continue;
        times[j].push(time(jobs[j])[1]);
      }
    }
    let cdtCell;
    if (guarded == null) {
      cdtCell = `> ${1000 * limitS} (stopped)`;
      notes.push(`cdt2d at ${n} vertices was stopped after ${limitS} s (CDT2D_LIMIT_S=${limitS}); its ratio is a bound.`);
    } else if (cdtRuns === 0) {
      times[2].push(guarded.ms);
      cdtCell = `${ms(guarded.ms)} (1 run)`;
      notes.push(`cdt2d at ${n} vertices took ${(guarded.ms / 1000).toFixed(1)} s: timed once.`);
    } else {
      cdtCell = ms(median(times[2])) + (cdtRuns < runs ? ` (${cdtRuns} runs)` : '');
    }
    const [c, p, e] = [0, 1, 3].map((j) => median(times[j]));
    const d = times[2].length > 0 ? median(times[2]) : null;
    const expected = n + 2 * h - 2;
    console.log(
      `| ${n} (${h}) | ${ms(c)} | ${ms(p)} | ${cdtCell} | ${ms(e)} | ${d == null ? `< ${ratio(c / (1000 * limitS))}` : ratio(c / d)} | ${ratio(p / e)} | ${counts.join(' / ')} (${expected}) |`,
    );
    counts.forEach((count, j) => {
      if (count === expected || count === '-') return;
      const filled = expected + h * (perHole - 2);
      notes.push(
        `at ${n} vertices ${names[j]} gave ${count} triangles, not n + 2h - 2 = ${expected}` +
          (count === filled ? `: the holes are triangulated too (${expected} + ${h} x (${perHole} - 2) = ${filled}), not left out.` : '.'),
      );
    });
  }
  for (const note of notes) console.log(`\nNote: ${note}`);
}

if (isMainThread) {
  await init();
  refineTables();
  await polygonTable();
} else {
  cdt2dWorker();
}
