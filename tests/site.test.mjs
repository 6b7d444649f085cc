// The course page as a static site (scripts/site.mjs, `npm run site`): written into a folder served
// under a sub-path (/crustmesh/, as a project page would be) by a plain static server that knows
// nothing of crustmesh; every lesson opened at its own address draws with no page error, every file
// the page asks for exists in the site, and nothing is asked for outside the sub-path.

import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { repoRoot } from './helpers.mjs';
import { serveDir } from './static-server.mjs';

const parent = mkdtempSync(join(tmpdir(), 'crustmesh-site-'));
execFileSync(process.execPath, [join(repoRoot, 'scripts/site.mjs'), join(parent, 'crustmesh')], { stdio: 'inherit' });
const { server, base, requests } = await serveDir(parent);
const site = `${base}crustmesh/`;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
after(async () => {
  await browser.close();
  server.close();
  rmSync(parent, { recursive: true, force: true });
});

/** Opens the site at `#id` in a new page (a full load); `errors` collects console errors and page
 * errors. */
async function open(id) {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${site}#${id}`);
  await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready');
  return { page, errors };
}

/** Waits until no job runs in the page's worker and two frames have drawn. */
const settle = (page) => page.evaluate(async () => {
  while (document.querySelector('[aria-busy="true"]')) await new Promise((r) => setTimeout(r, 10));
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
});

/** How many canvas pixels differ from its first pixel (the background). */
const inked = (page) => page.evaluate(() => {
  const c = document.querySelector('canvas');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 4; i < d.length; i += 4) if (d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2]) n++;
  return n;
});

// One visit, as a reader makes it: the site's address, then every lesson by its link in the table of
// contents; then a lesson opened straight from its own address.
const { page, errors } = await open('');
const lessons = await page.$$eval('nav a[data-lesson]', (as) => as.map((a) => a.dataset.lesson));
/** Waits until the lesson reports `n` samples, or fails at the page's first error (a scan missing). */
async function samples(n) {
  if (errors.length) throw new Error(errors.join('\n'));
  let onError, onConsole;
  const failed = new Promise((_, reject) => {
    page.on('pageerror', (onError = (e) => reject(e)));
    page.on('console', (onConsole = (m) => m.type() === 'error' && reject(new Error(m.text()))));
  });
  const shown = page.waitForFunction((n) => Number(document.getElementById('stat-samples')?.textContent) === n, n);
  return Promise.race([shown, failed]).finally(() => page.off('pageerror', onError).off('console', onConsole));
}
/** Lessons whose canvas starts empty on purpose, with the button that fills it. */
const emptyAtStart = { 'pslg-editor': '#example' };

test('the site lists its lessons from a sub-path', () => {
  assert.deepEqual(errors, []);
  assert.ok(lessons.length >= 20, `lessons in the table of contents: ${lessons.length}`);
  assert.equal(new Set(lessons).size, lessons.length);
});

for (const id of lessons) {
  test(`lesson "${id}": opened by its link in the static site, it draws`, async () => {
    errors.length = 0;
    await page.click(`nav a[data-lesson="${id}"]`);
    await page.waitForFunction((id) => document.getElementById(`lesson-${id}`) !== null, id);
    assert.equal(new URL(page.url()).hash, `#${id}`);
    if (emptyAtStart[id]) {
      await settle(page);
      assert.equal(await inked(page), 0, `${id} starts empty`);
      await page.click(emptyAtStart[id]);
    }
    if (id === 'bunny') {
      // Both scans come from the site's web/data/points3d.
      await samples(5295);
      await page.selectOption('#scan', 'horse');
      await samples(5014);
    }
    await settle(page);
    const ink = await inked(page);
    assert.ok(ink > 500, `${id}: the canvas is drawn (${ink} pixels off the background)`);
    assert.deepEqual(errors, [], `${id}: no page errors`);
  });
}

test('a lesson opened straight from its address in the site (a shared link) draws', async () => {
  const id = lessons.at(-1);
  const { page, errors } = await open(id);
  await settle(page);
  assert.ok(await page.$(`#lesson-${id}`));
  assert.ok((await inked(page)) > 500);
  assert.deepEqual(errors, []);
  await page.close();
});

test('every file the page asked for is in the site, under its sub-path', () => {
  const missing = requests.filter((r) => r.status !== 200 || !r.path.startsWith('/crustmesh/'));
  assert.deepEqual(missing, []);
  const asked = new Set(requests.map((r) => r.path));
  for (const path of ['/crustmesh/dist/index.js', '/crustmesh/dist/wasm/crustmesh_bg.wasm', '/crustmesh/dist/page/worker.js',
    '/crustmesh/web/page/layout.css', '/crustmesh/web/data/points3d/bunny.xyz', '/crustmesh/web/data/points3d/horse.xyz']) {
    assert.ok(asked.has(path), `${path} was loaded`);
  }
});
