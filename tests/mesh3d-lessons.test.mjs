// The 3D meshing lessons in a real browser: each lesson's main control changes the numbers it
// reports, consistently with what it illustrates (a smaller volume bound adds points on the edges
// and faces; a smaller radius-edge bound gives more tetrahedra and meets it; the clipping plane
// changes what is drawn; ODT and sliver perturbation remove slivers, and the red tetrahedra are
// exactly the package's slivers); the canvas changes; no console errors. Timings are logged.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, frame, num, stat, picture, setSlider, finish } from './lesson-harness.mjs';

const select = async (page, id, value) => {
  await page.selectOption(`#${id}`, value);
  await frame(page);
};

/** The two numbers of a stat shown as "a / b". */
const pair = async (page, name) => (await stat(page, name)).split('/').map((s) => Number(s.trim()));

test('lesson "3D constraints and encroachment": a smaller volume bound splits more subsegments and subfaces', async (t) => {
  const { page, errors, context } = await open('mesh3d-boundary');
  assert.match(await page.textContent('.idea'), /diametral sphere/);
  assert.equal(await stat(page, 'complete'), 'yes');
  const before = {
    edge: await num(page, 'edge-points'), face: await num(page, 'face-points'), tets: await num(page, 'tetrahedra'),
    subsegments: await num(page, 'subsegments'), subfaces: await num(page, 'subfaces'), ms: await num(page, 'mesh-ms'),
  };
  t.diagnostic(`cube, volume / 10^2.5: ${JSON.stringify(before)}`);
  assert.ok(before.edge > 0 && before.face > 0, 'the cube needs Steiner points on its edges and faces');
  // The page's own classification of the Steiner points (what it draws) agrees with the report.
  assert.deepEqual(await pair(page, 'drawn-edge-points'), [before.edge, before.face]);
  // The cube's 12 edges, each split into subsegments at its edge points.
  assert.equal(before.subsegments, 12 + before.edge);
  const shown = await picture(page);
  await setSlider(page, 'volume', 3);
  const after = { edge: await num(page, 'edge-points'), face: await num(page, 'face-points'), tets: await num(page, 'tetrahedra'), ms: await num(page, 'mesh-ms') };
  t.diagnostic(`cube, volume / 10^3: ${JSON.stringify(after)}`);
  assert.ok(after.tets > before.tets, `more tetrahedra: ${after.tets} > ${before.tets}`);
  assert.ok(after.edge + after.face > before.edge + before.face, 'more boundary points');
  assert.deepEqual(await pair(page, 'drawn-edge-points'), [after.edge, after.face]);
  assert.notEqual(await picture(page), shown, 'the picture changes');
  // No volume bound: the cube's six face diagonals are flat edges; their Delaunay recovery puts one
  // point on each face, none on the edges.
  await setSlider(page, 'volume', 0);
  assert.deepEqual([await num(page, 'edge-points'), await num(page, 'face-points')], [0, 6]);
  let now = await picture(page);
  await page.check('#equators');
  await frame(page);
  assert.notEqual(await picture(page), now, 'the equatorial spheres drawn');
  // The sharp wedge: still recovered.
  await setSlider(page, 'volume', 2.5);
  now = await picture(page);
  await select(page, 'shape', 'wedge');
  assert.equal(await stat(page, 'complete'), 'yes');
  assert.ok((await num(page, 'edge-points')) > 0);
  assert.deepEqual(await pair(page, 'drawn-edge-points'), [await num(page, 'edge-points'), await num(page, 'face-points')]);
  assert.notEqual(await picture(page), now);
  await finish(page, 'mesh3d-boundary', errors, context);
});

test('lesson "Refinement in 3D": a smaller radius-edge bound, more tetrahedra, each within it; the clipping plane moves', async (t) => {
  const { page, errors, context } = await open('mesh3d-refine');
  const at2 = { tets: await num(page, 'tetrahedra'), ratio: await num(page, 'max-radius-edge'), ms: await num(page, 'mesh-ms') };
  t.diagnostic(`torus, B = 2: ${JSON.stringify(at2)}`);
  assert.equal(await stat(page, 'complete'), 'yes');
  assert.ok(at2.ratio <= 2, `max radius-edge ${at2.ratio} <= 2`);
  const shown = await picture(page);
  await setSlider(page, 'radius-edge', 1.6);
  const at16 = { tets: await num(page, 'tetrahedra'), ratio: await num(page, 'max-radius-edge'), ms: await num(page, 'mesh-ms') };
  t.diagnostic(`torus, B = 1.6: ${JSON.stringify(at16)}`);
  assert.equal(await stat(page, 'complete'), 'yes');
  assert.ok(at16.tets > at2.tets, `more tetrahedra: ${at16.tets} > ${at2.tets}`);
  assert.ok(at16.ratio <= 1.6, `max radius-edge ${at16.ratio} <= 1.6`);
  assert.notEqual(await picture(page), shown);
  await setSlider(page, 'radius-edge', 3);
  assert.ok((await num(page, 'tetrahedra')) < at2.tets, 'a looser bound, fewer tetrahedra');
  // The clipping plane: more of the mesh on its near side as it moves.
  await setSlider(page, 'clip', 0.3);
  const [near30] = await pair(page, 'shown');
  const clipped = await picture(page);
  await setSlider(page, 'clip', 0.8);
  const [near80, cut80] = await pair(page, 'shown');
  assert.ok(near80 > near30 && cut80 > 0, `near side ${near30} -> ${near80}, cut ${cut80}`);
  assert.notEqual(await picture(page), clipped, 'the plane moves');
  await setSlider(page, 'clip', 1);
  assert.deepEqual(await pair(page, 'shown'), [await num(page, 'tetrahedra'), 0]);
  // Another domain, a volume bound.
  await select(page, 'shape', 'cube');
  assert.equal(await page.inputValue('#volume'), '2.5', 'the cube starts with a volume bound');
  await setSlider(page, 'volume', 0);
  const cube = await num(page, 'tetrahedra');
  await setSlider(page, 'volume', 2.5);
  assert.ok((await num(page, 'tetrahedra')) > cube, `a volume bound refines the cube: ${await num(page, 'tetrahedra')} > ${cube}`);
  assert.ok((await num(page, 'max-radius-edge')) <= 3);
  await finish(page, 'mesh3d-refine', errors, context);
});

test('lesson "Slivers after refinement": DR >= ODT >= perturbation slivers, exudation never lowers the smallest angle; the red ones are the report\'s slivers', async (t) => {
  const { page, errors, context } = await open('mesh3d-slivers');
  const counts = [await num(page, 'slivers-dr'), await num(page, 'slivers-odt'), await num(page, 'slivers-perturbation'), await num(page, 'slivers-exudation')];
  const stageMin = (await stat(page, 'min-dr')).split(' / ').map(Number);
  t.diagnostic(`torus slivers < 15 deg, DR / ODT / perturbation / exudation: ${counts.join(' / ')}; smallest dihedral ${stageMin.join(' / ')}`);
  assert.ok(counts[0] > 0, 'Delaunay refinement leaves slivers');
  assert.ok(counts[0] >= counts[1] && counts[1] >= counts[2], `${counts.join(' >= ')}`);
  assert.ok(counts[2] < counts[0], 'sliver removal removes some');
  assert.equal(stageMin.length, 4);
  for (let k = 1; k < 4; k++) assert.ok(stageMin[k] >= stageMin[k - 1], `stage ${k} lowers the smallest angle: ${stageMin.join(' / ')}`);
  const pictures = {};
  const minDihedral = {};
  const stages = ['dr', 'odt', 'perturbation', 'exudation', 'exudation-only'];
  for (const [k, stage] of stages.entries()) {
    await select(page, 'stage', stage);
    const red = await num(page, 'slivers');
    t.diagnostic(`${stage}: ${red} red of ${await num(page, 'tetrahedra')}, smallest dihedral ${await num(page, 'min-dihedral')}, ${await num(page, 'weighted')} weighted vertices, mesh3d ${await num(page, 'mesh-ms')} ms`);
    if (k < 4) assert.equal(red, counts[k], `${stage}: the red tetrahedra are the stage's slivers`);
    assert.equal(red, await num(page, 'reported-slivers'));
    minDihedral[stage] = await num(page, 'min-dihedral');
    if (red > 0) assert.ok(minDihedral[stage] < 15); else assert.ok(minDihedral[stage] >= 15);
    // Exudation alone finds weights that help; after perturbation it may find none.
    if (stage === 'exudation-only') assert.ok((await num(page, 'weighted')) > 0, `${stage}: some vertices weighted`);
    else if (stage !== 'exudation') assert.equal(await num(page, 'weighted'), 0, `${stage}: no weights`);
    pictures[stage] = await picture(page);
  }
  assert.ok(minDihedral.perturbation > minDihedral.dr, 'the smallest dihedral angle grows');
  assert.ok(minDihedral['exudation-only'] > minDihedral.dr, 'exudation alone raises it too');
  assert.equal(new Set([pictures.dr, pictures.odt, pictures.perturbation, pictures['exudation-only']]).size, 4, 'each stage draws another mesh');
  // The sliver angle: a looser one counts more.
  await select(page, 'stage', 'dr');
  const red15 = await num(page, 'slivers');
  let now = await picture(page);
  await setSlider(page, 'sliver-angle', 25);
  assert.ok((await num(page, 'slivers')) > red15, 'more red under 25 degrees');
  assert.notEqual(await picture(page), now, 'more red drawn');
  now = await picture(page);
  await page.check('#only-slivers');
  await frame(page);
  assert.notEqual(await picture(page), now);
  await setSlider(page, 'sliver-angle', 15);
  // Another domain.
  await select(page, 'shape', 'cube');
  const cube = [await num(page, 'slivers-dr'), await num(page, 'slivers-odt'), await num(page, 'slivers-perturbation'), await num(page, 'slivers-exudation')];
  t.diagnostic(`cube: ${cube.join(' / ')}`);
  assert.ok(cube[0] >= cube[1] && cube[1] >= cube[2]);
  assert.equal(await num(page, 'slivers'), cube[0]);
  await finish(page, 'mesh3d-slivers', errors, context);
});
