// The course page's toolbar in a real browser: the student's own files loaded (file picker and drag
// and drop) into the lessons that take them, bad files refused with a message naming the problem,
// the picture saved as PNG and SVG, the mesh in Triangle's formats and .off, and share links that
// restore a lesson's controls and points in a fresh page.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { repoRoot } from './helpers.mjs';
import { browser, open, frame, stat, num, picture, setSlider, finish } from './lesson-harness.mjs';

/** The sample files (tests/fixtures/page-files). */
const sample = (name) => readFileSync(join(repoRoot, 'tests/fixtures/page-files', name));

/** The lesson's note line. */
const note = (page) => page.evaluate(() => document.querySelector('.note')?.textContent ?? '');

/** Waits until the note mentions `text` (a file name: the load has finished), then for a frame. */
async function noteSays(page, text) {
  await page.waitForFunction((t) => (document.querySelector('.note')?.textContent ?? '').includes(t), text);
  await frame(page);
}

/** Loads a file through the file picker. */
async function pick(page, name, buffer) {
  await page.setInputFiles('#file-input', { name, mimeType: 'application/octet-stream', buffer });
  await noteSays(page, name);
}

/** Drops a file on the canvas, as a drag from the desktop does. */
async function drop(page, name, buffer) {
  const transfer = await page.evaluateHandle(([n, bytes]) => {
    const dt = new DataTransfer();
    dt.items.add(new File([Uint8Array.from(bytes)], n));
    return dt;
  }, [name, [...buffer]]);
  await page.dispatchEvent('canvas', 'dragover', { dataTransfer: transfer });
  await page.dispatchEvent('canvas', 'drop', { dataTransfer: transfer });
  await noteSays(page, name);
}

/** Clicks a toolbar button that downloads; returns the file's name and bytes. */
async function save(page, button) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
  return { name: download.suggestedFilename(), bytes: readFileSync(await download.path()) };
}

/** The mesh saved as `format`. */
async function saveMesh(page, format) {
  await page.selectOption('#mesh-format', format);
  return save(page, '#export-mesh');
}

/** Triangle's files: the count in the header (first data line), and the data lines after it. */
function triangleFile(text) {
  const lines = text.split('\n').map((l) => l.split('#')[0].trim()).filter((l) => l.length);
  return { count: Number(lines[0].split(/\s+/)[0]), lines };
}

/** A fresh page at `url` (a share link), ready. */
async function openUrl(url) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 } });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('status')?.textContent === 'ready');
  await frame(page);
  return { page, errors, context };
}

/** Clicks "Copy link" and returns the link. */
async function copyLink(page) {
  await page.click('#copy-link');
  return page.inputValue('#share-link');
}

test('"From points to shape" loads points from .txt (picker), .xyz with commas (drop) and .node', async () => {
  const { page, errors, context } = await open('points-to-shape');
  const seen = new Set([await picture(page)]);
  for (const [file, how, points] of [['points.txt', pick, 60], ['curve.xyz', drop, 48], ['grid.node', pick, 12]]) {
    await how(page, file, sample(file));
    assert.equal(await num(page, 'points'), points, `${file}: every point of the file`);
    assert.ok((await num(page, 'triangles')) > 0, `${file}: triangulated`);
    const now = await picture(page);
    assert.ok(!seen.has(now), `${file}: the canvas changed`);
    seen.add(now);
  }
  // The 4 x 3 grid has 2 (4 - 1)(3 - 1) triangles whatever the diagonals.
  assert.equal(await num(page, 'triangles'), 12);
  // Fitted to the world (900 x 600, a margin of 40 kept): the saved vertices (y flipped back up)
  // inside it, the square grid spanning its height.
  const node = triangleFile(String((await saveMesh(page, 'node')).bytes));
  const xy = node.lines.slice(1).map((l) => l.split(/\s+/).slice(1, 3).map(Number));
  assert.equal(xy.length, 12);
  const [xs, ys] = [xy.map((p) => p[0]), xy.map((p) => p[1])];
  assert.ok(Math.min(...xs) > 0 && Math.max(...xs) < 900 && Math.min(...ys) > 0 && Math.max(...ys) < 600, JSON.stringify(xy));
  assert.ok(Math.abs(Math.max(...ys) - Math.min(...ys) - 520) < 1e-6, 'the grid fills the height');
  assert.ok(Math.abs(Math.max(...xs) + Math.min(...xs) - 900) < 1e-6, 'centred');
  await finish(page, 'files-points-to-shape', errors, context);
});

test('bad files are refused with a message naming the problem, and the lesson keeps its points', async () => {
  const { page, errors, context } = await open('points-to-shape');
  const points = await num(page, 'points');
  const before = await picture(page);
  const cases = [
    ['bad.txt', '1 2\n3 4\nabc 5\n', [/bad\.txt/, /line 3/, /abc/]],
    ['short.txt', '# x y\n1 2\n3\n', [/line 3/, /2 numbers/]],
    ['notes.docx', 'hello', [/unknown file type \.docx/]],
    ['cloud.ply', sample('sphere.ply'), [/3D point cloud/]],
    ['empty.txt', '# nothing here\n', [/no points/]],
    ['broken.node', '5 2 0 0\n1 0 0\n2 1 0\n', [/line 4/, /after 2 of 5 vertices|ends/]],
  ];
  for (const [name, content, patterns] of cases) {
    await pick(page, name, Buffer.from(content));
    const message = await note(page);
    for (const p of patterns) assert.match(message, p, `${name}: ${message}`);
    assert.equal(await num(page, 'points'), points, `${name}: the points are kept`);
  }
  assert.equal(await picture(page), before, 'the picture is unchanged');
  // A dropped file with an error: the same message, no console error.
  await drop(page, 'dropped.txt', Buffer.from('0 0\n1 1\n2 NaN\n'));
  assert.match(await note(page), /dropped\.txt: line 3/);
  await finish(page, 'files-bad', errors, context);
});

test('bad PSLGs and point clouds name the line; a PSLG the library rejects says why', async () => {
  {
    const { page, errors, context } = await open('pslg-editor');
    await pick(page, 'missing.poly', Buffer.from('3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n2 2 9\n'));
    assert.match(await note(page), /missing\.poly: line 7: vertex 9 does not exist/);
    assert.equal(await num(page, 'vertices'), 0);
    // Two crossing segments: a valid file, an invalid PSLG; the library's own message.
    await pick(page, 'cross.poly', Buffer.from('4 2 0 0\n1 0 0\n2 1 1\n3 1 0\n4 0 1\n2 0\n1 1 2\n2 3 4\n0\n'));
    assert.equal(await num(page, 'segments'), 2);
    assert.match(await note(page), /cross/i);
    await finish(page, 'files-bad-pslg', errors, context);
  }
  {
    const { page, errors, context } = await open('cocone');
    const samples = await num(page, 'samples');
    await pick(page, 'cut.ply', Buffer.from('ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 1\n'));
    assert.match(await note(page), /cut\.ply: line 10: expected property z of vertex 2 of 3/);
    await pick(page, 'flat.txt', Buffer.from('1 2\n3 4\n'));
    assert.match(await note(page), /flat\.txt: line 1: expected `x y z`/);
    assert.equal(await num(page, 'samples'), samples);
    await finish(page, 'files-bad-cloud', errors, context);
  }
});

test('"The crust" reconstructs loaded points; its crust saved as .node and .poly', async () => {
  const { page, errors, context } = await open('crust');
  const before = await picture(page);
  await pick(page, 'points.txt', sample('points.txt'));
  assert.equal(await num(page, 'samples'), 60);
  // A dense sample of a smooth closed curve: the crust is the polygon through it.
  assert.equal(await num(page, 'edges'), 60);
  assert.equal(await stat(page, 'missing'), '-');
  assert.notEqual(await picture(page), before);
  const node = triangleFile(String((await saveMesh(page, 'node')).bytes));
  assert.equal(node.count, 60);
  const poly = triangleFile(String((await saveMesh(page, 'poly')).bytes));
  assert.equal(poly.count, 60, '.poly: its vertices');
  assert.equal(Number(poly.lines[61].split(/\s+/)[0]), 60, '.poly: the crust edges as segments');
  // No triangles: .ele is refused with a message, nothing downloaded.
  await page.selectOption('#mesh-format', 'ele');
  await page.click('#export-mesh');
  assert.match(await note(page), /\.ele needs triangles/);
  // Back to the curve: epsilon moved.
  await setSlider(page, 'epsilon', 0.2);
  assert.notEqual(await stat(page, 'missing'), '-');
  await finish(page, 'files-crust', errors, context);
});

test('"A PSLG" loads a .poly (holes included); the mesh saved as .node/.ele/.poly matches the counts', async () => {
  const { page, errors, context } = await open('pslg-editor');
  const before = await picture(page);
  await pick(page, 'frame.poly', sample('frame.poly'));
  assert.equal(await num(page, 'vertices'), 8);
  assert.equal(await num(page, 'segments'), 8);
  assert.equal(await num(page, 'holes'), 1);
  const triangles = await num(page, 'triangles');
  assert.equal(triangles, 8, 'the frame between two squares: 8 triangles');
  assert.notEqual(await picture(page), before);

  const node = await saveMesh(page, 'node');
  assert.equal(node.name, 'pslg-editor.node');
  assert.equal(triangleFile(String(node.bytes)).count, 8);
  const ele = triangleFile(String((await saveMesh(page, 'ele')).bytes));
  assert.equal(ele.count, triangles);
  assert.equal(ele.lines.length, triangles + 1);
  const poly = triangleFile(String((await saveMesh(page, 'poly')).bytes));
  assert.equal(poly.count, 8);
  assert.equal(Number(poly.lines[9].split(/\s+/)[0]), 8, 'segments');
  assert.equal(Number(poly.lines[18].split(/\s+/)[0]), 1, 'one hole');
  const off = String((await saveMesh(page, 'off')).bytes).split('\n').filter((l) => l && !l.startsWith('#'));
  assert.deepEqual(off[1].split(/\s+/).slice(0, 2).map(Number), [8, triangles]);

  // The saved .poly loads back: the same counts (it was fitted to the world the same way).
  await pick(page, 'again.poly', (await saveMesh(page, 'poly')).bytes);
  assert.equal(await num(page, 'triangles'), triangles);
  assert.equal(await num(page, 'holes'), 1);

  // The SVG: one element per item the lesson reports.
  const svg = String((await save(page, '#export-svg')).bytes);
  const counts = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const n = (sel) => doc.querySelectorAll(sel).length;
    return { error: n('parsererror'), fill: n('#layer-fill polygon'), input: n('#layer-input line'), vertices: n('#layer-vertices circle'), root: doc.documentElement.nodeName };
  }, svg);
  assert.deepEqual(counts, { error: 0, fill: triangles, input: 8, vertices: 8, root: 'svg' });
  await finish(page, 'files-pslg-editor', errors, context);
});

test('"Ruppert, step by step" refines a dropped .poly; the saved mesh has its Steiner points', async () => {
  const { page, errors, context } = await open('ruppert-steps');
  await page.click('#finish');
  await frame(page);
  const builtIn = await num(page, 'steiner');
  await drop(page, 'frame.poly', sample('frame.poly'));
  assert.equal(await num(page, 'steps'), 0);
  await page.click('#finish');
  await frame(page);
  assert.equal(await stat(page, 'complete'), 'true');
  const steiner = await num(page, 'steiner');
  assert.ok(steiner > 0 && steiner !== builtIn, `Steiner points ${steiner} (built-in PSLG: ${builtIn})`);
  const node = triangleFile(String((await saveMesh(page, 'node')).bytes));
  assert.equal(node.count, 8 + steiner, 'input vertices and Steiner points');
  const ele = triangleFile(String((await saveMesh(page, 'ele')).bytes));
  // Every triangle's ids name vertices of the .node file (1-based).
  for (const line of ele.lines.slice(1)) {
    for (const id of line.split(/\s+/).slice(1, 4).map(Number)) assert.ok(id >= 1 && id <= node.count, line);
  }
  await finish(page, 'files-ruppert', errors, context);
});

test('the 3D cocone reconstructs a .ply and an .off cloud; the surface saved as .off; a link keeps the cloud', async () => {
  const { page, errors, context } = await open('cocone');
  const seen = new Set([await picture(page)]);
  for (const [file, samples] of [['sphere.ply', 500], ['ellipsoid.off', 600]]) {
    await pick(page, file, sample(file));
    assert.equal(await num(page, 'samples'), samples, file);
    assert.equal(await stat(page, 'closed'), 'yes', `${file}: a closed surface`);
    assert.equal(await stat(page, 'genus'), '0', file);
    const now = await picture(page);
    assert.ok(!seen.has(now), `${file}: the canvas changed`);
    seen.add(now);
  }
  const triangles = await num(page, 'triangles');
  const off = await saveMesh(page, 'off');
  assert.equal(off.name, 'cocone.off');
  const lines = String(off.bytes).split('\n').filter((l) => l && !l.startsWith('#'));
  assert.equal(lines[0], 'OFF');
  assert.deepEqual(lines[1].split(/\s+/).slice(0, 2).map(Number), [600, triangles]);
  // 3D lessons have no SVG (their picture is not made of 2D layers); the PNG is the canvas.
  assert.equal(await page.$('#export-svg'), null);
  const png = (await save(page, '#export-png')).bytes;
  assert.deepEqual([...png.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  // A link carries the loaded cloud and theta.
  await setSlider(page, 'theta', 30);
  const numbers = { samples: await num(page, 'samples'), triangles: await num(page, 'triangles'), candidates: await num(page, 'candidates') };
  const link = await copyLink(page);
  await finish(page, 'files-cocone', errors, context);
  const fresh = await openUrl(link);
  assert.equal(await fresh.page.inputValue('#theta'), '30');
  assert.deepEqual({ samples: await num(fresh.page, 'samples'), triangles: await num(fresh.page, 'triangles'), candidates: await num(fresh.page, 'candidates') }, numbers);
  await finish(fresh.page, 'files-cocone-restored', fresh.errors, fresh.context);
});

test('"Refinement in 3D" saves its tetrahedra as Medit .mesh and TetGen .node/.ele, with the reported counts', async () => {
  const { page, errors, context } = await open('mesh3d-refine');
  const tets = await num(page, 'tetrahedra');
  const rows = (bytes) => String(bytes).split('\n').map((l) => l.trim()).filter((l) => l.length && !l.startsWith('#'));
  const medit = await saveMesh(page, 'mesh');
  assert.equal(medit.name, 'mesh3d-refine.mesh');
  const m = rows(medit.bytes);
  const at = (name) => m.indexOf(name);
  const n = Number(m[at('Vertices') + 1]);
  const xyz = m.slice(at('Vertices') + 2, at('Vertices') + 2 + n).map((r) => r.split(/\s+/).slice(0, 3).map(Number));
  assert.equal(Number(m[at('Tetrahedra') + 1]), tets, 'the reported tetrahedra');
  // Every tetrahedron of the file names its vertices and is positively oriented in its coordinates.
  for (const r of m.slice(at('Tetrahedra') + 2, at('Tetrahedra') + 2 + tets)) {
    const [a, b, c, d] = r.split(/\s+/).slice(0, 4).map((v) => xyz[Number(v) - 1]);
    assert.ok(a && b && c && d, r);
    const [u, v, w] = [b, c, d].map((p) => p.map((x, k) => x - a[k]));
    const det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
    assert.ok(det > 0, `tetrahedron ${r}: volume ${det / 6}`);
  }
  assert.ok(Number(m[at('Triangles') + 1]) > 0, 'the boundary triangles');
  const node = rows((await saveMesh(page, 'node')).bytes);
  assert.deepEqual(node[0].split(/\s+/).map(Number), [n, 3, 0, 0]);
  const ele = rows((await saveMesh(page, 'ele')).bytes);
  assert.deepEqual(ele[0].split(/\s+/).map(Number), [tets, 4, 0]);
  const off = rows((await saveMesh(page, 'off')).bytes);
  assert.equal(off[0], 'OFF');
  assert.equal(Number(off[1].split(/\s+/)[1]), Number(m[at('Triangles') + 1]), 'the boundary as a surface');
  await finish(page, 'files-mesh3d', errors, context);
});

test('"The crust in 3D" takes a dropped cloud', async () => {
  const { page, errors, context } = await open('crust-3d');
  const before = await picture(page);
  await drop(page, 'sphere.ply', sample('sphere.ply'));
  assert.equal(await num(page, 'samples'), 500);
  assert.ok((await num(page, 'triangles')) > 0);
  assert.notEqual(await picture(page), before);
  await finish(page, 'files-crust3d', errors, context);
});

test('"Why meshes" meshes a loaded .poly; its mesh saved with the reported counts; a link restores both', async () => {
  const { page, errors, context } = await open('why-meshes');
  await setSlider(page, 'min-angle', 30);
  const before = { triangles: await num(page, 'triangles'), shown: await picture(page) };
  await pick(page, 'frame.poly', sample('frame.poly'));
  const numbers = { triangles: await num(page, 'triangles'), vertices: await num(page, 'vertices'), minAngle: await stat(page, 'min-angle') };
  assert.notEqual(numbers.triangles, before.triangles);
  assert.notEqual(await picture(page), before.shown);
  assert.ok(Number(numbers.minAngle) >= 30, `the bound holds on the loaded PSLG: ${numbers.minAngle}`);
  assert.equal(triangleFile(String((await saveMesh(page, 'node')).bytes)).count, numbers.vertices);
  assert.equal(triangleFile(String((await saveMesh(page, 'ele')).bytes)).count, numbers.triangles);
  const link = await copyLink(page);
  await finish(page, 'files-why-meshes', errors, context);

  const fresh = await openUrl(link);
  assert.equal(await fresh.page.inputValue('#min-angle'), '30');
  assert.deepEqual({ triangles: await num(fresh.page, 'triangles'), vertices: await num(fresh.page, 'vertices'), minAngle: await stat(fresh.page, 'min-angle') }, numbers);
  // Another domain from the drop-down: the lesson's own again.
  await fresh.page.selectOption('#domain', 'key');
  await frame(fresh.page);
  assert.notEqual(await num(fresh.page, 'triangles'), numbers.triangles);
  await finish(fresh.page, 'files-why-meshes-restored', fresh.errors, fresh.context);
});

test('"The bunny" takes a cloud of one\'s own instead of the scan', async () => {
  const { page, errors, context } = await open('bunny');
  await page.waitForFunction(() => Number(document.querySelector('#stat-samples')?.textContent) > 5000);
  await drop(page, 'ellipsoid.off', sample('ellipsoid.off'));
  assert.equal(await num(page, 'samples'), 600);
  assert.equal(await stat(page, 'closed'), 'yes');
  await finish(page, 'files-bunny', errors, context);
});

test('PNG and SVG exports of a 2D lesson: a valid PNG of the canvas size, an SVG with every point and edge', async () => {
  const { page, errors, context } = await open('points-to-shape');
  const png = await save(page, '#export-png');
  assert.equal(png.name, 'points-to-shape.png');
  const b = png.bytes;
  assert.deepEqual([...b.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'the PNG signature');
  assert.equal(b.subarray(12, 16).toString('latin1'), 'IHDR');
  const size = await page.evaluate(() => [document.querySelector('canvas').width, document.querySelector('canvas').height]);
  assert.deepEqual([b.readUInt32BE(16), b.readUInt32BE(20)], size, 'the canvas bitmap size');
  assert.ok(b.length > 1000, `${b.length} bytes`);

  await page.check('#show-voronoi');
  await frame(page);
  const svg = String((await save(page, '#export-svg')).bytes);
  const points = await num(page, 'points');
  const triangles = await num(page, 'triangles');
  const counts = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const n = (sel) => doc.querySelectorAll(sel).length;
    return { error: n('parsererror'), points: n('#layer-points circle'), edges: n('#layer-edges line'), cells: n('#layer-voronoi polygon') };
  }, svg);
  assert.equal(counts.error, 0);
  assert.equal(counts.points, points);
  assert.equal(counts.cells, points, 'one Voronoi cell per point');
  // Euler: E = T + V - 1 for a triangulated convex hull (points in general position).
  assert.equal(counts.edges, triangles + points - 1);
  // The triangulation as Triangle's files: the same counts.
  assert.equal(triangleFile(String((await saveMesh(page, 'node')).bytes)).count, points);
  assert.equal(triangleFile(String((await saveMesh(page, 'ele')).bytes)).count, triangles);
  await finish(page, 'files-export', errors, context);
});

test('a shared link restores the points and the toggles of "From points to shape"', async () => {
  const { page, errors, context, at } = await open('points-to-shape');
  await page.click('#clear');
  for (const [x, y] of [[200, 150], [700, 120], [450, 500], [300, 350], [620, 380], [480, 250], [800, 550]]) await page.mouse.click(...at(x, y));
  // The last point is selected (highlighted); removing it leaves no selection, which a link does not keep.
  await page.keyboard.press('Delete');
  await page.check('#show-circles');
  await frame(page);
  const [points, triangles, shown] = [await num(page, 'points'), await num(page, 'triangles'), await picture(page)];
  assert.equal(points, 6);
  const link = await copyLink(page);
  assert.match(link, /#points-to-shape&s=[A-Za-z0-9_-]+$/);
  await finish(page, 'share-points', errors, context);

  const fresh = await openUrl(link);
  assert.equal(await num(fresh.page, 'points'), points);
  assert.equal(await num(fresh.page, 'triangles'), triangles);
  assert.equal(await fresh.page.isChecked('#show-circles'), true);
  assert.equal(await picture(fresh.page), shown, 'the same picture');
  await finish(fresh.page, 'share-points-restored', fresh.errors, fresh.context);
});

test('a shared link restores sliders and drop-downs ("The crust") and the steps taken ("Ruppert")', async () => {
  {
    const { page, errors, context } = await open('crust');
    await page.selectOption('#shape', 'ellipse');
    await setSlider(page, 'epsilon', 0.45);
    await page.selectOption('#step', '4');
    await frame(page);
    const numbers = { samples: await num(page, 'samples'), missing: await num(page, 'missing'), extra: await num(page, 'extra'), edges: await num(page, 'edges') };
    const link = await copyLink(page);
    await finish(page, 'share-crust', errors, context);
    const fresh = await openUrl(link);
    assert.equal(await fresh.page.inputValue('#epsilon'), '0.45');
    assert.equal(await fresh.page.textContent('#epsilon-value'), '0.45');
    assert.equal(await fresh.page.inputValue('#shape'), 'ellipse');
    assert.equal(await fresh.page.inputValue('#step'), '4');
    const again = { samples: await num(fresh.page, 'samples'), missing: await num(fresh.page, 'missing'), extra: await num(fresh.page, 'extra'), edges: await num(fresh.page, 'edges') };
    assert.deepEqual(again, numbers);
    await finish(fresh.page, 'share-crust-restored', fresh.errors, fresh.context);
  }
  {
    const { page, errors, context } = await open('ruppert-steps');
    await setSlider(page, 'min-angle', 30);
    for (let k = 0; k < 7; k++) await page.click('#step');
    await frame(page);
    const numbers = { steps: await num(page, 'steps'), steiner: await num(page, 'steiner'), rejected: await num(page, 'rejected') };
    assert.equal(numbers.steps, 7);
    const link = await copyLink(page);
    await finish(page, 'share-ruppert', errors, context);
    const fresh = await openUrl(link);
    assert.equal(await fresh.page.inputValue('#min-angle'), '30');
    assert.deepEqual({ steps: await num(fresh.page, 'steps'), steiner: await num(fresh.page, 'steiner'), rejected: await num(fresh.page, 'rejected') }, numbers);
    await finish(fresh.page, 'share-ruppert-restored', fresh.errors, fresh.context);
  }
});

test('a shared link keeps a curve one drew: the same curve, the same numbers, in a fresh page', async () => {
  const { page, errors, context, at } = await open('crust');
  await page.selectOption('#shape', 'drawn');
  await page.mouse.move(...at(300, 300));
  await page.mouse.down();
  for (let k = 1; k <= 60; k++) {
    const a = (2 * Math.PI * k) / 60;
    await page.mouse.move(...at(450 - 150 * Math.cos(a), 300 - 120 * Math.sin(a) * (1 + 0.3 * Math.cos(3 * a))));
  }
  await page.mouse.up();
  await frame(page);
  await setSlider(page, 'epsilon', 0.3);
  const numbers = async (p) => ({ samples: await num(p, 'samples'), edges: await num(p, 'edges'), missing: await stat(p, 'missing') });
  const drawn = await numbers(page);
  const shown = await picture(page);
  const link = await copyLink(page);
  assert.ok(JSON.parse(Buffer.from(link.split('&s=')[1], 'base64url').toString('utf8')).p.curve.length >= 20, 'the stroke is in the link');
  // Another preset leaves nothing of the drawing in a link.
  await page.selectOption('#shape', 'ellipse');
  await frame(page);
  assert.equal(JSON.parse(Buffer.from((await copyLink(page)).split('&s=')[1], 'base64url').toString('utf8')).p, undefined);
  await finish(page, 'files-drawn-curve', errors, context);
  const fresh = await openUrl(link);
  assert.equal(await fresh.page.inputValue('#shape'), 'drawn');
  assert.deepEqual(await numbers(fresh.page), drawn, 'the same sample and crust of the same curve');
  assert.equal(await picture(fresh.page), shown, 'the same picture');
  await finish(fresh.page, 'files-drawn-curve-restored', fresh.errors, fresh.context);
});

test('a shared link carries a loaded PSLG; a broken link says so; plain hashes still navigate', async () => {
  const { page, errors, context } = await open('pslg-editor');
  await pick(page, 'frame.poly', sample('frame.poly'));
  const triangles = await num(page, 'triangles');
  const link = await copyLink(page);
  await finish(page, 'share-pslg', errors, context);
  const fresh = await openUrl(link);
  assert.deepEqual([await num(fresh.page, 'vertices'), await num(fresh.page, 'segments'), await num(fresh.page, 'holes'), await num(fresh.page, 'triangles')], [8, 8, 1, triangles]);
  // Plain hash navigation to another lesson, then back: the lesson starts afresh.
  await fresh.page.click('nav a[data-lesson="crust"]');
  await fresh.page.waitForSelector('#lesson-crust');
  await fresh.page.click('nav a[data-lesson="pslg-editor"]');
  await fresh.page.waitForSelector('#lesson-pslg-editor');
  await frame(fresh.page);
  assert.equal(await num(fresh.page, 'vertices'), 0);
  await finish(fresh.page, 'share-pslg-restored', fresh.errors, fresh.context);

  const broken = await openUrl(link.replace(/&s=.*/, '&s=bm90IGpzb24'));
  assert.match(await note(broken.page), /could not be restored: the state is not JSON/);
  assert.equal(await num(broken.page, 'vertices'), 0);
  await finish(broken.page, 'share-broken', broken.errors, broken.context);
});

test('the toolbar is keyboard-accessible: real buttons, a labelled file input', async () => {
  const { page, errors, context } = await open('points-to-shape');
  const info = await page.evaluate(() => {
    const input = document.getElementById('file-input');
    const label = document.querySelector(`label[for="${input.id}"]`);
    return {
      label: label?.textContent ?? '',
      buttons: [...document.querySelectorAll('.toolbar button')].map((b) => [b.id, b.tagName, b.type]),
      link: document.querySelector('label[for="share-link"]')?.textContent ?? '',
    };
  });
  assert.match(info.label, /your data/i);
  assert.ok(info.link.length > 0);
  assert.deepEqual(info.buttons.map((b) => b[0]), ['export-png', 'export-svg', 'export-mesh', 'copy-link']);
  for (const [, tag, type] of info.buttons) assert.deepEqual([tag, type], ['BUTTON', 'button']);
  // Tab reaches the copy button; Enter presses it.
  await page.focus('#export-mesh');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'copy-link');
  await page.keyboard.press('Enter');
  assert.match(await page.inputValue('#share-link'), /#points-to-shape&s=/);
  await finish(page, 'files-keyboard', errors, context);
});
