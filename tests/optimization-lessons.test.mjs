// The mesh-optimisation and structured-mesh lessons in a real browser: each one's main interactions
// change the numbers the page reports and the canvas, consistently with the statements they
// illustrate; no console errors.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, frame, stat, num, picture, setSlider, finish } from './lesson-harness.mjs';

const clickAndDraw = async (page, selector) => {
  await page.click(selector);
  await frame(page);
};
const select = async (page, id, value) => {
  await page.selectOption(`#${id}`, value);
  await frame(page);
};

test('lesson "Structured meshes": each kind its own mesh and quality; the front advances triangle by triangle', async () => {
  const { page, errors, context } = await open('structured-meshes');
  // The advancing front on the disk, replayed: each step one triangle, the front drawn.
  assert.equal(await page.inputValue('#kind'), 'advancingFront');
  const triangles = await num(page, 'triangles');
  assert.ok(triangles > 50);
  assert.equal(await num(page, 'front-step'), triangles, 'the whole mesh first');
  assert.equal(await num(page, 'front-edges'), 0, 'no front left at the end');
  const whole = await picture(page);
  await clickAndDraw(page, '#step');
  assert.equal(await num(page, 'front-step'), 1);
  const boundary = await num(page, 'front-edges');
  assert.ok(boundary > 10, 'the front starts as the boundary');
  assert.match(await page.textContent('.note'), /^Step 1: /);
  const first = await picture(page);
  assert.notEqual(first, whole);
  for (let k = 0; k < 4; k++) await page.click('#step');
  await frame(page);
  assert.equal(await num(page, 'front-step'), 5);
  assert.notEqual(await picture(page), first, 'the front moved');
  await page.click('#play');
  await page.waitForFunction(() => Number(document.getElementById('stat-front-step').textContent) >= 40);
  await page.click('#play');
  await frame(page);
  const paused = await num(page, 'front-step');
  assert.ok(paused >= 40 && paused < triangles);
  await frame(page);
  assert.equal(await num(page, 'front-step'), paused, 'paused');
  await clickAndDraw(page, '#finish');
  assert.equal(await num(page, 'front-step'), triangles);
  assert.equal(await num(page, 'front-edges'), 0);
  assert.equal(await picture(page), whole, 'the end of the replay is the mesh');
  // Every kind: another mesh, another picture, its own quality.
  const seen = { advancingFront: { triangles, min: await num(page, 'min-angle'), max: await num(page, 'max-angle') } };
  let previous = whole;
  for (const kind of ['grid', 'deformed', 'quadtree', 'ruppert']) {
    await select(page, 'kind', kind);
    const q = { triangles: await num(page, 'triangles'), min: await num(page, 'min-angle'), max: await num(page, 'max-angle') };
    assert.ok(q.triangles > 50, `${kind}: ${q.triangles} triangles`);
    const now = await picture(page);
    assert.notEqual(now, previous, `${kind}: the picture changed`);
    previous = now;
    seen[kind] = q;
    assert.ok(await page.isDisabled('#step'), 'the replay is for the advancing front only');
  }
  const counts = new Set(Object.values(seen).map((q) => q.triangles));
  assert.equal(counts.size, 5, `five kinds, five triangle counts: ${JSON.stringify(seen)}`);
  assert.deepEqual([seen.grid.min, seen.grid.max], [45, 90], 'a grid is all right isosceles triangles');
  assert.ok(seen.ruppert.min >= 25, 'refinement meets its bound');
  assert.ok(seen.deformed.min < seen.ruppert.min, 'the deformed grid squeezes the cells of a disk');
  // The quadtree's cells overlay the mesh; the size slider grades it.
  await select(page, 'kind', 'quadtree');
  const coarse = await num(page, 'triangles');
  const withCells = await picture(page);
  await page.uncheck('#cells');
  await frame(page);
  assert.notEqual(await picture(page), withCells, 'the cells are drawn');
  await setSlider(page, 'size', 20);
  assert.ok((await num(page, 'triangles')) > coarse, 'a smaller size, more triangles');
  // Shapes: a hole or a re-entrant corner is beyond the deformed grid (the library says why); the
  // other kinds mesh them.
  await select(page, 'shape', 'holed');
  assert.ok((await num(page, 'triangles')) > 50);
  await select(page, 'kind', 'deformed');
  assert.equal(await num(page, 'triangles'), 0);
  assert.match(await page.textContent('.note'), /^No mesh: .*(hole|ring)/);
  await select(page, 'shape', 'L');
  assert.equal(await num(page, 'triangles'), 0);
  assert.match(await page.textContent('.note'), /^No mesh: .*quadrilateral/);
  await select(page, 'kind', 'advancingFront');
  assert.ok((await num(page, 'triangles')) > 50);
  assert.ok(!(await page.isDisabled('#step')));
  await select(page, 'shape', 'blob');
  assert.ok((await num(page, 'triangles')) > 50);
  await finish(page, 'structured-meshes', errors, context);
});

test('lesson "Lloyd\'s iteration": each step lowers the CVT energy; the largest angle never grows', async () => {
  const { page, errors, context } = await open('lloyd-iterations');
  assert.equal(await num(page, 'iteration'), 0);
  const start = { energy: await num(page, 'energy'), max: await num(page, 'max-angle'), min: await num(page, 'min-angle'), picture: await picture(page) };
  assert.equal(await num(page, 'energy-ratio'), 1);
  let energy = start.energy;
  for (let k = 1; k <= 5; k++) {
    await clickAndDraw(page, '#step');
    assert.equal(await num(page, 'iteration'), k);
    const e = await num(page, 'energy');
    assert.ok(e <= energy, `step ${k}: the energy rose, ${energy} -> ${e}`);
    energy = e;
  }
  assert.ok(energy < start.energy, `5 steps lowered the energy: ${start.energy} -> ${energy}`);
  assert.ok((await num(page, 'energy-ratio')) < 1);
  assert.ok((await num(page, 'max-angle')) <= start.max, 'the largest angle did not grow');
  assert.ok((await num(page, 'min-angle')) >= start.min, 'the smallest angle did not drop');
  assert.notEqual(await picture(page), start.picture, 'the vertices, cells and arrows moved');
  assert.match(await page.textContent('.note'), /^Step 5: /);
  // Play runs steps by itself; pause stops it.
  await page.click('#play');
  await page.waitForFunction(() => Number(document.getElementById('stat-iteration').textContent) >= 8);
  await page.click('#play');
  await frame(page);
  const paused = await num(page, 'iteration');
  await frame(page);
  assert.equal(await num(page, 'iteration'), paused, 'paused');
  assert.ok((await num(page, 'energy')) <= energy);
  // Another domain, sliding boundary vertices: a new start, and the energy falls there too.
  await select(page, 'domain', 'annulus');
  await select(page, 'boundary', 'slide');
  assert.equal(await num(page, 'iteration'), 0);
  const annulus = await num(page, 'energy');
  assert.notEqual(annulus, start.energy);
  for (let k = 0; k < 3; k++) await page.click('#step');
  await frame(page);
  assert.ok((await num(page, 'energy')) < annulus);
  await clickAndDraw(page, '#restart');
  assert.equal(await num(page, 'iteration'), 0);
  assert.equal(await num(page, 'energy'), annulus, 'restart: the same random points');
  await clickAndDraw(page, '#reseed');
  assert.notEqual(await num(page, 'energy'), annulus, 'other random points');
  // From a refined mesh (already good): the energy still falls, the angle range does not widen.
  await select(page, 'start', 'refined');
  const refined = { energy: await num(page, 'energy'), max: await num(page, 'max-angle'), min: await num(page, 'min-angle') };
  for (let k = 0; k < 5; k++) await page.click('#step');
  await frame(page);
  assert.equal(await num(page, 'iteration'), 5);
  assert.ok((await num(page, 'energy')) < refined.energy);
  assert.ok((await num(page, 'max-angle')) <= refined.max && (await num(page, 'min-angle')) >= refined.min);
  await finish(page, 'lloyd-iterations', errors, context);
});

test('lesson "Refinement, then smoothing": Lloyd and ODT lower the largest angle of the refined mesh, keep its smallest', async () => {
  const { page, errors, context } = await open('smoothing-compare');
  const read = async () => {
    const out = {};
    for (const n of ['dr', 'lloyd', 'odt']) out[n] = { min: await num(page, `min-${n}`), max: await num(page, `max-${n}`), obtuse: await num(page, `obtuse-${n}`), spread: await num(page, `spread-${n}`) };
    return out;
  };
  for (const [domain, bound, iterations] of [['plate', 25, 30], ['rectangle', 20, 30], ['lake', 30, 30]]) {
    await select(page, 'domain', domain);
    await setSlider(page, 'min-angle', bound);
    await setSlider(page, 'iterations', iterations);
    const q = await read();
    const where = `${domain} at ${bound} degrees, ${iterations} iterations: ${JSON.stringify(q)}`;
    assert.ok(q.dr.min >= bound, where);
    assert.ok(q.lloyd.max < q.dr.max && q.odt.max < q.dr.max, `smoothing lowers the largest angle: ${where}`);
    assert.ok(q.lloyd.min >= q.dr.min && q.odt.min >= q.dr.min, `and keeps the smallest: ${where}`);
    assert.ok(q.lloyd.obtuse < q.dr.obtuse && q.odt.obtuse < q.dr.obtuse, `fewer obtuse angles: ${where}`);
    assert.ok(q.lloyd.spread < q.dr.spread && q.odt.spread < q.dr.spread, `angles closer to 60: ${where}`);
  }
  // No smoothing iterations: the three meshes are the same.
  const before = await picture(page);
  await setSlider(page, 'iterations', 0);
  const q = await read();
  assert.equal(q.lloyd.max, q.dr.max);
  assert.equal(q.odt.max, q.dr.max);
  assert.notEqual(await picture(page), before);
  await finish(page, 'smoothing-compare', errors, context);
});

test('lesson "Refine, smooth, repeat": the phases alternate, every refinement ends at the bound, the histogram follows', async () => {
  const { page, errors, context } = await open('refine-smooth');
  for (const [domain, smoother, bound, repairs] of [['plate', 'lloyd', 28, true], ['annulus', 'odt', 25, true], ['lake', 'lloyd', 30, false]]) {
    await select(page, 'domain', domain);
    await select(page, 'smoother', smoother);
    await setSlider(page, 'min-angle', bound);
    const phases = await num(page, 'phases');
    assert.ok(phases >= 3, `${domain}, ${smoother}: ${phases} phases`);
    assert.equal(await num(page, 'phase'), 0);
    assert.equal(await stat(page, 'kind'), 'refine');
    assert.ok((await num(page, 'min-angle')) >= bound);
    const kinds = [];
    const dips = [];
    const start = await num(page, 'vertices');
    let previous = await picture(page);
    let changed = 0;
    for (let k = 0; k < phases; k++) {
      await setSlider(page, 'phase', k);
      assert.equal(await num(page, 'phase'), k);
      const kind = await stat(page, 'kind');
      kinds.push(kind);
      if (kind === 'refine') assert.ok((await num(page, 'min-angle')) >= bound, `${domain}, ${smoother}: phase ${k} refined to ${bound}`);
      else if ((await num(page, 'min-angle')) < bound) dips.push(k);
      const now = await picture(page);
      if (now !== previous) changed++;
      previous = now;
    }
    assert.equal(kinds.at(-1), 'refine', 'the last phase is a refinement');
    assert.ok(kinds.includes('smooth'), `smoothing phases: ${kinds}`);
    assert.ok(changed >= 2, 'the histogram changes from phase to phase');
    assert.equal(await num(page, 'vertices'), await num(page, 'final-vertices'), 'the last phase is the final mesh');
    if (repairs) {
      // Smoothing broke the bound somewhere, and a later refinement added points to repair it.
      assert.ok(dips.length > 0, `${domain}, ${smoother}: a smoothing step went below ${bound}`);
      assert.ok((await num(page, 'final-vertices')) > start, 'the repairs added vertices');
    }
  }
  // Run, then play through every phase by itself.
  await page.click('#run');
  await page.waitForFunction(() => document.getElementById('play').textContent === 'play'
    && Number(document.getElementById('stat-phase').textContent) === Number(document.getElementById('stat-phases').textContent) - 1);
  assert.equal(await stat(page, 'kind'), 'refine');
  assert.ok((await num(page, 'min-angle')) >= 30);
  await finish(page, 'refine-smooth', errors, context);
});

test('lesson "Poisson on the mesh": a bad mesh gives a much larger error; refining a good one lowers it', async () => {
  const { page, errors, context } = await open('poisson-quality');
  const read = async () => ({
    vertices: await num(page, 'vertices'),
    l2: await num(page, 'l2-error'),
    max: await num(page, 'max-error'),
    maxAngle: await num(page, 'max-angle'),
    condition: await num(page, 'condition'),
  });
  await select(page, 'mesh', 'good');
  await setSlider(page, 'fineness', 5);
  const good = await read();
  const goodPicture = await picture(page);
  await select(page, 'mesh', 'bad');
  const bad = await read();
  assert.notEqual(await picture(page), goodPicture);
  assert.ok(bad.vertices > 0.7 * good.vertices && bad.vertices < 1.3 * good.vertices, `similar vertex counts: ${good.vertices}, ${bad.vertices}`);
  assert.ok(good.maxAngle < 130 && bad.maxAngle > 160, `angles: good ${good.maxAngle}, bad ${bad.maxAngle}`);
  assert.ok(bad.l2 > 5 * good.l2, `L2 error: good ${good.l2}, bad ${bad.l2}`);
  assert.ok(bad.max > 5 * good.max, `max error: good ${good.max}, bad ${bad.max}`);
  assert.ok(good.condition > 1 && bad.condition > 1);
  // Refining the good mesh: more vertices, a smaller error (about h^2), a larger condition number.
  await select(page, 'mesh', 'good');
  let previous = null;
  for (const level of [2, 4, 6, 8]) {
    await setSlider(page, 'fineness', level);
    const q = await read();
    if (previous) {
      assert.ok(q.vertices > previous.vertices, `level ${level}: more vertices`);
      assert.ok(q.l2 < previous.l2, `level ${level}: the L2 error fell, ${previous.l2} -> ${q.l2}`);
      assert.ok(q.max < previous.max, `level ${level}: the max error fell`);
      assert.ok(q.condition > previous.condition, `level ${level}: the condition grew`);
    }
    previous = q;
  }
  const edges = await picture(page);
  await page.uncheck('#edges');
  await frame(page);
  assert.notEqual(await picture(page), edges);
  await finish(page, 'poisson-quality', errors, context);
});
