// `node bench/page-drag.mjs`: the course page in Debian's Chromium (headless, software rasterization,
// as the tests launch it), lesson "The crust, step by step" with its "5000 random points on the
// curve": one sample is picked up with the mouse and dragged for 100 pointer moves. Each move the
// lesson re-triangulates and recomputes the crust (Voronoi vertices, Delaunay of samples and
// vertices, the sample-sample edges, compared with the curve's polygon) in its pointermove handler,
// and the next animation frame refills the scene's layers and draws the changed rectangle.
//
// Measured in the page, per move: `update` = the synchronous pointermove handler (performance.now()
// around dispatchEvent; the move is a PointerEvent dispatched on the canvas while the real mouse
// button is down), `frame` = from the animation frame's start (the rAF timestamp) to the end of the
// lesson's frame callback (ours is queued after it in the same frame), `total` = both. The peer does
// the same work per move with d3-delaunay (Delaunator inside) in the same page: Delaunay of the
// samples, its circumcentres, Delaunay of both, the sample-sample edges, the same comparison, then
// draws the same picture (curve, edges, Voronoi vertices, samples) with Canvas2D, ending with a
// one-pixel getImageData so that Canvas2D's deferred rasterization is included (as bench/render.mjs).
// Prints a markdown table against the 16 ms budget of 60 frames per second.

import { chromium } from 'playwright-core';
import { serve } from '../scripts/serve.mjs';

const MOVES = 100;
const server = await serve(0);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

const stats = (xs) => {
  const s = xs.slice().sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)];
  return { median: q(0.5), p95: q(0.95), max: s[s.length - 1], over: xs.filter((x) => x > 16).length };
};

async function run(dpr) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, deviceScaleFactor: dpr });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`http://127.0.0.1:${server.address().port}/#crust`);
  await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready');
  await page.click('#random-on-curve');
  await page.waitForFunction(() => document.getElementById('stat-samples')?.textContent === '5000');
  // The samples' positions, as a user would get them: from the lesson's share link.
  await page.click('#copy-link');
  const link = await page.inputValue('#share-link');
  const state = JSON.parse(Buffer.from(new URL(link).hash.split('&s=')[1], 'base64url').toString('utf8'));
  const points = state.l.points;
  const canvas = await (await page.$('canvas')).boundingBox();
  const css = canvas.width / 900; // CSS pixels per world unit
  // The sample nearest to the middle of the right-hand petal, away from the others.
  let pick = 0;
  for (let i = 0; i < points.length; i += 2) {
    if (Math.hypot(points[i] - 730, points[i + 1] - 300) < Math.hypot(points[pick] - 730, points[pick + 1] - 300)) pick = i;
  }
  const [sx, sy] = [canvas.x + points[pick] * css, canvas.y + points[pick + 1] * css];
  await page.addScriptTag({ url: '/node_modules/d3-delaunay/dist/d3-delaunay.js' });
  // Warm-up: a few moves (wasm tiers up, caches fill), then the measured drag.
  await page.mouse.move(sx, sy);
  await page.mouse.down();
  const result = await page.evaluate(async ([sx, sy, moves]) => {
    const canvas = document.querySelector('canvas');
    const nextFrame = () => new Promise((r) => requestAnimationFrame(r));
    const ours = { update: [], frame: [], total: [] };
    const at = (k) => [sx + 25 * Math.sin((2 * Math.PI * k) / 50), sy - 25 * (1 - Math.cos((2 * Math.PI * k) / 50))];
    for (let k = -10; k < moves; k++) {
      const [x, y] = at(k);
      const t0 = performance.now();
      canvas.dispatchEvent(new PointerEvent('pointermove', { bubbles: true, clientX: x, clientY: y, pointerId: 1, buttons: 1, isPrimary: true, pointerType: 'mouse' }));
      const t1 = performance.now();
      const frameStart = await new Promise((r) => requestAnimationFrame((ts) => r({ ts, end: performance.now() })));
      if (k < 0) continue;
      const frame = frameStart.end - Math.max(frameStart.ts, t1);
      ours.update.push(t1 - t0);
      ours.frame.push(frame);
      ours.total.push(t1 - t0 + frame);
    }
    await nextFrame();

    // The peer: the same work with d3-delaunay and Canvas2D, on a canvas of the same size.
    const rect = canvas.getBoundingClientRect();
    const dpr = devicePixelRatio;
    const other = document.createElement('canvas');
    other.width = canvas.width;
    other.height = canvas.height;
    other.style.cssText = `position:absolute;left:0;top:0;width:${rect.width}px;height:${rect.height}px`;
    document.body.append(other);
    const ctx = other.getContext('2d');
    const scale = (rect.width / 900) * dpr;
    const link = document.getElementById('share-link').value;
    const b64 = link.split('&s=')[1].replace(/-/g, '+').replace(/_/g, '/');
    const pts = Float64Array.from(JSON.parse(new TextDecoder().decode(Uint8Array.from(atob(b64), (c) => c.charCodeAt(0)))).l.points);
    const n = pts.length / 2;
    const truth = new Set();
    for (let i = 0; i < n; i++) truth.add(Math.min(i, (i + 1) % n) * 0x100000000 + Math.max(i, (i + 1) % n));
    const pick = (() => {
      let best = 0;
      for (let i = 0; i < n; i++) if (Math.hypot(pts[2 * i] - 730, pts[2 * i + 1] - 300) < Math.hypot(pts[2 * best] - 730, pts[2 * best + 1] - 300)) best = i;
      return best;
    })();
    const [px, py] = [pts[2 * pick], pts[2 * pick + 1]];
    const { Delaunay } = window.d3;
    const theirs = { update: [], frame: [], total: [] };
    const circle = (x, y, r) => {
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    };
    for (let k = -10; k < moves; k++) {
      pts[2 * pick] = px + (25 / (rect.width / 900)) * Math.sin((2 * Math.PI * k) / 50);
      pts[2 * pick + 1] = py - (25 / (rect.width / 900)) * (1 - Math.cos((2 * Math.PI * k) / 50));
      const t0 = performance.now();
      const d = new Delaunay(pts);
      const t = d.triangles;
      const vv = new Float64Array(2 * (t.length / 3));
      for (let i = 0, j = 0; i < t.length; i += 3, j += 2) {
        const [ax, ay, bx, by, cx, cy] = [pts[2 * t[i]], pts[2 * t[i] + 1], pts[2 * t[i + 1]], pts[2 * t[i + 1] + 1], pts[2 * t[i + 2]], pts[2 * t[i + 2] + 1]];
        const [dx, dy, ex, ey] = [bx - ax, by - ay, cx - ax, cy - ay];
        const bl = dx * dx + dy * dy, cl = ex * ex + ey * ey, den = 2 * (dx * ey - dy * ex);
        vv[j] = ax + (ey * bl - dy * cl) / den;
        vv[j + 1] = ay + (dx * cl - ex * bl) / den;
      }
      const all = new Float64Array(pts.length + vv.length);
      all.set(pts);
      all.set(vv, pts.length);
      const d2 = new Delaunay(all);
      const edges = [];
      const T = d2._delaunator.triangles, H = d2._delaunator.halfedges;
      for (let e = 0; e < T.length; e++) {
        if (H[e] > e) continue;
        const a = T[e], b = T[e % 3 === 2 ? e - 2 : e + 1];
        if (a < n && b < n) edges.push(a, b);
      }
      const found = new Set(), right = [], extra = [], missing = [];
      for (let e = 0; e < edges.length; e += 2) {
        const [a, b] = [Math.min(edges[e], edges[e + 1]), Math.max(edges[e], edges[e + 1])];
        found.add(a * 0x100000000 + b);
        (truth.has(a * 0x100000000 + b) ? right : extra).push(a, b);
      }
      for (const key of truth) if (!found.has(key)) missing.push(Math.floor(key / 0x100000000), key % 0x100000000);
      const t1 = performance.now();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = '#fff';
      ctx.fillRect(0, 0, other.width, other.height);
      ctx.setTransform(scale, 0, 0, scale, 0, 0);
      const stroke = (ids, color, width) => {
        ctx.beginPath();
        for (let e = 0; e < ids.length; e += 2) {
          ctx.moveTo(pts[2 * ids[e]], pts[2 * ids[e] + 1]);
          ctx.lineTo(pts[2 * ids[e + 1]], pts[2 * ids[e + 1] + 1]);
        }
        ctx.strokeStyle = color;
        ctx.lineWidth = width / (rect.width / 900);
        ctx.stroke();
      };
      stroke(right, '#0072b2', 2.5);
      stroke(missing, '#e69f00', 2.5);
      stroke(extra, '#d55e00', 4);
      const r = 1 / (rect.width / 900);
      ctx.beginPath();
      for (let i = 0; i < vv.length; i += 2) circle(vv[i], vv[i + 1], 2.5 * r);
      ctx.fillStyle = 'rgba(0, 158, 115, 0.35)';
      ctx.fill();
      ctx.beginPath();
      for (let i = 0; i < pts.length; i += 2) circle(pts[i], pts[i + 1], 2 * r);
      ctx.fillStyle = '#222';
      ctx.fill();
      ctx.getImageData(0, 0, 1, 1);
      const t2 = performance.now();
      if (k < 0) continue;
      theirs.update.push(t1 - t0);
      theirs.frame.push(t2 - t1);
      theirs.total.push(t2 - t0);
    }
    other.remove();
    return { ours, theirs, size: [canvas.width, canvas.height], edges: Number(document.getElementById('stat-edges').textContent) };
  }, [sx, sy, MOVES]);
  await page.mouse.up();
  await context.close();
  if (errors.length) throw new Error(errors.join('\n'));
  return result;
}

try {
  const fmt = (s) => `${s.median.toFixed(1)} / ${s.p95.toFixed(1)} / ${s.max.toFixed(1)}`;
  console.log(`| canvas (device px) | who | update: triangulate + crust + compare (ms) | frame: fill + draw (ms) | total per move (ms): median / p95 / max | moves over 16 ms (of ${MOVES}) |`);
  console.log('| --- | --- | ---: | ---: | ---: | ---: |');
  for (const dpr of [1, 2]) {
    const r = await run(dpr);
    for (const [who, m] of [['crustmesh (the lesson)', r.ours], ['d3-delaunay + Canvas2D', r.theirs]]) {
      const [u, f, t] = [stats(m.update), stats(m.frame), stats(m.total)];
      console.log(`| ${r.size[0]}x${r.size[1]} (DPR ${dpr}) | ${who} | ${u.median.toFixed(1)} (p95 ${u.p95.toFixed(1)}) | ${f.median.toFixed(1)} (p95 ${f.p95.toFixed(1)}) | ${fmt(t)} | ${t.over} |`);
    }
  }
} finally {
  await browser.close();
  server.close();
}
