// 'crustmesh/delaunay' in a real browser (Debian's Chromium, the page tests' harness): its init()
// fetches its own wasm next to it and nothing of the full module, gives Node's arrays, and the
// full entry loaded later in the same page works beside it.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { triangulate } from 'crustmesh';
import { fixtures } from './helpers.mjs';
import { base, browser } from './lesson-harness.mjs';

await init();

test('in a page: the small entry fetches only its own wasm, gives the same arrays as Node, and the full entry joins it', async () => {
  const context = await browser.newContext();
  const page = await context.newPage();
  const errors = [];
  const wasm = [];
  // A blank page of the server's origin (not the course page, which loads the full module).
  await page.route(`${base}blank.html`, (r) => r.fulfill({ contentType: 'text/html', body: '<!doctype html><title>blank</title>' }));
  await page.goto(`${base}blank.html`);
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => r.url().endsWith('.wasm') && wasm.push(new URL(r.url()).pathname));
  const { coords } = fixtures().find((f) => f.name === 'ukraine');

  const small = await page.evaluate(async ([dist, flat]) => {
    const { default: init, triangulate, Delaunay } = await import(`${dist}delaunay-entry.js`);
    await init();
    const t = triangulate(Float64Array.from(flat));
    const v = new Delaunay(Float64Array.from(flat)).voronoi([-1e3, -1e3, 1e4, 1e4]);
    return { triangles: [...t.triangles], halfedges: [...t.halfedges], hull: [...t.hull], cells: [...v.cellCoords] };
  }, [`${base}dist/`, [...coords]]);
  assert.deepEqual(wasm, ['/dist/wasm-delaunay/crustmesh_delaunay_bg.wasm'], 'only the small module was fetched');
  const inNode = triangulate(coords);
  assert.deepEqual(small.triangles, [...inNode.triangles]);
  assert.deepEqual(small.halfedges, [...inNode.halfedges]);
  assert.deepEqual(small.hull, [...inNode.hull]);
  assert.ok(small.cells.length > 0);

  const both = await page.evaluate(async ([dist, flat]) => {
    const full = await import(`${dist}index.js`);
    let before = '';
    try {
      full.refine({ vertices: [0, 0, 1, 0, 0, 1], segments: [0, 1, 1, 2, 2, 0] });
    } catch (e) {
      before = e.message;
    }
    await full.init();
    const m = full.refine({ vertices: [0, 0, 1, 0, 0, 1], segments: [0, 1, 1, 2, 2, 0] }, { minAngle: 20 });
    const small = await import(`${dist}delaunay-entry.js`);
    return { before, meshTriangles: m.triangles.length, triangles: [...small.triangulate(Float64Array.from(flat)).triangles] };
  }, [`${base}dist/`, [...coords]]);
  assert.match(both.before, /call `await init\(\)` from 'crustmesh'/);
  assert.ok(both.meshTriangles > 0, 'the full entry works after its init()');
  assert.deepEqual(both.triangles, [...inNode.triangles], 'the Delaunay family, now on the full module: the same arrays');
  assert.deepEqual(wasm, ['/dist/wasm-delaunay/crustmesh_delaunay_bg.wasm', '/dist/wasm/crustmesh_bg.wasm']);
  assert.deepEqual(errors, []);
  await context.close();
});
