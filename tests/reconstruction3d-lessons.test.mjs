// The 3D reconstruction lessons in a real browser: the orbit camera answers the pointer, the wheel
// and the keyboard; each lesson's sliders and switches change the numbers it reports, consistently
// with the statements they illustrate (slivers flatten with a good radius-edge ratio, more samples
// give better normals, the poles and not the Voronoi vertices follow the medial axis, the crust and
// the cocone close the surface of a dense sample with the right genus, the bunny has holes but no
// non-manifold edge); the canvas changes; no console errors.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, frame, num, stat, picture, setSlider, finish } from './lesson-harness.mjs';

const select = async (page, id, value) => {
  await page.selectOption(`#${id}`, value);
  await frame(page);
};

/** Drags across the canvas centre by (dx, dy) CSS pixels. */
async function drag(page, dx, dy) {
  const box = await (await page.$('canvas')).boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2);
  await page.mouse.move(x + dx, y + dy);
  await page.mouse.up();
  await frame(page);
}

test('lesson "Slivers": the tetrahedron flattens while its radius-edge ratio stays small; a sampled sphere has slivers', async () => {
  const { page, errors, context } = await open('slivers');
  const before = { dihedral: await num(page, 'min-dihedral'), volume: await num(page, 'volume'), ratio: await num(page, 'radius-edge') };
  assert.ok(before.dihedral > 20 && before.volume > 0.1, JSON.stringify(before));
  const shown = await picture(page);
  await setSlider(page, 'latitude', 0.5);
  const flat = { dihedral: await num(page, 'min-dihedral'), volume: await num(page, 'volume'), ratio: await num(page, 'radius-edge') };
  assert.ok(flat.dihedral < 2 && flat.volume < 0.01, `nearly cocircular: ${JSON.stringify(flat)}`);
  assert.ok(flat.ratio < 1.5, 'the radius-edge ratio stays good');
  assert.notEqual(await picture(page), shown);
  // The camera: a drag, the wheel and the arrow keys each change the picture.
  let now = await picture(page);
  await drag(page, 120, 40);
  assert.notEqual(await picture(page), now, 'drag rotates');
  now = await picture(page);
  await page.mouse.wheel(0, 300);
  await frame(page);
  assert.notEqual(await picture(page), now, 'wheel zooms');
  now = await picture(page);
  await page.focus('canvas');
  await page.keyboard.press('ArrowLeft');
  await frame(page);
  assert.notEqual(await picture(page), now, 'arrow keys rotate');
  now = await picture(page);
  await page.check('#orthographic');
  await frame(page);
  assert.notEqual(await picture(page), now, 'orthographic lens');
  await page.check('#sampled');
  await frame(page);
  assert.ok((await num(page, 'tetrahedra')) > 1000);
  const slivers = await num(page, 'slivers');
  assert.ok(slivers > 0, 'a Delaunay tetrahedralization of surface samples has slivers');
  await setSlider(page, 'threshold', 25);
  assert.ok((await num(page, 'slivers')) > slivers, 'a looser threshold counts more');
  await finish(page, 'slivers', errors, context);
});

test('lesson "Poles": denser samples give pole vectors closer to the true normals', async () => {
  const { page, errors, context } = await open('poles');
  await setSlider(page, 'samples', 400);
  const coarse = await num(page, 'mean-error');
  const coarsePicture = await picture(page);
  await setSlider(page, 'samples', 5000);
  const fine = await num(page, 'mean-error');
  assert.ok(fine < coarse, `mean normal error ${fine} < ${coarse}`);
  assert.ok(fine < 5, `5000 samples of the ellipsoid: ${fine} degrees`);
  assert.notEqual(await picture(page), coarsePicture);
  await select(page, 'shape', 'torus');
  assert.ok((await num(page, 'max-error')) < 45);
  await finish(page, 'poles', errors, context);
});

test('lesson "The medial axis from the poles": the inner poles lie near the medial axis, the Voronoi vertices do not', async () => {
  const { page, errors, context } = await open('medial-axis-3d');
  const poles = await num(page, 'poles-near');
  const all = await num(page, 'voronoi-near');
  assert.ok(poles > 80, `inner poles near the torus's centre circle: ${poles}%`);
  assert.ok(all < poles - 20, `Voronoi vertices: ${all}%`);
  const shown = await picture(page);
  await page.uncheck('#show-voronoi');
  await frame(page);
  assert.notEqual(await picture(page), shown);
  await select(page, 'shape', 'ellipsoid');
  assert.ok((await num(page, 'poles-near')) > (await num(page, 'voronoi-near')));
  await finish(page, 'medial-axis-3d', errors, context);
});

test('lesson "The crust in 3D": each stage narrows the candidates; the result is a closed surface of the right genus', async () => {
  const { page, errors, context } = await open('crust-3d');
  const candidates = await num(page, 'candidates');
  const filtered = await num(page, 'filtered');
  const pruned = await num(page, 'pruned');
  const triangles = await num(page, 'triangles');
  assert.ok(candidates >= filtered && filtered >= pruned, `${candidates} >= ${filtered} >= ${pruned}`);
  assert.equal(await stat(page, 'closed'), 'yes');
  assert.equal(await num(page, 'genus'), 1, 'a torus');
  assert.equal(triangles, 2 * (await num(page, 'samples')), 'a closed torus: F = 2V');
  const pictures = { 6: await picture(page) };
  for (const step of ['1', '2', '3', '4', '5']) {
    await select(page, 'step', step);
    pictures[step] = await picture(page);
  }
  // Each stage that removes triangles draws something else.
  assert.notEqual(pictures[1], pictures[2], 'the poles');
  assert.notEqual(pictures[2], pictures[3], 'the candidates');
  if (filtered < candidates) assert.notEqual(pictures[3], pictures[4], 'normal filtering');
  if (pruned < filtered) assert.notEqual(pictures[4], pictures[5], 'pruning');
  assert.notEqual(pictures[5], pictures[6], 'the walk orients the surface');
  await select(page, 'shape', 'sphere');
  assert.equal(await num(page, 'genus'), 0);
  await setSlider(page, 'samples', 200);
  assert.ok((await num(page, 'samples')) < 300);
  await finish(page, 'crust-3d', errors, context);
});

test('lesson "The cocone": theta changes the candidates; the default closes the ellipsoid', async () => {
  const { page, errors, context } = await open('cocone');
  assert.equal(await stat(page, 'closed'), 'yes');
  assert.equal(await num(page, 'genus'), 0);
  assert.equal(await num(page, 'unused'), 0);
  const candidates = await num(page, 'candidates');
  await setSlider(page, 'theta', 50);
  assert.ok((await num(page, 'candidates')) > candidates, 'a wider cocone lets in more triangles');
  await setSlider(page, 'theta', 2);
  assert.ok((await num(page, 'candidates')) < candidates, 'a narrow cocone fewer');
  const shown = await picture(page);
  await page.check('#candidates');
  await frame(page);
  assert.notEqual(await picture(page), shown);
  await finish(page, 'cocone', errors, context);
});

test('lesson "The bunny": a real scan gives an oriented surface without non-manifold edges, with holes', async () => {
  const { page, errors, context } = await open('bunny');
  await page.waitForFunction(() => Number(document.getElementById('stat-triangles')?.textContent) > 0);
  await frame(page);
  assert.equal(await num(page, 'samples'), 5295);
  assert.equal(await num(page, 'non-manifold-edges'), 0);
  assert.ok((await num(page, 'boundary-loops')) > 0, 'the scan has holes');
  assert.ok((await num(page, 'triangles')) > 10000);
  assert.match(await page.textContent('.idea'), /Stanford 3D Scanning Repository/);
  const cocone = await picture(page);
  await select(page, 'method', 'crust');
  assert.equal(await num(page, 'non-manifold-edges'), 0);
  assert.notEqual(await picture(page), cocone);
  await select(page, 'scan', 'horse');
  await page.waitForFunction(() => Number(document.getElementById('stat-samples')?.textContent) === 5014);
  await frame(page);
  assert.equal(await num(page, 'non-manifold-edges'), 0);
  await finish(page, 'bunny', errors, context);
});
