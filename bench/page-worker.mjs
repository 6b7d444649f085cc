// The course page's work in a Web Worker, measured (a benchmark, not a test): the lesson "From points
// to shape" triangulates 1M random points (its "large set") in the page's worker, then the same job
// on the main thread, while the page records its animation frames (requestAnimationFrame deltas).
// In the worker the page keeps drawing at the display's rate; on the main thread the longest frame
// is about the whole run. Prints a Markdown table.
//
//   node bench/page-worker.mjs [--points 1000000] [--runs 3]      (after npm run build; Debian's Chromium)

import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const root = fileURLToPath(new URL('..', import.meta.url));
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const points = arg('points', 1_000_000);
const runs = arg('runs', 3);

const { serve } = await import(pathToFileURL(join(root, 'scripts/serve.mjs')).href);
const server = await serve(0);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(`${base}#points-to-shape`);
  await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready');
  if (!(await page.$(`#large-count option[value="${points}"]`))) {
    // Another size than the lesson offers: added to its drop-down for the measurement.
    await page.evaluate((n) => document.getElementById('large-count').append(new Option(String(n), String(n))), points);
  }

  /** One triangulation of the large set, in the worker or on the main thread, with the frames meanwhile. */
  async function measure(mainThread, n) {
    await page.selectOption('#large-count', String(n));
    await page.setChecked('#large-main', mainThread);
    await page.evaluate(() => {
      const frames = (window.__frames = []);
      const tick = (t) => {
        frames.push(t);
        if (window.__frames === frames) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    // A few frames before the start, so that the first delta is the display's.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const t0 = await page.evaluate(() => performance.now());
    // A click whose handler returns at once (the worker) or after the whole run (the main thread).
    await page.evaluate(() => setTimeout(() => document.getElementById('large-set').click()));
    const where = mainThread ? 'on the main thread' : 'in a worker';
    await page.waitForFunction((w) => (document.querySelector('.note')?.textContent ?? '').includes(`triangulated ${w}`) && !document.querySelector('[aria-busy="true"]'), where, { timeout: 600_000, polling: 50 });
    const t1 = await page.evaluate(() => performance.now());
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const frames = await page.evaluate((t0) => {
      const f = window.__frames;
      window.__frames = null;
      return f.filter((t) => t >= t0 - 20);
    }, t0);
    const deltas = [];
    for (let i = 1; i < frames.length; i++) deltas.push(frames[i] - frames[i - 1]);
    deltas.sort((a, b) => a - b);
    const q = (p) => deltas[Math.min(deltas.length - 1, Math.floor(p * deltas.length))];
    return {
      wall: t1 - t0,
      triangulate: Number(await page.textContent('#stat-large-ms')),
      triangles: Number(await page.textContent('#stat-large-triangles')),
      frames: deltas.length,
      median: q(0.5),
      p95: q(0.95),
      max: deltas.at(-1),
    };
  }

  // Run 0 is cold (the worker starts, the wasm code is compiled by the baseline tier first);
  // the runs after it are what a student who clicks again gets.
  const rows = [];
  for (let r = 0; r <= runs; r++) {
    for (const mainThread of [false, true]) rows.push({ where: mainThread ? 'main thread' : 'Web Worker', run: r === 0 ? '0 (cold)' : r, ...(await measure(mainThread, points)) });
  }
  if (errors.length) throw new Error(`console errors: ${errors.join('; ')}`);

  const f = (x) => x.toFixed(1);
  console.log(`${points.toLocaleString('en-US')} random points triangulated by the course page ("From points to shape", large set), Chromium ${browser.version()}, headless; frame times are requestAnimationFrame deltas in the page from the click to the result.`);
  console.log();
  console.log('| where | run | click to result (ms) | triangulate (ms) | triangles | frames | median frame (ms) | p95 frame (ms) | longest frame (ms) |');
  console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const r of rows) console.log(`| ${r.where} | ${r.run} | ${Math.round(r.wall)} | ${Math.round(r.triangulate)} | ${r.triangles} | ${r.frames} | ${f(r.median)} | ${f(r.p95)} | ${f(r.max)} |`);
  await context.close();
} finally {
  await browser.close();
  server.close();
}
