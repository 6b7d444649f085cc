// The native CLI against the packed npm package and against Shewchuk's Triangle itself.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, writeFileSync, existsSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import init, { triangulate, crust, nnCrust, parametricCurve, epsilonSample } from 'crustmesh';
import { fixtures, repoRoot, decodePng } from './helpers.mjs';

await init();

const cli = process.env.CRUSTMESH_CLI ?? join(repoRoot, 'target/release/crustmesh');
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
