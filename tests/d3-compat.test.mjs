// crustmesh's Delaunay and Voronoi against d3-delaunay 6, member by member, and its Delaunator
// against Delaunator 5, on random, grid, cocircular, coincident, one-, two-, three-point and
// collinear inputs. Where d3 depends on Delaunator's triangle order (another valid order for
// cocircular points, the start of an interior cell's ring) outputs are compared up to that order;
// where d3 jitters collinear input, what does not depend on the jitter is compared.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { Delaunay, Delaunator, triangulate } from 'crustmesh';
import * as d3 from 'd3-delaunay';
import OriginalDelaunator from 'delaunator';
import { checkDelaunay } from './helpers.mjs';

await init();

/** Corners of cells computed two ways agree to this fraction of the box diagonal. */
const TOLERANCE = 1e-9;

/** Reproducible uniform numbers in [0, 1) (mulberry32). */
function rng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const randomPoints = (n, seed) => {
  const r = rng(seed);
  return Array.from({ length: n }, () => [r() * 100, r() * 100]);
};
const grid = Array.from({ length: 49 }, (_, k) => [10 + 10 * (k % 7), 10 + 10 * Math.floor(k / 7)]);
// Twelve integer points exactly on the circle of radius 5 around (50, 50).
const cocircular = [[5, 0], [4, 3], [3, 4], [0, 5], [-3, 4], [-4, 3], [-5, 0], [-4, -3], [-3, -4], [0, -5], [3, -4], [4, -3]].map(([x, y]) => [50 + x, 50 + y]);
const coincident = (() => {
  const base = randomPoints(30, 7);
  return [...base, base[3], base[17], base[3], base[0]];
})();

/** Inputs on which d3's triangulation is unique (general position): outputs compare one to one. */
const GENERAL = {
  random: randomPoints(300, 1),
  three: [[30, 40], [60, 50], [40, 80]],
  four: [[10, 10], [90, 20], [50, 90], [45, 40]],
  random40: randomPoints(40, 2),
};
/** Inputs with cocircular points: another valid triangulation, the same cells. */
const DEGENERATE = { grid, cocircular, coincident };
const BOX = [-10, -10, 110, 110];

const close = (a, b, tol) => Math.abs(a - b) <= tol;

/** A ring without its closing point, near-repeated corners and corners on a straight side, so
 * rings built by different arithmetic compare corner by corner. */
function corners(ring, tol) {
  let pts = ring.slice(0, -1);
  for (let changed = true; changed && pts.length > 2; ) {
    changed = false;
    for (let k = 0; k < pts.length && pts.length > 2; k++) {
      const [a, b, c] = [pts[(k + pts.length - 1) % pts.length], pts[k], pts[(k + 1) % pts.length]];
      const len = Math.hypot(c[0] - a[0], c[1] - a[1]);
      const off = len === 0 ? 0 : Math.abs((c[0] - a[0]) * (b[1] - a[1]) - (c[1] - a[1]) * (b[0] - a[0])) / len;
      if (Math.hypot(b[0] - a[0], b[1] - a[1]) <= tol || off <= tol) {
        pts.splice(k, 1);
        changed = true;
        k--;
      }
    }
  }
  return pts;
}

/** Asserts that two closed rings are the same polygon, the same way round, up to rotation. */
function assertSameRing(ours, theirs, tol, what) {
  const a = corners(ours, tol);
  const b = corners(theirs, tol);
  assert.equal(a.length, b.length, `${what}: ${JSON.stringify(ours)} vs d3 ${JSON.stringify(theirs)}`);
  const shift = b.findIndex((p) => close(p[0], a[0][0], tol) && close(p[1], a[0][1], tol));
  assert.ok(shift >= 0, `${what}: no corner of d3's ring at ${a[0]}`);
  for (let k = 0; k < a.length; k++) {
    const q = b[(k + shift) % b.length];
    assert.ok(close(a[k][0], q[0], tol) && close(a[k][1], q[1], tol), `${what}: corner ${k} ${a[k]} vs d3 ${q} (same winding)`);
  }
}

const tri = (t, k) => [t[3 * k], t[3 * k + 1], t[3 * k + 2]];
/** A triangle as its rotation starting at its smallest id: keeps the winding. */
const rotKey = ([a, b, c]) => (a < b && a < c ? [a, b, c] : b < c ? [b, c, a] : [c, a, b]).join(',');
const triangleSet = (t) => new Set(Array.from({ length: t.length / 3 }, (_, k) => rotKey(tri(t, k))));
const cyclicEqual = (a, b) => a.length === b.length && (a.length === 0 || a.some((_, s) => a.every((_, k) => a[(k + s) % a.length] === b[k])));

/** Segments "x0,y0,x1,y1" of an M/L path (each M starts one), undirected, in a multiset. */
function segments(path, tol) {
  const out = [];
  for (const part of path.split('M').filter(Boolean)) {
    const pts = part.replace(/Z$/, '').split('L').map((s) => s.split(',').map(Number));
    for (let k = 0; k + 1 < pts.length; k++) out.push([pts[k], pts[k + 1]]);
    if (part.endsWith('Z') && pts.length > 2) out.push([pts[pts.length - 1], pts[0]]);
  }
  const key = ([p, q]) => {
    const [a, b] = p[0] < q[0] || (p[0] === q[0] && p[1] <= q[1]) ? [p, q] : [q, p];
    return [a, b].flat().map((v) => Math.round(v / tol)).join(',');
  };
  return out.map(key).sort();
}

/** A d3-style context recording every call. */
function recorder() {
  const calls = [];
  return {
    calls,
    moveTo: (...a) => calls.push(['M', ...a]),
    lineTo: (...a) => calls.push(['L', ...a]),
    arc: (...a) => calls.push(['A', ...a]),
    rect: (...a) => calls.push(['R', ...a]),
    closePath: () => calls.push(['Z']),
  };
}

for (const [name, points] of Object.entries(GENERAL)) {
  test(`${name}: Delaunay members equal d3-delaunay's (unique triangulation)`, () => {
    const ours = Delaunay.from(points);
    const theirs = d3.Delaunay.from(points);
    assert.deepEqual(ours.points, theirs.points, 'from() builds the same Float64Array');
    assert.deepEqual(triangleSet(ours.triangles), triangleSet(theirs.triangles), 'the same triangles, the same way round');
    assert.deepEqual([...ours.hull], [...theirs.hull], 'the hull, from Delaunator\'s start');
    assert.equal(ours.collinear, undefined);
    assert.equal(theirs.collinear, undefined);
    if (points.length === 3) {
      // One triangle: Delaunator's starts at its first seed, so every index array is d3's.
      assert.deepEqual([...ours.triangles], [...theirs.triangles], 'the triangle from d3\'s corner');
      assert.deepEqual([...ours.halfedges], [...theirs.halfedges]);
      assert.deepEqual([...ours.inedges], [...theirs.inedges]);
      assert.equal(ours.render(), theirs.render());
      assert.equal(ours.renderTriangle(0), theirs.renderTriangle(0));
    }
    const n = points.length;
    for (let i = 0; i < n; i++) {
      const a = [...ours.neighbors(i)];
      const b = [...theirs.neighbors(i)];
      if (ours._hullIndex[i] >= 0) {
        // From the hull predecessor round to the hull successor: no triangle order involved.
        assert.deepEqual(a, b, `neighbors(${i}) of a hull point, in d3's order`);
        assert.equal(ours.triangles[ours.inedges[i]], theirs.triangles[theirs.inedges[i]], `inedges[${i}] comes from the same hull point`);
        assert.equal(ours.halfedges[ours.inedges[i]], -1, `inedges[${i}] is the hull halfedge`);
      } else {
        assert.ok(cyclicEqual(a, b), `neighbors(${i}), up to the start: ${a} vs ${b}`);
      }
      const e = ours.inedges[i];
      assert.equal(ours.triangles[e % 3 === 2 ? e - 2 : e + 1], i, `inedges[${i}] ends at ${i}`);
      assert.equal(ours._hullIndex[i], theirs._hullIndex[i] >= 0 ? [...ours.hull].indexOf(i) : -1, `_hullIndex[${i}]`);
    }
    const r = rng(n);
    for (let k = 0; k < 200; k++) {
      const [x, y, start] = [r() * 120 - 10, r() * 120 - 10, Math.floor(r() * n)];
      assert.equal(ours.find(x, y, start), theirs.find(x, y, start), `find(${x}, ${y}, ${start})`);
    }
    assert.equal(ours.find(NaN, 1), theirs.find(NaN, 1));
    assert.deepEqual(segments(ours.render(), 1e-9), segments(theirs.render(), 1e-9), 'render(): every edge once, then the hull');
    assert.equal(ours.renderHull(), theirs.renderHull(), 'renderHull()');
    assert.deepEqual(ours.hullPolygon(), theirs.hullPolygon(), 'hullPolygon()');
    const theirRings = [...theirs.trianglePolygons()];
    const ourRings = [...ours.trianglePolygons()];
    assert.equal(ourRings.length, theirRings.length);
    const byKey = new Map(theirRings.map((ring, k) => [rotKey(tri(theirs.triangles, k)).split(',').sort().join(), ring]));
    ourRings.forEach((ring, k) => {
      const key = rotKey(tri(ours.triangles, k)).split(',').sort().join();
      assertSameRing(ring, byKey.get(key), 0, `trianglePolygon(${k})`);
      assert.equal(ours.renderTriangle(k).match(/[ML]/g).length, 3);
    });
    for (const args of [[], [null, 3], [3], [undefined, 0], [null, 2.5]]) {
      assert.equal(ours.renderPoints(...args), theirs.renderPoints(...args), `renderPoints(${args.map(String)})`);
    }
    const [c1, c2] = [recorder(), recorder()];
    ours.renderPoints(c1, 4);
    theirs.renderPoints(c2, 4);
    assert.deepEqual(c1.calls, c2.calls, 'renderPoints(context, r) makes the same calls');
  });

  test(`${name}: Voronoi members equal d3-delaunay's`, () => {
    const ours = Delaunay.from(points).voronoi(BOX);
    const theirs = d3.Delaunay.from(points).voronoi(BOX);
    const tol = TOLERANCE * Math.hypot(BOX[2] - BOX[0], BOX[3] - BOX[1]);
    assert.deepEqual([ours.xmin, ours.ymin, ours.xmax, ours.ymax], [theirs.xmin, theirs.ymin, theirs.xmax, theirs.ymax]);
    assert.deepEqual(ours.vectors, theirs.vectors, 'vectors: the rays of the hull cells');
    const centre = (v, t, k) => [v.circumcenters[2 * k], v.circumcenters[2 * k + 1], rotKey(tri(t, k)).split(',').sort().join()];
    const theirCentres = new Map(Array.from({ length: theirs.circumcenters.length / 2 }, (_, k) => centre(theirs, theirs.delaunay.triangles, k)).map(([x, y, key]) => [key, [x, y]]));
    for (let k = 0; k < ours.circumcenters.length / 2; k++) {
      const [x, y, key] = centre(ours, ours.delaunay.triangles, k);
      const [u, v] = theirCentres.get(key);
      assert.ok(close(x, u, 1e-9 * Math.hypot(u, v)) && close(y, v, 1e-9 * Math.hypot(u, v)), `circumcenter of triangle ${key}`);
    }
    const theirCells = new Map([...theirs.cellPolygons()].map((c) => [c.index, c]));
    const ourCells = [...ours.cellPolygons()];
    assert.deepEqual(ourCells.map((c) => c.index), [...theirCells.keys()], 'cellPolygons(): the same cells, with index');
    const inside = (t) => {
      const [x, y] = [ours.circumcenters[2 * t], ours.circumcenters[2 * t + 1]];
      return x > BOX[0] && x < BOX[2] && y > BOX[1] && y < BOX[3];
    };
    let sameStart = 0;
    for (const cell of ourCells) {
      const i = cell.index;
      const theirsCell = theirCells.get(i);
      assertSameRing(cell, theirsCell, tol, `cellPolygon(${i})`);
      assert.deepEqual(ours.cellPolygon(i), [...cell]);
      // A hull cell whose Voronoi vertices are in the box starts at d3's corner.
      const t = ours.delaunay.triangles;
      const vertices = Array.from({ length: t.length }, (_, e) => e).filter((e) => t[e] === i).map((e) => Math.floor(e / 3));
      if (ours.delaunay._hullIndex[i] >= 0 && vertices.every(inside)) {
        assert.ok(close(cell[0][0], theirsCell[0][0], tol) && close(cell[0][1], theirsCell[0][1], tol), `cell ${i} starts at d3's corner: ${cell[0]} vs ${theirsCell[0]}`);
        sameStart++;
      }
      const d = ours.renderCell(i);
      assert.equal(d.match(/[ML]/g).length, cell.length - 1, `renderCell(${i}) draws the ring`);
      assert.deepEqual(new Set(ours.neighbors(i)), new Set(theirs.neighbors(i)), `voronoi.neighbors(${i})`);
    }
    assert.ok(sameStart > 0, 'some hull cells are compared by their start');
    assert.deepEqual(segments(ours.render(), 1e-7), segments(theirs.render(), 1e-7), 'render(): every Voronoi edge once, clipped');
    assert.equal(ours.renderBounds(), theirs.renderBounds());
    const [c1, c2] = [recorder(), recorder()];
    ours.renderBounds(c1);
    theirs.renderBounds(c2);
    assert.deepEqual(c1.calls, c2.calls, 'renderBounds(context) uses rect');
    const r = rng(points.length + 5);
    for (let k = 0; k < 300; k++) {
      const [i, x, y] = [Math.floor(r() * points.length), r() * 120 - 10, r() * 120 - 10];
      assert.equal(ours.contains(i, x, y), theirs.contains(i, x, y), `contains(${i}, ${x}, ${y})`);
    }
    assert.equal(ours.renderCell(points.length + 3), undefined);
  });
}

for (const [name, points] of Object.entries(DEGENERATE)) {
  test(`${name}: another valid triangle order where d3's is one of several; the same cells and nearest points`, () => {
    const ours = Delaunay.from(points);
    const theirs = d3.Delaunay.from(points);
    assert.equal(ours.triangles.length, theirs.triangles.length, 'as many triangles');
    if (name === 'grid') assert.deepEqual([...ours.hull], [...theirs.hull], 'the hull with its collinear points, from Delaunator\'s start');
    if (name === 'coincident') assert.deepEqual([...ours.hull], [...theirs.hull], 'the hull from Delaunator\'s start, copies aside');
    // On one exact circle every point is equally far from Delaunator's centre: its start is its sort's.
    if (name === 'cocircular') assert.ok(cyclicEqual([...ours.hull], [...theirs.hull]), 'the hull up to its start');
    const key = (i) => `${points[i][0]},${points[i][1]}`;
    assert.deepEqual(new Set([...ours.hull].map(key)), new Set([...theirs.hull].map(key)), 'the hull points');
    const vo = ours.voronoi(BOX);
    const vt = theirs.voronoi(BOX);
    const tol = TOLERANCE * Math.hypot(BOX[2] - BOX[0], BOX[3] - BOX[1]);
    // d3 keeps one copy of a duplicate, not always the first: compare cells by position.
    const theirByPosition = new Map([...vt.cellPolygons()].map((c) => [key(c.index), c]));
    const ourCells = [...vo.cellPolygons()];
    assert.equal(ourCells.length, theirByPosition.size, 'one cell per distinct point');
    let d3Most = 0;
    for (const cell of ourCells) {
      assertSameRing(cell, theirByPosition.get(key(cell.index)), tol, `cell ${cell.index}`);
      const first = points.findIndex((p) => key(points.indexOf(p)) === key(cell.index));
      assert.equal(cell.index, first, 'a duplicate point\'s cell belongs to its smallest index');
      // Cells meeting at a point only (the diagonals of a grid square, the centre of the circle) are
      // not neighbours. d3 agrees on the grid; around the circle its circumcentres differ by
      // rounding, which leaves it tiny sides between every pair of cells.
      const mine = new Set(vo.neighbors(cell.index));
      const d3s = new Set(vt.neighbors(cell.index));
      if (name === 'grid') assert.deepEqual(mine, d3s, `voronoi.neighbors(${cell.index})`);
      if (name === 'cocircular') {
        const i = cell.index;
        assert.deepEqual(mine, new Set([(i + 1) % 12, (i + 11) % 12]), `voronoi.neighbors(${i}): the cells beside it on the circle`);
        assert.ok([...mine].every((j) => d3s.has(j)));
        d3Most = Math.max(d3Most, d3s.size);
      }
    }
    if (name === 'cocircular') assert.equal(d3Most, 11, 'd3 gives one cell every other cell as a neighbour (README)');
    const r = rng(3);
    const dist = (i, x, y) => (points[i][0] - x) ** 2 + (points[i][1] - y) ** 2;
    for (let k = 0; k < 200; k++) {
      const [x, y, start] = [r() * 120 - 10, r() * 120 - 10, Math.floor(r() * points.length)];
      assert.equal(dist(ours.find(x, y, start), x, y), dist(theirs.find(x, y, start), x, y), 'find(): a nearest point, as d3');
    }
    for (const args of [[], [null, 3], [1.5]]) assert.equal(ours.renderPoints(...args), theirs.renderPoints(...args));
  });
}

test('one point: d3\'s box cell from (xmax, ymin), its hull, no neighbours (d3 yields -1)', () => {
  for (const points of [[[3, 4]], [[3, 4], [3, 4]], [[-50, 200]]]) {
    const ours = Delaunay.from(points);
    const theirs = d3.Delaunay.from(points);
    assert.deepEqual([...ours.hull], [...theirs.hull]);
    assert.equal(ours.renderHull(), theirs.renderHull());
    assert.equal(ours.render(), theirs.render());
    assert.deepEqual(ours.hullPolygon(), theirs.hullPolygon());
    assert.deepEqual([...ours.neighbors(0)], [], 'no neighbours');
    assert.deepEqual([...theirs.neighbors(0)], [-1], 'd3 yields -1, a placeholder of its fake triangle');
    assert.equal(ours.triangles.length, 0, 'no triangles');
    assert.deepEqual([...theirs.triangles], [0, -1, -1], 'd3 fills a placeholder triangle');
    for (const [x, y, i] of [[0, 0, 0], [9, 9, points.length - 1]]) assert.equal(ours.find(x, y, i), theirs.find(x, y, i));
    for (const bounds of [[0, 0, 10, 10], [5, 6, 7, 8]]) {
      const vo = ours.voronoi(bounds);
      const vt = theirs.voronoi(bounds);
      assert.deepEqual(vo.cellPolygon(0), vt.cellPolygon(0), 'the box, from d3\'s corner');
      assert.equal(vo.renderCell(0), vt.renderCell(0));
      assert.deepEqual([...vo.cellPolygons()].map((c) => c.index), [...vt.cellPolygons()].map((c) => c.index));
      assert.equal(vo.render(), vt.render(), 'no Voronoi edges: null');
      assert.deepEqual(vo.vectors, vt.vectors);
      assert.equal(vo.circumcenters.length, 0);
      assert.equal(vo.contains(0, 1, 1), vt.contains(0, 1, 1));
      assert.deepEqual([...vo.neighbors(0)], [...vt.neighbors(0)]);
    }
  }
});

test('two points: the same cells from the same corner (with d3\'s midpoint corner), edges, rays and paths', () => {
  const r = rng(11);
  const cases = [[[3, 4], [6, 5]], [[3, 4], [3, 8]], [[2, 5], [8, 5]], [[7, 1], [1, 9]]];
  for (let k = 0; k < 40; k++) cases.push([[r() * 10, r() * 10], [r() * 10, r() * 10]]);
  for (const points of cases) {
    const ours = Delaunay.from(points);
    const theirs = d3.Delaunay.from(points);
    const what = JSON.stringify(points);
    assert.deepEqual([...ours.hull], [...theirs.hull], what);
    assert.equal(ours.triangles.length, 0);
    assert.deepEqual([...theirs.triangles], [theirs.hull[0], theirs.hull[1], theirs.hull[1]], 'd3\'s placeholder triangle');
    assert.equal(ours.render(), theirs.render(), `${what}: render()`);
    assert.deepEqual([...ours.neighbors(0)], [...theirs.neighbors(0)]);
    assert.deepEqual([...ours.neighbors(1)], [...theirs.neighbors(1)]);
    const vo = ours.voronoi([0, 0, 10, 10]);
    const vt = theirs.voronoi([0, 0, 10, 10]);
    assert.deepEqual(vo.vectors, vt.vectors, `${what}: vectors`);
    assert.deepEqual([...ours.inedges], [-1, -1], 'no triangles, no incoming halfedges (d3: its placeholder\'s)');
    assert.equal(vo.circumcenters.length, 0, 'no triangles, no circumcentres (d3: its placeholder\'s)');
    assert.equal(vo.render(), vt.render(), `${what}: the bisector as two rays from the midpoint`);
    for (let i = 0; i < 2; i++) {
      const [a, b] = [vo.cellPolygon(i), vt.cellPolygon(i)];
      assert.equal(a.length, b.length, `${what}: cell ${i}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
      a.forEach((p, m) => assert.ok(close(p[0], b[m][0], 1e-12) && close(p[1], b[m][1], 1e-12), `${what}: cell ${i} corner ${m}: ${p} vs ${b[m]}`));
      assert.deepEqual([...vo.neighbors(i)], [...vt.neighbors(i)]);
    }
    for (let k = 0; k < 20; k++) {
      const [x, y] = [r() * 12 - 1, r() * 12 - 1];
      assert.equal(ours.find(x, y), theirs.find(x, y));
      assert.equal(vo.contains(1, x, y), vt.contains(1, x, y));
    }
  }
});

test('collinear points: `collinear` as d3, neighbours along the line as d3, no jitter, the input untouched', (t) => {
  const r = rng(5);
  const cases = [
    [[0, 0], [3, 3], [1, 1], [-2, -2], [2, 2]],
    [[5, 3], [5, -1], [5, 7], [5, 0]],
    Array.from({ length: 30 }, () => { const t = r() * 10; return [1 + 2 * t, 7 - t]; }),
  ];
  for (const points of cases) {
    const flat = Float64Array.from(points.flat());
    const copy = Float64Array.from(flat);
    const ours = new Delaunay(flat);
    const theirs = d3.Delaunay.from(points);
    assert.deepEqual(ours.collinear, theirs.collinear, 'collinear: every id sorted by x, then y');
    assert.deepEqual(flat, copy, 'the input is not jittered');
    const length = Math.hypot(...[0, 1].map((c) => Math.max(...points.map((p) => p[c])) - Math.min(...points.map((p) => p[c]))));
    const moved = Math.max(...points.flat().map((v, k) => Math.abs(theirs.points[k] - v)));
    assert.ok(moved >= 0.5e-8 * length && moved <= 1.5e-8 * length, `d3 moved its points by about 1e-8 of the line's length: ${moved / length}`);
    assert.equal(ours.points, flat, 'points is the caller\'s array');
    assert.equal(ours.triangles.length, 0, 'no flat triangles (d3 triangulates the jittered points)');
    for (let i = 0; i < points.length; i++) assert.deepEqual([...ours.neighbors(i)], [...theirs.neighbors(i)], `neighbors(${i})`);
    const dist = (i, x, y) => (points[i][0] - x) ** 2 + (points[i][1] - y) ** 2;
    for (let k = 0; k < 50; k++) {
      const [x, y] = [r() * 30 - 5, r() * 30 - 5];
      let best = Infinity;
      for (let i = 0; i < points.length; i++) best = Math.min(best, dist(i, x, y));
      assert.equal(dist(ours.find(x, y, k % points.length), x, y), best, 'find() on a line: the nearest point');
    }
    // d3's cells are those of its jittered points, whose flat triangles need not be Delaunay: some
    // are off by far more than the jitter. Ours are checked against the definition instead: every
    // corner is at least as near to its point as to any other, and the slabs tile the box.
    const bounds = [-10, -10, 30, 30];
    const vo = ours.voronoi(bounds);
    const vt = theirs.voronoi(bounds);
    let area = 0;
    let d3Agrees = 0;
    for (const cell of vo.cellPolygons()) {
      for (const [x, y] of cell) {
        for (let j = 0; j < points.length; j++) {
          assert.ok(dist(cell.index, x, y) <= dist(j, x, y) + 1e-9, `slab cell ${cell.index}: corner ${x}, ${y} is nearer to ${j}`);
        }
      }
      for (let k = 0; k + 1 < cell.length; k++) area += (cell[k][0] * cell[k + 1][1] - cell[k + 1][0] * cell[k][1]) / 2;
      try {
        assertSameRing(cell, vt.cellPolygon(cell.index), 1e-5, '');
        d3Agrees++;
      } catch {
        // d3's cell of a jittered point
      }
    }
    assert.ok(Math.abs(area - 1600) <= 1e-9 * 1600, `the slabs tile the box: ${area}`);
    assert.equal([...vo.cellPolygons()].length, points.length);
    t.diagnostic(`${d3Agrees} of ${points.length} slab cells equal d3's (jittered) cells to 1e-5`);
  }
  assert.equal(new Delaunay([0, 0, 1, 1, 0, 1]).collinear, undefined);
  const readme = [0, 0, 1, 1, 2, 2];
  const d = new Delaunay(readme);
  assert.deepEqual(d.collinear, Int32Array.of(0, 1, 2));
  assert.equal(d.triangles.length, 0);
  assert.deepEqual(readme, [0, 0, 1, 1, 2, 2]);
  assert.throws(() => new Delaunay([0, 0, 1, 0, 0, 1, 5]), /length 7 is not a multiple of 2/);
  assert.equal(new d3.Delaunay([0, 0, 1, 0, 0, 1, 5]).triangles.length, 3, 'd3 drops the trailing coordinate');
  assert.throws(() => new Delaunay([0, 0, 1, 0, NaN, 1]), /is NaN/);
  assert.doesNotThrow(() => new d3.Delaunay([0, 0, 1, 0, NaN, 1]).voronoi([0, 0, 1, 1]), 'd3 takes NaN in');
});

test('nearly collinear points: exact Delaunay triangles where d3 declares them collinear and jitters them', () => {
  // 0.1 k, 0.3 k are not exactly on one line in binary: the exact triangulation has thin triangles.
  const points = Array.from({ length: 10 }, (_, k) => [0.1 * k, 0.3 * k]);
  const flat = Float64Array.from(points.flat());
  const ours = new Delaunay(flat);
  const theirs = d3.Delaunay.from(points);
  assert.ok(theirs.collinear, 'd3 takes them for collinear');
  assert.ok(points.flat().some((v, k) => v !== theirs.points[k]), 'and moves them');
  assert.equal(ours.collinear, undefined);
  assert.ok(ours.triangles.length > 0, 'crustmesh triangulates them as they are');
  assert.equal(checkDelaunay(flat, ours), null, 'exactly Delaunay');
  assert.deepEqual(flat, Float64Array.from(points.flat()), 'unmoved');
});

test('update() re-reads points edited in place, like d3 (and from() output, constructor arrays)', () => {
  const points = randomPoints(50, 9);
  const ours = Delaunay.from(points);
  const theirs = d3.Delaunay.from(points);
  for (let k = 0; k < 20; k++) {
    ours.points[2 * k] = theirs.points[2 * k] = 100 - ours.points[2 * k];
  }
  ours.update();
  theirs.update();
  assert.deepEqual(triangleSet(ours.triangles), triangleSet(theirs.triangles), 'after update(): d3\'s new triangles');
  const plain = points.flat();
  const mine = new Delaunay(plain);
  assert.equal(mine.points, plain, 'a plain array is kept as points, as d3 keeps it');
  const before = triangleSet(mine.triangles);
  plain[0] = 50;
  plain[1] = 50;
  mine.update();
  const after = new d3.Delaunay(plain.slice());
  assert.deepEqual(triangleSet(mine.triangles), triangleSet(after.triangles));
  assert.notDeepEqual(triangleSet(mine.triangles), before, 'the diagram changed');
  // Voronoi.update() updates its Delaunay too.
  const v = ours.voronoi(BOX);
  const w = theirs.voronoi(BOX);
  ours.points[4] = theirs.points[4] = 3;
  v.update();
  w.update();
  for (const cell of v.cellPolygons()) assertSameRing(cell, w.cellPolygon(cell.index), 1e-7, `cell ${cell.index} after update()`);
});

test('from(points, fx, fy, that): accessors called as d3 calls them, on arrays and iterables', () => {
  const objects = [{ x: 1, y: 2 }, { x: 5, y: 1 }, { x: 3, y: 6 }, { x: 0, y: 4 }];
  const that = { scale: 2 };
  const log = [];
  const fx = function (p, i, all) { log.push([this, i, all]); return p.x * this.scale; };
  const fy = function (p) { return p.y * this.scale; };
  const ours = Delaunay.from(objects, fx, fy, that);
  const theirs = d3.Delaunay.from(objects, fx, fy, that);
  assert.deepEqual(ours.points, theirs.points);
  assert.deepEqual(log.slice(0, 4), log.slice(4), 'the same this, index and points');
  assert.equal(log[0][0], that);
  function* gen() { yield* objects; }
  assert.deepEqual(Delaunay.from(gen(), fx, fy, that).points, d3.Delaunay.from(gen(), fx, fy, that).points, 'an iterable');
  assert.deepEqual(Delaunay.from(new Set([[1, 2], [3, 4], [0, 5]])).points, d3.Delaunay.from(new Set([[1, 2], [3, 4], [0, 5]])).points);
});

test('Path: d3\'s path strings for arcs (radius 0, a pen elsewhere, a negative radius)', () => {
  const delaunay = Delaunay.from([[1, 1], [4, 1], [2, 5]]);
  const theirs = d3.Delaunay.from([[1, 1], [4, 1], [2, 5]]);
  assert.equal(delaunay.renderPoints(0), theirs.renderPoints(0));
  assert.equal(delaunay.renderPoints(null, 1e-7), theirs.renderPoints(null, 1e-7));
  assert.throws(() => delaunay.renderPoints(-1), /radius -1 is negative/);
  assert.throws(() => theirs.renderPoints(-1), /negative radius/);
});

test('Delaunator: its errors for invalid arrays (never reaching wasm), update() and trianglesLen', () => {
  const cases = [{ length: -1 }, { length: -3 }, { length: 2 ** 33 }, ['a', 0, 1, 1], [null, 0, 1, 1, 2, 2], [undefined, 1]];
  for (const coords of cases) {
    let expected;
    try {
      new OriginalDelaunator(coords);
    } catch (e) {
      expected = e;
    }
    if (!expected) continue; // Delaunator accepts it; crustmesh's own check is below
    assert.throws(() => new Delaunator(coords), (e) => {
      assert.equal(e.constructor, expected.constructor, `${JSON.stringify(coords)}: ${e.message}`);
      assert.ok(!(e instanceof WebAssembly.RuntimeError));
      const words = expected.message.replace(/-?\d+$/, '');
      assert.ok(e.message.includes(words), `${JSON.stringify(coords)}: "${e.message}" contains Delaunator's "${words}"`);
      return true;
    });
  }
  assert.throws(() => new Delaunator({ length: -1 }), /^RangeError: Invalid typed array length: -1 \(coords\.length/);
  assert.throws(() => new Delaunator(['a', 0, 1, 1]), /^Error: Expected coords to contain numbers\. coords\[0\] is the string "a"/);
  assert.throws(() => new Delaunator({ length: 2.5 }), RangeError);
  for (const length of [-1, 2.5, 2 ** 33]) assert.throws(() => triangulate({ length }), RangeError, `triangulate({ length: ${length} })`);
  assert.throws(() => new Delaunay({ length: -1 }), /Invalid typed array length: -1 \(points\.length/);
  assert.throws(() => Delaunay.from({ length: -2 }), RangeError);
  // The module still works, and update() with trianglesLen follows Delaunator.
  const coords = Float64Array.from(randomPoints(100, 4).flat());
  const ours = new Delaunator(coords);
  const theirs = new OriginalDelaunator(Float64Array.from(coords));
  for (let k = 0; k < 30; k++) coords[k] = theirs.coords[k] = 50 + (coords[k] - 50) * 1.7;
  ours.update();
  theirs.update();
  assert.equal(ours.trianglesLen, theirs.trianglesLen);
  assert.equal(ours.trianglesLen, ours.triangles.length);
  assert.deepEqual(triangleSet(ours.triangles), triangleSet(theirs.triangles));
  assert.deepEqual([...ours.hull], [...theirs.hull], 'the hull from Delaunator\'s start');
  for (let seed = 1; seed < 40; seed++) {
    const c = Float64Array.from(randomPoints(3, seed).flat());
    assert.deepEqual([...new Delaunator(c).triangles], [...new OriginalDelaunator(c).triangles], 'three points: Delaunator\'s triangle');
  }
  for (let seed = 1; seed < 60; seed++) {
    const c = Float64Array.from(randomPoints(3 + seed * 7, seed).flat());
    assert.deepEqual([...new Delaunator(c).hull], [...new OriginalDelaunator(c).hull], `${c.length / 2} random points: the hull`);
  }
});
