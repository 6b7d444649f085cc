// `node bench/reconstruct.mjs`: crust (one-step, and staged through Del(S u V)) and NN-crust on
// epsilon-samples of 10k, 100k and 1M points, beside triangulate on the same points, in one Node
// process (wasm). The samples: a 0.25-sample of a rose, copied on a grid of rotated, spread-out
// copies (far enough apart not to change each other's lfs) up to the size wanted.

import init, { triangulate, crust, nnCrust, parametricCurve, epsilonSample } from '../dist/index.js';

await init();
const base = epsilonSample(parametricCurve({ kind: 'rose', a: 0.4, k: 5 }, 20000), 0.25).points;
const perCopy = base.length / 2;

function tiled(n) {
  const copies = Math.ceil(n / perCopy);
  const side = Math.ceil(Math.sqrt(copies));
  const out = new Float64Array(2 * copies * perCopy);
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

const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];

console.log(`(${perCopy} samples per rose copy)`);
console.log('| samples | triangulate (ms) | crust (ms) | ratio | crust, staged (ms) | ratio | NN-crust (ms) | ratio |');
console.log('| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const n of [10_000, 100_000, 1_000_000]) {
  const pts = tiled(n);
  const runs = n >= 1_000_000 ? 3 : 9;
  crust(pts); // warm-up
  // Alternate the four jobs, rotating which goes first, so that drift hits all alike.
  const jobs = [() => triangulate(pts), () => crust(pts), () => crust(pts, { stages: true }), () => nnCrust(pts)];
  const times = jobs.map(() => []);
  for (let r = 0; r < runs; r++) {
    for (let k = 0; k < 4; k++) {
      const j = (k + r) % 4;
      const t0 = performance.now();
      jobs[j]();
      times[j].push(performance.now() - t0);
    }
  }
  const [t, c, s, nn] = times.map(median);
  console.log(`| ${n} | ${t.toFixed(1)} | ${c.toFixed(1)} | ${(c / t).toFixed(2)} | ${s.toFixed(1)} | ${(s / t).toFixed(2)} | ${nn.toFixed(1)} | ${(nn / t).toFixed(2)} |`);
}
