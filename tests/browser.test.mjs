// A real browser (Debian's Chromium driven by playwright-core) against the course page.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import init, { triangulate } from 'crustmesh';
import { fixtures } from './helpers.mjs';
import { base, browser, shots } from './lesson-harness.mjs';

await init();

/** The world the lessons draw in (web/page/lesson.ts). */
const WORLD_WIDTH = 900;

async function openLesson(hash, options = {}) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, ...options });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${base}#${hash}`);
  await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready');
  await page.waitForTimeout(100); // the first frame
  return { page, errors, context };
}

let snapshots = 0;

/** Keeps a copy of the canvas's pixels in the page (read back from its 2D context); returns its name. */
async function pixels(page) {
  const name = `snap${snapshots++}`;
  await page.evaluate((name) => {
    const c = document.querySelector('canvas');
    (window.__snapshots ??= {})[name] = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  }, name);
  return { page, name };
}

/** How many pixels differ between two snapshots. */
async function differingPixels(a, b) {
  return a.page.evaluate(([x, y]) => {
    const [p, q] = [window.__snapshots[x], window.__snapshots[y]];
    if (p.length !== q.length) return Math.max(p.length, q.length) / 4;
    let n = 0;
    for (let i = 0; i < p.length; i += 4) if (p[i] !== q[i] || p[i + 1] !== q[i + 1] || p[i + 2] !== q[i + 2]) n++;
    return n;
  }, [a.name, b.name]);
}

const stat = async (page, name) => Number(await page.textContent(`#stat-${name}`));
const nextFrame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

test('the package loads in a page and gives the same arrays as in Node', async () => {
  const { page, errors, context } = await openLesson('points-to-shape');
  const { coords } = fixtures().find((f) => f.name === 'ukraine');
  const inBrowser = await page.evaluate(async (flat) => {
    const { triangulate } = await import('crustmesh');
    const t = triangulate(Float64Array.from(flat));
    return { triangles: [...t.triangles], halfedges: [...t.halfedges], hull: [...t.hull] };
  }, [...coords]);
  const inNode = triangulate(coords);
  assert.deepEqual(inBrowser.triangles, [...inNode.triangles]);
  assert.deepEqual(inBrowser.halfedges, [...inNode.halfedges]);
  assert.deepEqual(inBrowser.hull, [...inNode.hull]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the shell: both chapters in order, a link per lesson, each lesson at its own address', async () => {
  const { page, errors, context } = await openLesson('');
  const chapters = await page.$$eval('nav h2', (hs) => hs.map((h) => h.textContent));
  assert.deepEqual(chapters, ['Reconstruction', 'Meshing']);
  const links = await page.$$eval('nav a', (as) => as.map((a) => a.getAttribute('href')));
  assert.ok(links.includes('#points-to-shape'));
  for (const href of links) {
    await page.goto(`${base}${href}`);
    await page.waitForFunction((id) => document.getElementById(`lesson-${id}`) !== null, href.slice(1));
    assert.ok((await page.textContent('.idea')).length > 40, `${href} states its idea`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('lesson "From points to shape": clicks add points, the count matches the package, drag and toggles redraw', async () => {
  const { page, errors, context } = await openLesson('points-to-shape');
  await page.click('#clear');
  await nextFrame(page);
  assert.equal(await stat(page, 'points'), 0);
  assert.equal(await stat(page, 'triangles'), 0);
  const empty = await pixels(page);

  const canvas = await page.$('canvas');
  const box = await canvas.boundingBox();
  const clicks = [[0.2, 0.25], [0.8, 0.2], [0.55, 0.8], [0.15, 0.7], [0.45, 0.45], [0.7, 0.55], [0.35, 0.15]];
  for (const [fx, fy] of clicks) await page.mouse.click(box.x + fx * box.width, box.y + fy * box.height);
  await nextFrame(page);
  const world = clicks.flatMap(([fx, fy]) => [fx * box.width * (WORLD_WIDTH / box.width), fy * box.height * (WORLD_WIDTH / box.width)]);
  const expected = triangulate(world);
  assert.equal(await stat(page, 'points'), clicks.length);
  assert.equal(await stat(page, 'triangles'), expected.triangles.length / 3, 'the page reports what the package computes');
  const drawn = await pixels(page);
  assert.ok((await differingPixels(empty, drawn)) > 500, 'the canvas shows the points and edges');

  // Drag the middle point far to the right: the drawing follows, the count stays consistent.
  const [mx, my] = [box.x + 0.45 * box.width, box.y + 0.45 * box.height];
  await page.mouse.move(mx, my);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(mx + k * 0.04 * box.width, my + k * 0.01 * box.height);
  await page.mouse.up();
  await nextFrame(page);
  const dragged = await pixels(page);
  assert.ok((await differingPixels(drawn, dragged)) > 100, 'the drawing follows the drag');
  const end = [(0.45 + 0.32) * WORLD_WIDTH, (0.45 * box.height + 0.08 * box.height) * (WORLD_WIDTH / box.width)];
  const moved = world.slice();
  moved.splice(8, 2, ...end);
  assert.equal(await stat(page, 'points'), clicks.length);
  assert.equal(await stat(page, 'triangles'), triangulate(moved).triangles.length / 3);
  // The point is drawn where it was dropped: the point colour (vermillion) is there, not at the start.
  const colorAt = async (fx, fy) => page.evaluate(([fx, fy]) => {
    const c = document.querySelector('canvas');
    const d = c.getContext('2d').getImageData(Math.round(fx * c.width), Math.round(fy * c.height), 1, 1).data;
    return [d[0], d[1], d[2]];
  }, [fx, fy]);
  const isPoint = ([r, g, b]) => r > 180 && g < 140 && b < 90; // vermillion
  const isSelected = ([r, g, b]) => r > 180 && g > 90 && g < 150 && b > 140; // reddish purple
  const dropped = await colorAt(0.77, 0.53);
  assert.ok(isSelected(dropped), `the dragged point, selected, at the drop position: ${dropped}`);
  assert.ok(!isPoint(await colorAt(0.45, 0.45)), 'no point left at the start');

  // Voronoi cells and circumcircles change the picture.
  await page.check('#show-voronoi');
  await nextFrame(page);
  const withVoronoi = await pixels(page);
  assert.ok((await differingPixels(dragged, withVoronoi)) > 1000, 'the Voronoi layer is drawn');
  await page.check('#show-circles');
  await nextFrame(page);
  assert.ok((await differingPixels(withVoronoi, await pixels(page))) > 500, 'the circumcircles are drawn');
  await page.uncheck('#show-voronoi');
  await page.uncheck('#show-circles');
  await nextFrame(page);
  assert.equal(await differingPixels(dragged, await pixels(page)), 0, 'hiding the layers restores the picture exactly');

  // Right-click removes a point.
  await page.mouse.click(box.x + 0.8 * box.width, box.y + 0.2 * box.height, { button: 'right' });
  await nextFrame(page);
  assert.equal(await stat(page, 'points'), clicks.length - 1);

  // Random N points.
  await page.fill('#random-count', '500');
  await page.click('#random');
  await nextFrame(page);
  assert.equal(await stat(page, 'points'), 500);
  const t = await stat(page, 'triangles');
  assert.ok(t > 950 && t < 998, `Euler: 2n - 2 - hull triangles, got ${t}`);
  await page.click('#example');
  await page.check('#show-voronoi');
  await nextFrame(page);
  await page.screenshot({ path: join(shots, 'points-to-shape.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('sharp on HiDPI screens: the canvas has device pixels, and a key removes the selected point', async () => {
  const { page, errors, context } = await openLesson('points-to-shape', { deviceScaleFactor: 2 });
  const size = await page.evaluate(() => {
    const c = document.querySelector('canvas');
    return { width: c.width, height: c.height, css: c.clientWidth, cssH: c.clientHeight };
  });
  assert.equal(size.width, 2 * size.css);
  assert.equal(size.height, 2 * size.cssH);
  const before = await stat(page, 'points');
  const canvas = await page.$('canvas');
  const box = await canvas.boundingBox();
  await page.mouse.click(box.x + 0.5 * box.width, box.y + 0.06 * box.height);
  assert.equal(await stat(page, 'points'), before + 1);
  await page.keyboard.press('Delete');
  assert.equal(await stat(page, 'points'), before);
  await page.screenshot({ path: join(shots, 'points-to-shape-hidpi.png') });
  assert.deepEqual(errors, []);
  await context.close();
});
