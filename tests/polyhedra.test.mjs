// The inputs and measures of 3D meshing through the packed package, checked independently: the
// test polyhedra are closed oriented manifolds of the right size, Euler characteristic and volume;
// their sharp edges are the creases by their dihedral angles; a mesh3d result's vertex features
// agree with the geometry (corners are the surface's vertices, edge points lie on their input edge,
// facet points on their facet, interior points off the boundary) and its subsegments chain each
// input edge; the tetrahedron measures agree with a direct computation and with mesh3d's own report;
// circumcentres are equidistant; one vertex-id check for every 3D call; bad input named.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, {
  polyhedron, sharpEdges, dihedralAngles, minDihedrals, radiusEdgeRatios, tetQuality, circumcenters3d,
  mesh3d, FEATURE_KINDS, writeSurface, View3d,
} from 'crustmesh';
import { surfaceVolume, dihedralAngles as directDihedrals } from './mesh3d-helpers.mjs';

await init();

/** A vertex on an input edge lies on its line: distance below this times the edge's length. */
const ON_EDGE_REL = 1e-12;
/** A vertex on a facet lies in its plane: distance below this times the facet's diameter. */
const ON_FACET_REL = 1e-12;
/** Two computations of the same angle (degrees) agree this closely. */
const ANGLE_ABS = 1e-9;
/** A circumcentre's distances to the corners agree this closely, relative to the radius. */
const RADIUS_REL = 1e-9;

const P = (v, i) => [v[3 * i], v[3 * i + 1], v[3 * i + 2]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.sqrt(dot(a, a));

/** Distance of p from the line through a and b. */
function lineDistance(p, a, b) {
  const d = sub(b, a);
  return norm(cross(sub(p, a), d)) / norm(d);
}

/** Closed oriented 2-manifold: each directed edge once and its reverse once; returns V - E + F. */
function eulerOfClosedManifold({ vertices, triangles }, name) {
  const directed = new Set();
  for (let k = 0; k < triangles.length; k += 3) {
    for (let j = 0; j < 3; j++) {
      const key = `${triangles[k + j]},${triangles[k + ((j + 1) % 3)]}`;
      assert.ok(!directed.has(key), `${name}: directed edge ${key} twice`);
      directed.add(key);
    }
  }
  for (const key of directed) {
    const [a, b] = key.split(',');
    assert.ok(directed.has(`${b},${a}`), `${name}: edge ${key} on one triangle only (not closed)`);
  }
  const used = new Set(triangles);
  assert.equal(used.size, vertices.length / 3, `${name}: every vertex in a triangle`);
  return vertices.length / 3 - directed.size / 2 + triangles.length / 3;
}

const DOMAINS = [
  // kind, params, vertices, triangles, Euler characteristic, volume (exact or bounds)
  ['cube', {}, 8, 12, 2, [1, 1]],
  ['cube', { size: 2 }, 8, 12, 2, [8, 8]],
  ['octahedron', { radius: 1.5 }, 6, 8, 2, [(4 / 3) * 1.5 ** 3, (4 / 3) * 1.5 ** 3]],
  ['icosphere', { subdivisions: 0 }, 12, 20, 2, [2.5, (4 / 3) * Math.PI]],
  ['icosphere', {}, 42, 80, 2, [3.5, (4 / 3) * Math.PI]],
  ['icosphere', { radius: 2, subdivisions: 2 }, 162, 320, 2, [8 * 4, 8 * (4 / 3) * Math.PI]],
  ['torus', {}, 72, 144, 0, [1, 2 * Math.PI ** 2 * 0.16]],
  ['torus', { majorRadius: 3, minorRadius: 1, majorSegments: 20, minorSegments: 8 }, 160, 320, 0, [40, 2 * Math.PI ** 2 * 3]],
  ['wedge', {}, 6, 8, 2, [Math.sin(Math.PI / 6) / 2, Math.sin(Math.PI / 6) / 2]],
  ['wedge', { angle: 120 }, 6, 8, 2, [Math.sin((2 * Math.PI) / 3) / 2, Math.sin((2 * Math.PI) / 3) / 2]],
];

for (const [kind, params, nv, nt, euler, [lo, hi]] of DOMAINS) {
  test(`polyhedron('${kind}', ${JSON.stringify(params)}): ${nv} vertices, ${nt} triangles, a closed manifold of Euler characteristic ${euler}, positive volume`, () => {
    const p = polyhedron(kind, params);
    assert.ok(p.vertices instanceof Float64Array && p.triangles instanceof Uint32Array);
    assert.equal(p.vertices.length / 3, nv);
    assert.equal(p.triangles.length / 3, nt);
    assert.equal(eulerOfClosedManifold(p, kind), euler);
    const v = surfaceVolume(p);
    assert.ok(v > 0, `${kind}: outward (volume ${v})`);
    assert.ok(Math.abs(p.volume - v) <= 1e-12 * v, `${kind}: the reported volume ${p.volume} is the enclosed one ${v}`);
    assert.ok(v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12), `${kind}: volume ${v} in [${lo}, ${hi}]`);
    assert.deepEqual(polyhedron(kind, params), p, 'deterministic');
  });
}

test('sharpEdges: the cube has its 12 edges (no face diagonal), the wedge its 30-degree edge below 31 and its three long edges below 76', () => {
  const cube = polyhedron('cube');
  const e = sharpEdges(cube, 180);
  assert.equal(e.length, 24);
  for (let k = 0; k < e.length; k += 2) {
    const d = sub(P(cube.vertices, e[k + 1]), P(cube.vertices, e[k]));
    assert.equal(d.filter((x) => x !== 0).length, 1, `edge ${e[k]}-${e[k + 1]} is axis-parallel`);
    assert.ok(e[k] < e[k + 1]);
  }
  assert.deepEqual([...sharpEdges(cube, 89)], [], 'a cube edge is 90 degrees');
  const wedge = polyhedron('wedge', { angle: 30 });
  assert.deepEqual([...sharpEdges(wedge, 31)], [0, 3]);
  assert.equal(sharpEdges(wedge, 76).length, 6, 'the two 75-degree edges too');
  assert.throws(() => sharpEdges(cube, 200), /angle: 200/);
  assert.throws(() => sharpEdges({ vertices: cube.vertices, triangles: cube.triangles.slice(3) }, 90), /surface\.triangles/);
});

test('polyhedron: bad kinds and parameters are named', () => {
  for (const [kind, params, message] of [
    ['dodecahedron', {}, /kind: "dodecahedron"/],
    ['cube', { radius: 1 }, /params: unknown field `radius` for cube/],
    ['cube', { size: -1 }, /params\.size: -1: expected a positive number/],
    ['cube', { size: '1' }, /params\.size: "1": expected a number/],
    ['icosphere', { subdivisions: 1.5 }, /params\.subdivisions: 1\.5/],
    ['icosphere', { subdivisions: 8 }, /params\.subdivisions: 8/],
    ['torus', { minorRadius: 1 }, /params\.minorRadius: 1: expected less than majorRadius/],
    ['torus', { majorSegments: 2 }, /params\.majorSegments: 2/],
    ['wedge', { angle: 180 }, /params\.angle: 180/],
    ['wedge', { angle: NaN }, /params\.angle: NaN/],
  ]) {
    assert.throws(() => polyhedron(kind, params), message, `${kind} ${JSON.stringify(params)}`);
  }
});

for (const [kind, params, options] of [
  ['cube', {}, { maxVolume: 0.005 }],
  ['wedge', { angle: 30 }, { maxVolume: 0.0005 }],
  ['icosphere', { subdivisions: 1 }, { maxVolume: 0.01 }],
  ['torus', {}, {}],
]) {
  test(`mesh3d of the ${kind}: vertex features agree with the geometry, subsegments chain each input edge`, () => {
    const surface = polyhedron(kind, params);
    const m = mesh3d(surface, options);
    assert.equal(m.report.complete, true);
    const n0 = surface.vertices.length / 3;
    const nv = m.vertices.length / 3;
    assert.equal(m.featureKinds.length, nv);
    assert.equal(m.featureIndices.length, nv);
    const onBoundary = new Set(m.boundary);
    const count = { corner: 0, edge: 0, facet: 0, interior: 0 };
    // The facets' triangles and sizes.
    const facetTriangles = new Map();
    m.triangleFacets.forEach((f, t) => (facetTriangles.get(f) ?? facetTriangles.set(f, []).get(f)).push(t));
    for (let v = 0; v < nv; v++) {
      const kind = FEATURE_KINDS[m.featureKinds[v]];
      const index = m.featureIndices[v];
      count[kind]++;
      const p = P(m.vertices, v);
      if (v < n0) {
        assert.equal(kind, 'corner', `vertex ${v} of the surface is a corner`);
        assert.equal(index, v);
        assert.deepEqual(p, P(surface.vertices, v));
      } else assert.notEqual(kind, 'corner', `Steiner point ${v} is no corner`);
      if (kind === 'edge') {
        const [a, b] = [m.edges[2 * index], m.edges[2 * index + 1]];
        assert.ok(a < n0 && b < n0 && a < b, `edge ${index}: ${a}-${b}`);
        const [pa, pb] = [P(surface.vertices, a), P(surface.vertices, b)];
        const length = norm(sub(pb, pa));
        assert.ok(lineDistance(p, pa, pb) <= ON_EDGE_REL * length, `vertex ${v} on edge ${a}-${b}: distance ${lineDistance(p, pa, pb)}`);
        const t = dot(sub(p, pa), sub(pb, pa)) / length ** 2;
        assert.ok(t > 0 && t < 1, `vertex ${v} inside edge ${a}-${b} (t = ${t})`);
      } else if (kind === 'facet') {
        const ts = facetTriangles.get(index);
        assert.ok(ts && ts.length > 0, `facet ${index} has input triangles`);
        const ids = ts.flatMap((t) => [...surface.triangles.slice(3 * t, 3 * t + 3)]);
        const [a, b, c] = [0, 1, 2].map((k) => P(surface.vertices, ids[k]));
        const normal = cross(sub(b, a), sub(c, a));
        let diameter = 0;
        for (const i of ids) diameter = Math.max(diameter, norm(sub(P(surface.vertices, i), a)));
        const distance = Math.abs(dot(sub(p, a), normal)) / norm(normal);
        assert.ok(distance <= ON_FACET_REL * diameter, `vertex ${v} in the plane of facet ${index}: distance ${distance}`);
        assert.ok(onBoundary.has(v), `facet vertex ${v} on the boundary`);
      } else if (kind === 'interior') {
        assert.equal(index, 0xffffffff);
        assert.ok(!onBoundary.has(v), `interior vertex ${v} off the boundary`);
      }
    }
    assert.equal(count.corner, n0);
    assert.ok(count.edge + count.facet + count.interior === nv - n0);
    // The input edges are the creases: every edge of a non-flat angle. (Not asked of the torus:
    // its quads are planar trapezoids, and whether rounding leaves their diagonals exactly flat
    // varies, while sharpEdges measures in floating point.)
    if (kind !== 'torus') assert.deepEqual([...m.edges].sort((x, y) => x - y), [...sharpEdges(surface, 180)].sort((x, y) => x - y));
    // Subsegments: boundary edges, one chain per input edge through exactly its edge points.
    const boundaryEdges = new Set();
    for (let k = 0; k < m.boundary.length; k += 3) {
      for (let j = 0; j < 3; j++) {
        const [a, b] = [m.boundary[k + j], m.boundary[k + ((j + 1) % 3)]];
        boundaryEdges.add(`${Math.min(a, b)},${Math.max(a, b)}`);
      }
    }
    const s = m.subsegments;
    assert.equal(s.length / 2, m.edges.length / 2 + count.edge);
    let k = 0;
    for (let e = 0; e < m.edges.length / 2; e++) {
      let at = m.edges[2 * e];
      const inner = m.featureKinds.filter((kind, v) => kind === 1 && m.featureIndices[v] === e).length;
      for (let j = 0; j <= inner; j++, k += 2) {
        assert.equal(s[k], at, `edge ${e}: a chain`);
        assert.ok(boundaryEdges.has(`${Math.min(s[k], s[k + 1])},${Math.max(s[k], s[k + 1])}`), `subsegment ${s[k]}-${s[k + 1]} is a boundary edge`);
        at = s[k + 1];
      }
      assert.equal(at, m.edges[2 * e + 1], `edge ${e}: the chain ends at its second vertex`);
    }
  });
}

test('dihedralAngles, minDihedrals, radiusEdgeRatios and tetQuality: as computed directly, and as mesh3d reports its mesh', () => {
  const m = mesh3d(polyhedron('icosphere', { subdivisions: 1 }), { maxVolume: 0.02 });
  const nt = m.tetrahedra.length / 4;
  const angles = dihedralAngles(m.vertices, m.tetrahedra);
  const mins = minDihedrals(m.vertices, m.tetrahedra);
  const ratios = radiusEdgeRatios(m.vertices, m.tetrahedra);
  assert.equal(angles.length, 6 * nt);
  assert.equal(mins.length, nt);
  for (let t = 0; t < nt; t++) {
    const corners = [0, 1, 2, 3].map((k) => P(m.vertices, m.tetrahedra[4 * t + k]));
    const direct = directDihedrals(corners);
    for (let j = 0; j < 6; j++) assert.ok(Math.abs(angles[6 * t + j] - direct[j]) < ANGLE_ABS, `tetrahedron ${t}, edge ${j}`);
    assert.equal(mins[t], Math.min(...angles.slice(6 * t, 6 * t + 6)));
    assert.ok(ratios[t] >= Math.sqrt(6) / 4 - 1e-12, `radius-edge ${ratios[t]} at least the regular tetrahedron's`);
  }
  const q = tetQuality(m.vertices, m.tetrahedra, 15);
  assert.deepEqual(q, m.report.quality, 'the report of the final mesh');
  assert.equal(q.maxRadiusEdge, Math.max(...ratios));
  assert.equal(q.minDihedral, Math.min(...mins));
  assert.equal(q.slivers, mins.filter((a) => a < 15).length);
  // The regular tetrahedron.
  const regular = [1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1];
  assert.ok(Math.abs(radiusEdgeRatios(regular, [0, 1, 2, 3])[0] - Math.sqrt(6) / 4) < 1e-12);
  for (const a of dihedralAngles(regular, [0, 1, 2, 3])) assert.ok(Math.abs(a - (Math.acos(1 / 3) * 180) / Math.PI) < ANGLE_ABS);
  // A flat one.
  const flat = [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0];
  assert.ok(dihedralAngles(flat, [0, 1, 2, 3]).every((a) => a === 0 || a === 180), 'a flat one: 0 or 180');
  const collinear = dihedralAngles([0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0], [0, 1, 2, 3]);
  for (const j of [0, 1, 3]) assert.equal(collinear[j], 0, 'zero along the edges of the face 0 1 2 without area');
  assert.equal(radiusEdgeRatios(flat, [0, 1, 2, 3])[0], Infinity);
  // Bad input.
  assert.throws(() => minDihedrals(regular, [0, 1, 2, 4]), /tetrahedra: vertex id 4 at index 3 is out of range, there are 4 vertices/);
  assert.throws(() => minDihedrals(regular, [0, 1, 2]), /tetrahedra: length 3 is not a multiple of 4/);
  assert.throws(() => minDihedrals(regular, [0, 1, 2, -3]), /tetrahedra\[3\] is -3: expected a vertex id/);
  assert.throws(() => tetQuality(regular, [0, 1, 2, 3], -1), /sliverAngle: -1/);
  assert.throws(() => dihedralAngles([0, 0, NaN, ...regular.slice(3)], [0, 1, 2, 3]), /vertices\[2\] is NaN/);
});

test('circumcenters3d: tetrahedra and triangles, each centre equidistant from its corners, a triangle\'s in its plane', () => {
  const m = mesh3d(polyhedron('cube'), { maxVolume: 0.05 });
  const tc = circumcenters3d(m.vertices, m.tetrahedra, 4);
  assert.equal(tc.length, (3 * m.tetrahedra.length) / 4);
  for (let t = 0; t < m.tetrahedra.length / 4; t++) {
    const o = P(tc, t);
    const d = [0, 1, 2, 3].map((k) => norm(sub(P(m.vertices, m.tetrahedra[4 * t + k]), o)));
    for (const x of d) assert.ok(Math.abs(x - d[0]) <= RADIUS_REL * d[0], `tetrahedron ${t}: ${d}`);
  }
  const fc = circumcenters3d(m.vertices, m.boundary, 3);
  for (let f = 0; f < m.boundary.length / 3; f++) {
    const o = P(fc, f);
    const [a, b, c] = [0, 1, 2].map((k) => P(m.vertices, m.boundary[3 * f + k]));
    const d = [a, b, c].map((p) => norm(sub(p, o)));
    for (const x of d) assert.ok(Math.abs(x - d[0]) <= RADIUS_REL * d[0], `face ${f}: ${d}`);
    const n = cross(sub(b, a), sub(c, a));
    assert.ok(Math.abs(dot(sub(o, a), n)) / norm(n) <= RADIUS_REL * d[0], `face ${f}: the centre in its plane`);
  }
  const o = circumcenters3d([1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 1, 2], 3);
  for (const x of o) assert.ok(Math.abs(x - 1 / 3) < 1e-15);
  assert.throws(() => circumcenters3d(m.vertices, m.boundary, 5), /corners: 5: expected 3 \(triangles\) or 4 \(tetrahedra\)/);
  assert.throws(() => circumcenters3d(m.vertices, [0, 1], 3), /cells: length 2 is not a multiple of 3/);
});

test('vertex ids: one check for writeSurface and the 3D view (negative, fractional, NaN named)', () => {
  const s = { vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, 1, NaN] };
  assert.throws(() => writeSurface(s, 'off'), /surface\.triangles\[2\] is NaN: expected a vertex id/);
  const view = new View3d(40, 40);
  try {
    assert.throws(() => view.segments(s.vertices, [0, -1]), /ids\[1\] is -1: expected a vertex id/);
    assert.throws(() => view.surface(s.vertices, [0, 1, 0.5]), /triangles\[2\] is 0\.5: expected a vertex id/);
    assert.throws(() => view.tetrahedra(s.vertices, [0, 1, 2, -1]), /tetrahedra\[3\] is -1: expected a vertex id/);
  } finally {
    view.free();
  }
});
