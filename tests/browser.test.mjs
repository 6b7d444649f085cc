// A real browser (Debian's Chromium driven by playwright-core) against the course page.

import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import init, { triangulate } from 'crustmesh';
import { fixtures, repoRoot } from './helpers.mjs';

await init();
const { serve } = await import(pathToFileURL(join(repoRoot, 'scripts/serve.mjs')).href);
const server = await serve(0);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
after(async () => {
  await browser.close();
  server.close();
});

async function openPage() {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(base);
  await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready');
  return { page, errors };
}

test('the page loads the package and triangulates; the browser gives the same arrays as Node', async () => {
  const { page, errors } = await openPage();
  const { coords } = fixtures().find((f) => f.name === 'ukraine');
  const inBrowser = await page.evaluate(async (flat) => {
    const { triangulate } = await import('./dist/index.js');
    const t = triangulate(Float64Array.from(flat));
    return { triangles: [...t.triangles], halfedges: [...t.halfedges], hull: [...t.hull] };
  }, [...coords]);
  const inNode = triangulate(coords);
  assert.deepEqual(inBrowser.triangles, [...inNode.triangles]);
  assert.deepEqual(inBrowser.halfedges, [...inNode.halfedges]);
  assert.deepEqual(inBrowser.hull, [...inNode.hull]);

  // The page's own controls: new random points change the reported counts consistently.
  await page.fill('#count', '1000');
  await page.click('#random');
  const points = Number(await page.textContent('#points'));
  const triangles = Number(await page.textContent('#triangles'));
  assert.equal(points, 1000);
  assert.ok(triangles > 1900 && triangles < 2000, `Euler: about 2n - 2 - hull triangles, got ${triangles}`);
  mkdirSync(join(repoRoot, 'test-output'), { recursive: true });
  await page.screenshot({ path: join(repoRoot, 'test-output/page.png') });
  assert.deepEqual(errors, []);
  await page.close();
});
