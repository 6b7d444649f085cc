// The packed package in the major bundlers: one small app (tests/bundlers/src/app.js) built by Vite,
// webpack 5, esbuild and Rollup with the configs the README shows, each build served from a plain
// static server and opened in Chromium; and the same app on the Vite dev server. In each, the page's
// triangulation must be exactly Delaunay (checked here with exact integers) and every array must
// equal crustmesh's in Node, bit for bit. When the package has the small entry `crustmesh/delaunay`,
// the app imports it too and checks it against the full entry; otherwise the output says so.
//
// The bundlers live in their own fixture (tests/bundlers/package.json and its lock file), installed
// by `scripts/setup.sh --bundlers` (which `npm test` runs), never by `npm start`.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import { chromium } from 'playwright-core';
import init, { triangulate, Delaunay, refine } from 'crustmesh';
import { checkDelaunay, repoRoot } from './helpers.mjs';
import { serveDir } from './static-server.mjs';

const run = promisify(execFile);
const fixture = join(repoRoot, 'tests/bundlers');
const work = join(fixture, 'build');
const bin = (file) => join(fixture, 'node_modules', file);

if (!existsSync(bin('.package-lock.json'))) {
  throw new Error('the bundlers fixture is not installed: run `bash scripts/setup.sh --bundlers` (npm test does)');
}

// The package as this app installed it (the packed tarball, scripts/test-js.sh).
const installed = join(dirname(fileURLToPath(import.meta.resolve('crustmesh'))), '..');
const manifest = JSON.parse(readFileSync(join(installed, 'package.json'), 'utf8'));
const hasSmall = './delaunay' in manifest.exports;
const smallWasm = Object.keys(manifest.exports).find((k) => k.endsWith('.wasm') && k !== './crustmesh_bg.wasm');

await init();
const app = await import(pathToFileURL(join(fixture, 'src/app.js')).href);

let browser;
before(async () => {
  // The fixture's sources in a scratch folder inside it (its node_modules found by walking up),
  // with the packed package copied in as npm would install it (it has no dependencies).
  rmSync(work, { recursive: true, force: true });
  mkdirSync(join(work, 'node_modules'), { recursive: true });
  for (const f of ['src', 'index.html', 'page.html', 'vite.config.js', 'webpack.config.js', 'rollup.config.mjs']) {
    cpSync(join(fixture, f), join(work, f), { recursive: true });
  }
  cpSync(installed, join(work, 'node_modules/crustmesh'), { recursive: true, dereference: true });
  if (hasSmall) cpSync(join(work, 'src/main-delaunay.js'), join(work, 'src/main.js'));
  else console.log('# crustmesh/delaunay is not in this package: the bundled apps check the full entry only');
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
});
after(async () => {
  await browser?.close();
  rmSync(work, { recursive: true, force: true });
});

/** The README's CDN example, the CDN's address being `cdn`. */
const cdnPage = (cdn) => `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body>
<script type="module">
  import init, { Delaunay } from '${cdn}crustmesh@${manifest.version}/dist/index.js';

  await init(); // fetches dist/wasm/crustmesh_bg.wasm from beside it
  const delaunay = Delaunay.from([[0, 0], [1, 0], [0, 1], [1, 1], [0.5, 0.3]]);
  window.result = [...delaunay.triangles];
</script>
</body></html>
`;

/** What crustmesh computes in Node for the app's inputs. */
function inNode() {
  const coords = app.points();
  const t = triangulate(coords);
  const v = new Delaunay(coords).voronoi(app.bounds);
  const m = refine(app.domain, app.refineOptions);
  return {
    coords: [...coords], triangles: [...t.triangles], halfedges: [...t.halfedges], hull: [...t.hull],
    cellCoords: [...v.cellCoords], offsets: [...v.offsets],
    mesh: { vertices: [...m.vertices], triangles: [...m.triangles], minAngle: m.stats.minAngle, complete: m.stats.complete },
  };
}
const expected = inNode();

/** Opens `url`, waits for the app, checks its results; `wasmRequests` lists the .wasm files fetched. */
async function openApp(url, name) {
  const context = await browser.newContext();
  const page = await context.newPage();
  const errors = [];
  const wasm = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('response', (r) => new URL(r.url()).pathname.endsWith('.wasm') && wasm.push({ status: r.status(), type: r.headers()['content-type'] }));
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('status')?.textContent !== 'loading');
  const result = await page.evaluate(() => window.result);
  await context.close();
  assert.equal(result.error, undefined, `${name}: the app failed: ${result.error}`);
  assert.deepEqual(errors, [], `${name}: no page errors`);
  assert.equal(wasm.length, hasSmall ? 2 : 1, `${name}: one .wasm per entry fetched: ${JSON.stringify(wasm)}`);
  for (const w of wasm) assert.deepEqual(w, { status: 200, type: 'application/wasm' }, name);
  // Exact, independently of the package: every triangle turns the right way, every edge is Delaunay.
  assert.equal(checkDelaunay(result.coords, result), null, `${name}: the bundled triangulation is Delaunay`);
  assert.equal(result.wrongTurn, 0, `${name}: the bundled orient2d agrees`);
  assert.equal(result.notDelaunay, 0, `${name}: the bundled incircle agrees`);
  assert.ok(result.mesh.complete && result.mesh.minAngle >= app.refineOptions.minAngle, `${name}: refine met its bound`);
  const { small, wrongTurn, notDelaunay, ...arrays } = result;
  assert.deepEqual(arrays, expected, `${name}: the same arrays as in Node`);
  if (hasSmall) {
    assert.deepEqual(small, { triangulate: true, delaunator: true, voronoi: true, orient2d: true, incircle: true },
      `${name}: crustmesh/delaunay gives the full entry's results bit for bit`);
  } else {
    assert.equal(small, null);
  }
}

/** Runs the command `[file, ...args]` in the scratch folder, serves `out` statically and opens it
 * (with `page` as its index.html, for the bundlers that write no HTML). */
async function buildAndOpen(name, [file, ...args], out, page = null) {
  const { stdout, stderr } = await run(file, args, { cwd: work, maxBuffer: 1 << 24 });
  assert.doesNotMatch(stdout + stderr, /warn/i, `${name}: the build has no warnings`);
  if (page) cpSync(join(work, page), join(work, out, 'index.html'));
  const { server, base } = await serveDir(join(work, out));
  try {
    await openApp(base, name);
  } finally {
    server.close();
  }
}

test('Vite: `vite build` served from a static server', async () => {
  await buildAndOpen('vite build', [process.execPath, bin('vite/bin/vite.js'), 'build', '--logLevel', 'warn'], 'out/vite');
});

test('Vite: the dev server', async () => {
  const { createServer } = await import(pathToFileURL(bin('vite/dist/node/index.js')).href);
  // Its pre-bundled dependencies in the scratch folder: a cache from an earlier run would hold an
  // earlier crustmesh (the cache is keyed by the lock file, which the packed package is not in).
  const server = await createServer({ root: work, cacheDir: join(work, '.vite'), logLevel: 'warn', server: { host: '127.0.0.1', port: 0 } });
  await server.listen();
  try {
    await openApp(server.resolvedUrls.local[0], 'vite dev');
  } finally {
    await server.close();
  }
});

test('webpack 5', async () => {
  await buildAndOpen('webpack', [process.execPath, bin('webpack-cli/bin/cli.js'), '--config', 'webpack.config.js'], 'out/webpack', 'page.html');
});

test('Rollup', async () => {
  await buildAndOpen('rollup', [process.execPath, bin('rollup/dist/bin/rollup'), '--config', 'rollup.config.mjs', '--silent', '--failAfterWarnings'], 'out/rollup', 'page.html');
});

test('esbuild', async () => {
  const entry = hasSmall ? 'src/esbuild-main-delaunay.js' : 'src/esbuild-main.js';
  // bin/esbuild: a Node script, or the native binary once esbuild's install script has run.
  const args = [bin('esbuild/bin/esbuild'), entry, '--bundle', '--format=esm', '--loader:.wasm=file',
    '--outfile=out/esbuild/main.js', '--log-level=warning'];
  if (hasSmall) {
    assert.ok(smallWasm, 'crustmesh/delaunay: the package exports its .wasm file (for bundlers without import.meta.url assets)');
    args.push(`--alias:crustmesh-delaunay-wasm=crustmesh/${smallWasm.slice(2)}`);
  }
  await buildAndOpen('esbuild', args, 'out/esbuild', 'page.html');
});

test('a CDN: a page imports the package by its URL on another origin, in a <script type="module">', async () => {
  // The CDN serves the package's files as they are, allowing every origin; the page is elsewhere.
  cpSync(installed, join(work, `cdn/crustmesh@${manifest.version}`), { recursive: true, dereference: true });
  const cdn = await serveDir(join(work, 'cdn'), { cors: true });
  mkdirSync(join(work, 'cdn-page'));
  writeFileSync(join(work, 'cdn-page/index.html'), cdnPage(cdn.base));
  const site = await serveDir(join(work, 'cdn-page'));
  const context = await browser.newContext();
  try {
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(site.base);
    await page.waitForFunction(() => window.result !== undefined);
    const points = [[0, 0], [1, 0], [0, 1], [1, 1], [0.5, 0.3]];
    assert.deepEqual(await page.evaluate(() => window.result), [...Delaunay.from(points).triangles]);
    assert.deepEqual(errors, []);
    assert.ok(cdn.requests.some((r) => r.path === `/crustmesh@${manifest.version}/dist/wasm/crustmesh_bg.wasm` && r.status === 200),
      'the .wasm came from the CDN');
    assert.deepEqual(site.requests.map((r) => r.path), ['/'], 'the page itself served nothing else');
  } finally {
    await context.close();
    cdn.server.close();
    site.server.close();
  }
});

test('ESM only: require() refuses the package; CommonJS code imports it with import()', async () => {
  writeFileSync(join(work, 'common.cjs'), `
    let required;
    try { require('crustmesh'); required = 'loaded'; } catch (e) { required = e.code; }
    import('crustmesh').then(async ({ default: init, triangulate }) => {
      await init();
      console.log(JSON.stringify({ required, triangles: [...triangulate([0, 0, 1, 0, 0, 1]).triangles] }));
    });
  `);
  const { stdout } = await run(process.execPath, ['common.cjs'], { cwd: work });
  assert.deepEqual(JSON.parse(stdout), { required: 'ERR_PACKAGE_PATH_NOT_EXPORTED', triangles: [...triangulate([0, 0, 1, 0, 0, 1]).triangles] });
});
