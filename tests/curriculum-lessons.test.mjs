// The curriculum's remaining ideas in a real browser: where the points come from (a 3D sample cut
// in 2D sections), the gallery of meshes, the constants of Ruppert's proof and size optimality. Each
// lesson's controls change the numbers it reports as the statements say, and the canvas; the
// theorems' inequalities are checked on the numbers measured; no console errors.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, frame, stat, num, picture, setSlider, finish } from './lesson-harness.mjs';

const select = async (page, id, value) => {
  await page.selectOption(`#${id}`, value);
  await frame(page);
};

/** The proof's C_S at the angle bound alpha (degrees), computed here independently of the page. */
const cs = (alpha) => (1 + Math.SQRT2) / (1 - 2 * Math.SQRT2 * Math.sin((alpha * Math.PI) / 180));

test('lesson "Where the points come from": the plane\'s slab is a 2D sample; the crust finds the section\'s curves', async (t) => {
  const { page, errors, context } = await open('context');
  assert.match(await page.textContent('.idea'), /2D sections/);
  assert.match(await page.textContent('.note'), /synthetic/);
  // The medical scanner's organ (an ellipsoid) cut across: one closed curve, found by the crust.
  const first = { slab: await num(page, 'slab'), components: await num(page, 'components'), closed: await num(page, 'closed'), expected: await num(page, 'expected') };
  t.diagnostic(`ellipsoid, plane at 0.1, slab 0.03: ${JSON.stringify(first)}`);
  assert.deepEqual([first.expected, first.components, first.closed], [1, 1, 1], 'a thin slab across the organ: one closed section curve');
  let before = await picture(page);
  await setSlider(page, 'height', -0.5);
  assert.notEqual(await num(page, 'slab'), first.slab, 'moving the plane changes the points in the slab');
  assert.equal(await num(page, 'closed'), 1);
  assert.notEqual(await picture(page), before, 'the plane and its slab are redrawn');
  // A machined ring (a torus): every plane across it cuts two curves, and the crust finds both.
  await select(page, 'application', 'reverse');
  for (const h of [-0.3, 0, 0.3]) {
    await setSlider(page, 'height', h);
    const row = { h, slab: await num(page, 'slab'), components: await num(page, 'components'), closed: await num(page, 'closed'), expected: await num(page, 'expected') };
    t.diagnostic(`torus: ${JSON.stringify(row)}`);
    assert.deepEqual([row.expected, row.closed], [2, 2], `plane at ${h}: two closed curves`);
  }
  // Above the ring: nothing to cut.
  await setSlider(page, 'height', 1);
  await setSlider(page, 'thickness', 0.01);
  assert.equal(await num(page, 'expected'), 0);
  // A thick slab near the top, where the plane is nearly tangent: a bad sample of the section, broken up.
  await setSlider(page, 'height', 0.9);
  await setSlider(page, 'thickness', 0.15);
  const thick = { slab: await num(page, 'slab'), components: await num(page, 'components'), closed: await num(page, 'closed') };
  t.diagnostic(`torus, plane at 0.9, slab 0.15: ${JSON.stringify(thick)}`);
  assert.ok(thick.components > 2 || thick.closed < 2, 'a thick slab where the plane is nearly tangent breaks the section up');
  // Another application: another shape, its own text; a thin slab through the vase gives one curve.
  before = await picture(page);
  const samples = await num(page, 'samples');
  await select(page, 'application', 'heritage');
  assert.notEqual(await num(page, 'samples'), samples);
  assert.match(await page.textContent('.note'), /vase/);
  await setSlider(page, 'height', 0.2);
  await setSlider(page, 'thickness', 0.03);
  assert.equal(await num(page, 'expected'), 1);
  assert.equal(await num(page, 'closed'), 1, 'the vase\'s section: one closed curve');
  assert.notEqual(await picture(page), before);
  // Turning the 3D view changes the picture, not the numbers.
  const slab = await num(page, 'slab');
  before = await picture(page);
  await setSlider(page, 'turn', 120);
  assert.equal(await num(page, 'slab'), slab);
  assert.notEqual(await picture(page), before);
  await finish(page, 'context', errors, context);
});

test('lesson "A gallery of meshes": every method meshes the domain, reports its counts and links to its lesson', async (t) => {
  const { page, errors, context, at } = await open('gallery');
  const expected = {
    grid: 'structured-meshes', front: 'structured-meshes', ruppert: 'ruppert-steps', small: 'small-angles',
    off: 'off-centers', optimized: 'refine-smooth', solid: 'mesh3d-refine', sharp: 'mesh3d-boundary',
  };
  const seen = {};
  const pictures = new Set();
  for (const [method, lesson] of Object.entries(expected)) {
    await select(page, 'method', method);
    const row = {
      vertices: await num(page, 'vertices'), triangles: await stat(page, 'triangles'), tetrahedra: await stat(page, 'tetrahedra'),
      minAngle: await num(page, 'min-angle'), rest: await stat(page, 'min-angle-rest'), unfixed: await stat(page, 'unfixed'),
    };
    seen[method] = row;
    t.diagnostic(`${method}: ${JSON.stringify(row)}`);
    assert.equal(await page.getAttribute('#gallery-link', 'href'), `#${lesson}`);
    assert.ok(row.vertices > 0 && row.minAngle > 0, `${method} made a mesh`);
    pictures.add(await picture(page));
  }
  assert.equal(pictures.size, Object.keys(expected).length, 'every method draws its own picture');
  // 2D counts: structured and refined meshes differ; off-centres use fewer points than circumcentres.
  const counts = new Set(Object.values(seen).map((r) => r.vertices));
  assert.ok(counts.size >= 5, `the methods report different vertex counts: ${[...counts]}`);
  assert.ok(seen.off.vertices <= seen.ruppert.vertices, 'off-centres: no more points than circumcentres');
  assert.equal(seen.grid.minAngle, 45, 'a grid of right isosceles triangles');
  for (const m of ['ruppert', 'off', 'optimized']) {
    assert.ok(Number(seen[m].rest) >= 28, `${m}: every triangle not next to the small input angle meets the bound 28`);
    assert.ok(seen[m].minAngle < 13, `${m}: the V's 12.5 degree input angle stays`);
  }
  assert.ok(Number(seen.small.unfixed) > 0, 'the protected triangles at the V are reported');
  assert.ok(Number(seen.solid.tetrahedra) > 100 && seen.solid.triangles === '-');
  assert.ok(seen.solid.minAngle >= 10, 'the torus after sliver removal: no dihedral angle below 10');
  // The 3D view turns with the pointer.
  await select(page, 'method', 'solid');
  let before = await picture(page);
  await page.mouse.move(...at(450, 300));
  await page.mouse.down();
  await page.mouse.move(...at(520, 330), { steps: 4 });
  await page.mouse.up();
  await frame(page);
  assert.notEqual(await picture(page), before, 'dragging turns the 3D mesh');
  // Back to 2D: the scene is drawn in full over the 3D picture; the angle bound changes the mesh.
  await select(page, 'method', 'off');
  before = await picture(page);
  await setSlider(page, 'min-angle-bound', 33);
  const tighter = await num(page, 'vertices');
  assert.ok(tighter > seen.off.vertices, `a tighter bound, more points: ${tighter} > ${seen.off.vertices}`);
  assert.ok((await num(page, 'min-angle-rest')) >= 33);
  assert.notEqual(await picture(page), before);
  // The link opens the lesson that explains the method.
  await select(page, 'method', 'small');
  await page.click('#gallery-link');
  await page.waitForFunction(() => document.getElementById('lesson-small-angles') !== null);
  await finish(page, 'gallery', errors, context);
});

test('lesson "The proof\'s constants": C_S grows to infinity at 20.7 degrees; the spacing theorem holds below it', async (t) => {
  const { page, errors, context } = await open('ruppert-constants');
  const rows = [];
  for (const alpha of [5, 10, 15, 20]) {
    const before = await picture(page);
    await setSlider(page, 'alpha', alpha);
    const row = {
      alpha, cs: await num(page, 'c-s'), ct: await num(page, 'c-t'), bound: await num(page, 'bound'), measured: await num(page, 'measured'),
      vertices: await num(page, 'vertices'), minAngle: await num(page, 'min-angle'),
    };
    rows.push(row);
    t.diagnostic(JSON.stringify(row));
    assert.ok(Math.abs(row.cs - cs(alpha)) < 0.01, `C_S(${alpha}) = ${row.cs}`);
    assert.ok(row.ct >= 1 && row.cs >= row.ct, 'C_S >= C_T >= 1');
    assert.ok(Math.abs(row.bound - 1 / (cs(alpha) + 1)) < 1e-4);
    // The theorem, measured on the output: no vertex closer to another than lfs / (C_S + 1).
    assert.ok(row.measured >= row.bound, `alpha ${alpha}: closest vertex at ${row.measured} lfs >= ${row.bound}`);
    assert.equal(await stat(page, 'holds'), 'yes');
    assert.ok(row.minAngle >= alpha, 'every angle meets the bound');
    assert.equal(await stat(page, 'complete'), 'yes');
    assert.notEqual(await picture(page), before, 'the marker and the mesh move');
  }
  for (let k = 1; k < rows.length; k++) {
    assert.ok(rows[k].cs > rows[k - 1].cs, 'C_S grows with alpha');
    assert.ok(rows[k].vertices >= rows[k - 1].vertices, 'more vertices for a larger bound');
  }
  assert.ok(rows[3].cs > 70 && rows[3].vertices > rows[1].vertices, `near 20.7 the constant blows up (${rows[3].cs}) and the mesh grows`);
  await setSlider(page, 'alpha', 20.7);
  assert.ok((await num(page, 'c-s')) > 1000, 'just below the limit, C_S is huge');
  // Beyond the proof: no constant, yet the library still ends, every angle above the bound.
  for (const alpha of [25, 33]) {
    await setSlider(page, 'alpha', alpha);
    const row = { alpha, vertices: await num(page, 'vertices'), minAngle: await num(page, 'min-angle'), complete: await stat(page, 'complete') };
    t.diagnostic(JSON.stringify(row));
    assert.equal(await stat(page, 'c-s'), 'none');
    assert.equal(await stat(page, 'holds'), 'no bound');
    assert.equal(row.complete, 'yes', `alpha ${alpha}: the refinement ends beyond the proof's 20.7`);
    assert.ok(row.minAngle >= alpha);
    assert.ok(row.vertices > rows[3].vertices);
  }
  assert.match(await page.textContent('.note'), /proof's, not the algorithm's/);
  // The other domain: the theorem holds there too.
  await select(page, 'domain', 'slotted');
  await setSlider(page, 'alpha', 18);
  assert.ok((await num(page, 'measured')) >= (await num(page, 'bound')));
  assert.equal(await stat(page, 'holds'), 'yes');
  await finish(page, 'ruppert-constants', errors, context);
});

test('lesson "Size optimality": the vertex count follows the integral of 1 / lfs^2 within a bounded ratio', async (t) => {
  const { page, errors, context } = await open('size-optimality');
  for (const family of ['channel', 'domains']) {
    await select(page, 'family', family);
    for (const alpha of [20, 30]) {
      await setSlider(page, 'alpha', alpha);
      const row = {
        family, alpha, integralSpread: await num(page, 'integral-spread'), ratioMin: await num(page, 'ratio-min'),
        ratioMax: await num(page, 'ratio-max'), spread: await num(page, 'ratio-spread'),
      };
      t.diagnostic(JSON.stringify(row));
      assert.ok(row.ratioMin > 0.1, 'N / I bounded below');
      assert.ok(row.spread < 3, `${family} at ${alpha}: N / I stays within a factor 3 (${row.spread}) while I grows ${row.integralSpread} times`);
    }
    assert.ok((await num(page, 'integral-spread')) > 8, 'the family spans a range of integrals');
  }
  // Down the channel family at 15 degrees: narrower channel, larger integral, more vertices; the
  // spacing theorem checked on each mesh.
  await select(page, 'family', 'channel');
  await setSlider(page, 'alpha', 15);
  let last = { vertices: 0, integral: 0 };
  for (const member of [0, 2, 4, 5]) {
    const before = await picture(page);
    await setSlider(page, 'member', member);
    const row = { member, vertices: await num(page, 'vertices'), integral: await num(page, 'integral'), closest: await num(page, 'closest'), bound: await num(page, 'bound') };
    t.diagnostic(JSON.stringify(row));
    assert.ok(row.vertices > last.vertices && row.integral > last.integral, 'a narrower channel: a larger integral, more vertices');
    assert.ok(row.closest >= row.bound, `no two vertices closer than lfs / (C_S + 1): ${row.closest} >= ${row.bound}`);
    assert.equal(await stat(page, 'holds'), 'yes');
    if (member > 0) assert.notEqual(await picture(page), before);
    last = row;
  }
  await finish(page, 'size-optimality', errors, context);
});
