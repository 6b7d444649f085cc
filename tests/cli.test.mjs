// The native CLI against the packed npm package and against Shewchuk's Triangle itself.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, writeFileSync, existsSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import init, { triangulate, crust, nnCrust, parametricCurve, epsilonSample, refine, surfaceSamples, crust3d, cocone, readSurface } from 'crustmesh';
import { fixtures, repoRoot, decodePng, orientSign } from './helpers.mjs';
import { ANGLE_TOL, AREA_BOUND_REL, inRing, measure, onSegment, randomDomain } from './mesh-helpers.mjs';

await init();

const cli = process.env.CRUSTMESH_CLI ?? join(repoRoot, 'target/interop/crustmesh');
const triangleBin = process.env.TRIANGLE_BIN ?? join(repoRoot, '.cache/triangle/triangle');

function writeNode(path, coords, firstIndex = 1) {
  const n = coords.length / 2;
  // String(x) is the shortest round-trip decimal: the CLI reads back the very same doubles.
  const lines = [`# ${n} points`, `${n} 2 0 0`];
  for (let i = 0; i < n; i++) lines.push(`${i + firstIndex} ${coords[2 * i]} ${coords[2 * i + 1]}`);
  writeFileSync(path, lines.join('\n') + '\n');
}

const hash = (typed) => createHash('sha256').update(new Uint8Array(typed.buffer, typed.byteOffset, typed.byteLength)).digest('hex').slice(0, 16);

for (const { name, coords } of fixtures()) {
  test(`fixture ${name}: the CLI and the npm package give identical arrays; Triangle reads ours and we read Triangle's`, (t) => {
    const dir = mkdtempSync(join(tmpdir(), 'crustmesh-cli-'));
    const file = join(dir, 'points.node');
    writeNode(file, coords);
    execFileSync(cli, ['triangulate', file, '--json', join(dir, 'points.json'), '--quiet']);
    const native = JSON.parse(readFileSync(join(dir, 'points.json'), 'utf8'));
    const wasm = triangulate(coords);
    const pairs = [
      ['triangles', Uint32Array.from(native.triangles), wasm.triangles],
      ['halfedges', Int32Array.from(native.halfedges), wasm.halfedges],
      ['hull', Uint32Array.from(native.hull), wasm.hull],
    ];
    for (const [what, a, b] of pairs) {
      assert.equal(hash(a), hash(b), `${what}: native and wasm hashes`);
      assert.deepEqual(a, b, what);
    }
    t.diagnostic(pairs.map(([what, a]) => `${what} ${hash(a)}`).join(', '));

    // Triangle loads our .node/.ele (-r: read a mesh and keep it, -Q: quiet) and keeps every triangle.
    const ours = spawnSync(triangleBin, ['-rQ', join(dir, 'points.1')], { encoding: 'utf8' });
    assert.equal(ours.status, 0, `triangle -r read our files: ${ours.stdout}${ours.stderr}`);
    const header = (path) => readFileSync(path, 'utf8').split('\n').find((l) => l.trim() && !l.startsWith('#'));
    assert.equal(Number(header(join(dir, 'points.2.ele')).split(/\s+/)[0]), wasm.triangles.length / 3);

    // We read what Triangle writes (its own Delaunay triangulation of the same file) and check it.
    const tri = mkdtempSync(join(tmpdir(), 'crustmesh-triangle-'));
    writeNode(join(tri, 'points.node'), coords, 0);
    execFileSync(triangleBin, ['-Q', join(tri, 'points.node')]);
    const checked = spawnSync(cli, ['check', join(tri, 'points.1.node'), join(tri, 'points.1.ele')], { encoding: 'utf8' });
    assert.equal(checked.status, 0, checked.stdout + checked.stderr);
    assert.match(checked.stdout, /a Delaunay triangulation of/);
  });
}

test('--png draws the triangulation: the picture has the size asked for, points where the points are', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-png-'));
  const file = join(dir, 'square.txt');
  writeFileSync(file, '0 0\n10 0\n10 10\n0 10\n5 5\n');
  execFileSync(cli, ['triangulate', file, '--png', join(dir, 'square.png'), '--size', '300x200', '--quiet']);
  const png = await decodePng(readFileSync(join(dir, 'square.png')));
  assert.deepEqual([png.width, png.height], [300, 200]);
  const at = (x, y) => Array.from(png.data.subarray(4 * (y * png.width + x), 4 * (y * png.width + x) + 4));
  // The picture fits the square into 300x200 with a 12 px margin: the centre point is drawn at the
  // centre, in the points' colour (vermillion); a spot inside a triangle is background.
  const [r, g, b] = at(150, 100);
  assert.ok(r > 180 && g < 140 && b < 90, `a point at the centre: ${[r, g, b]}`);
  assert.deepEqual(at(150, 60), [255, 255, 255, 255]);
  let ink = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] < 250 || png.data[i + 2] < 250) ink++;
  assert.ok(ink > 1500, `edges are drawn (${ink} inked pixels)`);
  const bad = spawnSync(cli, ['triangulate', file, '--png', join(dir, 'x.png'), '--size', '0x10'], { encoding: 'utf8' });
  assert.equal(bad.status, 2);
  assert.match(bad.stderr, /each side must be between 1 and/);
});

test('crust and --nn: the .edge and .curves files hold what the package computes', () => {
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-crust-'));
  const s = epsilonSample(parametricCurve({ kind: 'rose', a: 0.35, k: 3 }, 2000), 0.3);
  const file = join(dir, 'samples.node');
  writeNode(file, s.points, 1);
  for (const [flag, f] of [[[], crust], [['--nn'], nnCrust]]) {
    execFileSync(cli, ['crust', file, ...flag, '--png', join(dir, 'crust.png'), '--quiet']);
    const lines = readFileSync(join(dir, 'samples.1.edge'), 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#'));
    const [count, markers] = lines[0].trim().split(/\s+/).map(Number);
    assert.equal(markers, 0);
    const edges = lines.slice(1).flatMap((l) => l.trim().split(/\s+/).slice(1, 3).map((v) => Number(v) - 1));
    const expected = f(s.points);
    assert.equal(count, expected.edges.length / 2);
    assert.deepEqual(edges, [...expected.edges]);
    const curves = readFileSync(join(dir, 'samples.1.curves'), 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#'));
    assert.equal(curves.length, expected.curves.length);
    const [kind, ...ids] = curves[0].split('#')[0].trim().split(/\s+/);
    assert.equal(kind, expected.closed[0] ? 'closed' : 'open');
    assert.deepEqual(ids.map((v) => Number(v) - 1), [...expected.curves[0]]);
  }
  assert.ok(existsSync(join(dir, 'crust.png')));
});

test('malformed files: a clear error with the line, exit code 1, and no output written', () => {
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-bad-'));
  const cases = [
    ['truncated.node', '4 2 0 0\n1 0 0\n2 1 0\n', /line 4: the file ends after 2 of 4 vertices/],
    ['word.node', '2 2 0 0\n1 0 0\n2 one 0\n', /line 3: expected x \(a number\), found "one"/],
    ['header.node', 'points 2 0 0\n', /line 1: expected the number of vertices/],
    ['words.txt', '0 0\n1 1\nhello world\n', /line 3: expected x \(a number\), found "hello"/],
    ['nan.txt', '0 0\n1 nan\n', /line 2: y is "nan": expected a finite number/],
    ['huge.txt', '0 0\n1 1e300\n2 2\n', /coords\[3\] = 1e300 is outside the range/],
    ['binary.txt', Buffer.from([0x00, 0xff, 0xfe, 0x41]), /not a text file/],
  ];
  for (const [name, content, message] of cases) {
    const path = join(dir, name);
    writeFileSync(path, content);
    const run = spawnSync(cli, ['triangulate', path], { encoding: 'utf8' });
    assert.equal(run.status, 1, `${name}: exit code`);
    assert.match(run.stderr, message, name);
    assert.match(run.stderr, new RegExp(name.replace('.', '\\.')), `${name}: the message names the file`);
  }
  assert.deepEqual(readdirSync(dir).filter((f) => f.includes('.1.')), [], 'nothing half-written');
  const usage = spawnSync(cli, ['triangulate'], { encoding: 'utf8' });
  assert.equal(usage.status, 2);
  assert.match(usage.stderr, /needs an input file/);
  assert.ok(existsSync(cli));
});

// ---- Quality meshing: `crustmesh refine` and Triangle, reading each other's .poly/.node/.ele ----

const triangleMissing = () => (existsSync(triangleBin) ? null : `Triangle is not built: ${triangleBin} does not exist (scripts/setup.sh builds it)`);

/** The data lines of a Triangle file as arrays of numbers (comments and blank lines dropped). */
function dataLines(text) {
  return text
    .split('\n')
    .map((l) => l.split('#')[0].trim())
    .filter((l) => l.length > 0)
    .map((l) => l.split(/[\s,]+/).map(Number));
}

/** A .node file: coordinates, markers, and the first index (0 or 1, as Triangle keeps its input's). */
function parseNode(text) {
  const lines = dataLines(text);
  const [n, dim, nAttr, nMarkers] = lines[0];
  assert.equal(dim, 2, '.node: two dimensions');
  assert.equal(lines.length, n + 1, '.node: one line per vertex');
  const coords = new Float64Array(2 * n);
  const markers = [];
  for (let i = 0; i < n; i++) {
    const row = lines[1 + i];
    coords[2 * i] = row[1];
    coords[2 * i + 1] = row[2];
    if (nMarkers) markers.push(row[3 + nAttr]);
  }
  return { n, coords, markers, first: n > 0 ? lines[1][0] : 0 };
}

/** An .ele file: 0-based triangles (as written: counter-clockwise, y up) and their attributes. */
function parseEle(text, first) {
  const lines = dataLines(text);
  const [count, perTriangle, nAttr] = lines[0];
  assert.equal(perTriangle, 3, '.ele: three nodes per triangle');
  assert.equal(lines.length, count + 1, '.ele: one line per triangle');
  const triangles = new Uint32Array(3 * count);
  const attributes = [];
  for (let t = 0; t < count; t++) {
    const row = lines[1 + t];
    assert.equal(row[0], t + first, '.ele: numbered from the .node file\'s first index');
    for (let k = 0; k < 3; k++) triangles[3 * t + k] = row[1 + k] - first;
    if (nAttr) attributes.push(row[4]);
  }
  return { count, triangles, attributes };
}

/** A .poly file whose vertices are in the companion .node (as FILE.1.poly is): segments with
 * markers, holes, regions. */
function parsePoly(text, first) {
  const lines = dataLines(text);
  let at = 0;
  const [nv] = lines[at++];
  at += nv;
  const [ns, withMarkers] = lines[at++];
  const segments = [];
  const markers = [];
  for (let k = 0; k < ns; k++) {
    const row = lines[at++];
    segments.push(row[1] - first, row[2] - first);
    if (withMarkers) markers.push(row[3]);
  }
  const [nh] = lines[at++];
  const holes = [];
  for (let k = 0; k < nh; k++) holes.push(...lines[at++].slice(1, 3));
  const regions = [];
  if (at < lines.length) {
    const [nr] = lines[at++];
    for (let k = 0; k < nr; k++) regions.push(...lines[at++].slice(1, 5));
  }
  return { vertexCount: nv, segments, markers, holes, regions };
}

/** The test domain of the refine tests: the unit square split by a wall at x = 0.25 (left of it a
 * region, attribute 7, area bound 0.002), with a square hole. 1-based, boundary markers 1 (outside),
 * 3 (wall), 2 (hole). */
const box = {
  vertices: [0, 0, 0.25, 0, 1, 0, 1, 1, 0.25, 1, 0, 1, 0.5, 0.4, 0.7, 0.4, 0.7, 0.6, 0.5, 0.6],
  segments: [0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 0, 1, 4, 6, 7, 7, 8, 8, 9, 9, 6],
  markers: [1, 1, 1, 1, 1, 1, 3, 2, 2, 2, 2],
  holes: [0.6, 0.5],
  regions: [0.1, 0.5, 7, 0.002],
};
const boxOuter = [0, 0, 1, 0, 1, 1, 0, 1];
const boxHole = [0.5, 0.4, 0.7, 0.4, 0.7, 0.6, 0.5, 0.6];

function writePolyFile(path, { vertices, segments, markers, holes, regions }) {
  const n = vertices.length / 2;
  const lines = [`# ${n} vertices`, `${n} 2 0 1`];
  for (let i = 0; i < n; i++) lines.push(`${i + 1} ${vertices[2 * i]} ${vertices[2 * i + 1]} 0`);
  lines.push(`${segments.length / 2} 1`);
  for (let k = 0; k < segments.length / 2; k++) lines.push(`${k + 1} ${segments[2 * k] + 1} ${segments[2 * k + 1] + 1} ${markers[k]}`);
  lines.push(`${holes.length / 2}`);
  for (let k = 0; k < holes.length / 2; k++) lines.push(`${k + 1} ${holes[2 * k]} ${holes[2 * k + 1]}`);
  lines.push(`${regions.length / 4}`);
  for (let k = 0; k < regions.length / 4; k++) lines.push(`${k + 1} ${regions.slice(4 * k, 4 * k + 4).join(' ')}`);
  writeFileSync(path, lines.join('\n') + '\n');
}

const eleCount = (path) => Number(dataLines(readFileSync(path, 'utf8'))[0][0]);
const nodeCount = (path) => Number(dataLines(readFileSync(path, 'utf8'))[0][0]);

test('refine -q 30 -a 0.01 on a .poly with a hole and a region: the report, parsed .1.node/.1.ele/.1.poly meet the bounds and equal the package\'s mesh; Triangle -rp loads them', (t) => {
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-refine-'));
  const file = join(dir, 'box.poly');
  writePolyFile(file, box);
  const run = spawnSync(cli, ['refine', file, '-q', '30', '-a', '0.01'], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stdout + run.stderr);
  const report = run.stdout;
  assert.match(report, /box\.poly: 10 vertices, 11 segments, 1 holes, 1 regions/);
  assert.match(report, /refined to 30 degrees, area <= 0\.01 \(off-centres\)/);
  const smallest = Number(report.match(/angles: smallest ([\d.]+), largest ([\d.]+) degrees; complete/)?.[1]);
  assert.ok(smallest >= 30, `the report gives the angle reached: ${smallest}`);
  assert.match(report, /every triangle meets the 30 degree bound/);
  assert.match(report, /wrote .*box\.1\.node, .*box\.1\.ele and .*box\.1\.poly/);

  const node = parseNode(readFileSync(join(dir, 'box.1.node'), 'utf8'));
  const ele = parseEle(readFileSync(join(dir, 'box.1.ele'), 'utf8'), node.first);
  const poly = parsePoly(readFileSync(join(dir, 'box.1.poly'), 'utf8'), node.first);
  assert.equal(node.first, 1, 'numbered as the input');
  assert.match(report, new RegExp(`: ${ele.count} triangles, ${node.n} vertices;`), 'the report counts what was written');
  assert.deepEqual(node.coords.subarray(0, box.vertices.length), Float64Array.from(box.vertices), 'the input vertices first');
  assert.equal(poly.vertexCount, 0, '.1.poly: the vertices are in .1.node');
  assert.deepEqual([poly.holes, poly.regions], [box.holes, box.regions], '.1.poly keeps the holes and regions');
  assert.equal(ele.attributes.length, ele.count, 'one region attribute per triangle');

  const { coords } = node;
  const per = measure(coords, ele.triangles);
  let lowest = 180;
  let area = 0;
  per.forEach((p, k) => {
    const [a, b, c] = p.ids;
    assert.equal(orientSign(coords[2 * a], coords[2 * a + 1], coords[2 * b], coords[2 * b + 1], coords[2 * c], coords[2 * c + 1]), 1, `triangle ${k}: counter-clockwise with y up`);
    assert.ok(p.minAngle >= 30 - ANGLE_TOL, `triangle ${k}: smallest angle ${p.minAngle}`);
    const [x, y] = p.centroid;
    assert.ok(inRing(boxOuter, x, y) && !inRing(boxHole, x, y), `triangle ${k} in the domain`);
    const left = x < 0.25;
    assert.equal(ele.attributes[k], left ? 7 : 0, `triangle ${k}: region attribute`);
    assert.ok(p.area <= (left ? 0.002 : 0.01) * (1 + AREA_BOUND_REL), `triangle ${k}: area ${p.area}`);
    lowest = Math.min(lowest, p.minAngle);
    area += p.area;
  });
  assert.ok(Math.abs(area - (1 - 0.2 * 0.2)) < 1e-12, `the triangles cover the domain: ${area}`);
  assert.ok(Math.abs(lowest - smallest) < 1e-3, `the report's smallest angle ${smallest} is the files' ${lowest}`);

  // Segment and vertex markers: a mesh segment carries the marker of the input segment it lies on;
  // a vertex on a segment carries a segment marker, a vertex inside the domain 0.
  const inputOf = (x, y) => {
    for (let s = 0; s < box.segments.length / 2; s++) {
      const [p, q] = [box.segments[2 * s], box.segments[2 * s + 1]];
      if (onSegment(box.vertices, p, q, x, y)) return s;
    }
    return -1;
  };
  const boundaryVertex = new Set();
  for (let k = 0; k < poly.segments.length / 2; k++) {
    const [a, b] = [poly.segments[2 * k], poly.segments[2 * k + 1]];
    const s = inputOf((coords[2 * a] + coords[2 * b]) / 2, (coords[2 * a + 1] + coords[2 * b + 1]) / 2);
    assert.ok(s >= 0, `mesh segment ${a}-${b} lies on an input segment`);
    assert.equal(poly.markers[k], box.markers[s], `mesh segment ${a}-${b}: the marker of input segment ${s}`);
    boundaryVertex.add(a).add(b);
  }
  for (let v = 0; v < node.n; v++) {
    if (boundaryVertex.has(v)) assert.ok([1, 2, 3].includes(node.markers[v]), `vertex ${v} on a segment: marker ${node.markers[v]}`);
    else assert.equal(node.markers[v], 0, `vertex ${v} inside: marker 0`);
  }

  // The same mesh as the npm package's refine (the CLI writes counter-clockwise with y up, the
  // package Delaunator's order: the second and third vertex swapped).
  const wasm = refine({ vertices: box.vertices, segments: box.segments, holes: box.holes, regions: box.regions }, { minAngle: 30, maxArea: 0.01 });
  assert.deepEqual(node.coords, wasm.vertices, 'the CLI and the package: the same vertices');
  const flipped = wasm.triangles.slice();
  for (let k = 0; k < flipped.length; k += 3) [flipped[k + 1], flipped[k + 2]] = [flipped[k + 2], flipped[k + 1]];
  assert.deepEqual(ele.triangles, flipped, 'and the same triangles');
  assert.deepEqual(Float64Array.from(ele.attributes), wasm.triangleAttributes, 'and the same attributes');

  const skip = triangleMissing();
  if (skip) {
    t.skip(skip);
    return;
  }
  // Triangle reads our .node, .ele and .poly (-r refine a mesh, -p with its segments, -Q quiet) and,
  // refining nothing, keeps every vertex and triangle.
  const loaded = spawnSync(triangleBin, ['-rpQ', join(dir, 'box.1')], { encoding: 'utf8' });
  assert.equal(loaded.status, 0, `triangle -rpQ read our files: ${loaded.stdout}${loaded.stderr}`);
  assert.equal(nodeCount(join(dir, 'box.2.node')), node.n, 'Triangle kept our vertices');
  assert.equal(eleCount(join(dir, 'box.2.ele')), ele.count, 'and our triangles');
  assert.equal(parsePoly(readFileSync(join(dir, 'box.2.poly'), 'utf8'), 1).segments.length, poly.segments.length, 'and our segments');
  // Asked to refine to 30 degrees itself, Triangle may add points but loses none.
  const again = spawnSync(triangleBin, ['-rpq30Q', join(dir, 'box.1')], { encoding: 'utf8' });
  assert.equal(again.status, 0, again.stdout + again.stderr);
  const added = nodeCount(join(dir, 'box.2.node')) - node.n;
  assert.ok(added >= 0, 'Triangle -rpq30 keeps our vertices');
  t.diagnostic(`crustmesh: ${node.n} vertices, ${ele.count} triangles, smallest angle ${smallest}; Triangle -rpq30 added ${added} vertices`);
});

const sameTriangles = (a, b) => {
  const set = (tris) => new Set(Array.from({ length: tris.length / 3 }, (_, k) => [...tris.subarray(3 * k, 3 * k + 3)].sort((x, y) => x - y).join(' ')));
  const [x, y] = [set(a), set(b)];
  return x.size === y.size && [...x].every((k) => y.has(k));
};

test('Triangle\'s -pq30 output (.1.poly with .1.node) is read by crustmesh refine; the constrained triangulations agree in triangle count', (t) => {
  const skip = triangleMissing();
  if (skip) {
    t.skip(skip);
    return;
  }
  const random = randomDomain(5);
  const inputs = [
    { name: 'box', poly: box, outer: boxOuter, holes: [boxHole] },
    { name: 'random', poly: { vertices: [...random.pslg.vertices], segments: [...random.pslg.segments], markers: random.pslg.segments.filter((_, k) => k % 2 === 0).map(() => 1), holes: [...random.pslg.holes], regions: [] }, outer: random.outer, holes: random.holes },
  ];
  for (const input of inputs) {
    for (const switches of ['-pq30Q', '-pq30a0.005Q']) {
      const where = `${input.name} ${switches}`;
      const dir = mkdtempSync(join(tmpdir(), 'crustmesh-from-triangle-'));
      writePolyFile(join(dir, 'x.poly'), input.poly);
      const tri = spawnSync(triangleBin, [switches, join(dir, 'x.poly')], { encoding: 'utf8' });
      assert.equal(tri.status, 0, tri.stdout + tri.stderr);
      const triNode = parseNode(readFileSync(join(dir, 'x.1.node'), 'utf8'));
      const triEle = parseEle(readFileSync(join(dir, 'x.1.ele'), 'utf8'), triNode.first);
      // A copy for Triangle's own constrained triangulation of the same files (both write x.2.*).
      const other = mkdtempSync(join(tmpdir(), 'crustmesh-triangle-cdt-'));
      for (const f of ['x.1.node', 'x.1.poly']) writeFileSync(join(other, f), readFileSync(join(dir, f)));

      // crustmesh reads Triangle's .1.poly (0 vertices: they come from .1.node), constrained (no -q, no -a).
      const ours = spawnSync(cli, ['refine', join(dir, 'x.1.poly')], { encoding: 'utf8' });
      assert.equal(ours.status, 0, ours.stdout + ours.stderr);
      assert.match(ours.stdout, new RegExp(`x\\.1\\.poly: ${triNode.n} vertices, \\d+ segments, ${input.poly.holes.length / 2} holes`), `${where}: every vertex of .1.node read`);
      assert.match(ours.stdout, /constrained Delaunay: \d+ triangles, \d+ vertices; 0 Steiner points/);
      const node = parseNode(readFileSync(join(dir, 'x.2.node'), 'utf8'));
      const ele = parseEle(readFileSync(join(dir, 'x.2.ele'), 'utf8'), node.first);
      assert.deepEqual(node.coords, triNode.coords, `${where}: the same vertices, exactly`);
      for (const p of measure(node.coords, ele.triangles)) {
        const [x, y] = p.centroid;
        assert.ok(inRing(input.outer, x, y) && !input.holes.some((h) => inRing(h, x, y)), `${where}: a triangle outside the domain`);
      }
      const cdt = spawnSync(triangleBin, ['-pQ', join(other, 'x.1.poly')], { encoding: 'utf8' });
      assert.equal(cdt.status, 0, cdt.stdout + cdt.stderr);
      assert.equal(ele.count, eleCount(join(other, 'x.2.ele')), `${where}: crustmesh and Triangle, the same number of triangles for the same .poly`);
      assert.equal(ele.count, triEle.count, `${where}: and as Triangle's quality mesh, a triangulation of the same vertices and subsegments`);
      t.diagnostic(`${where}: Triangle ${triNode.n} vertices, ${triEle.count} triangles; crustmesh's constrained triangulation of them ${ele.count}, ${sameTriangles(ele.triangles, triEle.triangles) ? 'the very same triangles' : 'other triangles (cocircular points)'}`);
    }
  }

  // And on the original input, both constrained: the same count.
  const plain = mkdtempSync(join(tmpdir(), 'crustmesh-cdt-'));
  writePolyFile(join(plain, 'box.poly'), box);
  execFileSync(cli, ['refine', join(plain, 'box.poly'), '--quiet']);
  const ourCount = eleCount(join(plain, 'box.1.ele'));
  execFileSync(triangleBin, ['-pQ', join(plain, 'box.poly')]);
  assert.equal(ourCount, eleCount(join(plain, 'box.1.ele')), 'constrained triangulations of box.poly');
});

test('refine reports what misses the bound: triangles at small input angles (a comb) with their ids, and a budget (-S) that ran out', () => {
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-comb-'));
  const comb = [0, 0, 8, 0, 8, 1];
  for (let i = 8; i > 0; i--) comb.push(i - 0.5, 4, i - 1, 1);
  const n = comb.length / 2;
  const segments = [...Array(n).keys()].flatMap((i) => [i, (i + 1) % n]);
  writePolyFile(join(dir, 'comb.poly'), { vertices: comb, segments, markers: segments.filter((_, k) => k % 2 === 0).map(() => 1), holes: [], regions: [] });
  const run = spawnSync(cli, ['refine', join(dir, 'comb.poly'), '-q', '25'], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stdout + run.stderr);
  const node = parseNode(readFileSync(join(dir, 'comb.1.node'), 'utf8'));
  const ele = parseEle(readFileSync(join(dir, 'comb.1.ele'), 'utf8'), node.first);
  const below = measure(node.coords, ele.triangles).flatMap((p, k) => (p.minAngle < 25 ? [k + node.first] : []));
  assert.ok(below.length > 0, 'the teeth are 19 degrees wide');
  const line = run.stdout.match(/(\d+) triangles below 25 degrees: (\d+) next to small input angles \(left on purpose\), 0 for the budget, 0 with no place for a point; triangles ([\d ]+)/);
  assert.ok(line, run.stdout);
  assert.equal(Number(line[1]), below.length, 'the count of triangles below the bound');
  assert.equal(Number(line[2]), below.length, 'all next to small input angles');
  assert.deepEqual(line[3].trim().split(' ').map(Number), below.slice(0, 20), 'their ids, as numbered in the .ele file');
  assert.match(run.stdout, /; complete/);
  const budget = spawnSync(cli, ['refine', join(dir, 'comb.poly'), '-q', '25', '-a', '0.01', '-S', '3'], { encoding: 'utf8' });
  // Incomplete: exit status 3 and one line on stderr saying why, the files written all the same.
  assert.equal(budget.status, 3, budget.stderr);
  assert.match(budget.stdout, /; 3 Steiner points/);
  assert.match(budget.stdout, /NOT complete: the Steiner budget \(-S\) ran out/);
  assert.match(budget.stdout, /\d+ for the budget/);
  assert.match(budget.stderr, /^crustmesh: incomplete: .*comb\.poly: the Steiner budget \(-S 3\) ran out; \d+ triangles miss the bounds \(written to .*comb\.1\.ele\)\n$/);
  const written = parseEle(readFileSync(join(dir, 'comb.1.ele'), 'utf8'), node.first);
  assert.ok(written.triangles.length > 0, 'the incomplete mesh is written');
});

test('two region seeds in one region: the last one wins, as in Triangle -A', (t) => {
  const skip = triangleMissing();
  if (skip) {
    t.skip(skip);
    return;
  }
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-regions-'));
  const twice = { ...box, regions: [0.1, 0.5, 7, 0, 0.1, 0.6, 9, 0] };
  writePolyFile(join(dir, 'ours.poly'), twice);
  writePolyFile(join(dir, 'theirs.poly'), twice);
  execFileSync(cli, ['refine', join(dir, 'ours.poly'), '--quiet']);
  execFileSync(triangleBin, ['-pAQ', join(dir, 'theirs.poly')]);
  const attributes = (name) => new Set(parseEle(readFileSync(join(dir, `${name}.1.ele`), 'utf8'), 1).attributes);
  assert.deepEqual(attributes('ours'), attributes('theirs'));
});

// ---- crust3d: 3D samples in, a surface out ----

function writeXyz(path, coords) {
  const lines = ['# x y z'];
  for (let i = 0; i < coords.length; i += 3) lines.push(`${coords[i]} ${coords[i + 1]} ${coords[i + 2]}`);
  writeFileSync(path, lines.join('\n') + '\n');
}

/** Each directed edge once and each edge twice: a closed oriented surface; V - E + F. */
function closedOriented(triangles) {
  const directed = new Set();
  for (let k = 0; k < triangles.length; k += 3) {
    for (let j = 0; j < 3; j++) {
      const key = `${triangles[k + j]},${triangles[k + ((j + 1) % 3)]}`;
      if (directed.has(key)) return null;
      directed.add(key);
    }
  }
  for (const key of directed) if (!directed.has(key.split(',').reverse().join(','))) return null;
  return { vertices: new Set(triangles).size, euler: new Set(triangles).size - directed.size / 2 + triangles.length / 3 };
}

for (const [name, shape, n, genus] of [['sphere', { kind: 'sphere', radius: 1 }, 1500, 0], ['torus', { kind: 'torus', major: 1, minor: 0.4 }, 3000, 1]]) {
  test(`crust3d ${name}.xyz -o .off/.ply/.obj (crust and --cocone): a closed manifold through every sample, the package's very triangles`, (t) => {
    const dir = mkdtempSync(join(tmpdir(), 'crustmesh-crust3d-'));
    const samples = surfaceSamples(shape, n, 21);
    const count = samples.length / 3;
    const xyz = join(dir, `${name}.xyz`);
    writeXyz(xyz, samples);
    for (const [flags, method] of [[[], crust3d], [['--cocone'], cocone], [['--cocone', '--theta', '0.3'], (c) => cocone(c, { theta: 0.3 })]]) {
      const wasm = method(samples);
      for (const format of ['off', 'ply', 'obj']) {
        const out = join(dir, `${name}${flags.join('')}.${format}`);
        const run = spawnSync(cli, ['crust3d', xyz, '-o', out, ...flags], { encoding: 'utf8' });
        assert.equal(run.status, 0, run.stderr);
        const label = `${flags.join(' ') || 'crust'} .${format}`;
        assert.match(run.stdout, new RegExp(`${count} samples \\(0 unused\\), ${wasm.triangles.length / 3} triangles, 1 components, 0 boundary loops, closed \\(genus ${genus}\\)`), label);
        const back = readSurface(readFileSync(out), format);
        assert.deepEqual(back.vertices, samples, `${label}: every sample a vertex, exactly, in input order`);
        assert.deepEqual(back.triangles, wasm.triangles, `${label}: the triangles the package computes`);
        const c = closedOriented(back.triangles);
        assert.ok(c, `${label}: a closed oriented surface`);
        assert.equal(c.vertices, count, `${label}: through every sample`);
        assert.equal(c.euler, 2 - 2 * genus, `${label}: genus`);
        assert.ok(!readdirSync(dir).some((f) => f.endsWith('.tmp')), 'no temporary file left');
      }
    }
    // A surface file as input: its vertices are the samples, its faces ignored.
    const again = join(dir, 'again.off');
    const run = spawnSync(cli, ['crust3d', join(dir, `${name}.ply`), '-o', again, '--quiet'], { encoding: 'utf8' });
    assert.equal(run.status, 0, run.stderr);
    assert.equal(run.stdout, '');
    assert.deepEqual(readSurface(readFileSync(again), 'off').triangles, crust3d(samples).triangles);
    t.diagnostic(`${count} samples`);
  });
}

test('crust3d --png draws the shaded surface from a fitted camera', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-crust3d-png-'));
  const xyz = join(dir, 'torus.xyz');
  writeXyz(xyz, surfaceSamples({ kind: 'torus', major: 1, minor: 0.4 }, 1500, 2));
  execFileSync(cli, ['crust3d', xyz, '-o', join(dir, 'torus.off'), '--png', join(dir, 'torus.png'), '--size', '320x240', '--quiet']);
  const png = await decodePng(readFileSync(join(dir, 'torus.png')));
  assert.deepEqual([png.width, png.height], [320, 240]);
  const at = (x, y) => Array.from(png.data.subarray(4 * (y * png.width + x), 4 * (y * png.width + x) + 4));
  const background = at(0, 0);
  assert.deepEqual(at(319, 239), background, 'corners: background');
  let ink = 0;
  const shades = new Set();
  for (let i = 0; i < png.data.length; i += 4) {
    if (png.data[i] !== background[0] || png.data[i + 1] !== background[1] || png.data[i + 2] !== background[2]) {
      ink++;
      shades.add(png.data[i] * 65536 + png.data[i + 1] * 256 + png.data[i + 2]);
    }
  }
  assert.ok(ink > 0.1 * 320 * 240 && ink < 0.9 * 320 * 240, `the surface covers part of the picture (${ink} pixels)`);
  assert.ok(shades.size > 20, `shaded: ${shades.size} colours`);
  // Usage errors: exit code 2, nothing written.
  for (const [args, message] of [
    [['crust3d', xyz], /needs an output file/],
    [['crust3d', xyz, '-o', join(dir, 'x.stl')], /extension must be \.off, \.ply or \.obj/],
    [['crust3d', xyz, '-o', join(dir, 'x.off'), '--theta', '0.3'], /--theta goes with --cocone/],
    [['crust3d', xyz, '-o', join(dir, 'x.off'), '--cocone', '--theta', '2'], /--theta: 2 is not an angle in \(0, pi \/ 2\)/],
    [['crust3d', xyz, '-o', join(dir, 'x.off'), '--cocone', '--theta', 'wide'], /--theta "wide": expected an angle in radians/],
    [['crust3d', xyz, '-o', join(dir, 'x.off'), '--nn'], /unknown option "--nn"/],
    [['crust3d', xyz, '-o', join(dir, 'x.off'), '--size', '10x10'], /--size goes with --png/],
    [['crust3d', join(dir, 'points.stl'), '-o', join(dir, 'x.off')], /unknown input format/],
  ]) {
    const run = spawnSync(cli, args, { encoding: 'utf8' });
    assert.equal(run.status, 2, `${args.join(' ')}: ${run.stderr}`);
    assert.match(run.stderr, message);
    assert.ok(!existsSync(join(dir, 'x.off')) && !existsSync(join(dir, 'x.stl')));
  }
});
