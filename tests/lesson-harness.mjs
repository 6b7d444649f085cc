// The browser harness of the page tests: the course page served from the repo, Debian's
// Chromium driven by playwright-core, and helpers to read a lesson's numbers and picture.

import { after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { repoRoot } from './helpers.mjs';

const { serve } = await import(pathToFileURL(join(repoRoot, 'scripts/serve.mjs')).href);
const server = await serve(0);
/** The course page's address, and the browser (closed after the tests). */
export const base = `http://127.0.0.1:${server.address().port}/`;
export const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
after(async () => {
  await browser.close();
  server.close();
});
/** Where screenshots go. */
export const shots = join(repoRoot, 'test-output');
mkdirSync(shots, { recursive: true });

/** Opens index.html#id in a fresh context (Playwright context options, e.g. another viewport or
 * touch, override the defaults); `at(x, y)` gives the page coordinates of a world point (the
 * lessons' world is 900 units wide). Console errors are collected in `errors`. */
export async function open(id, contextOptions = {}) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, ...contextOptions });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${base}#${id}`);
  await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready');
  await frame(page);
  const canvas = await (await page.$('canvas')).boundingBox();
  const at = (x, y) => [canvas.x + (x * canvas.width) / 900, canvas.y + (y * canvas.width) / 900];
  return { page, errors, context, at };
}

/** Waits until no lesson computes in the page's worker (a computing lesson marks its figure
 * aria-busy until it has shown the result), then for two animation frames (the page has drawn). */
export const frame = (page) => page.evaluate(async () => {
  while (document.querySelector('[aria-busy="true"]')) await new Promise((r) => setTimeout(r, 10));
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
});
/** The text of the lesson's number `name`. */
export const stat = async (page, name) => (await page.textContent(`#stat-${name}`)).trim();
/** The lesson's number `name`, as a number. */
export const num = async (page, name) => Number(await stat(page, name));

/** A hash of the canvas pixels, to tell whether the picture changed. */
export const picture = (page) => page.evaluate(() => {
  const c = document.querySelector('canvas');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let h = 2166136261;
  for (let i = 0; i < d.length; i += 4) h = Math.imul(h ^ (d[i] + 7 * d[i + 1] + 13 * d[i + 2]), 16777619);
  return h;
});

/** Sets a slider (an input element) and waits for the redraw. */
export async function setSlider(page, id, value) {
  await page.fill(`#${id}`, String(value));
  await frame(page);
}

/** Keeps a screenshot in test-output/, checks the console stayed clean, closes the context. */
export async function finish(page, id, errors, context) {
  await page.screenshot({ path: join(shots, `${id}.png`) });
  assert.deepEqual(errors, []);
  await context.close();
}
