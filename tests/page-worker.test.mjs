// The course page's heavy work in a Web Worker (web/page/worker.ts, jobs.ts, LessonHost.compute), in
// a real browser: the 3D meshing lessons' numbers, computed in the worker, are the package's numbers
// in Node for the same options; a long job shows a progress bar whose counts increase; Cancel
// (from the keyboard) stops it quietly and the next job runs in a fresh worker; the main thread
// handles input and draws frames while the worker computes. Checked by events, never by timings.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { mesh3d, polyhedron } from 'crustmesh';
import { open, frame, num, stat, finish } from './lesson-harness.mjs';

await init();

const NO_SLIVER_REMOVAL = { odtIterations: 0, perturbationRounds: 0, exudationRounds: 0 };

/** The page's workers running web/page/worker.js. */
const pageWorkers = (page) => page.workers().filter((w) => w.url().endsWith('/dist/page/worker.js'));

/** Starts recording, in the page, every text of the progress line and whether it was ever shown. */
const recordProgress = (page) => page.evaluate(() => {
  const status = document.getElementById('job-status');
  const line = status.parentElement;
  window.__progress = { texts: [], shown: false };
  new MutationObserver(() => {
    const text = status.textContent;
    if (text && window.__progress.texts.at(-1) !== text) window.__progress.texts.push(text);
    if (!line.hidden) window.__progress.shown = true;
  }).observe(line, { subtree: true, childList: true, characterData: true, attributes: true });
});

test('"Refinement in 3D" and "Slivers after refinement": the numbers computed in the worker are the package\'s in Node', async (t) => {
  const { page, errors, context } = await open('mesh3d-refine');
  assert.equal(pageWorkers(page).length, 1, 'the lesson computed in the page\'s worker');
  // The lessons' torus is the package's (built in wasm: the same bits in Node and in every browser).
  const surface = polyhedron('torus', { majorRadius: 1, minorRadius: 0.4, majorSegments: 12, minorSegments: 6 });
  for (const ratio of [2, 1.6]) {
    if (ratio !== 2) {
      await page.fill('#radius-edge', String(ratio));
      await frame(page);
    }
    const m = mesh3d(surface, { radiusEdge: ratio, ...NO_SLIVER_REMOVAL });
    const q = m.report.quality;
    const shown = { tets: await num(page, 'tetrahedra'), vertices: await num(page, 'vertices'), ratio: await stat(page, 'max-radius-edge'), dihedral: await stat(page, 'min-dihedral') };
    t.diagnostic(`torus, B = ${ratio}: page ${JSON.stringify(shown)}`);
    assert.deepEqual(shown, { tets: q.tetrahedra, vertices: m.vertices.length / 3, ratio: q.maxRadiusEdge.toFixed(3), dihedral: q.minDihedral.toFixed(1) });
    assert.equal(q.tetrahedra, m.tetrahedra.length / 4);
  }
  await finish(page, 'worker-mesh3d-refine', errors, context);

  const slivers = await open('mesh3d-slivers');
  const full = mesh3d(surface, { sliverAngle: 15 });
  const expected = ['delaunay refinement', 'odt', 'perturbation', 'exudation'].map((s) => full.report.stages.find((x) => x.stage === s).slivers);
  const counts = [];
  for (const s of ['dr', 'odt', 'perturbation', 'exudation']) counts.push(await num(slivers.page, `slivers-${s}`));
  assert.deepEqual(counts, expected, 'sliver counts per stage');
  await slivers.page.selectOption('#stage', 'exudation');
  await frame(slivers.page);
  assert.equal(await num(slivers.page, 'tetrahedra'), full.tetrahedra.length / 4);
  await finish(slivers.page, 'worker-mesh3d-slivers', slivers.errors, slivers.context);
});

test('a long job shows a progress bar with done / total counts that increase, then hides it', async () => {
  const { page, errors, context } = await open('mesh3d-refine');
  // The slivers lesson's five mesh3d runs are one job with a step each: open it within the page.
  await page.evaluate(() => { location.hash = '#mesh3d-slivers'; });
  await page.waitForSelector('#lesson-mesh3d-slivers');
  await recordProgress(page);
  await page.waitForSelector('#job-progress', { state: 'visible' });
  assert.equal(await page.getAttribute('#job-status', 'role'), 'status');
  assert.equal(await page.getAttribute('#job-status', 'aria-live'), 'polite');
  assert.equal(await page.textContent('#job-cancel'), 'Cancel');
  await frame(page);
  assert.ok(await page.isHidden('#job-progress'), 'hidden when the job is done');
  const { texts, shown } = await page.evaluate(() => window.__progress);
  assert.ok(shown, 'the progress line was shown');
  const steps = texts.map((s) => s.match(/^(\d+) \/ (\d+) (.+)$/)).filter(Boolean).map((m) => ({ done: Number(m[1]), total: Number(m[2]), label: m[3] }));
  assert.ok(steps.length >= 3, `progress texts: ${JSON.stringify(texts)}`);
  assert.ok(steps.every((s) => s.total === 5), JSON.stringify(steps));
  for (let k = 1; k < steps.length; k++) assert.ok(steps[k].done >= steps[k - 1].done, `never back: ${JSON.stringify(steps)}`);
  assert.ok(new Set(steps.map((x) => x.done)).size >= 3, `the count of runs grows: ${JSON.stringify(steps)}`);
  assert.match(steps.at(-1).label, /^mesh3d: /);
  // Within a run, the package's own steps: its stages and their counts.
  assert.ok(steps.some((x) => /^mesh3d: \S+, (delaunay refinement|odt|perturbation|exudation) \d+ of at most \d+$/.test(x.label)), JSON.stringify(steps.map((x) => x.label)));
  assert.ok((await num(page, 'slivers-dr')) > 0, 'the result is shown');
  await finish(page, 'worker-progress', errors, context);
});

test('Cancel stops a million-point triangulation quietly; the next job runs in a fresh worker', async () => {
  const { page, errors, context } = await open('points-to-shape');
  const before = { points: await num(page, 'points'), triangles: await num(page, 'triangles') };
  let workers = 0;
  page.on('worker', (w) => w.url().endsWith('/dist/page/worker.js') && workers++);
  await page.selectOption('#large-count', '2000000');
  await page.click('#large-set');
  await page.waitForSelector('#job-progress', { state: 'visible' });
  // The line shows the job's label first, then the worker's counts as they come.
  await page.waitForFunction(() => /^\d+ \/ \d+ /.test(document.querySelector('#job-status')?.textContent ?? ''));
  assert.match(await page.textContent('#job-status'), /^\d+ \/ \d+ /);
  // From the keyboard: the Cancel button takes the focus and Enter.
  await page.focus('#job-cancel');
  await page.keyboard.press('Enter');
  await frame(page);
  assert.ok(await page.isHidden('#job-progress'), 'the progress line is gone');
  assert.match(await page.textContent('.note'), /cancelled/);
  assert.equal(await page.$('#stat-large-triangles'), null, 'no result');
  assert.deepEqual({ points: await num(page, 'points'), triangles: await num(page, 'triangles') }, before, 'the lesson\'s own drawing is untouched');
  // The next job: a fresh worker, to the end.
  await page.selectOption('#large-count', '1000000');
  await page.click('#large-set');
  await frame(page);
  const triangles = await num(page, 'large-triangles');
  assert.ok(triangles > 1_990_000 && triangles < 2_000_000, `1M random points: 2n - 2 - hull triangles, got ${triangles}`);
  assert.match(await page.textContent('.note'), /^1,000,000 random points triangulated in a worker/);
  assert.equal(workers, 2, 'a fresh worker after the cancellation');
  await finish(page, 'worker-cancel', errors, context);
});

test('the page handles input and draws frames while the worker triangulates', async () => {
  const { page, errors, context } = await open('points-to-shape');
  await page.click('#large-set');
  await page.waitForSelector('#job-progress', { state: 'visible' });
  // While the job runs: a real click on a checkbox is handled (the lesson redraws with the
  // circumcircles), a frame is drawn, and the figure still says it is busy when both happened.
  await page.evaluate(() => {
    const box = document.getElementById('show-circles');
    const busy = () => document.querySelector('[aria-busy="true"]') !== null;
    window.__during = new Promise((resolve) => box.addEventListener('change', () => {
      const handled = { checked: box.checked, busy: busy() };
      requestAnimationFrame(() => resolve({ ...handled, framed: busy() }));
    }, { once: true }));
  });
  await page.click('#show-circles');
  const during = await page.evaluate(() => window.__during);
  assert.deepEqual(during, { checked: true, busy: true, framed: true }, 'the click was handled and a frame drawn during the job');
  // A slider-like control too: the count typed in a number input is there at once.
  await page.fill('#random-count', '321');
  assert.equal(await page.inputValue('#random-count'), '321');
  assert.ok(await page.isVisible('#job-progress'), 'the job still runs');
  await frame(page);
  assert.ok((await num(page, 'large-triangles')) > 1_990_000);
  await finish(page, 'worker-responsive', errors, context);
});

test('the large set on the main thread gives what the worker gives; Escape cancels too', async () => {
  const { page, errors, context } = await open('points-to-shape');
  await page.selectOption('#large-count', '100000');
  await page.click('#large-set');
  await frame(page);
  const inWorker = await num(page, 'large-triangles');
  assert.match(await page.textContent('.note'), /in a worker/);
  await page.check('#large-main');
  await page.click('#large-set');
  await frame(page);
  assert.match(await page.textContent('.note'), /on the main thread/);
  assert.equal(await num(page, 'large-triangles'), inWorker, 'the same seeded points, the same triangulation');
  await page.uncheck('#large-main');
  await page.selectOption('#large-count', '2000000');
  await page.click('#large-set');
  await page.waitForSelector('#job-progress', { state: 'visible' });
  await page.keyboard.press('Escape');
  await frame(page);
  assert.ok(await page.isHidden('#job-progress'));
  assert.match(await page.textContent('.note'), /cancelled/);
  assert.equal(await num(page, 'large-triangles'), inWorker, 'the last result stays');
  await finish(page, 'worker-main-thread', errors, context);
});
