// 3D through the packed package: the Delaunay tetrahedralization (checked exactly here with BigInt
// arithmetic: orientation, neighbour symmetry, the empty-sphere property across every interior
// face, a closed outward hull), poles as normal estimates, the 3D crust and the cocone on sphere
// and torus samples (closed manifolds of the right genus through every sample, enclosing the right
// volume), the stages, the surface files, and bad input.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { delaunay3d, poles, crust3d, cocone, surfaceSamples, readSurface, writeSurface, triangulate } from 'crustmesh';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { exact, repoRoot } from './helpers.mjs';

await init();

/** mulberry32: deterministic random numbers in [0, 1). */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const sign = (v) => (v > 0n ? 1 : v < 0n ? -1 : 0);
const P = (coords, i) => [exact(coords[3 * i]), exact(coords[3 * i + 1]), exact(coords[3 * i + 2])];
const sub = (u, v) => [u[0] - v[0], u[1] - v[1], u[2] - v[2]];
const det3 = (u, v, w) => u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);

/** Exact sign of (b - a) . ((c - a) x (d - a)): +1 when d is on the right-hand normal's side of a, b, c. */
function orient3dSign(a, b, c, d) {
  return sign(det3(sub(b, a), sub(c, a), sub(d, a)));
}

/** Exact: +1 when e is strictly inside the sphere of the positive tetrahedron a, b, c, d. */
function inSphereSign(a, b, c, d, e) {
  const rows = [a, b, c, d].map((p) => {
    const q = sub(p, e);
    return [q[0], q[1], q[2], q[0] * q[0] + q[1] * q[1] + q[2] * q[2]];
  });
  // Laplace expansion along the lifted column. For a positive tetrahedron this determinant is
  // negative when e is inside (e.g. the unit corner tetrahedron and e = (0.1, 0.1, 0.1)).
  let D = 0n;
  for (let r = 0; r < 4; r++) {
    const minor = rows.filter((_, k) => k !== r).map((row) => row.slice(0, 3));
    const cof = det3(minor[0], minor[1], minor[2]);
    D += ((r + 3) % 2 === 0 ? 1n : -1n) * rows[r][3] * cof;
  }
  return -sign(D);
}

/** Each directed edge used once, each undirected edge twice, V - E + F; also the vertices used. */
function closedSurface(triangles) {
  const directed = new Set();
  for (let k = 0; k < triangles.length; k += 3) {
    const t = [triangles[k], triangles[k + 1], triangles[k + 2]];
    for (let j = 0; j < 3; j++) {
      const key = `${t[j]},${t[(j + 1) % 3]}`;
      if (directed.has(key)) return { ok: false, why: `directed edge ${key} used twice` };
      directed.add(key);
    }
  }
  for (const key of directed) {
    const [a, b] = key.split(',');
    if (!directed.has(`${b},${a}`)) return { ok: false, why: `edge ${key} has one triangle` };
  }
  const vertices = new Set(triangles);
  return { ok: true, euler: vertices.size - directed.size / 2 + triangles.length / 3, vertices };
}

/** The signed volume enclosed by an oriented surface (divergence theorem). */
function signedVolume(v, t) {
  let s = 0;
  for (let k = 0; k < t.length; k += 3) {
    const [a, b, c] = [t[k], t[k + 1], t[k + 2]].map((i) => [v[3 * i], v[3 * i + 1], v[3 * i + 2]]);
    s += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return s / 6;
}

const triangleKeys = (t) => {
  const out = new Set();
  for (let k = 0; k < t.length; k += 3) out.add([t[k], t[k + 1], t[k + 2]].sort((x, y) => x - y).join(','));
  return out;
};

for (const [name, n, seed, spread] of [['cube', 300, 1, 1], ['flat slab', 250, 2, 1e-3], ['large offset', 200, 3, 1]]) {
  test(`delaunay3d on ${n} random points (${name}): positive tetrahedra, symmetric neighbours, empty spheres, a closed outward hull (exact)`, () => {
    const rnd = random(seed);
    const coords = new Float64Array(3 * n);
    for (let i = 0; i < n; i++) {
      coords[3 * i] = rnd() + (name === 'large offset' ? 1e6 : 0);
      coords[3 * i + 1] = rnd();
      coords[3 * i + 2] = spread * rnd();
    }
    const copy = coords.slice();
    const m = delaunay3d(coords);
    assert.deepEqual(coords, copy, 'the input was modified');
    assert.deepEqual(m.vertices, coords, 'vertices: a copy of the input');
    assert.notEqual(m.vertices, coords);
    const T = m.tetrahedra.length / 4;
    assert.ok(T > n, `${T} tetrahedra`);
    assert.equal(m.neighbors.length, 4 * T);
    assert.equal(m.circumcenters.length, 3 * T);
    const pts = Array.from({ length: n }, (_, i) => P(coords, i));
    const tet = (t) => [0, 1, 2, 3].map((k) => m.tetrahedra[4 * t + k]);
    const used = new Set();
    for (let t = 0; t < T; t++) {
      const [a, b, c, d] = tet(t);
      [a, b, c, d].forEach((v) => used.add(v));
      assert.equal(orient3dSign(pts[a], pts[b], pts[c], pts[d]), 1, `tetrahedron ${t} is not positive`);
      for (let k = 0; k < 4; k++) {
        const u = m.neighbors[4 * t + k];
        if (u === -1) continue;
        const back = [0, 1, 2, 3].filter((j) => m.neighbors[4 * u + j] === t);
        assert.equal(back.length, 1, `tetrahedron ${u} does not have ${t} as a neighbour once`);
        const face = tet(t).filter((_, j) => j !== k).sort((x, y) => x - y);
        const other = tet(u).filter((_, j) => j !== back[0]).sort((x, y) => x - y);
        assert.deepEqual(face, other, `tetrahedra ${t} and ${u} do not share the face`);
        if (t < u) {
          const opposite = tet(u)[back[0]];
          assert.notEqual(inSphereSign(pts[a], pts[b], pts[c], pts[d], pts[opposite]), 1, `vertex ${opposite} is inside the sphere of tetrahedron ${t}`);
        }
      }
    }
    assert.equal(used.size, n, 'every (distinct, random) point is a vertex');
    // The circumcentres are equidistant from their tetrahedron's vertices (floating point).
    for (let t = 0; t < T; t += 7) {
      const c = [0, 1, 2].map((k) => m.circumcenters[3 * t + k]);
      const r = tet(t).map((v) => Math.hypot(coords[3 * v] - c[0], coords[3 * v + 1] - c[1], coords[3 * v + 2] - c[2]));
      assert.ok(Math.max(...r) - Math.min(...r) <= 1e-6 * Math.max(...r), `circumcentre ${t}`);
    }
    // The hull: closed, a sphere (V - E + F = 2), every face outward (the centroid behind it).
    const hull = closedSurface(m.hull);
    assert.ok(hull.ok, hull.why);
    assert.equal(hull.euler, 2);
    assert.equal(m.hull.length / 3, m.neighbors.filter((v) => v === -1).length);
    const centroid = [0, 1, 2].map((k) => coords.filter((_, i) => i % 3 === k).reduce((s, v) => s + v, 0) / n);
    const g = centroid.map(exact);
    for (let k = 0; k < m.hull.length; k += 3) {
      const [a, b, c] = [m.hull[k], m.hull[k + 1], m.hull[k + 2]];
      assert.equal(orient3dSign(pts[a], pts[b], pts[c], g), -1, `hull triangle ${k / 3} faces inward`);
    }
  });
}

test('delaunay3d: degenerate input gives no tetrahedra, not an error; cospherical points are decided', () => {
  assert.equal(delaunay3d([]).tetrahedra.length, 0);
  assert.equal(delaunay3d([0, 0, 0, 1, 0, 0, 0, 1, 0]).tetrahedra.length, 0);
  assert.equal(delaunay3d([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 3, 0]).tetrahedra.length, 0, 'coplanar');
  const cube = [];
  for (let i = 0; i < 8; i++) cube.push(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const m = delaunay3d(cube);
  assert.equal(m.hull.length / 3, 12, 'two triangles per square face');
  const hull = closedSurface(m.hull);
  assert.ok(hull.ok && hull.euler === 2);
  // Duplicates merged: the second copy is in no tetrahedron.
  const dup = delaunay3d([...cube, 1, 1, 1]);
  assert.ok(!dup.tetrahedra.includes(8));
});

test('poles on sphere samples: normals within 10 degrees of the radial direction (either sign) for most samples; the pole set', () => {
  const s = surfaceSamples({ kind: 'sphere', radius: 2 }, 1000, 5);
  const p = poles(s);
  const n = s.length / 3;
  for (const a of [p.positive, p.negative, p.normals]) assert.equal(a.length, 3 * n);
  assert.equal(p.atInfinity.length, n);
  assert.ok(p.atInfinity.every((v) => v === 0 || v === 1));
  let good = 0;
  for (let i = 0; i < n; i++) {
    const r = Math.hypot(s[3 * i], s[3 * i + 1], s[3 * i + 2]);
    const len = Math.hypot(p.normals[3 * i], p.normals[3 * i + 1], p.normals[3 * i + 2]);
    assert.ok(Math.abs(len - 1) < 1e-9, `normal ${i} is not a unit vector`);
    const cos = Math.abs((s[3 * i] * p.normals[3 * i] + s[3 * i + 1] * p.normals[3 * i + 1] + s[3 * i + 2] * p.normals[3 * i + 2]) / r);
    if (cos >= Math.cos((10 * Math.PI) / 180)) good++;
  }
  assert.ok(good >= 0.95 * n, `${good} of ${n} normals within 10 degrees`);
  // The pole set: finite points, most of them near the centre (the sphere's medial axis).
  assert.equal(p.poleSet.length % 3, 0);
  assert.ok(p.poleSet.length > 0 && p.poleSet.every(Number.isFinite));
  let near = 0;
  for (let k = 0; k < p.poleSet.length; k += 3) if (Math.hypot(p.poleSet[k], p.poleSet[k + 1], p.poleSet[k + 2]) < 1) near++;
  assert.ok(near >= 0.5 * (p.poleSet.length / 3), `${near} of ${p.poleSet.length / 3} poles near the centre`);
});

test('surfaceSamples: on the surface, about n of them, deterministic by seed', () => {
  const cases = [
    [{ kind: 'sphere', radius: 1.5 }, (x, y, z) => Math.hypot(x, y, z) - 1.5],
    [{ kind: 'ellipsoid', a: 2, b: 1, c: 0.5 }, (x, y, z) => Math.hypot(x / 2, y, z / 0.5) - 1],
    [{ kind: 'torus', major: 1, minor: 0.3 }, (x, y, z) => Math.hypot(Math.hypot(x, y) - 1, z) - 0.3],
  ];
  for (const [shape, f] of cases) {
    const s = surfaceSamples(shape, 800, 9);
    const n = s.length / 3;
    assert.ok(n > 700 && n < 900, `${shape.kind}: ${n} samples`);
    for (let i = 0; i < n; i++) assert.ok(Math.abs(f(s[3 * i], s[3 * i + 1], s[3 * i + 2])) < 1e-9, `${shape.kind}: sample ${i} off the surface`);
    assert.deepEqual(surfaceSamples(shape, 800, 9), s, 'same seed, same samples');
    assert.notDeepEqual(surfaceSamples(shape, 800, 10), s, 'another seed, other samples');
  }
  assert.deepEqual(surfaceSamples({ kind: 'sphere', radius: 1 }, 200), surfaceSamples({ kind: 'sphere', radius: 1 }, 200, 0), 'seed 0 by default');
  assert.equal(surfaceSamples({ kind: 'sphere', radius: 1 }, 0).length, 0);
});

const SHAPES = [
  ['sphere', { kind: 'sphere', radius: 1 }, 1500, 0, (4 / 3) * Math.PI],
  ['torus', { kind: 'torus', major: 1, minor: 0.4 }, 3000, 1, 2 * Math.PI * Math.PI * 1 * 0.4 * 0.4],
];
const METHODS = [['crust3d', crust3d], ['cocone', cocone]];

for (const [sname, shape, n, genus, volume] of SHAPES) {
  const samples = surfaceSamples(shape, n, 11);
  for (const [mname, method] of METHODS) {
    test(`${mname} on ${samples.length / 3} samples of a ${sname}: a closed oriented manifold of genus ${genus} through every sample, outward, enclosing the volume`, (t) => {
      const plain = Array.from(samples);
      const copy = samples.slice();
      const start = performance.now();
      const r = method(samples);
      t.diagnostic(`${mname}: ${(performance.now() - start).toFixed(0)} ms`);
      assert.deepEqual(samples, copy, 'the input was modified');
      assert.deepEqual(r.vertices, samples, 'vertices: a copy of the input');
      assert.notEqual(r.vertices, samples);
      const { report } = r;
      assert.equal(report.closed, true);
      assert.equal(report.orientedManifold, true);
      assert.equal(report.components, 1);
      assert.equal(report.genus, genus);
      assert.equal(report.eulerCharacteristic, 2 - 2 * genus);
      assert.equal(report.nonManifoldEdges, 0);
      assert.equal(report.nonManifoldVertices, 0);
      assert.deepEqual(report.boundaryLoops, []);
      assert.equal(r.unused.length, 0, 'every sample used');
      assert.equal(r.stages, undefined, 'no stages unless asked');
      // Checked here independently of the report.
      const surface = closedSurface(r.triangles);
      assert.ok(surface.ok, surface.why);
      assert.equal(surface.euler, 2 - 2 * genus);
      assert.equal(surface.vertices.size, samples.length / 3, 'every sample in a triangle');
      const v = signedVolume(samples, r.triangles);
      t.diagnostic(`volume ${v.toFixed(4)}, true ${volume.toFixed(4)}`);
      assert.ok(v > 0, 'outward normals (positive volume)');
      assert.ok(Math.abs(v - volume) < 0.05 * volume, `volume ${v} vs ${volume}`);
      // A plain array gives the same surface and is not modified either.
      const again = method(plain);
      assert.deepEqual(plain, Array.from(copy));
      assert.deepEqual(again.triangles, r.triangles, 'deterministic, plain or typed');
    });
  }
}

test('stages on request: pruned within filtered within candidates; the surface from them; the poles as poles() gives them', () => {
  const s = surfaceSamples({ kind: 'ellipsoid', a: 1.5, b: 1, c: 0.8 }, 800, 4);
  for (const [mname, method] of METHODS) {
    const r = method(s, { stages: true });
    assert.ok(r.stages, `${mname}: stages`);
    const { candidates, filtered, pruned } = r.stages;
    for (const a of [candidates, filtered, pruned]) assert.ok(a instanceof Uint32Array && a.length % 3 === 0);
    const [C, F, Pr] = [candidates, filtered, pruned].map(triangleKeys);
    for (const k of F) assert.ok(C.has(k), `${mname}: filtered triangle ${k} is not a candidate`);
    for (const k of Pr) assert.ok(F.has(k), `${mname}: pruned-stage triangle ${k} is not in filtered`);
    assert.ok(Pr.size > 0 && Pr.size <= F.size && F.size <= C.size);
    if (mname === 'cocone') assert.equal(F.size, C.size, 'cocone: filtered = candidates');
    assert.deepEqual(method(s).triangles, r.triangles, `${mname}: stages do not change the surface`);
    const p = poles(s);
    assert.deepEqual(r.stages.poles.normals, p.normals);
    assert.deepEqual(r.stages.poles.atInfinity, p.atInfinity);
    assert.deepEqual(r.stages.poles.poleSet, p.poleSet);
  }
});

test('options: defaults equal the documented values; angles in radians', () => {
  const s = surfaceSamples({ kind: 'sphere', radius: 1 }, 600, 2);
  assert.deepEqual(crust3d(s, { normalAngle: (3 * Math.PI) / 8, sharpAngle: 1.5 * Math.PI }).triangles, crust3d(s).triangles);
  assert.deepEqual(cocone(s, { theta: Math.PI / 8, sharpAngle: 1.5 * Math.PI }).triangles, cocone(s, {}).triangles);
  // Turning normal filtering off (pi / 2) still finds the sphere on a dense sample.
  assert.equal(crust3d(s, { normalAngle: Math.PI / 2 }).report.genus, 0);
  assert.equal(cocone(s, { theta: 0.3 }).report.closed, true);
});

test('an open sample (a hemisphere): the report agrees with the triangles (boundary loops are the one-triangle edges), unused samples listed', () => {
  // Holes on convex shapes are often bridged (the reconstruction is closed across them); whatever
  // comes out, the report must describe it.
  const s = surfaceSamples({ kind: 'sphere', radius: 1 }, 1500, 3);
  const half = s.filter((_, i) => s[3 * Math.floor(i / 3) + 2] < 0.05);
  for (const [mname, method] of METHODS) {
    const r = method(half);
    const count = new Map();
    for (let k = 0; k < r.triangles.length; k += 3) {
      for (let j = 0; j < 3; j++) {
        const [a, b] = [r.triangles[k + j], r.triangles[k + ((j + 1) % 3)]];
        const key = a < b ? `${a},${b}` : `${b},${a}`;
        count.set(key, (count.get(key) ?? 0) + 1);
      }
    }
    const single = [...count].filter(([, c]) => c === 1).map(([k]) => k);
    assert.ok([...count.values()].every((c) => c <= 2), `${mname}: no non-manifold edge`);
    assert.equal(r.report.nonManifoldEdges, 0);
    const loopEdges = [];
    for (const loop of r.report.boundaryLoops) {
      assert.ok(loop instanceof Uint32Array && loop.length >= 3);
      for (let i = 0; i < loop.length; i++) {
        const [a, b] = [loop[i], loop[(i + 1) % loop.length]];
        loopEdges.push(a < b ? `${a},${b}` : `${b},${a}`);
      }
    }
    assert.deepEqual(loopEdges.sort(), single.sort(), `${mname}: the boundary loops are the one-triangle edges`);
    assert.equal(r.report.closed, single.length === 0 && r.report.orientedManifold, `${mname}: closed`);
    const used = new Set(r.triangles);
    for (const u of r.unused) assert.ok(!used.has(u));
    assert.equal(used.size + r.unused.length, half.length / 3, `${mname}: every sample used or listed as unused`);
    const V = used.size;
    assert.equal(r.report.eulerCharacteristic, V - count.size + r.triangles.length / 3);
  }
  // Fewer than four points: no triangles, every sample unused, not an error.
  const tiny = crust3d([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  assert.equal(tiny.triangles.length, 0);
  assert.equal(tiny.report.closed, false);
  assert.equal(tiny.report.genus, null);
  assert.deepEqual([...tiny.unused], [0, 1, 2]);
});

test('readSurface / writeSurface: .off, .ply and .obj round trip exactly; .xyz and binary .ply read', () => {
  const s = surfaceSamples({ kind: 'sphere', radius: 1 }, 300, 8);
  const r = cocone(s);
  for (const format of ['off', 'ply', 'obj']) {
    const text = writeSurface(r, format);
    assert.equal(typeof text, 'string');
    for (const input of [text, new TextEncoder().encode(text)]) {
      const back = readSurface(input, format);
      assert.deepEqual(back.vertices, r.vertices, `${format}: vertices`);
      assert.deepEqual(back.triangles, r.triangles, `${format}: triangles`);
    }
  }
  // Plain arrays, and a point cloud (no triangles).
  assert.deepEqual(readSurface(writeSurface({ vertices: [0, 0, 0, 1, 2, 3] }, 'off'), 'off').vertices, Float64Array.from([0, 0, 0, 1, 2, 3]));
  const xyz = readSurface('# a cloud\n0 0 0\n1, 2, 3\n\n4\t5\t6 0.1 0.2 0.3\n', 'xyz');
  assert.deepEqual(xyz.vertices, Float64Array.from([0, 0, 0, 1, 2, 3, 4, 5, 6]));
  assert.equal(xyz.triangles.length, 0);
  // Binary little-endian ply: float vertices, a quad face fan-triangulated.
  const header = 'ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n';
  const body = new DataView(new ArrayBuffer(4 * 12 + 1 + 16));
  [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0].forEach((v, i) => body.setFloat32(4 * i, v, true));
  body.setUint8(48, 4);
  [0, 1, 2, 3].forEach((v, i) => body.setInt32(49 + 4 * i, v, true));
  const bytes = new Uint8Array([...new TextEncoder().encode(header), ...new Uint8Array(body.buffer)]);
  const ply = readSurface(bytes, 'ply');
  assert.deepEqual(ply.vertices, Float64Array.from([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]));
  assert.deepEqual(ply.triangles, Uint32Array.from([0, 1, 2, 0, 2, 3]));
  // Errors name the line or the byte offset.
  assert.throws(() => readSurface(bytes.subarray(0, bytes.length - 3), 'ply'), /ply: byte offset \d+/);
  assert.throws(() => readSurface('OFF\n3 1 0\n0 0 0\n1 0 0\n', 'off'), /line 5/);
  assert.throws(() => readSurface('v 0 0 0\nv 1 0 0\nf 1 2 7\n', 'obj'), /line 3/);
  assert.throws(() => readSurface('0 0 0\n1 zero 0\n', 'xyz'), /line 2/);
  assert.throws(() => readSurface('OFF', 'stl'), /format: "stl": expected "xyz", "ply", "off" or "obj"/);
  assert.throws(() => writeSurface(r, 'xyz'), /format: "xyz": expected "off", "ply" or "obj"/);
});

test('bad input: a plain Error naming the problem, and the next call still works', () => {
  const s = surfaceSamples({ kind: 'sphere', radius: 1 }, 200, 1);
  const ok = () => {
    assert.equal(triangulate([0, 0, 1, 0, 0, 1]).triangles.length, 3);
    assert.equal(delaunay3d([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]).tetrahedra.length, 4);
  };
  const rows = [
    [() => delaunay3d([0, 0, 0, 1, NaN, 0]), /coords\[4\] is NaN/],
    [() => poles([0, 0, 0, 1, 0]), /coords: length 5 is not a multiple of 3/],
    [() => crust3d([0, 0, Infinity]), /coords\[2\] is Infinity/],
    [() => cocone([0, 0, 0, 1]), /coords: length 4 is not a multiple of 3/],
    [() => crust3d(s, { normalangle: 1 }), /options: unknown field `normalangle`, expected one of normalAngle, sharpAngle, closeHoles, stages/],
    [() => crust3d(s, { normalAngle: 'wide' }), /options\.normalAngle: invalid type: string "wide"/],
    [() => crust3d(s, { normalAngle: 0 }), /options\.normalAngle: 0 is not a positive angle/],
    [() => crust3d(s, { sharpAngle: 3 }), /options\.sharpAngle: 3 is not an angle in \(pi, 2 pi\]/],
    [() => crust3d(s, { theta: 0.3 }), /options: unknown field `theta`, expected one of normalAngle/],
    [() => cocone(s, { theta: 2 }), /options\.theta: 2 is not an angle in \(0, pi \/ 2\)/],
    [() => cocone(s, { theta: -0.1 }), /options\.theta: -0\.1 is not an angle/],
    [() => cocone(s, { theta: NaN }), /options\.theta: NaN is not an angle/],
    [() => cocone(s, { closeHoles: -1 }), /options\.closeHoles: -1: expected a non-negative integer/],
    [() => crust3d(s, { closeHoles: 2.5 }), /options\.closeHoles: 2\.5: expected a non-negative integer/],
    [() => crust3d(s, { closeHoles: 'all' }), /options\.closeHoles: invalid type: string "all"/],
    [() => cocone(s, { stages: 'yes' }), /options\.stages: invalid type: string "yes"/],
    [() => cocone(s, 'fast'), /options: expected an object/],
    [() => surfaceSamples({ kind: 'cube', side: 1 }, 10), /shape\.kind: "cube": expected one of "sphere", "ellipsoid", "torus"/],
    [() => surfaceSamples({ kind: 'sphere', r: 1 }, 10), /shape: unknown field `r`, expected one of kind, radius/],
    [() => surfaceSamples({ kind: 'torus', major: 1 }, 10), /shape: missing field `minor`/],
    [() => surfaceSamples({ kind: 'torus', major: 1, minor: 2 }, 10), /shape\.minor: 2: must be below shape\.major/],
    [() => surfaceSamples({ kind: 'sphere', radius: '1' }, 10), /shape\.radius: expected a number/],
    [() => surfaceSamples({ kind: 'sphere', radius: 1 }, -1), /n: -1: expected a non-negative integer/],
    [() => surfaceSamples({ kind: 'sphere', radius: 1 }, 2.5), /n: 2\.5: expected a non-negative integer/],
    [() => surfaceSamples({ kind: 'sphere', radius: 1 }, 10, -3), /seed: -3: expected a non-negative integer/],
    [() => writeSurface({ vertices: [0, 0, 0], triangles: [0, 1, 2] }, 'off'), /surface\.triangles: vertex id 1 at index 1 is out of range/],
    [() => writeSurface({ vertices: [0, 0, NaN] }, 'off'), /surface\.vertices\[2\] is NaN/],
    [() => writeSurface({ vertices: [0, 0] }, 'obj'), /surface\.vertices: length 2 is not a multiple of 3/],
  ];
  for (const [call, message] of rows) {
    assert.throws(call, (e) => {
      assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), `${message}: ${e}`);
      assert.match(e.message, message);
      return true;
    });
    ok();
  }
});

test('no leak: 100 rounds of every 3D function (stages, errors included) leave the wasm memory where it was', async () => {
  // The instance's memory, as tests/memory.test.mjs reaches it (the package's internal dist/init.js).
  const dist = new URL('.', import.meta.resolve('crustmesh'));
  const { wasmMemory } = await import(new URL('init.js', dist).href);
  const s = surfaceSamples({ kind: 'sphere', radius: 1 }, 300, 1);
  const off = writeSurface(cocone(s), 'off');
  const round = () => {
    crust3d(s, { stages: true });
    cocone(s, { stages: true });
    delaunay3d(s);
    poles(s);
    readSurface(off, 'off');
    assert.throws(() => cocone(s, { theta: 9 }));
    assert.throws(() => readSurface('OFF\n9 0 0\n', 'off'));
  };
  for (let k = 0; k < 20; k++) round();
  const before = wasmMemory().buffer.byteLength;
  for (let k = 0; k < 100; k++) round();
  assert.equal(wasmMemory().buffer.byteLength, before);
});

test('closeHoles: on the bunny scan, a larger bound closes more of the small holes; the result stays an oriented manifold', () => {
  const text = readFileSync(join(repoRoot, 'web/data/points3d/bunny.xyz'), 'utf8');
  const samples = readSurface(text, 'xyz').vertices;
  for (const [mname, method] of METHODS) {
    const loops = [0, 4, 12].map((closeHoles) => {
      const r = method(samples, { closeHoles });
      assert.equal(r.report.orientedManifold, true, `${mname} closeHoles ${closeHoles}: ${JSON.stringify({ ...r.report, boundaryLoops: r.report.boundaryLoops.length })}`);
      assert.equal(r.report.nonManifoldVertices, 0);
      return r.report.boundaryLoops;
    });
    assert.ok(loops[0].length >= loops[1].length && loops[1].length > loops[2].length, `${mname}: ${loops.map((l) => l.length)}`);
    assert.ok(loops[1].filter((l) => l.length <= 4).length <= loops[0].filter((l) => l.length <= 4).length);
  }
});
