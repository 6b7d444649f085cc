// The 3D view through the packed package: View3d (crustmesh-render's Renderer3d in wasm) draws a
// reconstructed surface; the camera turns, zooms and round-trips; the PNG decodes to the frame;
// bad arguments throw Errors naming them and the view keeps working.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { View3d, cocone, surfaceSamples, palette } from 'crustmesh';
import { decodePng } from './helpers.mjs';

await init();

/** Pixels that differ from the white background. */
function inked(rgba) {
  let n = 0;
  for (let i = 0; i < rgba.length; i += 4) if (rgba[i] !== 255 || rgba[i + 1] !== 255 || rgba[i + 2] !== 255) n++;
  return n;
}

test('a reconstructed sphere fills a centred disc; orbiting a sphere keeps its outline, zooming grows it', () => {
  const samples = surfaceSamples({ kind: 'sphere', radius: 1 }, 1500, 4);
  const surface = cocone(samples);
  const view = new View3d(200, 160);
  view.surface(surface.vertices, surface.triangles, { back: 'hidden' });
  assert.equal(view.fit(), true);
  const frame = view.rgba();
  assert.equal(frame.length, 200 * 160 * 4);
  const area = inked(frame);
  // The fitted camera frames the sphere around the bounding box (radius sqrt 3, plus a margin):
  // the disc's radius is about 80 / (1.1 sqrt 3) = 42 pixels, and no corner is covered.
  const expected = Math.PI * (80 / (1.1 * Math.sqrt(3))) ** 2;
  assert.ok(area > 0.8 * expected && area < 1.3 * expected, `${area} pixels, about ${Math.round(expected)} expected`);
  for (const [x, y] of [[0, 0], [199, 0], [0, 159], [199, 159]]) assert.equal(frame[4 * (y * 200 + x)], 255);
  // The centre pixel is lit (the front faces the camera: outward normals).
  const c = 4 * (80 * 200 + 100);
  assert.ok(frame[c] < 255 && frame[c + 3] === 255);
  const camera = view.camera;
  view.orbit(90, 30);
  const turned = view.rgba();
  assert.notDeepEqual(turned, frame, 'the facets move');
  assert.ok(Math.abs(inked(turned) - area) < 0.05 * area, 'a sphere has the same outline from everywhere');
  view.camera = camera;
  assert.deepEqual(view.rgba(), frame, 'the camera round-trips');
  view.zoom(-400);
  assert.ok(inked(view.rgba()) > area * 1.3, 'zooming in grows the disc');
  view.free();
});

test('back faces show in their own colour on an inside-out surface; points and vectors draw over it', async () => {
  const verts = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
  const outward = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3];
  const inward = outward.map((_, i) => outward[i - (i % 3) + [0, 2, 1][i % 3]]);
  const colour = (tris) => {
    const view = new View3d(120, 120);
    view.surface(verts, tris, { color: palette().accent, back: '#ff0000' });
    view.fit();
    const f = view.rgba();
    view.free();
    let red = 0;
    for (let i = 0; i < f.length; i += 4) if (f[i] > 150 && f[i + 1] < 60 && f[i + 2] < 60) red++;
    return red;
  };
  assert.equal(colour(outward), 0, 'seen from outside: front faces only');
  assert.ok(colour(inward) > 500, 'reversed: the back colour shows');
  const view = new View3d(120, 120);
  const id = view.surface(verts, outward, {});
  view.fit();
  const plain = view.rgba();
  view.points(verts, { color: '#000000', radius: 4 });
  view.vectors(verts, [1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1], 0.3, {});
  const dressed = view.rgba();
  assert.ok(inked(dressed) > inked(plain));
  view.setVisible(id, false);
  assert.ok(inked(view.rgba()) < inked(dressed));
  const png = await decodePng(view.png());
  assert.deepEqual([png.width, png.height], [120, 120]);
  view.free();
});

test('tetrahedra explode apart; bad arguments are Errors naming them; a freed view throws', () => {
  const verts = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1];
  const tets = [0, 1, 2, 3, 1, 2, 3, 4];
  const view = new View3d(160, 120);
  view.tetrahedra(verts, tets, { explode: 0 });
  view.fit();
  const solid = inked(view.rgba());
  view.clear();
  view.tetrahedra(verts, tets, { explode: 0.5 });
  assert.ok(inked(view.rgba()) < solid, 'shrunk tetrahedra cover less');
  assert.throws(() => view.surface([0, 0, 0, 1], [0, 1, 2]), (e) => e instanceof Error && /vertices/.test(e.message));
  assert.throws(() => view.surface(verts, [0, 1, 9]), /triangles: index 2 is vertex 9/);
  assert.throws(() => view.tetrahedra(verts, [0, 1, 2]), /tetrahedra/);
  assert.throws(() => view.points([0, 0, Number.NaN, 1, 1], {}), /coords/);
  assert.throws(() => (view.camera = { target: [0, 0, 0], yaw: 0, pitch: 0, distance: -1, fov: 1, orthoSize: 1 }), /camera/);
  assert.throws(() => new View3d(-1, 10), /width/);
  const zero = new View3d(0, 10);
  assert.throws(() => zero.rgba(), /width: 0 pixels/);
  zero.free();
  assert.ok(view.rgba().length > 0, 'the view still works after the errors');
  view.free();
  assert.throws(() => view.rgba(), /used after free/);
});
