// The d3-delaunay-style helpers through the packed package: Voronoi cells, find, neighbors, render.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { Delaunay } from 'crustmesh';
import * as d3 from 'd3-delaunay';
import { fixtures, orientSign } from './helpers.mjs';

await init();

/** Cells may differ from the truth (and from d3's, where d3's are right) by this fraction of the
 * box diagonal: the corners are floating-point constructions. */
const CELL_TOLERANCE = 1e-9;
/** Relative tolerance on the sum of the cells' areas against the box's. */
const AREA_TOLERANCE = 1e-12;

function paddedBounds(coords) {
  let [xmin, ymin, xmax, ymax] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < coords.length; i += 2) {
    xmin = Math.min(xmin, coords[i]);
    xmax = Math.max(xmax, coords[i]);
    ymin = Math.min(ymin, coords[i + 1]);
    ymax = Math.max(ymax, coords[i + 1]);
  }
  const pad = 0.1 * Math.max(xmax - xmin, ymax - ymin);
  return [xmin - pad, ymin - pad, xmax + pad, ymax + pad];
}

function ringArea(ring) {
  let twice = 0;
  for (let i = 0; i + 1 < ring.length; i++) twice += ring[i][0] * ring[i + 1][1] - ring[i + 1][0] * ring[i][1];
  return twice / 2;
}

function segmentDistance(p, a, b) {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/** Symmetric Hausdorff distance between two closed rings (vertices to the other's boundary). */
function ringDistance(r, s) {
  const oneWay = (u, v) => Math.max(...u.map((p) => Math.min(...v.slice(1).map((q, k) => segmentDistance(p, v[k], q)))));
  return Math.max(oneWay(r, s), oneWay(s, r));
}

/**
 * The true Voronoi cell of point i, by brute force: the box clipped by the bisectors of the other
 * points, nearest first, until they are too far to matter. Independent of any triangulation.
 * Returns a closed ring in d3's orientation, or null for a point without a cell.
 */
function trueCell(coords, i, [xmin, ymin, xmax, ymax]) {
  const [px, py] = [coords[2 * i], coords[2 * i + 1]];
  const others = [];
  for (let j = 0; j < coords.length / 2; j++) {
    if (j === i) continue;
    const d = Math.hypot(coords[2 * j] - px, coords[2 * j + 1] - py);
    if (d === 0) {
      if (j < i) return null; // a duplicate: the smallest index owns the cell
      continue;
    }
    others.push([d, j]);
  }
  others.sort((a, b) => a[0] - b[0]);
  let poly = [[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]];
  for (const [d, j] of others) {
    const reach = Math.max(...poly.map(([x, y]) => Math.hypot(x - px, y - py)));
    if (d > 2 * reach) break;
    const [qx, qy] = [coords[2 * j], coords[2 * j + 1]];
    const [mx, my, dx, dy] = [(px + qx) / 2, (py + qy) / 2, qx - px, qy - py];
    const side = ([x, y]) => (x - mx) * dx + (y - my) * dy;
    const next = [];
    for (let k = 0; k < poly.length; k++) {
      const [a, b] = [poly[k], poly[(k + 1) % poly.length]];
      const [sa, sb] = [side(a), side(b)];
      if (sa <= 0) next.push(a);
      if ((sa < 0 && sb > 0) || (sa > 0 && sb < 0)) {
        const t = sa / (sa - sb);
        next.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
      }
    }
    poly = next;
    if (poly.length === 0) return null;
  }
  return [...poly, poly[0]]; // counter-clockwise with y up: d3's sense
}

/** The largest distance by which a corner lies outside one of the ring's edge lines (0 if convex). */
function convexityDefect(ring, minEdge) {
  let worst = 0;
  for (let k = 0; k + 1 < ring.length; k++) {
    const [a, b] = [ring[k], ring[k + 1]];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    // An edge between corners that rounding separated (near-cocircular points) has no direction.
    if (len <= minEdge) continue;
    for (const p of ring) {
      // d3's orientation is counter-clockwise with y up: the inside is to the left of each edge.
      const right = -((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])) / len;
      worst = Math.max(worst, right);
    }
  }
  return worst;
}

for (const { name, coords } of fixtures()) {
  test(`fixture ${name}: Voronoi cells are true, convex, tile the box, and match d3-delaunay where d3 is right`, (t) => {
    const bounds = paddedBounds(coords);
    const [xmin, ymin, xmax, ymax] = bounds;
    const diagonal = Math.hypot(xmax - xmin, ymax - ymin);
    const before = Float64Array.from(coords);
    const ours = new Delaunay(coords).voronoi(bounds);
    assert.deepEqual(coords, before, 'the input is not modified (d3 jitters collinear input in place)');

    let total = 0;
    const cells = new Map();
    for (const cell of ours.cellPolygons()) {
      cells.set(cell.index, cell);
      const area = ringArea(cell);
      total += area;
      assert.ok(area >= 0, `cell ${cell.index} is in d3's orientation (positive shoelace area, clockwise on a y-down screen)`);
      assert.ok(convexityDefect(cell, CELL_TOLERANCE * diagonal) <= CELL_TOLERANCE * diagonal, `cell ${cell.index} is convex`);
    }
    const boxArea = (xmax - xmin) * (ymax - ymin);
    assert.ok(Math.abs(total - boxArea) <= AREA_TOLERANCE * boxArea, `cells tile the box: ${total} vs ${boxArea}`);

    // d3-delaunay keeps one copy of a duplicate point, not always the first: compare by position.
    const first = new Map();
    const canonical = (i) => {
      const key = `${coords[2 * i]},${coords[2 * i + 1]}`;
      if (!first.has(key)) first.set(key, i);
      return first.get(key);
    };
    for (let i = 0; i < coords.length / 2; i++) canonical(i);

    const theirs = d3.Delaunay.from(Array.from({ length: coords.length / 2 }, (_, i) => [coords[2 * i], coords[2 * i + 1]])).voronoi(bounds);
    // Every cell of ours is the true cell; and every true cell is one of ours.
    for (let i = 0; i < coords.length / 2; i++) {
      const truth = trueCell(coords, i, bounds);
      const mine = cells.get(i);
      assert.equal(mine === undefined, truth === null, `point ${i} has a cell exactly when it should`);
      if (truth) {
        const d = ringDistance(mine, truth);
        assert.ok(d <= CELL_TOLERANCE * diagonal, `cell ${i} differs from the true cell by ${d / diagonal} of the diagonal`);
      }
    }

    let matched = 0;
    let d3Wrong = 0;
    for (const cell of theirs.cellPolygons()) {
      const truth = trueCell(coords, canonical(cell.index), bounds);
      if (!truth || ringDistance(cell, truth) > CELL_TOLERANCE * diagonal) {
        d3Wrong++; // d3's cell is not the Voronoi cell (its triangulation is not Delaunay here)
        continue;
      }
      const mine = cells.get(canonical(cell.index));
      assert.ok(mine, `d3 has a cell for point ${cell.index}, so do we`);
      const d = ringDistance(mine, cell);
      assert.ok(d <= CELL_TOLERANCE * diagonal, `cell ${cell.index} differs from d3's by ${d / diagonal} of the diagonal`);
      matched++;
    }
    t.diagnostic(`${matched} cells equal d3's; ${d3Wrong} of d3's ${matched + d3Wrong} cells are not the true cell`);
    if (['issue13', 'issue44', 'ukraine'].includes(name)) {
      assert.equal(d3Wrong, 0, 'd3 is right on these fixtures, and every cell agrees');
      assert.equal(matched, cells.size);
    }
  });
}

test('points outside the box keep the part of their cell inside it, like d3-delaunay', () => {
  const coords = Float64Array.from({ length: 400 }, (_, k) => (Math.abs(Math.sin(k * 7.13 + 1.7) * 1e4) % 10));
  const bounds = [3, 3, 7, 7];
  const ours = new Delaunay(coords).voronoi(bounds);
  const theirs = d3.Delaunay.from(Array.from({ length: 200 }, (_, i) => [coords[2 * i], coords[2 * i + 1]])).voronoi(bounds);
  let total = 0;
  let outside = 0;
  for (let i = 0; i < 200; i++) {
    const mine = ours.cellPolygon(i);
    const truth = trueCell(coords, i, bounds);
    assert.equal(mine === null, truth === null, `point ${i}`);
    if (!mine) continue;
    total += ringArea(mine);
    const [x, y] = [coords[2 * i], coords[2 * i + 1]];
    if (x < 3 || x > 7 || y < 3 || y > 7) outside++;
    assert.ok(ringDistance(mine, truth) <= CELL_TOLERANCE * 6, `cell ${i} is the true cell`);
    const d3Cell = theirs.cellPolygon(i);
    assert.ok(d3Cell && ringDistance(mine, d3Cell) <= CELL_TOLERANCE * 6, `cell ${i} equals d3's`);
  }
  assert.ok(outside > 0, 'some cells belong to points outside the box');
  assert.ok(Math.abs(total - 16) < 1e-12 * 16, 'the cells tile the box');
});

test('find() returns the nearest point, like brute force, from any start', () => {
  const { coords } = fixtures().find((f) => f.name === 'ukraine');
  const delaunay = new Delaunay(coords);
  const n = coords.length / 2;
  let start = 0;
  for (let k = 0; k < 500; k++) {
    const x = coords[2 * (k % n)] + Math.sin(k) * 0.37;
    const y = coords[2 * (k % n) + 1] + Math.cos(k * 1.3) * 0.41;
    let best = Infinity;
    for (let i = 0; i < n; i++) best = Math.min(best, (coords[2 * i] - x) ** 2 + (coords[2 * i + 1] - y) ** 2);
    const found = delaunay.find(x, y, start);
    assert.equal((coords[2 * found] - x) ** 2 + (coords[2 * found + 1] - y) ** 2, best);
    start = found;
  }
  assert.equal(delaunay.find(NaN, 0), -1);
  assert.equal(new Delaunay([]).find(0, 0), -1);
  const line = new Delaunay([0, 0, 1, 1, 2, 2, 3, 3]);
  assert.equal(line.find(2.2, 1.9), 2);
});

test('neighbors() are the triangles\' edges, and match d3-delaunay on random points', () => {
  for (const { name, coords } of fixtures()) {
    const ours = new Delaunay(coords);
    const expected = Array.from({ length: coords.length / 2 }, () => new Set());
    const t = ours.triangles;
    for (let e = 0; e < t.length; e++) {
      const [a, b] = [t[e], t[e % 3 === 2 ? e - 2 : e + 1]];
      expected[a].add(b);
      expected[b].add(a);
    }
    for (let i = 0; i < coords.length / 2; i++) {
      const list = [...ours.neighbors(i)];
      assert.equal(list.length, expected[i].size, `${name}: no neighbour of ${i} twice`);
      assert.deepEqual(new Set(list), expected[i], `${name}: neighbours of ${i}`);
    }
  }
  const random = Float64Array.from({ length: 2000 }, (_, k) => Math.abs(Math.sin(k * 12.9898 + 78.233) * 43758.5453) % 1);
  const ours = new Delaunay(random);
  const theirs = new d3.Delaunay(Float64Array.from(random));
  for (let i = 0; i < random.length / 2; i++) {
    assert.deepEqual(new Set(ours.neighbors(i)), new Set(theirs.neighbors(i)), `random: neighbours of ${i}`);
  }
  const line = new Delaunay([2, 2, 0, 0, 1, 1, 3, 3]);
  assert.deepEqual([...line.neighbors(2)].sort(), [0, 1]);
  assert.deepEqual([...line.neighbors(3)], [0]);
  const cells = [...line.voronoi([-1, -1, 4, 4]).cellPolygons()];
  assert.equal(cells.length, 4, 'collinear points get slab cells, without jitter');
});

test('render() draws into a context and into an SVG path string', () => {
  const delaunay = Delaunay.from([[0, 0], [10, 0], [0, 10], [10, 10], [4, 5]]);
  const calls = [];
  const context = {
    moveTo: (x, y) => calls.push(['M', x, y]),
    lineTo: (x, y) => calls.push(['L', x, y]),
    arc: (x, y, r) => calls.push(['A', x, y, r]),
    closePath: () => calls.push(['Z']),
  };
  delaunay.render(context);
  const interior = (delaunay.triangles.length - delaunay.hull.length) / 2; // (3T - H) / 2
  assert.equal(calls.filter((c) => c[0] === 'M').length, interior + 1, 'every interior edge once, then the hull as one path');
  assert.equal(calls.filter((c) => c[0] === 'L').length, interior + delaunay.hull.length - 1);
  calls.length = 0;
  delaunay.renderPoints(context, 3);
  assert.equal(calls.filter((c) => c[0] === 'A').length, 5);
  const svg = delaunay.voronoi([0, 0, 10, 10]).render();
  assert.match(svg, /^M[-\d.e]+,[-\d.e]+L/);
  assert.equal(typeof delaunay.renderHull(), 'string');
});
