// The Meshing lessons in a real browser: each one's main interactions change the numbers the page
// reports and the canvas, consistently with the statements they illustrate; no console errors.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, frame, stat, num, picture, setSlider, finish } from './lesson-harness.mjs';

const click = async (page, at, x, y) => {
  await page.mouse.click(...at(x, y));
  await frame(page);
};

test('lesson "Why meshes": refinement removes the slivers of the constrained triangulation', async () => {
  const { page, errors, context } = await open('why-meshes');
  await page.selectOption('#mesh', 'poor');
  await frame(page);
  const poor = { min: await num(page, 'min-angle'), triangles: await num(page, 'triangles') };
  await page.selectOption('#mesh', 'refined');
  await frame(page);
  const refined = { min: await num(page, 'min-angle'), triangles: await num(page, 'triangles') };
  assert.ok(poor.min < 20, `the input alone has slivers: ${poor.min}`);
  assert.ok(refined.min >= 25, `refined to the bound 25: ${refined.min}`);
  assert.ok(refined.triangles > poor.triangles);
  await setSlider(page, 'min-angle', 32);
  assert.ok((await num(page, 'min-angle')) >= 32);
  await page.selectOption('#mesh', 'sized');
  await frame(page);
  assert.ok((await num(page, 'triangles')) > refined.triangles, 'an area bound makes more, smaller triangles');
  const before = await picture(page);
  await page.selectOption('#domain', 'key');
  await frame(page);
  assert.notEqual(await picture(page), before);
  assert.ok((await num(page, 'min-angle')) >= 32);
  await finish(page, 'why-meshes', errors, context);
});

test('lesson "A PSLG": clicks build a domain, its CDT is drawn; crossing segments get the library\'s message', async () => {
  const { page, errors, context, at } = await open('pslg-editor');
  await page.click('#clear');
  await page.selectOption('#mode', 'segments');
  // A square, clicked corner by corner (empty space adds a vertex), closed on the first corner.
  const square = [[200, 150], [500, 150], [500, 450], [200, 450], [200, 150]];
  for (let k = 0; k + 1 < square.length; k++) {
    await click(page, at, ...square[k]);
    await click(page, at, ...square[k + 1]);
  }
  assert.equal(await num(page, 'vertices'), 4);
  assert.equal(await num(page, 'segments'), 4);
  assert.equal(await num(page, 'triangles'), 2, 'a square is two triangles');
  // A vertex inside: four triangles around it.
  await page.selectOption('#mode', 'points');
  await click(page, at, 330, 280);
  assert.equal(await num(page, 'triangles'), 4);
  // A segment crossing the square's side: the library rejects it and says why.
  await page.selectOption('#mode', 'segments');
  await click(page, at, 330, 280);
  await click(page, at, 700, 300);
  assert.match(await page.textContent('.note'), /cross/i);
  assert.equal(await num(page, 'triangles'), 0);
  await page.click('#undo');
  await page.click('#undo');
  await frame(page);
  assert.equal(await num(page, 'triangles'), 4, 'undo restores the valid PSLG');
  await page.click('#example');
  await frame(page);
  assert.ok((await num(page, 'triangles')) > 10 && (await num(page, 'holes')) > 0);
  await finish(page, 'pslg-editor', errors, context);
});

test('lesson "Encroached segments": splitting at midpoints until no vertex lies in a diametral circle', async () => {
  const { page, errors, context, at } = await open('encroachment');
  const start = await num(page, 'encroached');
  const segments = await num(page, 'subsegments');
  // A point dropped on the middle of the lowest segment's circle (470 is its y) encroaches it.
  await click(page, at, 270, 440);
  assert.ok((await num(page, 'encroached')) >= Math.max(1, start));
  assert.ok((await num(page, 'angle')) > 90, 'an encroaching point sees its segment at more than 90 degrees');
  await page.click('#split');
  await frame(page);
  assert.equal(await num(page, 'encroached'), 0);
  const splits = await num(page, 'splits');
  assert.ok(splits > 0);
  assert.equal(await num(page, 'subsegments'), segments + splits, 'each split makes one more subsegment');
  assert.ok((await num(page, 'angle')) <= 90);
  await page.click('#reset');
  await frame(page);
  assert.equal(await num(page, 'subsegments'), segments);
  await finish(page, 'encroachment', errors, context);
});

test('lesson "Ruppert, step by step": steps tell events, the counts add up, the end meets the bound', async () => {
  const { page, errors, context } = await open('ruppert-steps');
  assert.equal(await num(page, 'steps'), 0);
  const first = await picture(page);
  await page.click('#step');
  await frame(page);
  assert.equal(await num(page, 'steps'), 1);
  assert.match(await page.textContent('.note'), /^Step 1: /);
  assert.notEqual(await picture(page), first);
  for (let k = 0; k < 5; k++) await page.click('#step');
  await frame(page);
  assert.equal(await num(page, 'steps'), 6);
  // Play for a while: the steps go on by themselves; pause stops them.
  await page.click('#play');
  await page.waitForFunction(() => Number(document.getElementById('stat-steps').textContent) > 8);
  await page.click('#play');
  await frame(page);
  const paused = await num(page, 'steps');
  await frame(page);
  assert.equal(await num(page, 'steps'), paused, 'paused');
  await page.click('#finish');
  await frame(page);
  assert.equal(await stat(page, 'complete'), 'true');
  assert.ok((await num(page, 'min-angle')) >= 25);
  assert.match(await page.textContent('.note'), /^Done after \d+ steps/);
  // Every Steiner point is a segment split or a point inserted in a triangle.
  assert.equal(await num(page, 'steiner'), (await num(page, 'splits')) + (await num(page, 'insertions')));
  const offCentres = await num(page, 'steiner');
  await page.uncheck('#off-centers');
  await page.click('#finish');
  await frame(page);
  assert.ok((await num(page, 'steiner')) > offCentres, 'circumcentres need more points here');
  await setSlider(page, 'min-angle', 32);
  await page.click('#finish');
  await frame(page);
  assert.ok((await num(page, 'min-angle')) >= 32);
  await finish(page, 'ruppert-steps', errors, context);
});

test('lesson "The circumcentre doubles the angle": wherever the apex goes, the new angle is min(2θ, 90 - θ)', async () => {
  const { page, errors, context, at } = await open('doubling-angle');
  const seen = new Set();
  // Drag the apex (it starts at 470, 110) to several places.
  let [x, y] = [470, 110];
  for (const [nx, ny] of [[430, 200], [600, 150], [300, 60], [445, 330]]) {
    await page.mouse.move(...at(x, y));
    await page.mouse.down();
    await page.mouse.move(...at(nx, ny), { steps: 4 });
    await page.mouse.up();
    await frame(page);
    [x, y] = [nx, ny];
    const theta = await num(page, 'theta');
    seen.add(theta);
    assert.ok(Math.abs((await num(page, 'central')) - 2 * theta) < 1e-3, 'the circumcentre sees the shortest edge at 2θ');
    assert.ok(Math.abs((await num(page, 'new-min')) - (await num(page, 'new-bound'))) < 1e-3);
    assert.ok(Math.abs((await num(page, 'ratio')) - (await num(page, 'ratio-formula'))) < 1e-4, 'R / |uv| = 1 / (2 sin θ)');
  }
  assert.ok(seen.size >= 3, `the drags changed the triangle: ${[...seen]}`);
  await finish(page, 'doubling-angle', errors, context);
});

test('lesson "lfs of a PSLG": the probe reads lfs; refined edge lengths stay within constant factors of it', async () => {
  const { page, errors, context, at } = await open('pslg-lfs');
  await page.mouse.move(...at(300, 300));
  await frame(page);
  const a = await num(page, 'lfs');
  await page.mouse.move(...at(450, 200));
  await frame(page);
  const b = await num(page, 'lfs');
  assert.ok(a > 0 && b > 0 && a !== b, `lfs varies: ${a}, ${b}`);
  const [lo, hi] = (await stat(page, 'lfs-range')).split(' to ').map(Number);
  assert.ok(lo > 0 && hi > lo);
  await page.selectOption('#show', 'mesh');
  await frame(page);
  const n20 = await num(page, 'mesh-vertices');
  await setSlider(page, 'min-angle', 30);
  const n30 = await num(page, 'mesh-vertices');
  assert.ok(n30 > n20, 'a larger bound, more vertices');
  // Size optimality, drawn: every edge at a vertex is within constant factors of lfs there.
  const [min, max] = [await num(page, 'edge-lfs-min'), await num(page, 'edge-lfs-max')];
  assert.ok(min > 0.01 && max < 100 && min < max, `edge / lfs in [${min}, ${max}]`);
  await finish(page, 'pslg-lfs', errors, context);
});

test('lesson "Small input angles": a sharp apex ends complete, its unfixed triangles listed, the rest good', async () => {
  const { page, errors, context } = await open('small-angles');
  for (const apex of [5, 15, 40]) {
    await setSlider(page, 'apex-angle', apex);
    assert.equal(await stat(page, 'complete'), 'true');
    assert.ok((await num(page, 'min-angle-rest')) >= 20, 'away from the apex the bound holds');
    if (apex < 20) assert.ok((await num(page, 'unfixed')) > 0, `apex ${apex}: triangles at the apex cannot be fixed`);
  }
  await setSlider(page, 'apex-angle', 90);
  assert.equal(await num(page, 'unfixed'), 0);
  await setSlider(page, 'apex-angle', 3);
  assert.ok((await num(page, 'shells')) > 0, 'splits near the apex fall on concentric shells');
  const before = await picture(page);
  await page.selectOption('#zoom', '16');
  await frame(page);
  assert.notEqual(await picture(page), before);
  await finish(page, 'small-angles', errors, context);
});

test('lesson "Off-centres against circumcentres": the same bound met with fewer points', async () => {
  const { page, errors, context } = await open('off-centers');
  for (const bound of [25, 30, 33]) {
    await setSlider(page, 'min-angle', bound);
    const [off, circ] = [await num(page, 'steiner-off'), await num(page, 'steiner-circ')];
    assert.ok(off < circ, `at ${bound}: off-centres ${off}, circumcentres ${circ}`);
    assert.ok((await num(page, 'min-off')) >= bound && (await num(page, 'min-circ')) >= bound);
    assert.ok(Math.abs((await num(page, 'saving')) - (100 * (circ - off)) / circ) < 0.06);
  }
  await finish(page, 'off-centers', errors, context);
});
