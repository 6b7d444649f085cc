// The bad-input matrix through the CLI (docs/BAD_INPUT.md): for every command and file kind, a
// truncated file, binary garbage, huge numbers and the geometric rows give exit code 1, a message
// naming the file and the problem, and no output file (outputs are written atomically, so none
// appears on failure, not even a temporary one).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readdirSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { repoRoot } from './helpers.mjs';

const cli = process.env.CRUSTMESH_CLI ?? join(repoRoot, 'target/interop/crustmesh');

const GARBAGE = Buffer.from(Array.from({ length: 256 }, (_, k) => (k * 167 + 13) & 255));
const SQUARE_POLY = '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n';
const poly = (vertices, segments, holes = []) =>
  [`${vertices.length / 2} 2 0 0`, ...Array.from({ length: vertices.length / 2 }, (_, i) => `${i + 1} ${vertices[2 * i]} ${vertices[2 * i + 1]}`),
    `${segments.length / 2} 0`, ...Array.from({ length: segments.length / 2 }, (_, k) => `${k + 1} ${segments[2 * k] + 1} ${segments[2 * k + 1] + 1}`),
    `${holes.length / 2}`, ...Array.from({ length: holes.length / 2 }, (_, k) => `${k + 1} ${holes[2 * k]} ${holes[2 * k + 1]}`)].join('\n') + '\n';
const SQ = [0, 0, 1, 0, 1, 1, 0, 1];
const SQS = [0, 1, 1, 2, 2, 3, 3, 0];

/** [command args (FILE is replaced), file name, content, expected message] */
const ROWS = [
  // .node and plain x y files, for triangulate and crust
  ...['triangulate', 'crust'].flatMap((cmd) => [
    [[cmd, 'FILE'], 'truncated.node', '4 2 0 0\n1 0 0\n2 1 0\n', /line 4: the file ends after 2 of 4 vertices/],
    [[cmd, 'FILE'], 'cut-mid-line.node', '3 2 0 0\n1 0 0\n2 1 0\n3 0', /line 4: expected `<index> <x> <y>` \(3 fields\), found 2/],
    [[cmd, 'FILE'], 'garbage.node', GARBAGE, /not a text file \(invalid UTF-8 at byte \d+\)/],
    [[cmd, 'FILE'], 'garbage.txt', GARBAGE, /not a text file \(invalid UTF-8 at byte \d+\)/],
    [[cmd, 'FILE'], 'huge.node', '3 2 0 0\n1 0 0\n2 1e300 0\n3 0 1\n', /coords\[2\] = 1e300 is outside the range of the exact predicates/],
    [[cmd, 'FILE'], 'overflow.node', '3 2 0 0\n1 0 0\n2 1e400 0\n3 0 1\n', /line 3: x is "1e400": expected a finite number/],
    [[cmd, 'FILE'], 'tiny.txt', '0 0\n1e-300 0\n0 1\n', /coords\[2\] = 1e-300 is outside the range/],
    [[cmd, 'FILE'], 'nan.txt', '0 0\nNaN 1\n1 1\n', /line 2: x is "NaN": expected a finite number/],
    [[cmd, 'FILE'], 'inf.txt', '0 0\n1 inf\n1 1\n', /line 2: y is "inf": expected a finite number/],
    [[cmd, 'FILE'], 'huge-count.node', '99999999999999999999 2 0 0\n1 0 0\n', /line 1: .*number of vertices/],
    [[cmd, 'FILE'], 'too-many.node', '20000000 2 0 0\n1 0 0\n', /line 3: the file ends after 1 of 20000000 vertices|more than|limit/],
    [[cmd, 'FILE'], 'odd.txt', '0 0\n1\n', /line 2: expected `x y` \(2 numbers\), found 1 fields/],
  ]),
  // .poly for refine (every mode)
  ...[[], ['-q', '30'], ['-D'], ['-a', '0.1']].flatMap((flags) => [
    [['refine', 'FILE', ...flags], 'truncated.poly', '4 2 0 0\n1 0 0\n2 1 0\n', /line 4: the file ends after 2 of 4 vertices/],
    [['refine', 'FILE', ...flags], 'no-segments-line.poly', '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n', /line 6: .*segments/],
    [['refine', 'FILE', ...flags], 'garbage.poly', GARBAGE, /not a text file \(invalid UTF-8 at byte \d+\)/],
    [['refine', 'FILE', ...flags], 'huge.poly', poly([0, 0, 1e300, 0, 1e300, 1e300, 0, 1e300], SQS), /vertices\[2\] = 1e300 is outside the range/],
    [['refine', 'FILE', ...flags], 'crossing.poly', poly(SQ, [...SQS, 0, 2, 1, 3]), /segments 4 and 5 cross/],
    [['refine', 'FILE', ...flags], 'missing.poly', '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 9\n0\n', /line 10: vertex 9 does not exist \(the vertices are numbered 1 to 4\)/],
    [['refine', 'FILE', ...flags], 'zero-length.poly', poly(SQ, [...SQS, 2, 2]), /segment 4 \(2 - 2\) has length zero|segment 5/],
    [['refine', 'FILE', ...flags], 'hole-outside.poly', poly(SQ, SQS, [5, 5]), /hole 0 at \(5, 5\) is outside the domain/],
    [['refine', 'FILE', ...flags], 'zero-area.poly', poly([0, 0, 1, 0, 2, 0], [0, 1, 1, 2]), /the vertices are collinear: the domain has no area/],
    [['refine', 'FILE', ...flags], 'empty.poly', '', /line 1: empty file: expected a header/],
  ]),
  // 3D point clouds and surfaces for crust3d (the output OUT is never written)
  ...[[], ['--cocone']].flatMap((flags) => [
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'truncated.off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n', /line 5: /],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'bad-face.off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n', /line 6: vertex id 7 is out of range/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'garbage.xyz', GARBAGE, /not text: invalid UTF-8 at byte \d+/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'garbage.off', GARBAGE, /not text: invalid UTF-8 at byte \d+/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'garbage.ply', GARBAGE, /line 1: /],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'garbage.obj', GARBAGE, /line 1: not text: invalid UTF-8 at byte \d+/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'truncated-binary.ply', Buffer.concat([Buffer.from('ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nend_header\n'), Buffer.alloc(30)]), /ply: byte offset \d+/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'truncated-binary-be.ply', Buffer.concat([Buffer.from('ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\nend_header\n'), Buffer.alloc(47)]), /ply: byte offset \d+/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'nan.xyz', '0 0 0\nNaN 1 1\n1 1 1\n', /line 2: x is "NaN": expected a finite number/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'huge.xyz', '0 0 0\n1e300 0 0\n0 1 0\n0 0 1\n', /coords\[3\] = 1e300 is outside the range of the exact predicates/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'two-columns.xyz', '0 0 0\n1 2\n', /line 2: expected `x y z` \(3 numbers\), found 2 fields/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'empty.xyz', '', /no points in the file/],
    [['crust3d', 'FILE', '-o', 'OUT', ...flags], 'bad-face.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n', /line 4: /],
  ]),
  // closed surfaces for mesh3d (written as TetGen's OUT.node and OUT.ele, which never appear)
  ...[
    ['truncated.off', 'OFF\n8 12 0\n0 0 0\n1 0 0\n', /line 5: /],
    ['bad-face.off', 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n', /line 10: vertex id 9 is out of range/],
    ['garbage.off', GARBAGE, /not text: invalid UTF-8 at byte \d+/],
    ['garbage.ply', GARBAGE, /line 1: /],
    ['garbage.obj', GARBAGE, /line 1: not text: invalid UTF-8 at byte \d+/],
    ['truncated-binary.ply', Buffer.concat([Buffer.from('ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nend_header\n'), Buffer.alloc(30)]), /ply: byte offset \d+/],
    ['nan.off', 'OFF\n4 4 0\n0 0 0\nNaN 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n', /line 4: /],
    ['huge.off', 'OFF\n4 4 0\n0 0 0\n1e300 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n', /vertices\[3\] = 1e300 is outside the range of the exact predicates/],
    ['points-only.off', 'OFF\n4 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n', /no faces in the file \(4 vertices\)/],
    ['open.off', 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n', /triangles: the surface is not closed/],
    ['inward.off', 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n', /triangles: the faces are oriented inward/],
    ['flat.off', 'OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n', /triangles: (self-intersection|.*no volume)/],
    ['bad-face.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 9\n', /line 8: /],
  ].map(([name, content, message]) => [['mesh3d', 'FILE', '-o', 'OUT', '--format', 'tetgen'], name, content, message]),
  // .node + .ele for check
  [['check', 'FILE', 'OTHER'], 'truncated.ele', '2 3 0\n1 1 2 3\n', /line 3: the file ends after 1 of 2 triangles/],
  [['check', 'FILE', 'OTHER'], 'garbage.ele', GARBAGE, /not a text file \(invalid UTF-8 at byte \d+\)/],
  [['check', 'FILE', 'OTHER'], 'missing-vertex.ele', '1 3 0\n1 1 2 9\n', /9/],
  [['check', 'FILE', 'OTHER'], 'huge.ele', '1 3 0\n1 1 2 99999999999999999999\n', /line 2/],
];

test('every bad file: exit code 1, a message naming the file and the problem, no output written', () => {
  const failures = [];
  for (const [args, name, content, message] of ROWS) {
    const dir = mkdtempSync(join(tmpdir(), 'crustmesh-cli-bad-'));
    const file = join(dir, name);
    writeFileSync(file, content);
    let argv = args.map((a) => (a === 'FILE' ? file : a === 'OUT' ? join(dir, 'out.off') : a));
    if (args.includes('OTHER')) {
      // check NODE ELE: the bad file is the .ele; a good .node beside it.
      const node = join(dir, 'good.node');
      writeFileSync(node, '3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n');
      argv = ['check', node, file];
    }
    argv.push('--quiet');
    if (args[0] === 'check') argv.pop();
    const run = spawnSync(cli, argv, { encoding: 'utf8', timeout: 20000 });
    const label = `${args.join(' ')} ${name}`;
    const problems = [];
    if (run.status !== 1) problems.push(`exit code ${run.status} (signal ${run.signal})`);
    if (!message.test(run.stderr)) problems.push(`message ${JSON.stringify(run.stderr)} does not match ${message}`);
    if (!run.stderr.includes(name)) problems.push(`message ${JSON.stringify(run.stderr)} does not name ${name}`);
    if (/panicked|RUST_BACKTRACE/.test(run.stderr)) problems.push('a panic');
    const left = readdirSync(dir).filter((f) => f !== name && f !== 'good.node');
    if (left.length > 0) problems.push(`files written: ${left.join(', ')}`);
    if (problems.length > 0) failures.push(`${label}: ${problems.join('; ')}`);
  }
  assert.deepEqual(failures, []);
});

test('documented results, not errors: 1 or 2 points, equal or collinear points give an empty triangulation; a good file after the bad ones works', () => {
  for (const [name, content, triangles] of [
    ['one.txt', '1 2\n', 0],
    ['two.txt', '0 0\n1 1\n', 0],
    ['equal.txt', '3 3\n3 3\n3 3\n', 0],
    ['collinear.txt', '0 0\n1 1\n2 2\n3 3\n', 0],
    ['square.txt', '0 0\n1 0\n1 1\n0 1\n', 2],
  ]) {
    const dir = mkdtempSync(join(tmpdir(), 'crustmesh-cli-doc-'));
    const file = join(dir, name);
    writeFileSync(file, content);
    const run = spawnSync(cli, ['triangulate', file, '--quiet'], { encoding: 'utf8' });
    assert.equal(run.status, 0, `${name}: ${run.stderr}`);
    const ele = readdirSync(dir).find((f) => f.endsWith('.1.ele'));
    assert.ok(ele, `${name}: an .ele`);
    const header = readFileSync(join(dir, ele), 'utf8').split('\n').find((l) => l.trim() && !l.startsWith('#'));
    assert.equal(Number(header.trim().split(/\s+/)[0]), triangles, `${name}: triangles`);
  }
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-cli-doc-'));
  writeFileSync(join(dir, 'square.poly'), SQUARE_POLY);
  const run = spawnSync(cli, ['refine', join(dir, 'square.poly'), '-q', '30', '-a', '0.1', '--quiet'], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  assert.deepEqual(readdirSync(dir).sort(), ['square.1.ele', 'square.1.node', 'square.1.poly', 'square.poly']);
});

test('crust3d: a missing input file is exit code 1 naming it, and no output', () => {
  const dir = mkdtempSync(join(tmpdir(), 'crustmesh-cli-missing-'));
  for (const name of ['missing.xyz', 'missing.ply', 'missing.off', 'missing.obj']) {
    const run = spawnSync(cli, ['crust3d', join(dir, name), '-o', join(dir, 'out.off')], { encoding: 'utf8' });
    assert.equal(run.status, 1, run.stderr);
    assert.match(run.stderr, new RegExp(`crustmesh: error: .*${name.replace('.', '\\.')}: No such file`));
    assert.deepEqual(readdirSync(dir), []);
  }
});
