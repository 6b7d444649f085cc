// `node bench/render.mjs`: crustmesh-render in wasm against Chromium's Canvas2D, in one page of
// Debian's Chromium (headless, software rasterization), on the Delaunay edges of 2k, 7k and 50k
// random points in a 1280x800 frame. Prints a markdown table.

import { chromium } from 'playwright-core';
import { serve } from '../scripts/serve.mjs';

const server = await serve(0);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1300, height: 1700 }, deviceScaleFactor: 1 });
  await page.goto(`http://127.0.0.1:${server.address().port}/bench/render.html`);
  await page.waitForFunction(() => document.title === 'ready');
  console.log('| points | edges | crustmesh full frame (ms) | Canvas2D full frame (ms) | ratio | crustmesh full frame, layer refilled (ms) | ratio | crustmesh drag frame (ms) | Canvas2D drag frame (ms) | triangulate (ms) |');
  console.log('| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const n of [2000, 7000, 50000]) {
    const r = await page.evaluate(([n, runs]) => window.runBench(n, runs), [n, n > 10000 ? 9 : 21]);
    console.log(`| ${n} | ${r.edges} | ${r.full.toFixed(1)} (raster ${r.renderOnly.toFixed(1)}) | ${r.canvas2d.toFixed(1)} | ${(r.full / r.canvas2d).toFixed(2)} | ${r.refilled.toFixed(1)} | ${(r.refilled / r.canvas2d).toFixed(2)} | ${r.dragOurs.toFixed(2)} | ${r.dragTheirs.toFixed(1)} | ${r.triangulate.toFixed(1)} |`);
  }
} finally {
  await browser.close();
  server.close();
}
