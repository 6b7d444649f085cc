// `npm run bench`: crustmesh against delaunator in one Node process, on the same point sets, timing
// what a user pays: the typed-array transfer into wasm and back included. Median of several runs,
// the two libraries alternating so that drift on a noisy machine hits both alike.

import init, { Delaunator } from '../dist/index.js';
import OriginalDelaunator from 'delaunator';

await init();

function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) >>> 0;
    let t = seed;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function uniform(n, rand) {
  return Float64Array.from({ length: 2 * n }, () => rand() * 1000);
}

function gaussian(n, rand) {
  const c = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const r = Math.sqrt(-2 * Math.log(1 - rand())) * 100;
    const a = 2 * Math.PI * rand();
    c[2 * i] = r * Math.cos(a);
    c[2 * i + 1] = r * Math.sin(a);
  }
  return c;
}

function grid(n) {
  const side = Math.ceil(Math.sqrt(n));
  return Float64Array.from({ length: 2 * n }, (_, k) => (k % 2 === 0 ? Math.floor(k / 2) % side : Math.floor(Math.floor(k / 2) / side)));
}

/** Points along random segments: many collinear points, a degenerate case for sweeps. */
function segments(n, count, rand) {
  const c = new Float64Array(2 * n);
  const per = Math.ceil(n / count);
  for (let i = 0; i < n; i++) {
    const s = Math.floor(i / per);
    if (i % per === 0) segments.ends = [rand(), rand(), rand(), rand()].map((v) => v * 1000);
    const [ax, ay, bx, by] = segments.ends;
    const t = (i % per) / per;
    c[2 * i] = ax + t * (bx - ax);
    c[2 * i + 1] = ay + t * (by - ay);
    void s;
  }
  return c;
}

/** Points along a closed curve (a five-petal flower), in curve order: the crust's input, nearly
 * cocircular neighbourhoods everywhere. */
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

const rand = mulberry32(20261212);
const sets = [
  ['100k uniform', uniform(100_000, rand), 15],
  ['1M uniform', uniform(1_000_000, rand), 7],
  ['1M gaussian', gaussian(1_000_000, rand), 7],
  ['1M grid', grid(1_000_000), 7],
  ['200k on 100 segments', segments(200_000, 100, rand), 7],
  ['5k on a closed curve', curve(5_000), 31],
  ['50k on a closed curve', curve(50_000), 3],
];

const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];

console.log('| points | crustmesh (ms) | delaunator (ms) | ratio |');
console.log('| --- | ---: | ---: | ---: |');
for (const [name, coords, runs] of sets) {
  const ours = [];
  const theirs = [];
  // one warm-up each
  new Delaunator(coords);
  new OriginalDelaunator(coords);
  for (let r = 0; r < runs; r++) {
    const first = r % 2 === 0;
    const timeOurs = () => {
      const t = performance.now();
      const d = new Delaunator(coords);
      ours.push(performance.now() - t);
      return d.trianglesLen;
    };
    const timeTheirs = () => {
      const t = performance.now();
      const d = new OriginalDelaunator(coords);
      theirs.push(performance.now() - t);
      return d.trianglesLen;
    };
    if (first) {
      timeOurs();
      timeTheirs();
    } else {
      timeTheirs();
      timeOurs();
    }
  }
  const [a, b] = [median(ours), median(theirs)];
  console.log(`| ${name} | ${a.toFixed(1)} | ${b.toFixed(1)} | ${(a / b).toFixed(2)} |`);
}
