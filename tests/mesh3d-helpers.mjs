// Shared helpers of the 3D meshing suites (mesh3d.test.mjs, cli-mesh3d.test.mjs): test surfaces
// built here (a box, an icosphere, a torus: closed, outward by the right-hand rule), and an
// independent checker of a tetrahedral mesh of such a surface: exact orientation by
// robust-predicates, volume and boundary by plain floating-point formulas written here.

import assert from 'node:assert/strict';
import { orient3d } from 'robust-predicates';

/** Volumes agree with the surface's divergence-theorem volume to this relative error. */
export const VOLUME_REL = 1e-9;
/** The boundary faces' areas on each input triangle sum to its area to this relative error. */
export const AREA_REL = 1e-9;
/** A boundary vertex lies in its input triangle's plane to this distance, relative to the size. */
export const ON_PLANE = 1e-9;

/** The box [x0, x0 + a] x [y0, y0 + b] x [z0, z0 + c]: 8 vertices, 12 triangles, outward. */
export function box(a = 1, b = a, c = a, [x0, y0, z0] = [0, 0, 0]) {
  const vertices = [];
  for (let i = 0; i < 8; i++) vertices.push(x0 + (i & 1) * a, y0 + ((i >> 1) & 1) * b, z0 + ((i >> 2) & 1) * c);
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const triangles = quads.flatMap((q) => [q[0], q[1], q[2], q[0], q[2], q[3]]);
  return { vertices: Float64Array.from(vertices), triangles: Uint32Array.from(triangles) };
}

/** The icosahedron in the sphere of `r` about the origin, each triangle split in four `sub` times,
 * new vertices pushed onto the sphere. */
export function icosphere(r = 1, sub = 1) {
  const t = (1 + Math.sqrt(5)) / 2;
  const onSphere = (p) => {
    const s = r / Math.hypot(p[0], p[1], p[2]);
    return [p[0] * s, p[1] * s, p[2] * s];
  };
  const V = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]].map(onSphere);
  let F = [0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1];
  for (let s = 0; s < sub; s++) {
    const mid = new Map();
    const m = (a, b) => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      if (!mid.has(key)) {
        V.push(onSphere([V[a][0] + V[b][0], V[a][1] + V[b][1], V[a][2] + V[b][2]]));
        mid.set(key, V.length - 1);
      }
      return mid.get(key);
    };
    const G = [];
    for (let k = 0; k < F.length; k += 3) {
      const [a, b, c] = [F[k], F[k + 1], F[k + 2]];
      const [ab, bc, ca] = [m(a, b), m(b, c), m(c, a)];
      G.push(a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca);
    }
    F = G;
  }
  return { vertices: Float64Array.from(V.flat()), triangles: Uint32Array.from(F) };
}

/** The torus about the z axis (major radius R, minor r), nu x nv quads, two triangles each. */
export function torus(R = 1, r = 0.4, nu = 12, nv = 6) {
  const vertices = [];
  for (let i = 0; i < nu; i++) {
    for (let j = 0; j < nv; j++) {
      const [u, v] = [(2 * Math.PI * i) / nu, (2 * Math.PI * j) / nv];
      const w = R + r * Math.cos(v);
      vertices.push(w * Math.cos(u), w * Math.sin(u), r * Math.sin(v));
    }
  }
  const id = (i, j) => (i % nu) * nv + (j % nv);
  const triangles = [];
  for (let i = 0; i < nu; i++) {
    for (let j = 0; j < nv; j++) {
      const q = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
      triangles.push(q[0], q[1], q[2], q[0], q[2], q[3]);
    }
  }
  return { vertices: Float64Array.from(vertices), triangles: Uint32Array.from(triangles) };
}

/** Every triangle reversed (inward). */
export function reversed(s) {
  const t = Uint32Array.from(s.triangles);
  for (let k = 0; k < t.length; k += 3) [t[k + 1], t[k + 2]] = [t[k + 2], t[k + 1]];
  return { vertices: s.vertices, triangles: t };
}

/** A surface as Geomview .off text. */
export function offText({ vertices, triangles }) {
  const lines = ['OFF', `${vertices.length / 3} ${triangles.length / 3} 0`];
  for (let i = 0; i < vertices.length; i += 3) lines.push(`${vertices[i]} ${vertices[i + 1]} ${vertices[i + 2]}`);
  for (let k = 0; k < triangles.length; k += 3) lines.push(`3 ${triangles[k]} ${triangles[k + 1]} ${triangles[k + 2]}`);
  return lines.join('\n') + '\n';
}

const P = (v, i) => [v[3 * i], v[3 * i + 1], v[3 * i + 2]];
const sub = (u, v) => [u[0] - v[0], u[1] - v[1], u[2] - v[2]];
const cross = (u, v) => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
const norm = (u) => Math.hypot(u[0], u[1], u[2]);

/** Twice the vector area of triangle a, b, c (its right-hand normal, length twice the area). */
export function areaVector(v, a, b, c) {
  const p = P(v, a);
  return cross(sub(P(v, b), p), sub(P(v, c), p));
}

/** The volume enclosed by an oriented surface (divergence theorem). */
export function surfaceVolume({ vertices, triangles }) {
  let s = 0;
  for (let k = 0; k < triangles.length; k += 3) {
    const [a, b, c] = [triangles[k], triangles[k + 1], triangles[k + 2]].map((i) => P(vertices, i));
    s += dot(a, cross(b, c));
  }
  return s / 6;
}

/** The faces of a positive tetrahedron (a, b, c, d) opposite each vertex, oriented outward. */
export const FACES = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]];

/** An oriented triangle as a key independent of the starting vertex (not of the orientation). */
export function orientedKey(a, b, c) {
  const m = Math.min(a, b, c);
  return m === a ? `${a},${b},${c}` : m === b ? `${b},${c},${a}` : `${c},${a},${b}`;
}

/** The dihedral angles (degrees) of tetrahedron p[0..3], by atan2 of the face normals. */
export function dihedralAngles(p) {
  const out = [];
  for (const [i, j] of [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]) {
    const [k, l] = [0, 1, 2, 3].filter((m) => m !== i && m !== j);
    const e = sub(p[j], p[i]);
    const n1 = cross(e, sub(p[k], p[i]));
    const n2 = cross(e, sub(p[l], p[i]));
    out.push((Math.atan2(norm(cross(n1, n2)), dot(n1, n2)) * 180) / Math.PI);
  }
  return out;
}

/**
 * Checks a mesh3d result (`m`: vertices, tetrahedra, neighbors, boundary, boundaryFaces, report)
 * of `surface` independently. Always: ids in range, every vertex used, the surface's vertices kept
 * exactly, every tetrahedron positively oriented (robust-predicates' orient3d, exact, negative for
 * the right-hand rule's positive volume: it is positive when a, b, c are clockwise seen from d),
 * neighbours symmetric across the same face, the boundary exactly the faces without a neighbour
 * (oriented outward). When `complete` (default: the report's): the volume is the surface's, every
 * boundary face lies in the plane of its facet (coplanar input triangles, `triangleFacets`) with
 * the same orientation, and the faces on each facet sum to its area (both as areas and as vector
 * areas, so they tile it).
 * `keepsVertices: false` skips the check that the surface's vertices come first, unchanged.
 * Returns the measures computed here.
 */
export function checkMesh3d(surface, m, where, { complete = m.report.complete, keepsVertices = true } = {}) {
  const { vertices: V, tetrahedra: T, neighbors: N, boundary: B, boundaryFaces: BF } = m;
  const n = V.length / 3;
  const nIn = surface.vertices.length / 3;
  const nT = T.length / 4;
  assert.ok(V instanceof Float64Array && T instanceof Uint32Array && N instanceof Int32Array && B instanceof Uint32Array && BF instanceof Uint32Array, `${where}: typed arrays`);
  assert.equal(V.length % 3, 0, `${where}: vertices`);
  assert.equal(T.length % 4, 0, `${where}: tetrahedra`);
  assert.equal(N.length, T.length, `${where}: one neighbour per tetrahedron face`);
  assert.equal(BF.length * 3, B.length, `${where}: one input triangle per boundary face`);
  assert.ok(m.weights instanceof Float64Array && m.weights.length === V.length / 3, `${where}: one weight per vertex`);
  assert.equal(m.weights.filter((w) => w !== 0).length, m.report.exudation.weighted, `${where}: report.exudation.weighted counts the nonzero weights`);
  assert.ok(nT > 0, `${where}: tetrahedra`);
  if (keepsVertices) {
    assert.deepEqual(V.subarray(0, 3 * nIn), Float64Array.from(surface.vertices), `${where}: the surface's vertices keep their ids and coordinates`);
    assert.equal(m.report.steinerPoints, n - nIn, `${where}: report.steinerPoints`);
  }
  const used = new Uint8Array(n);
  for (let k = 0; k < T.length; k++) {
    assert.ok(T[k] < n, `${where}: tetrahedra[${k}] = ${T[k]} out of range`);
    used[T[k]] = 1;
  }
  // Every Steiner point is in a tetrahedron; so is every surface vertex when the mesh is complete.
  const unused = used.indexOf(0, complete ? 0 : nIn);
  assert.equal(unused, -1, `${where}: vertex ${unused} is in no tetrahedron`);

  // Orientation (exact) and volume.
  assert.ok(orient3d(0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1) < 0, "robust-predicates' convention: the unit corner tetrahedron is negative");
  let volume = 0;
  let minDihedral = Infinity;
  let maxDihedral = 0;
  let histogram = 0;
  for (let t = 0; t < nT; t++) {
    const p = [0, 1, 2, 3].map((j) => P(V, T[4 * t + j]));
    const o = orient3d(...p[0], ...p[1], ...p[2], ...p[3]);
    assert.ok(o < 0, `${where}: tetrahedron ${t} (${[...T.subarray(4 * t, 4 * t + 4)]}) is ${o === 0 ? 'flat' : 'negatively oriented'}`);
    volume += dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6;
    const angles = dihedralAngles(p);
    minDihedral = Math.min(minDihedral, ...angles);
    maxDihedral = Math.max(maxDihedral, ...angles);
    histogram += angles.length;
  }

  // Neighbours: symmetric, across the same three vertices; the faces without one are the boundary.
  const faceOf = (t, k) => FACES[k].map((j) => T[4 * t + j]);
  const sortedKey = (f) => [...f].sort((x, y) => x - y).join(',');
  const open = new Map();
  for (let t = 0; t < nT; t++) {
    for (let k = 0; k < 4; k++) {
      const u = N[4 * t + k];
      const f = faceOf(t, k);
      if (u === -1) {
        open.set(orientedKey(...f), 0);
        continue;
      }
      assert.ok(u >= 0 && u < nT && u !== t, `${where}: neighbors[${4 * t + k}] = ${u}`);
      const back = [0, 1, 2, 3].filter((j) => N[4 * u + j] === t);
      assert.equal(back.length, 1, `${where}: tetrahedron ${u} does not list ${t} as a neighbour exactly once`);
      assert.equal(sortedKey(faceOf(u, back[0])), sortedKey(f), `${where}: tetrahedra ${t} and ${u} are neighbours across different faces`);
    }
  }
  assert.equal(B.length / 3, open.size, `${where}: as many boundary faces as faces without a neighbour`);
  for (let f = 0; f < B.length / 3; f++) {
    const key = orientedKey(B[3 * f], B[3 * f + 1], B[3 * f + 2]);
    assert.ok(open.has(key), `${where}: boundary face ${f} (${key}) is not an outward tetrahedron face without a neighbour`);
    open.set(key, open.get(key) + 1);
  }
  assert.ok([...open.values()].every((c) => c === 1), `${where}: every open face is one boundary face`);

  const surfaceVol = surfaceVolume(surface);
  if (complete) {
    assert.ok(Math.abs(volume - surfaceVol) <= VOLUME_REL * Math.abs(surfaceVol), `${where}: volume ${volume}, the surface encloses ${surfaceVol}`);
    // The boundary tiles the facets (groups of coplanar input triangles, `triangleFacets`).
    const nTri = surface.triangles.length / 3;
    const TF = m.triangleFacets;
    assert.ok(TF instanceof Uint32Array && TF.length === nTri, `${where}: one facet per input triangle`);
    const nFacets = Math.max(...TF) + 1;
    const area = new Float64Array(nFacets);
    const vector = Array.from({ length: nFacets }, () => [0, 0, 0]);
    const first = new Int32Array(nFacets).fill(-1);
    for (let t = nTri - 1; t >= 0; t--) first[TF[t]] = t;
    let size = 0;
    for (const x of surface.vertices) size = Math.max(size, Math.abs(x));
    for (let f = 0; f < BF.length; f++) {
      const g = BF[f];
      assert.ok(g < nFacets, `${where}: boundary face ${f} lies in facet ${g}, of ${nFacets}`);
      const t = first[g];
      const [a, b, c] = [B[3 * f], B[3 * f + 1], B[3 * f + 2]];
      const w = areaVector(V, a, b, c);
      const [ta, tb, tc] = [0, 1, 2].map((j) => surface.triangles[3 * t + j]);
      const nrm = areaVector(surface.vertices, ta, tb, tc);
      const unit = nrm.map((x) => x / norm(nrm));
      for (const v of [a, b, c]) {
        const d = Math.abs(dot(sub(P(V, v), P(surface.vertices, ta)), unit));
        assert.ok(d <= ON_PLANE * size, `${where}: vertex ${v} of boundary face ${f} is ${d} off the plane of facet ${g}`);
      }
      assert.ok(dot(w, nrm) > 0, `${where}: boundary face ${f} is not oriented as facet ${g}`);
      area[g] += norm(w) / 2;
      for (let j = 0; j < 3; j++) vector[g][j] += w[j] / 2;
    }
    const want = Array.from({ length: nFacets }, () => [0, 0, 0]);
    for (let t = 0; t < nTri; t++) {
      const [ta, tb, tc] = [0, 1, 2].map((j) => surface.triangles[3 * t + j]);
      const w = areaVector(surface.vertices, ta, tb, tc);
      for (let j = 0; j < 3; j++) want[TF[t]][j] += w[j] / 2;
    }
    for (let g = 0; g < nFacets; g++) {
      const wantArea = norm(want[g]);
      assert.ok(Math.abs(area[g] - wantArea) <= AREA_REL * wantArea, `${where}: the boundary faces on facet ${g} have area ${area[g]}, it has ${wantArea}`);
      assert.ok(norm(sub(vector[g], want[g])) <= AREA_REL * wantArea, `${where}: the boundary faces on facet ${g} do not add up to its vector area`);
    }
  }
  return { volume, surfaceVolume: surfaceVol, minDihedral, maxDihedral, angles: histogram, tetrahedra: nT };
}
