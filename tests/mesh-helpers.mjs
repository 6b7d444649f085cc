// Shared helpers of the meshing suites (mesh.test.mjs, cli.test.mjs): seeded random domains (polygons
// with holes, no input angle below 60 degrees), and an independent checker of a Mesh2D in the npm
// package's conventions (README.md: JS triangles in Delaunator's order, i.e. robust-predicates'
// orient2d(a, b, c) > 0, counter-clockwise on a y-down screen).

import assert from 'node:assert/strict';
import { orient2d, incircle } from 'robust-predicates';

/** A vertex produced by a segment split lies on its input segment up to rounding: its distance to
 * the segment's line, relative to the magnitude of the coordinates involved (the ends' largest
 * coordinate or the segment's length, whichever is larger), is at most this. */
export const ON_SEGMENT = 1e-12;
/** Triangle areas sum to the domain's shoelace area within this relative error. */
export const AREA_REL = 1e-9;
/** Angles are computed here (atan2) and by the library (law of cosines): they agree to this, degrees. */
export const ANGLE_TOL = 1e-9;
/** Area bounds are compared with this relative slack (the library and the test round differently). */
export const AREA_BOUND_REL = 1e-12;

/** mulberry32: a small seeded generator of uniform numbers in [0, 1). */
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Signed shoelace area of a flat ring (positive counter-clockwise with y up), taken about its first
 * vertex so that a translated ring loses no precision. */
export function shoelace(ring) {
  let s = 0;
  const n = ring.length / 2;
  const [ox, oy] = [ring[0], ring[1]];
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    s += (ring[2 * i] - ox) * (ring[2 * j + 1] - oy) - (ring[2 * j] - ox) * (ring[2 * i + 1] - oy);
  }
  return s / 2;
}

/** Even-odd point in ring (the points asked about are never on the boundary). */
export function inRing(ring, x, y) {
  let inside = false;
  const n = ring.length / 2;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const [xi, yi, xj, yj] = [ring[2 * i], ring[2 * i + 1], ring[2 * j], ring[2 * j + 1]];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** The angle between the two ring edges at vertex i, degrees in [0, 180]: the smaller of the two
 * angles the segments make there. */
export function cornerAngle(ring, i) {
  const n = ring.length / 2;
  const p = (k) => [ring[2 * (((k % n) + n) % n)], ring[2 * (((k % n) + n) % n) + 1]];
  const [a, b, c] = [p(i - 1), p(i), p(i + 1)];
  return vectorAngle(a[0] - b[0], a[1] - b[1], c[0] - b[0], c[1] - b[1]);
}

/** The unsigned angle between two vectors, degrees. */
export function vectorAngle(ux, uy, vx, vy) {
  return (Math.atan2(Math.abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180) / Math.PI;
}

/** A PSLG from rings (outer first, then holes, each closed), with a seed per hole and extra segments. */
export function pslgFromRings(outer, holes, holeSeeds, extra = { vertices: [], segments: [] }) {
  const vertices = [];
  const segments = [];
  for (const ring of [outer, ...holes]) {
    const start = vertices.length / 2;
    const n = ring.length / 2;
    vertices.push(...ring);
    for (let i = 0; i < n; i++) segments.push(start + i, start + ((i + 1) % n));
  }
  const start = vertices.length / 2;
  vertices.push(...extra.vertices);
  for (const v of extra.segments) segments.push(start + v);
  const pslg = { vertices: Float64Array.from(vertices), segments: Uint32Array.from(segments) };
  if (holeSeeds.length > 0) pslg.holes = Float64Array.from(holeSeeds);
  return pslg;
}

/**
 * A random polygon with 1 to 3 holes: a star-shaped outer ring of 9 to 14 vertices (radii 1 to 1.4)
 * and regular 4- to 7-gon holes (rotated, either orientation) inside the disc of radius 0.6. Every
 * angle between two segments meeting at a vertex is at least 62 degrees.
 */
export function randomDomain(seed) {
  const random = rng(seed);
  let outer;
  for (;;) {
    const n = 9 + Math.floor(6 * random());
    outer = [];
    for (let i = 0; i < n; i++) {
      const theta = (2 * Math.PI * (i + 0.4 * (random() - 0.5))) / n;
      const r = 1 + 0.4 * random();
      outer.push(r * Math.cos(theta), r * Math.sin(theta));
    }
    if ([...Array(n).keys()].every((i) => cornerAngle(outer, i) >= 62)) break;
  }
  const holes = [];
  const seeds = [];
  const discs = [];
  const count = 1 + Math.floor(3 * random());
  for (let attempt = 0; attempt < 200 && holes.length < count; attempt++) {
    const rho = 0.07 + 0.08 * random();
    const dist = (0.6 - rho) * Math.sqrt(random());
    const phi = 2 * Math.PI * random();
    const [cx, cy] = [dist * Math.cos(phi), dist * Math.sin(phi)];
    if (discs.some(([x, y, r]) => Math.hypot(x - cx, y - cy) < r + rho + 0.05)) continue;
    const m = 4 + Math.floor(4 * random());
    const rot = 2 * Math.PI * random();
    const ring = [];
    for (let k = 0; k < m; k++) ring.push(cx + rho * Math.cos(rot + (2 * Math.PI * k) / m), cy + rho * Math.sin(rot + (2 * Math.PI * k) / m));
    if (random() < 0.5) {
      const reversed = [];
      for (let k = m - 1; k >= 0; k--) reversed.push(ring[2 * k], ring[2 * k + 1]);
      holes.push(reversed);
    } else holes.push(ring);
    seeds.push(cx, cy);
    discs.push([cx, cy, rho]);
  }
  return domain(`random ${seed}`, outer, holes, seeds);
}

/** A domain: its PSLG, rings for the inside test, and its area. */
export function domain(name, outer, holes = [], holeSeeds = [], extra) {
  const pslg = pslgFromRings(outer, holes, holeSeeds, extra);
  const area = Math.abs(shoelace(outer)) - holes.reduce((s, h) => s + Math.abs(shoelace(h)), 0);
  return { name, pslg, outer, holes, area };
}

/** The three angles of a triangle, degrees (atan2 of cross and dot: accurate for slivers too). */
export function triangleAngles(ax, ay, bx, by, cx, cy) {
  return [
    vectorAngle(bx - ax, by - ay, cx - ax, cy - ay),
    vectorAngle(ax - bx, ay - by, cx - bx, cy - by),
    vectorAngle(ax - cx, ay - cy, bx - cx, by - cy),
  ];
}

/** Per triangle of a mesh (flat vertices, flat triangles): smallest angle, area (positive), centroid. */
export function measure(vertices, triangles) {
  const out = [];
  for (let t = 0; t < triangles.length / 3; t++) {
    const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
    const [ax, ay, bx, by, cx, cy] = [vertices[2 * a], vertices[2 * a + 1], vertices[2 * b], vertices[2 * b + 1], vertices[2 * c], vertices[2 * c + 1]];
    out.push({
      ids: [a, b, c],
      minAngle: Math.min(...triangleAngles(ax, ay, bx, by, cx, cy)),
      area: Math.abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) / 2,
      centroid: [(ax + bx + cx) / 3, (ay + by + cy) / 3],
    });
  }
  return out;
}

const key = (a, b) => (a < b ? `${a},${b}` : `${b},${a}`);

/** Where point (x, y) lies along segment p-q (flat coordinates): its parameter t, and `off`, its
 * distance to the line relative to the magnitude of the segment (see ON_SEGMENT). */
export function along(vertices, p, q, x, y) {
  const [px, py, qx, qy] = [vertices[2 * p], vertices[2 * p + 1], vertices[2 * q], vertices[2 * q + 1]];
  const [dx, dy] = [qx - px, qy - py];
  const len2 = dx * dx + dy * dy;
  const [vx, vy] = [x - px, y - py];
  const scale = Math.max(Math.sqrt(len2), Math.abs(px), Math.abs(py), Math.abs(qx), Math.abs(qy));
  return { t: (vx * dx + vy * dy) / len2, off: Math.abs(vx * dy - vy * dx) / Math.sqrt(len2) / scale };
}

/** Whether point (x, y) lies inside segment p-q (ends excluded), within ON_SEGMENT. */
export function onSegment(vertices, p, q, x, y) {
  const { t, off } = along(vertices, p, q, x, y);
  return t > 0 && t < 1 && off <= ON_SEGMENT;
}

/**
 * Checks a Mesh2D against its domain, in the package's conventions; asserts with a message naming the
 * first violation. Checked always: the input vertices kept with their ids, ids in range, every vertex
 * used, every triangle in Delaunator's order, each directed edge used once and the boundary made of
 * segments, mesh segments are mesh edges, every input segment is a chain of mesh segments through
 * vertices on it (and nothing else is a mesh segment), the areas sum to the domain's, no centroid in a
 * hole or outside, constrained Delaunay (no neighbour's opposite vertex strictly inside a circumcircle
 * across a non-segment edge). Options: `minAngle` (every angle at least that), `maxArea`, `size` (a
 * function: area at most size(centroid)), `acrossSegments` (Delaunay across interior segments too),
 * `steiner` (the vertex count is the input's plus this).
 */
export function checkMesh(mesh, dom, options = {}) {
  const { vertices, triangles, segments } = mesh;
  const input = dom.pslg;
  const nIn = input.vertices.length / 2;
  const nv = vertices.length / 2;
  const where = dom.name;
  assert.ok(vertices instanceof Float64Array && triangles instanceof Uint32Array && segments instanceof Uint32Array, `${where}: array types`);
  assert.equal(triangles.length % 3, 0, `${where}: triangles length`);
  assert.equal(segments.length % 2, 0, `${where}: segments length`);
  assert.ok(triangles.length > 0, `${where}: no triangles`);
  assert.deepEqual(vertices.subarray(0, 2 * nIn), Float64Array.from(input.vertices), `${where}: the input vertices first, with their ids`);
  if (options.steiner !== undefined) assert.equal(nv, nIn + options.steiner, `${where}: vertex count = input + Steiner points`);
  if (mesh.triangleAttributes) assert.equal(mesh.triangleAttributes.length, triangles.length / 3, `${where}: one attribute per triangle`);

  const used = new Uint8Array(nv);
  const directed = new Map();
  for (let t = 0; t < triangles.length / 3; t++) {
    const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
    assert.ok(Math.max(a, b, c) < nv, `${where}: triangle ${t} has an id out of range`);
    const [ax, ay, bx, by, cx, cy] = [vertices[2 * a], vertices[2 * a + 1], vertices[2 * b], vertices[2 * b + 1], vertices[2 * c], vertices[2 * c + 1]];
    assert.ok(orient2d(ax, ay, bx, by, cx, cy) > 0, `${where}: triangle ${t} (${a} ${b} ${c}) is not in Delaunator's order (robust-predicates orient2d > 0)`);
    for (const [u, v, w] of [[a, b, c], [b, c, a], [c, a, b]]) {
      assert.ok(!directed.has(`${u}>${v}`), `${where}: directed edge ${u}->${v} in two triangles`);
      directed.set(`${u}>${v}`, { t, opposite: w });
    }
    used[a] = used[b] = used[c] = 1;
  }
  const unused = used.indexOf(0);
  assert.equal(unused, -1, `${where}: vertex ${unused} is in no triangle`);

  const meshSegments = new Set();
  for (let k = 0; k < segments.length; k += 2) {
    const [a, b] = [segments[k], segments[k + 1]];
    assert.ok(a !== b && Math.max(a, b) < nv, `${where}: mesh segment ${k / 2}`);
    assert.ok(directed.has(`${a}>${b}`) || directed.has(`${b}>${a}`), `${where}: mesh segment ${a}-${b} is not a mesh edge`);
    assert.ok(!meshSegments.has(key(a, b)), `${where}: mesh segment ${a}-${b} twice`);
    meshSegments.add(key(a, b));
  }

  // Every input segment is a chain of mesh segments joining its ends through vertices on it.
  const adjacency = new Map();
  for (let k = 0; k < segments.length; k += 2) {
    for (const [a, b] of [[segments[k], segments[k + 1]], [segments[k + 1], segments[k]]]) {
      if (!adjacency.has(a)) adjacency.set(a, []);
      adjacency.get(a).push(b);
    }
  }
  let chained = 0;
  for (let s = 0; s < input.segments.length; s += 2) {
    const [p, q] = [input.segments[s], input.segments[s + 1]];
    let at = p;
    let from = -1;
    let lastT = 0;
    let steps = 0;
    while (at !== q) {
      const onward = (adjacency.get(at) ?? []).filter((v) => {
        if (v === from) return false;
        if (v === q) return true;
        const { t, off } = along(vertices, p, q, vertices[2 * v], vertices[2 * v + 1]);
        return t > lastT && t < 1 && off <= ON_SEGMENT;
      });
      assert.equal(onward.length, 1, `${where}: input segment ${s / 2} (${p}-${q}): ${onward.length} ways on from vertex ${at}`);
      from = at;
      at = onward[0];
      if (at !== q) lastT = along(vertices, p, q, vertices[2 * at], vertices[2 * at + 1]).t;
      steps++;
      assert.ok(steps <= segments.length, `${where}: input segment ${s / 2}: the chain does not end`);
    }
    chained += steps;
  }
  assert.equal(chained, segments.length / 2, `${where}: the mesh segments are exactly the input segments' chains`);

  // Boundary edges (one triangle) are segments; constrained Delaunay across the others.
  const seen = new Set();
  for (const [name, { t }] of directed) {
    const [u, v] = name.split('>').map(Number);
    const twin = directed.get(`${v}>${u}`);
    if (!twin) {
      assert.ok(meshSegments.has(key(u, v)), `${where}: boundary edge ${u}-${v} (triangle ${t}) is not a segment`);
      continue;
    }
    if (seen.has(key(u, v))) continue;
    seen.add(key(u, v));
    if (meshSegments.has(key(u, v)) && !options.acrossSegments) continue;
    const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
    const d = twin.opposite;
    const s = incircle(vertices[2 * a], vertices[2 * a + 1], vertices[2 * b], vertices[2 * b + 1], vertices[2 * c], vertices[2 * c + 1], vertices[2 * d], vertices[2 * d + 1]);
    assert.ok(s >= 0, `${where}: edge ${u}-${v} is not ${meshSegments.has(key(u, v)) ? '' : 'constrained '}Delaunay: vertex ${d} is inside the circumcircle of triangle ${t}`);
  }

  // Areas, carving, and the bounds.
  const per = measure(vertices, triangles);
  const total = per.reduce((s, m) => s + m.area, 0);
  assert.ok(Math.abs(total - dom.area) <= AREA_REL * dom.area, `${where}: triangles cover ${total}, the domain is ${dom.area}`);
  for (let t = 0; t < per.length; t++) {
    const [x, y] = per[t].centroid;
    assert.ok(inRing(dom.outer, x, y), `${where}: triangle ${t}'s centroid (${x}, ${y}) is outside the domain`);
    const hole = dom.holes.findIndex((h) => inRing(h, x, y));
    assert.equal(hole, -1, `${where}: triangle ${t}'s centroid (${x}, ${y}) is in hole ${hole}`);
    if (options.minAngle !== undefined) {
      assert.ok(per[t].minAngle >= options.minAngle - ANGLE_TOL, `${where}: triangle ${t} has an angle of ${per[t].minAngle} < ${options.minAngle} degrees`);
    }
    if (options.maxArea) {
      assert.ok(per[t].area <= options.maxArea * (1 + AREA_BOUND_REL), `${where}: triangle ${t} has area ${per[t].area} > maxArea ${options.maxArea}`);
    }
    if (options.size) {
      const bound = options.size(x, y);
      assert.ok(per[t].area <= bound * (1 + AREA_BOUND_REL), `${where}: triangle ${t} has area ${per[t].area} > size(${x}, ${y}) = ${bound}`);
    }
  }
  return per;
}

/** Every mesh vertex outside each triangle's circumcircle (brute force, exact): truly Delaunay. */
export function checkEmptyCircles(mesh, where) {
  const { vertices: p, triangles } = mesh;
  const nv = p.length / 2;
  for (let t = 0; t < triangles.length / 3; t++) {
    const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
    for (let v = 0; v < nv; v++) {
      if (v === a || v === b || v === c) continue;
      const s = incircle(p[2 * a], p[2 * a + 1], p[2 * b], p[2 * b + 1], p[2 * c], p[2 * c + 1], p[2 * v], p[2 * v + 1]);
      assert.ok(s >= 0, `${where}: vertex ${v} (${p[2 * v]}, ${p[2 * v + 1]}) is strictly inside the circumcircle of triangle ${t} (${a} ${b} ${c})`);
    }
  }
}
