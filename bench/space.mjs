// `node bench/space.mjs`: 3D in the npm package (wasm), one Node process.
//
// Table 1: delaunay3d on the same random points as the native bench (100k, 1M in a cube;
// xorshift64* from the same seed as crates/crustmesh/benches/delaunay3d.rs) and on 100k
// Poisson-disk samples of a torus. Medians of three runs (one at 1M).
// Table 2: crust3d and cocone on the two scans (web/data/points3d) and on Poisson-disk samples of
// a torus (10k, 100k). Medians of three runs (one at 100k).
// Table 3: View3d frames (960 x 640) of the cocone of torus samples, 10k and 100k triangles,
// rotating 2 degrees per frame: median and 90th percentile over 60 frames, the RGBA copied out
// (what drawing into a canvas costs besides putImageData).

import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import init, { delaunay3d, crust3d, cocone, surfaceSamples, readSurface, View3d } from '../dist/index.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];
const quantile = (xs, q) => xs.slice().sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(q * xs.length))];
function timed(runs, f) {
  const times = [];
  let out;
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    out = f();
    times.push(performance.now() - t0);
  }
  return [median(times), out];
}

await init();

// xorshift64*, as the native bench.
function cube(n, state) {
  let s = state;
  const out = new Float64Array(3 * n);
  const mask = (1n << 64n) - 1n;
  for (let i = 0; i < 3 * n; i++) {
    s ^= s >> 12n;
    s ^= (s << 25n) & mask;
    s ^= s >> 27n;
    out[i] = Number(((s * 0x2545f4914f6cdd1dn) & mask) >> 11n) / 2 ** 53;
  }
  return [out, s];
}

console.log('| input | points | tetrahedra | delaunay3d (wasm) |');
console.log('| --- | ---: | ---: | ---: |');
let state = 0x123456789abcdef1n;
let points;
[points, state] = cube(10_000, state); // the native bench's first set, skipped here
for (const [label, n, runs] of [['random in a cube', 100_000, 3], ['random in a cube', 1_000_000, 1]]) {
  [points, state] = cube(n, state);
  const [ms, mesh] = timed(runs, () => delaunay3d(points));
  console.log(`| ${label} | ${n} | ${mesh.tetrahedra.length / 4} | ${ms.toFixed(0)} ms |`);
}
const torus100k = surfaceSamples({ kind: 'torus', major: 1, minor: 0.4 }, 100_000, 1);
{
  const [ms, mesh] = timed(3, () => delaunay3d(torus100k));
  console.log(`| Poisson-disk samples of a torus | ${torus100k.length / 3} | ${mesh.tetrahedra.length / 4} | ${ms.toFixed(0)} ms |`);
}

console.log();
console.log('| input | samples | crust3d (wasm) | triangles | cocone (wasm) | triangles | cocone: closed, loops |');
console.log('| --- | ---: | ---: | ---: | ---: | ---: | --- |');
const inputs = [
  ['bunny', readSurface(readFileSync(join(root, 'web/data/points3d/bunny.xyz'), 'utf8'), 'xyz').vertices, 3],
  ['horse', readSurface(readFileSync(join(root, 'web/data/points3d/horse.xyz'), 'utf8'), 'xyz').vertices, 3],
  ['torus 10k', surfaceSamples({ kind: 'torus', major: 1, minor: 0.4 }, 10_000, 1), 3],
  ['torus 100k', torus100k, 1],
];
for (const [label, samples, runs] of inputs) {
  const [c, cr] = timed(runs, () => crust3d(samples));
  const [k, kr] = timed(runs, () => cocone(samples));
  console.log(`| ${label} | ${samples.length / 3} | ${c.toFixed(0)} ms | ${cr.triangles.length / 3} | ${k.toFixed(0)} ms | ${kr.triangles.length / 3} | ${kr.report.closed ? 'closed' : 'open'}, ${kr.report.boundaryLoops.length} |`);
}

console.log();
console.log('| View3d frame, 960 x 640 | triangles | median | 90th percentile |');
console.log('| --- | ---: | ---: | ---: |');
for (const n of [5_000, 50_000]) {
  const s = surfaceSamples({ kind: 'torus', major: 1, minor: 0.4 }, n, 2);
  const surface = cocone(s);
  const view = new View3d(960, 640);
  view.surface(surface.vertices, surface.triangles, {});
  view.fit();
  const times = [];
  for (let f = 0; f < 60; f++) {
    view.orbit(3.5, 0);
    const t0 = performance.now();
    view.rgba();
    times.push(performance.now() - t0);
  }
  view.free();
  console.log(`| cocone of a torus | ${surface.triangles.length / 3} | ${median(times).toFixed(1)} ms | ${quantile(times, 0.9).toFixed(1)} ms |`);
}
