// The Reconstruction lessons in a real browser: each one's main interactions change the numbers the
// page reports and the canvas, consistently with the theorems they illustrate; no console errors.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, frame, stat, num, picture, setSlider, finish } from './lesson-harness.mjs';

test('lesson "Medial axis": the bitangent disk follows the pointer; another curve, another axis', async () => {
  const { page, errors, context, at } = await open('medial-axis');
  const before = await picture(page);
  await page.mouse.move(...at(450, 300));
  await frame(page);
  const r1 = await num(page, 'radius');
  await page.mouse.move(...at(600, 300));
  await frame(page);
  const r2 = await num(page, 'radius');
  assert.ok(r1 > 0 && r2 > 0 && r1 !== r2, `the disk's radius follows the pointer: ${r1}, ${r2}`);
  assert.notEqual(await picture(page), before);
  const points = await num(page, 'ma-points');
  await page.selectOption('#shape', 'neck');
  await frame(page);
  assert.notEqual(await num(page, 'ma-points'), points);
  assert.ok((await num(page, 'ma-outer')) > 0, 'a curve with a neck has an outer medial axis');
  await finish(page, 'medial-axis', errors, context);
});

test('lesson "Local feature size": lfs(x) follows the pointer along the curve and stays within its range', async () => {
  const { page, errors, context, at } = await open('lfs');
  const [lo, hi] = [await num(page, 'lfs-min'), await num(page, 'lfs-max')];
  const seen = new Set();
  for (const [x, y] of [[450, 250], [700, 300], [560, 235], [330, 370]]) {
    await page.mouse.move(...at(x, y));
    await frame(page);
    const v = await num(page, 'lfs-x');
    assert.ok(v >= lo - 0.05 && v <= hi + 0.05, `lfs(x) = ${v} in [${lo}, ${hi}]`);
    seen.add(v);
  }
  assert.ok(seen.size >= 3, 'lfs varies along the curve');
  assert.ok(lo < hi / 3, 'the neck is a small feature');
  await finish(page, 'lfs', errors, context);
});

test('lesson "epsilon-samples": the slider resamples; the sample achieves what it is asked', async () => {
  const { page, errors, context } = await open('epsilon-samples');
  const counts = [];
  for (const eps of [0.6, 0.3, 0.15]) {
    const before = await picture(page);
    await setSlider(page, 'epsilon', eps);
    const achieved = await num(page, 'achieved');
    assert.ok(achieved <= eps && achieved >= 0.8 * eps, `asked ${eps}, achieved ${achieved}`);
    counts.push(await num(page, 'samples'));
    assert.notEqual(await picture(page), before);
  }
  assert.ok(counts[0] < counts[1] && counts[1] < counts[2], `denser for smaller epsilon: ${counts}`);
  await finish(page, 'epsilon-samples', errors, context);
});

test('lesson "The lemma": wherever the disk is dragged, two pieces mean a medial-axis point inside', async () => {
  const { page, errors, context, at } = await open('lemma');
  const pieces = new Set();
  for (const [x, y, r] of [[450, 300, 40], [450, 300, 120], [230, 300, 30], [700, 220, 90], [450, 120, 20], [300, 420, 150]]) {
    await setSlider(page, 'radius', r);
    await page.mouse.move(...at(x, y));
    await page.mouse.down();
    await page.mouse.move(...at(x + 1, y));
    await page.mouse.up();
    await frame(page);
    const p = await num(page, 'pieces');
    pieces.add(p);
    assert.equal(await stat(page, 'lemma'), 'yes', `the lemma holds at (${x}, ${y}) r ${r}`);
    if (p >= 2) assert.equal(await stat(page, 'contains-axis'), 'yes');
  }
  assert.ok([...pieces].some((p) => p >= 2) && [...pieces].some((p) => p <= 1), `both cases seen: ${[...pieces]}`);
  await finish(page, 'lemma', errors, context);
});

test('lesson "Curve neighbours are Delaunay neighbours": below 1, no curve edge is missing, on every curve', async () => {
  const { page, errors, context } = await open('delaunay-neighbours');
  for (const shape of ['ellipse', 'rose', 'neck', 'spiral', 'superellipse']) {
    await page.selectOption('#shape', shape);
    for (const eps of [0.3, 0.6, 0.95]) {
      const before = await picture(page);
      await setSlider(page, 'epsilon', eps);
      assert.ok((await num(page, 'achieved')) <= eps);
      assert.equal(await num(page, 'missing'), 0, `${shape}, epsilon ${eps}`);
      if (eps !== 0.3) assert.notEqual(await picture(page), before);
    }
  }
  await finish(page, 'delaunay-neighbours', errors, context);
});

test('lesson "A 1-sample is not enough": sliding the start finds 1-samples the crust gets wrong', async () => {
  const { page, errors, context } = await open('one-sample');
  let failures = 0;
  for (let start = 0; start < 2000 && failures < 2; start += 100) {
    await setSlider(page, 'start', start);
    assert.ok((await num(page, 'achieved')) <= 1, 'still a 1-sample');
    if ((await num(page, 'wrong')) + (await num(page, 'missed')) > 0) failures++;
  }
  assert.ok(failures >= 1, 'some start gives a wrong crust');
  await finish(page, 'one-sample', errors, context);
});

test('lesson "The crust, step by step": each step draws; the 0.25 and 0.4 theorems hold; it fails when sparse', async () => {
  const { page, errors, context } = await open('crust');
  const pictures = new Set();
  for (const step of ['1', '2', '3', '4', '5']) {
    await page.selectOption('#step', step);
    await frame(page);
    pictures.add(await picture(page));
  }
  assert.equal(pictures.size, 5, 'every step shows something new');
  await setSlider(page, 'epsilon', 0.25);
  assert.deepEqual([await num(page, 'missing'), await num(page, 'extra')], [0, 0], '0.25: exactly the curve');
  await setSlider(page, 'epsilon', 0.4);
  assert.equal(await num(page, 'missing'), 0, '0.4: nothing missing');
  await setSlider(page, 'epsilon', 1.2);
  assert.ok((await num(page, 'missing')) + (await num(page, 'extra')) > 0, 'too sparse: errors');
  await finish(page, 'crust', errors, context);
});

test('lesson "NN-crust beside the crust": both exact below 1/3, errors when sparse', async () => {
  const { page, errors, context } = await open('nn-crust');
  await setSlider(page, 'epsilon', 0.3);
  assert.equal(await stat(page, 'nn-errors'), '0 + 0');
  assert.equal(await stat(page, 'crust-errors'), '0 + 0');
  const before = await picture(page);
  await setSlider(page, 'epsilon', 1.1);
  const [c, n] = [await stat(page, 'crust-errors'), await stat(page, 'nn-errors')];
  assert.ok(c !== '0 + 0' || n !== '0 + 0', `sparse samples break at least one: crust ${c}, NN ${n}`);
  assert.notEqual(await picture(page), before);
  await page.selectOption('#shape', 'ellipse');
  await frame(page);
  assert.notEqual(await picture(page), before);
  await finish(page, 'nn-crust', errors, context);
});

test('drawing a curve of one\'s own replaces the curve', async () => {
  const { page, errors, context, at } = await open('medial-axis');
  await page.selectOption('#shape', 'drawn');
  const before = await num(page, 'ma-points');
  await page.mouse.move(...at(300, 200));
  await page.mouse.down();
  for (let k = 1; k <= 60; k++) {
    const a = (2 * Math.PI * k) / 60;
    await page.mouse.move(...at(450 - 150 * Math.cos(a) - 0, 300 - 100 * Math.sin(a) + 0));
  }
  await page.mouse.up();
  await frame(page);
  assert.notEqual(await num(page, 'ma-points'), before, 'the drawn curve has its own medial axis');
  await finish(page, 'drawn-curve', errors, context);
});
