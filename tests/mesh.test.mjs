// Quality meshing through the packed package: refine (Ruppert), constrained, conforming,
// triangulatePolygon and the step-by-step Refiner. Every property is checked here independently of
// the library (tests/mesh-helpers.mjs: exact predicates from robust-predicates, angles by atan2,
// areas by the shoelace formula), on seeded random polygons with holes and on a few fixed domains.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { refine, constrained, conforming, triangulatePolygon, Refiner } from 'crustmesh';
import { orient2d, incircle } from 'robust-predicates';
import { exact } from './helpers.mjs';
import { ANGLE_TOL, ON_SEGMENT, along, onSegment, checkMesh, checkEmptyCircles, domain, measure, randomDomain, inRing, vectorAngle } from './mesh-helpers.mjs';

await init();

const SEEDS = [1, 2, 3, 4];
const ANGLES = [20, 25, 30];
const REASONS = ['smallInputAngle', 'budget', 'noPlace'];

/** The statistics agree with the triangles: angle range and histogram, nothing unfixed. */
function checkStats(mesh, where, minAngle) {
  const per = measure(mesh.vertices, mesh.triangles);
  const s = mesh.stats;
  assert.equal(s.complete, true, `${where}: complete`);
  assert.deepEqual([...s.unfixed], [], `${where}: nothing unfixed`);
  assert.deepEqual(s.unfixedReasons, [], `${where}: no reasons`);
  const lowest = Math.min(...per.map((p) => p.minAngle));
  assert.ok(Math.abs(s.minAngle - lowest) < 1e-6, `${where}: stats.minAngle ${s.minAngle}, measured ${lowest}`);
  assert.ok(s.minAngle >= minAngle - ANGLE_TOL, `${where}: stats.minAngle ${s.minAngle}`);
  assert.ok(s.maxAngle <= 180 - 2 * minAngle + 1e-6, `${where}: a ${minAngle} degree bound implies a largest angle <= ${180 - 2 * minAngle}, got ${s.maxAngle}`);
  assert.equal(s.angleHistogram.length, 180);
  assert.equal(s.angleHistogram.reduce((a, b) => a + b, 0), mesh.triangles.length, `${where}: three angles per triangle in the histogram`);
  assert.equal(s.angleHistogram.findIndex((c) => c > 0), Math.floor(s.minAngle), `${where}: the first histogram bin holds the smallest angle`);
  assert.ok(s.segmentSplits <= s.steinerPoints, `${where}: segment splits are Steiner points`);
}

for (const seed of SEEDS) {
  const dom = randomDomain(seed);
  for (const minAngle of ANGLES) {
    test(`refine ${dom.name} (${dom.holes.length} holes) at ${minAngle} degrees: complete, every angle >= ${minAngle}, Delaunator's order, area, carving, segment chains, constrained Delaunay`, () => {
      const mesh = refine(dom.pslg, { minAngle });
      checkMesh(mesh, dom, { minAngle, steiner: mesh.stats.steinerPoints });
      checkStats(mesh, dom.name, minAngle);
    });
    test(`refine ${dom.name} at ${minAngle} degrees with maxArea 0.004: every triangle within the area bound too`, () => {
      const maxArea = 0.004;
      const mesh = refine(dom.pslg, { minAngle, maxArea });
      checkMesh(mesh, dom, { minAngle, maxArea, steiner: mesh.stats.steinerPoints });
      checkStats(mesh, dom.name, minAngle);
      assert.ok(mesh.triangles.length / 3 >= dom.area / maxArea, 'at least area / maxArea triangles');
    });
  }
}

test('constrained(pslg): no new vertices, the domain exactly, constrained Delaunay', () => {
  for (const seed of [...SEEDS, 11, 12]) {
    const dom = randomDomain(seed);
    const mesh = constrained(dom.pslg);
    checkMesh(mesh, dom, { steiner: 0 });
    assert.equal(mesh.vertices.length, dom.pslg.vertices.length, `${dom.name}: the vertices are the input's`);
    assert.equal(mesh.stats.steinerPoints, 0);
    assert.equal(mesh.stats.complete, true);
    // A triangulation of a polygon with h holes and n vertices has n + 2h - 2 triangles.
    const n = dom.pslg.vertices.length / 2;
    assert.equal(mesh.triangles.length / 3, n + 2 * dom.holes.length - 2, `${dom.name}: triangle count`);
    assert.equal(mesh.segments.length, dom.pslg.segments.length, `${dom.name}: the mesh segments are the input segments`);
  }
});

/** A 3 x 3 grid of square holes in the unit square, with narrow corridors between them. */
function gridOfHoles() {
  const holes = [];
  const seeds = [];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const [x, y, side] = [0.03 + 0.33 * i, 0.03 + 0.33 * j, 0.28];
      holes.push([x, y, x + side, y, x + side, y + side, x, y + side]);
      seeds.push(x + side / 2, y + side / 2);
    }
  }
  return { holes, seeds };
}

test('conforming(pslg): Steiner points only on segments, and every triangle truly Delaunay (empty circumcircles)', () => {
  const slot = domain('square with a thin slot', [0, 0, 8, 0, 8, 8, 0, 8], [[0.5, 3.99, 7.5, 3.99, 7.5, 4.01, 0.5, 4.01]], [4, 4]);
  const { holes, seeds } = gridOfHoles();
  const grid = domain('a 3x3 grid of square holes with narrow corridors', [0, 0, 1, 0, 1, 1, 0, 1], holes, seeds);
  const r5 = (5 * Math.PI) / 180;
  const inner = domain('two inner segments at 5 degrees', [-1, -1, 1, -1, 1, 1, -1, 1], [], [], { vertices: [0, 0, 0.8, 0, 0.8 * Math.cos(r5), 0.8 * Math.sin(r5)], segments: [0, 1, 0, 2] });
  let splits = 0;
  for (const dom of [...SEEDS.map(randomDomain), slot, grid, inner]) {
    const mesh = conforming(dom.pslg);
    checkMesh(mesh, dom, { acrossSegments: true, steiner: mesh.stats.steinerPoints });
    checkEmptyCircles(mesh, dom.name);
    assert.equal(mesh.stats.complete, true);
    assert.equal(mesh.stats.segmentSplits, mesh.stats.steinerPoints, `${dom.name}: every Steiner point is a segment split`);
    const { vertices: v } = mesh;
    const input = dom.pslg;
    for (let k = input.vertices.length / 2; k < v.length / 2; k++) {
      let on = false;
      for (let s = 0; s < input.segments.length && !on; s += 2) {
        on = onSegment(input.vertices, input.segments[s], input.segments[s + 1], v[2 * k], v[2 * k + 1]);
      }
      assert.ok(on, `${dom.name}: Steiner point ${k} (${v[2 * k]}, ${v[2 * k + 1]}) is on no input segment`);
    }
    splits += mesh.stats.steinerPoints;
  }
  assert.ok(splits > 50, `the corridors and the slot need splits (${splits})`);
  // A budget below what is needed ends the work: complete false.
  const needed = conforming(grid.pslg).stats.steinerPoints;
  const budget = conforming(grid.pslg, { maxSteiner: needed - 1 });
  assert.equal(budget.stats.complete, false);
  assert.ok(budget.stats.steinerPoints <= needed - 1);
  checkMesh(budget, grid, { steiner: budget.stats.steinerPoints });
});

test('refine on narrow corridors (a grid of holes), scaled by 1e-6 and 1e6 and moved by 1000: the same guarantees at any scale', () => {
  const { holes, seeds } = gridOfHoles();
  for (const [scale, shift] of [[1, 0], [1e-6, 0], [1e6, 0], [1, 1000]]) {
    const f = (ring) => ring.map((c) => c * scale + shift);
    const dom = domain(`grid of holes x ${scale} + ${shift}`, f([0, 0, 1, 0, 1, 1, 0, 1]), holes.map(f), f(seeds));
    for (const minAngle of [20, 30]) {
      const maxArea = 0.002 * scale * scale;
      const mesh = refine(dom.pslg, { minAngle, maxArea });
      checkMesh(mesh, dom, { minAngle, maxArea, steiner: mesh.stats.steinerPoints });
      checkStats(mesh, dom.name, minAngle);
    }
    const base = randomDomain(6);
    const moved = domain(`${base.name} x ${scale} + ${shift}`, f(base.outer), base.holes.map(f), f([...base.pslg.holes]));
    const mesh = refine(moved.pslg, { minAngle: 30 });
    checkMesh(mesh, moved, { minAngle: 30, steiner: mesh.stats.steinerPoints });
    checkStats(mesh, moved.name, 30);
  }
});

/** Exact twice-area of the triangles (as BigInt, scaled by 2^2148), positive for Delaunator's order. */
function exactTwiceArea(coords, triangles) {
  const X = (i) => exact(coords[2 * i]);
  const Y = (i) => exact(coords[2 * i + 1]);
  let sum = 0n;
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    sum -= (X(b) - X(a)) * (Y(c) - Y(a)) - (Y(b) - Y(a)) * (X(c) - X(a));
  }
  return sum;
}

/** Exact twice the (unsigned) shoelace area of the vertices from..to of a flat ring list. */
function exactRingArea(coords, from, to) {
  let s = 0n;
  for (let i = from; i < to; i++) {
    const j = i + 1 < to ? i + 1 : from;
    s += exact(coords[2 * i]) * exact(coords[2 * j + 1]) - exact(coords[2 * j]) * exact(coords[2 * i + 1]);
  }
  return s < 0n ? -s : s;
}

/** Polygons in earcut's input style: each random domain's outer ring, then its hole rings. */
function polygonCases(withHoles) {
  const cases = [];
  for (const seed of [...SEEDS, 21, 22, 23]) {
    const dom = randomDomain(seed);
    const coords = [...dom.outer];
    const holeIndices = [];
    for (const h of withHoles ? dom.holes : []) {
      holeIndices.push(coords.length / 2);
      coords.push(...h);
    }
    cases.push({ name: dom.name, coords, holeIndices, outer: dom.outer, holes: withHoles ? dom.holes : [] });
  }
  return cases;
}

/** Checks triangulatePolygon on one case: ids into the input, Delaunator's order, the exact area of
 * the outer ring minus the holes, every triangle inside, ring edges on the boundary, constrained
 * Delaunay inside. */
function checkPolygon({ name, coords, holeIndices, outer, holes }) {
  const copy = [...coords];
  const triangles = holeIndices === undefined ? triangulatePolygon(Float64Array.from(coords)) : triangulatePolygon(coords, holeIndices);
  assert.deepEqual(coords, copy, `${name}: input not modified`);
  assert.ok(triangles instanceof Uint32Array, `${name}: a Uint32Array`);
  assert.equal(triangles.length % 3, 0);
  const n = coords.length / 2;
  assert.ok(triangles.every((v) => v < n), `${name}: indices into the input`);
  assert.equal(new Set(triangles).size, n, `${name}: every vertex used`);
  // Euler: a triangulation of a polygon with n vertices and h holes has n + 2h - 2 triangles.
  assert.equal(triangles.length / 3, n + 2 * holes.length - 2, `${name}: n + 2h - 2 triangles`);
  const edges = new Map();
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    assert.ok(orient2d(coords[2 * a], coords[2 * a + 1], coords[2 * b], coords[2 * b + 1], coords[2 * c], coords[2 * c + 1]) > 0, `${name}: triangle ${t / 3} in Delaunator's order`);
    for (const [u, v, w] of [[a, b, c], [b, c, a], [c, a, b]]) edges.set(`${u}>${v}`, { t, w });
    const [x, y] = [(coords[2 * a] + coords[2 * b] + coords[2 * c]) / 3, (coords[2 * a + 1] + coords[2 * b + 1] + coords[2 * c + 1]) / 3];
    assert.ok(inRing(outer, x, y), `${name}: triangle ${t / 3} (${a} ${b} ${c}) outside the polygon`);
    const hole = holes.findIndex((h) => inRing(h, x, y));
    assert.equal(hole, -1, `${name}: triangle ${t / 3} (${a} ${b} ${c}) is in hole ${hole}`);
  }
  // Exactly the polygon's area: the exact sum of the triangles equals the outer ring minus the holes.
  const starts = [0, ...(holeIndices ?? []), n];
  let expected = exactRingArea(coords, starts[0], starts[1]);
  for (let k = 1; k + 1 < starts.length; k++) expected -= exactRingArea(coords, starts[k], starts[k + 1]);
  assert.ok(exactTwiceArea(coords, triangles) === expected, `${name}: the triangles' exact area is the polygon's`);
  // Every ring edge is a triangle edge (on the boundary), and the rest is constrained Delaunay.
  const ring = new Set();
  for (let k = 0; k + 1 < starts.length; k++) {
    for (let i = starts[k]; i < starts[k + 1]; i++) {
      const j = i + 1 < starts[k + 1] ? i + 1 : starts[k];
      assert.ok(edges.has(`${i}>${j}`) !== edges.has(`${j}>${i}`), `${name}: ring edge ${i}-${j} is a boundary edge`);
      ring.add(`${i}>${j}`).add(`${j}>${i}`);
    }
  }
  for (const [e, { t }] of edges) {
    const [u, v] = e.split('>').map(Number);
    const twin = edges.get(`${v}>${u}`);
    if (ring.has(e)) continue;
    assert.ok(twin, `${name}: interior edge ${u}-${v} has two triangles`);
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    const d = twin.w;
    assert.ok(incircle(coords[2 * a], coords[2 * a + 1], coords[2 * b], coords[2 * b + 1], coords[2 * c], coords[2 * c + 1], coords[2 * d], coords[2 * d + 1]) >= 0, `${name}: edge ${u}-${v} is not Delaunay`);
  }
}

test("triangulatePolygon(coords) in earcut's style, no holes: a Uint32Array of input ids covering the polygon exactly", () => {
  // Random star-shaped rings, a non-convex L (clockwise with y up: earcut accepts either) with
  // holeIndices omitted, and a comb.
  const L = [0, 0, 0, 2, 1, 2, 1, 1, 2, 1, 2, 0];
  const comb = [0, 0, 8, 0, 8, 1];
  for (let i = 8; i > 0; i--) comb.push(i - 0.5, 4, i - 1, 1);
  for (const c of [...polygonCases(false), { name: 'L', coords: L, holeIndices: undefined, outer: L, holes: [] }, { name: 'comb', coords: comb, holeIndices: [], outer: comb, holes: [] }]) {
    checkPolygon(c);
  }
});

test("triangulatePolygon(coords, holeIndices) with holes: the holes are left out", () => {
  const square = { name: 'square with a square hole', coords: [0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 1, 3, 3, 3, 3, 1], holeIndices: [4], outer: [0, 0, 4, 0, 4, 4, 0, 4], holes: [[1, 1, 1, 3, 3, 3, 3, 1]] };
  for (const c of [square, ...polygonCases(true)]) checkPolygon(c);
});

test('offCenters: off-centres and circumcentres both meet 30 degrees; off-centres use fewer points in total', () => {
  const totals = { true: 0, false: 0 };
  for (const seed of [...SEEDS, 5, 6]) {
    const dom = randomDomain(seed);
    for (const offCenters of [true, false]) {
      const mesh = refine(dom.pslg, { minAngle: 30, offCenters });
      checkMesh(mesh, dom, { minAngle: 30, steiner: mesh.stats.steinerPoints });
      checkStats(mesh, `${dom.name} offCenters ${offCenters}`, 30);
      totals[offCenters] += mesh.stats.steinerPoints;
    }
  }
  assert.ok(totals.true < totals.false, `off-centres ${totals.true} points, circumcentres ${totals.false}`);
});

test("encroachment 'circle' and 'lens', order 'worstFirst' and 'shortestEdge': all meet the bound; with circles every subsegment is Delaunay too", () => {
  const splits = { lens: 0, circle: 0 };
  for (const seed of [...SEEDS, 5, 6]) {
    const dom = randomDomain(seed);
    for (const encroachment of ['lens', 'circle']) {
      for (const order of ['shortestEdge', 'worstFirst']) {
        for (const minAngle of [25, 30]) {
          const mesh = refine(dom.pslg, { minAngle, encroachment, order, maxArea: 0.05 });
          checkMesh(mesh, dom, { minAngle, maxArea: 0.05, acrossSegments: encroachment === 'circle', steiner: mesh.stats.steinerPoints });
          checkStats(mesh, `${dom.name} ${encroachment} ${order}`, minAngle);
          splits[encroachment] += mesh.stats.segmentSplits;
        }
      }
    }
  }
  assert.ok(splits.lens <= splits.circle, `segment splits: lenses ${splits.lens}, circles ${splits.circle}`);
});

test('a size function (x, y) => area that varies is respected at every triangle centroid, with maxArea and region bounds', () => {
  const size = (x, y) => 0.0005 + 0.02 * (x + 1.5) * (x + 1.5) + 0.01 * Math.abs(y);
  for (const seed of SEEDS.slice(0, 2)) {
    const dom = randomDomain(seed);
    const calls = [];
    const mesh = refine(dom.pslg, { minAngle: 25, size: (x, y) => (calls.push([x, y]), size(x, y)) });
    assert.ok(calls.length > 0 && calls.every(([x, y]) => typeof x === 'number' && typeof y === 'number'), 'called with numbers');
    checkMesh(mesh, dom, { minAngle: 25, size, steiner: mesh.stats.steinerPoints });
    const per = measure(mesh.vertices, mesh.triangles);
    const west = per.filter((p) => p.centroid[0] < -0.5).map((p) => p.area);
    const east = per.filter((p) => p.centroid[0] > 0.5).map((p) => p.area);
    const mean = (a) => a.reduce((s, v) => s + v, 0) / a.length;
    assert.ok(mean(west) < mean(east) / 3, `graded: mean area west ${mean(west)}, east ${mean(east)}`);
    // Both bounds at once: the smaller wins.
    const both = refine(dom.pslg, { minAngle: 25, size, maxArea: 0.01 });
    checkMesh(both, dom, { minAngle: 25, size, maxArea: 0.01 });
  }
  // A region's maxArea bounds its triangles only, and labels them.
  const square = domain('square with a wall', [0, 0, 1, 0, 2, 0, 2, 1, 1, 1, 0, 1], [], [], { vertices: [], segments: [] });
  square.pslg.segments = Uint32Array.from([...square.pslg.segments, 1, 4]);
  square.pslg.regions = Float64Array.from([0.5, 0.5, 7, 0.002]);
  const mesh = refine(square.pslg, { minAngle: 20 });
  const per = checkMesh(mesh, square, { minAngle: 20 });
  per.forEach((p, t) => {
    const left = p.centroid[0] < 1;
    assert.equal(mesh.triangleAttributes[t], left ? 7 : 0, `triangle ${t}: the region's attribute`);
    if (left) assert.ok(p.area <= 0.002 * (1 + 1e-12), `triangle ${t}: the region's area bound`);
  });
  assert.ok(per.some((p) => p.centroid[0] > 1 && p.area > 0.002), 'the bound is the region\'s only');
});

test('maxSteiner: a small budget ends the work, stats.complete false, no more points than allowed, still a valid mesh', () => {
  for (const seed of SEEDS) {
    const dom = randomDomain(seed);
    for (const maxSteiner of [0, 1, 5]) {
      const mesh = refine(dom.pslg, { minAngle: 30, maxArea: 0.01, maxSteiner });
      assert.equal(mesh.stats.complete, false, `${dom.name}, budget ${maxSteiner}`);
      assert.ok(mesh.stats.steinerPoints <= maxSteiner, `${mesh.stats.steinerPoints} > ${maxSteiner}`);
      checkMesh(mesh, dom, { steiner: mesh.stats.steinerPoints });
      const per = measure(mesh.vertices, mesh.triangles);
      const below = per.flatMap((p, t) => (p.minAngle < 30 - ANGLE_TOL ? [t] : []));
      assert.deepEqual([...mesh.stats.unfixed], below, 'unfixed: the triangles below the bound');
      assert.ok(mesh.stats.unfixedReasons.every((r) => r === 'budget'), `reasons ${mesh.stats.unfixedReasons}`);
    }
  }
});

test('Refiner: step() until done; events agree with the final stats and the vertices; intermediate meshes are valid; free()', () => {
  const comb = [0, 0, 8, 0, 8, 1];
  for (let i = 8; i > 0; i--) comb.push(i - 0.5, 4, i - 1, 1);
  const cases = [
    [randomDomain(1), { minAngle: 30, maxArea: 0.02 }],
    [randomDomain(2), { minAngle: 30, offCenters: false }],
    [randomDomain(3), { minAngle: 25, encroachment: 'circle', order: 'worstFirst' }],
    [domain('a comb with 19 degree teeth', comb), { minAngle: 25, maxArea: 0.05 }],
  ];
  for (const [dom, options] of cases) {
    const nIn = dom.pslg.vertices.length / 2;
    const r = new Refiner(dom.pslg, options);
    assert.equal(r.done, false);
    const events = [];
    const snapshots = new Set([0, 1, 2, 5, 17, 60]);
    for (let k = 0; ; k++) {
      if (snapshots.has(k)) {
        const m = r.mesh();
        checkMesh(m, { ...dom, name: `${dom.name} after ${k} steps` }, { steiner: r.steinerPoints });
      }
      const e = r.step();
      events.push(e);
      if (e.type === 'done') break;
      assert.ok(k < 100000, 'the refiner ends');
    }
    assert.equal(r.done, true);
    assert.deepEqual(r.step(), { type: 'done', complete: true }, 'done stays done');
    const final = r.mesh();
    const count = (type) => events.filter((e) => e.type === type).length;
    const s = final.stats;
    assert.equal(count('done'), 1);
    assert.equal(events.at(-1).complete, s.complete);
    assert.equal(count('splitSegment'), s.segmentSplits, 'splitSegment events = segmentSplits');
    assert.equal(count('splitSegment') + count('insertOffCenter') + count('insertCircumcenter'), s.steinerPoints, 'inserting events = steinerPoints');
    assert.equal(count('rejectCandidate'), s.rejected, 'rejectCandidate events = rejected');
    assert.equal(r.steinerPoints, s.steinerPoints);
    if (options.offCenters === false) assert.equal(count('insertOffCenter'), 0, 'no off-centres when asked for circumcentres');
    if (dom.name.includes('comb')) {
      assert.ok(events.some((e) => e.type === 'skipTriangle' && e.reason === 'smallInputAngle'), 'the comb: triangles left at small input angles');
      assert.ok(events.some((e) => e.type === 'splitSegment' && e.shell), 'the comb: concentric-shell splits');
      assert.equal(s.unfixed.length > 0 && s.unfixedReasons.every((x) => x === 'smallInputAngle'), true, 'the comb: unfixed at small angles');
    }
    // The k-th inserting event added vertex nIn + k, exactly at its point; split points lie on their
    // subsegment; event triangles are in Delaunator's order, and a Steiner point for a triangle lies
    // strictly inside its circumcircle (off-centre or circumcentre).
    const at = (i) => [final.vertices[2 * i], final.vertices[2 * i + 1]];
    let k = 0;
    for (const e of events) {
      if (e.triangle) {
        const [a, b, c] = e.triangle.map(at);
        assert.ok(orient2d(...a, ...b, ...c) > 0, `${e.type} ${e.triangle}: Delaunator's order`);
        if (e.type.startsWith('insert')) assert.ok(incircle(...a, ...b, ...c, ...e.point) < 0, `${e.type} ${e.triangle}: the point is inside the circumcircle`);
      }
      if (e.type === 'splitSegment' || e.type === 'insertOffCenter' || e.type === 'insertCircumcenter') {
        const v = nIn + k++;
        assert.deepEqual([final.vertices[2 * v], final.vertices[2 * v + 1]], e.point, `event ${events.indexOf(e)} (${e.type}) made vertex ${v}`);
        if (e.type === 'splitSegment') {
          const [a, b] = e.segment;
          assert.ok(a < v && b < v, 'the subsegment existed before');
          const { t, off } = along(final.vertices, a, b, e.point[0], e.point[1]);
          assert.ok(t > 0 && t < 1 && off <= ON_SEGMENT, `split point inside its subsegment (t ${t}, off ${off})`);
          assert.equal(typeof e.shell, 'boolean');
        } else {
          assert.ok(e.triangle.every((x) => x < v), 'the triangle existed before');
        }
      } else if (e.type === 'rejectCandidate') {
        assert.ok(e.encroached.length > 0 && e.encroached.length % 2 === 0, 'rejected for some subsegments');
      } else if (e.type === 'skipTriangle') {
        assert.ok(REASONS.includes(e.reason), e.reason);
      }
    }
    // Step by step gives what refine gives at once.
    const once = refine(dom.pslg, options);
    assert.deepEqual(final.vertices, once.vertices, 'Refiner and refine: the same vertices');
    assert.deepEqual(final.triangles, once.triangles, 'and the same triangles');
    // (At small input angles the angle bound is not checked; the area bound is.)
    checkMesh(final, dom, { minAngle: s.unfixed.length ? undefined : options.minAngle, maxArea: options.maxArea, steiner: s.steinerPoints });
    r.free();
    assert.throws(() => r.step(), /used after free/);
    r.free(); // twice is harmless
  }
  // run(n) stops after n steps.
  const r = new Refiner(randomDomain(1).pslg, { minAngle: 30 });
  const e = r.run(3);
  assert.notEqual(e.type, 'done');
  assert.equal(r.run().type, 'done');
  r.free();
});

/** The input vertices where two segments meet at less than 60 degrees, with the segments meeting there. */
function smallCorners(pslg) {
  const incident = new Map();
  for (let s = 0; s < pslg.segments.length; s += 2) {
    const [p, q] = [pslg.segments[s], pslg.segments[s + 1]];
    for (const [a, b] of [[p, q], [q, p]]) {
      if (!incident.has(a)) incident.set(a, []);
      incident.get(a).push(b);
    }
  }
  const v = pslg.vertices;
  const corners = new Map();
  for (const [c, ends] of incident) {
    for (let i = 0; i < ends.length; i++) {
      for (let j = i + 1; j < ends.length; j++) {
        const [a, b] = [ends[i], ends[j]];
        if (vectorAngle(v[2 * a] - v[2 * c], v[2 * a + 1] - v[2 * c + 1], v[2 * b] - v[2 * c], v[2 * b + 1] - v[2 * c + 1]) < 60) {
          if (!corners.has(c)) corners.set(c, new Set());
          corners.get(c).add(a).add(b);
        }
      }
    }
  }
  return corners;
}

/** Whether mesh vertex p lies on the input segment c-e (ends included). */
function onCornerSegment(vertices, c, e, p) {
  return p === c || p === e || onSegment(vertices, c, e, vertices[2 * p], vertices[2 * p + 1]);
}

test('small input angles (5 degrees on the boundary, 5 degrees between inner segments, a comb): complete, and stats.unfixed lists exactly the triangles below the bound, each at a small corner', () => {
  const r5 = (5 * Math.PI) / 180;
  const wedge = domain('a 5 degree wedge', [0, 0, 3, 0, 3 * Math.cos(r5 / 2), 3 * Math.sin(r5 / 2), 3 * Math.cos(r5), 3 * Math.sin(r5)]);
  const inner = domain('two inner segments at 5 degrees', [-1, -1, 1, -1, 1, 1, -1, 1], [], [], { vertices: [0, 0, 0.8, 0, 0.8 * Math.cos(r5), 0.8 * Math.sin(r5)], segments: [0, 1, 0, 2] });
  const teeth = 8;
  const comb = [0, 0, teeth, 0, teeth, 1];
  for (let i = teeth; i > 0; i--) comb.push(i - 0.5, 4, i - 1, 1);
  const combDomain = domain('a comb with 19 degree teeth and gaps', comb);
  for (const dom of [wedge, inner, combDomain]) {
    const corners = smallCorners(dom.pslg);
    assert.ok(corners.size > 0, `${dom.name} has small corners`);
    for (const minAngle of [20, 30]) {
      const mesh = refine(dom.pslg, { minAngle });
      const where = `${dom.name} at ${minAngle}`;
      checkMesh(mesh, dom, { steiner: mesh.stats.steinerPoints });
      assert.equal(mesh.stats.complete, true, `${where}: complete`);
      const { unfixed, unfixedReasons } = mesh.stats;
      assert.ok(unfixed instanceof Uint32Array);
      assert.equal(unfixedReasons.length, unfixed.length, `${where}: a reason per unfixed triangle`);
      assert.ok(unfixed.length > 0, `${where}: the triangles at the corner cannot meet the bound`);
      const per = measure(mesh.vertices, mesh.triangles);
      const listed = new Set(unfixed);
      per.forEach((p, t) => {
        if (listed.has(t)) assert.ok(p.minAngle < minAngle + ANGLE_TOL, `${where}: triangle ${t} is listed but has ${p.minAngle} degrees`);
        else assert.ok(p.minAngle >= minAngle - ANGLE_TOL, `${where}: triangle ${t} has ${p.minAngle} degrees and is not listed`);
      });
      unfixed.forEach((t, k) => {
        assert.equal(unfixedReasons[k], 'smallInputAngle', `${where}: triangle ${t}'s reason`);
        // Its shortest edge joins two points on the segments of one small corner.
        const ids = per[t].ids;
        const v = mesh.vertices;
        const len = (i, j) => Math.hypot(v[2 * ids[i]] - v[2 * ids[j]], v[2 * ids[i] + 1] - v[2 * ids[j] + 1]);
        const [i, j] = [[0, 1], [1, 2], [2, 0]].reduce((best, e) => (len(...e) < len(...best) ? e : best));
        const at = [...corners].some(([c, ends]) => [ids[i], ids[j]].every((p) => [...ends].some((e) => onCornerSegment(v, c, e, p))));
        assert.ok(at, `${where}: unfixed triangle ${t} (${ids}) is not at a small input corner`);
        // The corner it names: two input segments ending at the apex, the shortest edge's ends on
        // them (one each), at the same distance from the apex within 0.1% (Triangle's rule).
        const [apex, s1, s2] = mesh.stats.unfixedCorners.subarray(3 * k, 3 * k + 3);
        const seg = dom.pslg.segments;
        assert.notEqual(s1, s2, `${where}: triangle ${t} names one segment twice`);
        for (const s of [s1, s2]) assert.ok([seg[2 * s], seg[2 * s + 1]].includes(apex), `${where}: segment ${s} does not end at ${apex}`);
        const onSeg = (p, s) => onCornerSegment(v, apex, seg[2 * s] === apex ? seg[2 * s + 1] : seg[2 * s], p);
        const [p, q] = [ids[i], ids[j]];
        const nInput = dom.pslg.vertices.length / 2;
        assert.ok(p >= nInput && q >= nInput, `${where}: triangle ${t}'s shortest edge ends at an input vertex`);
        assert.ok((onSeg(p, s1) && onSeg(q, s2)) || (onSeg(p, s2) && onSeg(q, s1)), `${where}: triangle ${t}'s shortest edge is not on segments ${s1}, ${s2}`);
        const d2 = (w) => (v[2 * w] - v[2 * apex]) ** 2 + (v[2 * w + 1] - v[2 * apex + 1]) ** 2;
        assert.ok(d2(p) < 1.001 * d2(q) && d2(p) > 0.999 * d2(q), `${where}: triangle ${t}: shell distances ${d2(p)}, ${d2(q)}`);
      });
      assert.ok(mesh.stats.minAngle < minAngle);
    }
  }
});

test('maxArea holds next to small input angles too (as Triangle -q20 -a0.001 does on the same wedge)', () => {
  const r5 = (5 * Math.PI) / 180;
  const wedge = domain('a 5 degree wedge', [0, 0, 3, 0, 3 * Math.cos(r5 / 2), 3 * Math.sin(r5 / 2), 3 * Math.cos(r5), 3 * Math.sin(r5)]);
  const comb = [0, 0, 8, 0, 8, 1];
  for (let i = 8; i > 0; i--) comb.push(i - 0.5, 4, i - 1, 1);
  for (const [dom, maxArea] of [[wedge, 0.001], [domain('a comb', comb), 0.05]]) {
    const mesh = refine(dom.pslg, { minAngle: 20, maxArea });
    assert.equal(mesh.stats.complete, true);
    checkMesh(mesh, dom, { maxArea });
  }
});

test('errors are Errors naming the problem, and the next call still works', () => {
  const square = { vertices: [0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 3, 1, 3, 3, 1, 3], segments: [0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4], holes: [2, 2] };
  const good = () => {
    const m = refine(square, { minAngle: 30 });
    checkMesh(m, domain('square with a hole', [0, 0, 4, 0, 4, 4, 0, 4], [[1, 1, 3, 1, 3, 3, 1, 3]], [2, 2]), { minAngle: 30 });
  };
  const cases = [
    ['segment to a missing vertex', () => refine({ ...square, segments: [...square.segments, 3, 9] }), /segments: segment 8 names vertex 9, but there are 8 vertices/],
    ['zero-length segment', () => refine({ ...square, segments: [...square.segments, 2, 2] }), /segment 8 \(2 - 2\) has length zero/],
    ['zero-length segment between copies of a vertex', () => refine({ vertices: [...square.vertices, 4, 4], segments: [...square.segments, 2, 8], holes: [2, 2] }), /segment 8 \(2 - 8\) has length zero/],
    ['crossing segments', () => refine({ ...square, vertices: [...square.vertices, 0.2, 0.2, 0.8, 0.6, 0.2, 0.6, 0.8, 0.2], segments: [...square.segments, 8, 9, 10, 11] }), /segments: segments 8 and 9 cross/],
    ['a vertex inside a segment', () => refine({ ...square, segments: [...square.segments, 0, 6] }), /segments: segments 4 and 8 touch: a vertex of one lies inside the other/],
    ['hole seed outside', () => refine({ ...square, holes: [2, 2, 5, 5] }), /holes: hole 1 at \(5, 5\) is outside the domain/],
    ['region seed outside', () => refine({ ...square, regions: [-1, 2, 1, 0] }), /regions: region 0 at \(-1, 2\) is outside the domain/],
    ['NaN coordinate', () => refine({ ...square, vertices: [0, 0, 4, NaN, ...square.vertices.slice(4)] }), /vertices\[3\] is NaN/],
    ['a string coordinate', () => refine({ ...square, vertices: ['0', ...square.vertices.slice(1)] }), /pslg\.vertices\[0\] is the string "0"/],
    ['a negative vertex id', () => refine({ ...square, segments: [0, -1] }), /pslg\.segments\[1\] is -1/],
    ['an odd number of segment ids', () => refine({ ...square, segments: [0, 1, 1] }), /segments: length 3 is not a multiple of 2/],
    ['regions not in fours', () => refine({ ...square, regions: [0.5, 0.5, 1] }), /regions: length 3 is not a multiple of 4/],
    ['collinear vertices', () => refine({ vertices: [0, 0, 1, 0, 2, 0], segments: [0, 1, 1, 2] }), /pslg: the vertices are collinear: the domain has no area/],
    ['segments enclosing nothing', () => refine({ vertices: [0, 0, 1, 0, 0, 1], segments: [0, 1, 1, 2] }), /pslg: the segments enclose no area/],
    ['an unknown PSLG field', () => refine({ ...square, hole: [2, 2] }), /pslg: unknown field `hole`/],
    ['unknown option name', () => refine(square, { minAngel: 30 }), /options: unknown field `minAngel`, expected one of minAngle/],
    ['wrong option type', () => refine(square, { minAngle: 'thirty' }), /options\.minAngle: invalid type: string "thirty"/],
    ['wrong option type (boolean)', () => refine(square, { offCenters: 'yes' }), /options\.offCenters: invalid type: string "yes", expected a boolean/],
    ['bad enum value', () => refine(square, { encroachment: 'ellipse' }), /unknown variant `ellipse`, expected `circle` or `lens`/],
    ['bad order', () => refine(square, { order: 'random' }), /unknown variant `random`, expected `worstFirst` or `shortestEdge`/],
    ['angle bound out of range', () => refine(square, { minAngle: 60 }), /minAngle: 60 degrees: expected a number in \[0, 60\)/],
    ['negative budget', () => refine(square, { maxSteiner: -1 }), /options\.maxSteiner: -1/],
    ['size not a function', () => refine(square, { size: 0.1 }), /options\.size: expected a function/],
    ['size function throwing', () => refine(square, { minAngle: 30, size: () => { throw new Error('no size here'); } }), /options\.size threw: .*no size here/],
    ['size function returning a string', () => refine(square, { minAngle: 30, size: () => 'small' }), /options\.size returned "small": expected a number/],
    ['options not an object', () => refine(square, 30), /options: expected an object/],
    ['Refiner with a bad option', () => new Refiner(square, { order: 'fifo' }), /unknown variant `fifo`/],
    ['constrained with crossing segments', () => constrained({ ...square, vertices: [...square.vertices, 0.2, 0.2, 0.8, 0.6, 0.2, 0.6, 0.8, 0.2], segments: [...square.segments, 8, 9, 10, 11] }), /segments 8 and 9 cross/],
    ['conforming with an unknown option', () => conforming(square, { minAngle: 20 }), /options: unknown field `minAngle`, expected one of maxSteiner/],
    ['triangulatePolygon with a two-vertex hole', () => triangulatePolygon([0, 0, 4, 0, 4, 4, 1, 1, 2, 1], [3]), /coords: ring 1 has 2 vertices/],
    ['triangulatePolygon with hole indices not increasing', () => triangulatePolygon([0, 0, 4, 0, 4, 4, 1, 1, 2, 1, 1, 2], [3, 3]), /holeIndices\[1\] = 3/],
  ];
  for (const [what, call, message] of cases) {
    let error;
    try {
      call();
    } catch (e) {
      error = e;
    }
    assert.ok(error !== undefined, `${what}: throws`);
    assert.ok(error instanceof Error && !(error instanceof WebAssembly.RuntimeError), `${what}: a plain Error, got ${error}`);
    assert.match(error.message, message, what);
    good();
  }
  // A size function failing in the middle of step(): that step throws, and so does every later one
  // (the bound asked can no longer be honoured); the module itself goes on.
  let calls = 0;
  const r = new Refiner(square, { minAngle: 30, maxArea: 0.5, size: () => { if (++calls > 5) throw new Error('east'); return 1; } });
  assert.throws(() => r.run(), /options\.size threw: east/);
  assert.throws(() => r.step(), /options\.size threw: east/);
  r.free();
  // Failing already while the first queue is built (a plain square: two good triangles, whose size
  // is asked at once): the constructor throws.
  const plain = { vertices: [0, 0, 4, 0, 4, 4, 0, 4], segments: [0, 1, 1, 2, 2, 3, 3, 0] };
  assert.throws(() => new Refiner(plain, { minAngle: 30, size: () => { throw new Error('at once'); } }), /options\.size threw: at once/);
  good();
});

test('wrong option types name the option', () => {
  const square = { vertices: [0, 0, 1, 0, 1, 1, 0, 1], segments: [0, 1, 1, 2, 2, 3, 3, 0] };
  assert.throws(() => refine(square, { minAngle: 'thirty' }), /minAngle/);
  assert.throws(() => refine(square, { maxSteiner: 'many' }), /maxSteiner/);
  assert.throws(() => refine(square, { offCenters: 1 }), /offCenters/);
});

test('empty input (no points) gives an empty result, as Delaunator does', () => {
  for (const f of [refine, constrained, conforming]) {
    const m = f({ vertices: [], segments: [] });
    assert.deepEqual([m.vertices.length, m.triangles.length, m.segments.length], [0, 0, 0]);
  }
  assert.equal(triangulatePolygon([]).length, 0);
});

test('input arrays are not modified (typed arrays and plain arrays)', () => {
  const dom = randomDomain(3);
  const plain = { vertices: [...dom.pslg.vertices], segments: [...dom.pslg.segments], holes: [...dom.pslg.holes], regions: [0.9, 0, 3, 0.05] };
  const typed = { vertices: Float64Array.from(plain.vertices), segments: Uint32Array.from(plain.segments), holes: Float64Array.from(plain.holes), regions: Float64Array.from(plain.regions) };
  const copies = [plain, typed].map((p) => structuredClone(p));
  const options = { minAngle: 30, maxArea: 0.02, size: () => 0.03 };
  const optionsCopy = { ...options };
  for (const p of [plain, typed]) {
    refine(p, options);
    constrained(p);
    conforming(p);
    const r = new Refiner(p, options);
    r.run(10);
    r.mesh();
    r.free();
  }
  assert.deepEqual([plain, typed], copies);
  assert.deepEqual(options, optionsCopy);
  // The result does not alias the input.
  const m = refine(typed, { minAngle: 20 });
  m.vertices[0] = 12345;
  assert.notEqual(typed.vertices[0], 12345);
});

test('duplicate vertices and repeated segments: merged into the first copy, the mesh is still valid', () => {
  const dom = randomDomain(2);
  const v = [...dom.pslg.vertices];
  const n = v.length / 2;
  const pslg = { vertices: [...v, v[0], v[1]], segments: [...dom.pslg.segments, n, 1, 1, 0], holes: dom.pslg.holes };
  const mesh = refine(pslg, { minAngle: 25 });
  assert.ok(!mesh.triangles.includes(n), 'the copy is not used');
  assert.deepEqual(mesh.vertices.subarray(0, 2 * (n + 1)), Float64Array.from(pslg.vertices), 'every input vertex kept at its id');
  const rest = { vertices: Float64Array.from([...mesh.vertices.subarray(0, 2 * n), ...mesh.vertices.subarray(2 * n + 2)]) };
  const remap = (i) => (i > n ? i - 1 : i);
  const stripped = { vertices: rest.vertices, triangles: mesh.triangles.map(remap), segments: mesh.segments.map(remap), stats: mesh.stats };
  checkMesh(stripped, dom, { minAngle: 25 });
});
