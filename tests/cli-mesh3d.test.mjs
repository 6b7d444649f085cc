// The CLI's `mesh3d`: a closed surface file in, a Medit .mesh (or TetGen .node/.ele) out. The files
// are read back here with parsers of their own and checked independently: counts, 1-based ids in
// range, every vertex used, tetrahedra positively oriented (robust-predicates, exact), the volume
// and area of the surface; the mesh is the package's mesh3d for the same surface and options; the
// summary reports each stage; errors name the file and line or the option, exit non-zero, and leave
// no file behind.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { orient3d } from 'robust-predicates';
import init, { mesh3d, writeSurface } from 'crustmesh';
import { repoRoot } from './helpers.mjs';
import { box, torus, reversed, offText, areaVector, surfaceVolume } from './mesh3d-helpers.mjs';

await init();

const cli = process.env.CRUSTMESH_CLI ?? join(repoRoot, 'target/interop/crustmesh');
const run = (args) => spawnSync(cli, args, { encoding: 'utf8', timeout: 120000 });
const tmp = () => mkdtempSync(join(tmpdir(), 'crustmesh-mesh3d-'));

/** The data tokens of a text, `#` comments dropped. */
const tokens = (text) => text.split('\n').flatMap((l) => l.replace(/#.*/, '').trim().split(/\s+/).filter(Boolean));

/** A Medit .mesh file read here: { vertices, triangles, tetrahedra } with the file's 1-based ids. */
function parseMedit(text) {
  const t = tokens(text);
  let i = 0;
  const out = {};
  assert.deepEqual(t.slice(0, 4), ['MeshVersionFormatted', '2', 'Dimension', '3'], 'the header');
  i = 4;
  while (i < t.length && t[i] !== 'End') {
    const section = t[i++];
    const n = Number(t[i++]);
    const per = { Vertices: 4, Triangles: 4, Tetrahedra: 5 }[section];
    assert.ok(per, `unknown section ${section}`);
    const rows = [];
    for (let k = 0; k < n; k++) rows.push(t.slice(i + k * per, i + (k + 1) * per).map(Number));
    i += n * per;
    out[section] = rows;
  }
  assert.equal(t[i], 'End', 'the file ends with End');
  return {
    vertices: Float64Array.from(out.Vertices.flatMap((r) => r.slice(0, 3))),
    triangles: Uint32Array.from((out.Triangles ?? []).flatMap((r) => r.slice(0, 3))),
    tetrahedra: Uint32Array.from(out.Tetrahedra.flatMap((r) => r.slice(0, 4))),
    refs: [...out.Vertices.map((r) => r[3]), ...(out.Triangles ?? []).map((r) => r[3]), ...out.Tetrahedra.map((r) => r[4])],
  };
}

/** TetGen .node and .ele read here (1-based ids kept). */
function parseTetgen(nodeText, eleText) {
  const nt = tokens(nodeText).map(Number);
  const [n, dim, attributes, markers] = nt;
  assert.deepEqual([dim, attributes, markers], [3, 0, 0], '.node header');
  const vertices = [];
  for (let k = 0; k < n; k++) {
    const row = nt.slice(4 + 4 * k, 8 + 4 * k);
    assert.equal(row[0], k + 1, `.node: point ${k + 1} numbered 1-based`);
    vertices.push(...row.slice(1));
  }
  assert.equal(nt.length, 4 + 4 * n, '.node: nothing after the points');
  const et = tokens(eleText).map(Number);
  const [m, per, eleAttributes] = et;
  assert.deepEqual([per, eleAttributes], [4, 0], '.ele header');
  const tetrahedra = [];
  for (let k = 0; k < m; k++) {
    const row = et.slice(3 + 5 * k, 8 + 5 * k);
    assert.equal(row[0], k + 1, `.ele: tetrahedron ${k + 1} numbered 1-based`);
    tetrahedra.push(...row.slice(1));
  }
  assert.equal(et.length, 3 + 5 * m, '.ele: nothing after the tetrahedra');
  return { vertices: Float64Array.from(vertices), tetrahedra: Uint32Array.from(tetrahedra) };
}

/** Checks a mesh read from a file (1-based ids) of `surface`; returns its volume and boundary area. */
function checkFileMesh(surface, { vertices, tetrahedra, triangles }, where) {
  const n = vertices.length / 3;
  const used = new Uint8Array(n + 1);
  for (const id of [...tetrahedra, ...(triangles ?? [])]) {
    assert.ok(Number.isInteger(id) && id >= 1 && id <= n, `${where}: id ${id} is not in 1..${n}`);
    used[id] = 1;
  }
  assert.equal(used.indexOf(0, 1), -1, `${where}: vertex ${used.indexOf(0, 1)} is in no tetrahedron`);
  assert.deepEqual(vertices.subarray(0, surface.vertices.length), Float64Array.from(surface.vertices), `${where}: the surface's vertices first, unchanged`);
  const p = (id) => [vertices[3 * id - 3], vertices[3 * id - 2], vertices[3 * id - 1]];
  let volume = 0;
  for (let t = 0; t < tetrahedra.length; t += 4) {
    const [a, b, c, d] = [0, 1, 2, 3].map((j) => p(tetrahedra[t + j]));
    // robust-predicates' orient3d is negative for the right-hand rule's positive tetrahedra.
    assert.ok(orient3d(...a, ...b, ...c, ...d) < 0, `${where}: tetrahedron ${t / 4 + 1} is not positively oriented`);
    const [u, v, w] = [b, c, d].map((q) => [q[0] - a[0], q[1] - a[1], q[2] - a[2]]);
    volume += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
  }
  const want = surfaceVolume(surface);
  assert.ok(Math.abs(volume - want) <= 1e-9 * want, `${where}: volume ${volume}, the surface encloses ${want}`);
  let area = 0;
  if (triangles) {
    const zero = Float64Array.from([0, 0, 0, ...vertices]);
    for (let k = 0; k < triangles.length; k += 3) area += Math.hypot(...areaVector(zero, triangles[k], triangles[k + 1], triangles[k + 2])) / 2;
  }
  return { volume, area };
}

const surfaceArea = (s) => {
  let a = 0;
  for (let k = 0; k < s.triangles.length; k += 3) a += Math.hypot(...areaVector(s.vertices, s.triangles[k], s.triangles[k + 1], s.triangles[k + 2])) / 2;
  return a;
};

const BOX = box(1.5, 1, 0.75, [1e3, -20, 7]);

test('mesh3d IN.off -o OUT.mesh: a Medit file of positive tetrahedra filling the box, 1-based, the package\'s very mesh, and a summary per stage', () => {
  const dir = tmp();
  writeFileSync(join(dir, 'box.off'), offText(BOX));
  const r = run(['mesh3d', join(dir, 'box.off'), '-o', join(dir, 'box.mesh'), '-a', '0.01']);
  assert.equal(r.status, 0, r.stderr);
  assert.deepEqual(readdirSync(dir).sort(), ['box.mesh', 'box.off']);
  const file = parseMedit(readFileSync(join(dir, 'box.mesh'), 'utf8'));
  assert.ok(file.refs.every((x) => Number.isInteger(x)), 'integer references');
  const { area } = checkFileMesh(BOX, file, 'box.mesh');
  const wantArea = surfaceArea(BOX);
  assert.ok(Math.abs(area - wantArea) <= 1e-9 * wantArea, `boundary triangles: area ${area}, the box has ${wantArea}`);

  // The package gives the same mesh for the same surface and bound (ids 0-based there).
  const m = mesh3d(BOX, { maxVolume: 0.01 });
  assert.deepEqual(file.vertices, m.vertices, 'vertices: the package\'s');
  assert.deepEqual(file.tetrahedra, m.tetrahedra.map((v) => v + 1), 'tetrahedra: the package\'s');
  assert.deepEqual(file.triangles, m.boundary.map((v) => v + 1), 'boundary triangles: the package\'s');

  // The summary: the counts, then one line per stage of the report and the final quality.
  const lines = r.stdout.trim().split('\n');
  assert.match(lines[0], new RegExp(`box\\.off: 8 vertices, 12 triangles -> ${m.vertices.length / 3} vertices \\(${m.report.steinerPoints} Steiner\\), ${m.tetrahedra.length / 4} tetrahedra, complete; wrote .*box\\.mesh`));
  assert.match(lines[1], /stage\s+tetrahedra\s+min dihedral\s+max dihedral\s+max radius-edge\s+slivers/);
  const rows = [...m.report.stages, { ...m.report.quality, stage: 'final' }];
  assert.equal(lines.length, 2 + rows.length, r.stdout);
  rows.forEach((s, k) => {
    const f = lines[2 + k].trim().split(/\s{2,}/);
    assert.equal(f[0], s.stage);
    assert.equal(Number(f[1]), s.tetrahedra, `${s.stage}: tetrahedra`);
    assert.ok(Math.abs(Number(f[2]) - s.minDihedral) <= 0.005, `${s.stage}: min dihedral ${f[2]} vs ${s.minDihedral}`);
    assert.ok(Math.abs(Number(f[3]) - s.maxDihedral) <= 0.005, `${s.stage}: max dihedral`);
    assert.ok(Math.abs(Number(f[4]) - s.maxRadiusEdge) <= 0.0005, `${s.stage}: max radius-edge`);
    assert.equal(Number(f[5]), s.slivers, `${s.stage}: slivers`);
  });
  assert.equal(Number(lines.at(-1).trim().split(/\s{2,}/)[1]), file.tetrahedra.length / 4, 'the final count is the file\'s');

  const quiet = run(['mesh3d', join(dir, 'box.off'), '-o', join(dir, 'quiet.mesh'), '-a', '0.01', '--quiet']);
  assert.equal(quiet.status, 0, quiet.stderr);
  assert.equal(quiet.stdout, '', '--quiet prints nothing');
  assert.equal(readFileSync(join(dir, 'quiet.mesh'), 'utf8'), readFileSync(join(dir, 'box.mesh'), 'utf8'));
});

test('mesh3d --format tetgen: OUT.node and OUT.ele from -o\'s stem, 1-based, the same mesh as the Medit file; .ply and .obj inputs give it too', () => {
  const dir = tmp();
  const s = torus(1, 0.4, 12, 6);
  writeFileSync(join(dir, 'torus.off'), offText(s));
  const medit = run(['mesh3d', join(dir, 'torus.off'), '-o', join(dir, 'torus.mesh'), '--quiet']);
  assert.equal(medit.status, 0, medit.stderr);
  const tg = run(['mesh3d', join(dir, 'torus.off'), '-o', join(dir, 'out.mesh'), '--format', 'tetgen']);
  assert.equal(tg.status, 0, tg.stderr);
  assert.match(tg.stdout, /wrote .*out\.node and .*out\.ele/);
  assert.deepEqual(readdirSync(dir).sort(), ['out.ele', 'out.node', 'torus.mesh', 'torus.off'], 'no .mesh with --format tetgen');
  const t = parseTetgen(readFileSync(join(dir, 'out.node'), 'utf8'), readFileSync(join(dir, 'out.ele'), 'utf8'));
  checkFileMesh(s, t, 'out.node/.ele');
  const m = parseMedit(readFileSync(join(dir, 'torus.mesh'), 'utf8'));
  assert.deepEqual(t.vertices, m.vertices);
  assert.deepEqual(t.tetrahedra, m.tetrahedra);
  // An output name without an extension works too.
  const bare = run(['mesh3d', join(dir, 'torus.off'), '-o', join(dir, 'bare'), '--format', 'tetgen', '--quiet']);
  assert.equal(bare.status, 0, bare.stderr);
  assert.equal(readFileSync(join(dir, 'bare.ele'), 'utf8'), readFileSync(join(dir, 'out.ele'), 'utf8'));
  // The same surface as .ply and .obj.
  for (const format of ['ply', 'obj']) {
    writeFileSync(join(dir, `torus.${format}`), writeSurface(s, format));
    const r = run(['mesh3d', join(dir, `torus.${format}`), '-o', join(dir, `${format}.mesh`), '--quiet']);
    assert.equal(r.status, 0, r.stderr);
    assert.equal(readFileSync(join(dir, `${format}.mesh`), 'utf8'), readFileSync(join(dir, 'torus.mesh'), 'utf8'), `.${format}: the same mesh`);
  }
});

test('mesh3d flags: -q, -a (attached or apart), --odt, --perturb, --exude and -S are the package\'s options', () => {
  const dir = tmp();
  const s = box(2, 1, 1);
  writeFileSync(join(dir, 'b.off'), offText(s));
  const cases = [
    [['-q1.5', '-a', '0.05', '--perturb', '0'], { radiusEdge: 1.5, maxVolume: 0.05, perturbationRounds: 0 }],
    [['-q', '1.5', '-a0.05', '--odt', '0', '--perturb', '0'], { radiusEdge: 1.5, maxVolume: 0.05, odtIterations: 0, perturbationRounds: 0 }],
    [['-a', '0.02', '-S', '10', '--perturb', '0'], { maxVolume: 0.02, maxSteiner: 10, perturbationRounds: 0 }],
    [['-a', '0.02', '--odt', '0', '--perturb', '0', '--exude', '0'], { maxVolume: 0.02, odtIterations: 0, perturbationRounds: 0, exudationRounds: 0 }],
    [['-a', '0.02', '--odt', '0', '--perturb', '0', '--exude', '3'], { maxVolume: 0.02, odtIterations: 0, perturbationRounds: 0, exudationRounds: 3 }],
  ];
  for (const [flags, options] of cases) {
    const r = run(['mesh3d', join(dir, 'b.off'), '-o', join(dir, 'b.mesh'), ...flags]);
    const m = mesh3d(s, options);
    // Exit status 3 when the mesh is incomplete (one line on stderr; the file written all the same).
    assert.equal(r.status, m.report.complete ? 0 : 3, `${flags.join(' ')}: ${r.stderr}`);
    if (!m.report.complete) assert.match(r.stderr, /^crustmesh: incomplete: .*b\.off: INCOMPLETE \(.*\) \(written to .*b\.mesh\)\n$/);
    const file = parseMedit(readFileSync(join(dir, 'b.mesh'), 'utf8'));
    assert.deepEqual(file.tetrahedra, m.tetrahedra.map((v) => v + 1), `${flags.join(' ')}: the package's tetrahedra with ${JSON.stringify(options)}`);
    assert.equal(/INCOMPLETE/.test(r.stdout), !m.report.complete, `${flags.join(' ')}: the summary says whether the mesh is complete`);
  }
});

test('mesh3d: the CLI (native) and the package (wasm) give the same mesh with sliver perturbation on (every decision uses + - * / sqrt only)', () => {
  const dir = tmp();
  const s = torus(1, 0.4, 12, 6);
  writeFileSync(join(dir, 'torus.off'), offText(s));
  const r = run(['mesh3d', join(dir, 'torus.off'), '-o', join(dir, 'torus.mesh'), '--quiet']);
  assert.equal(r.status, 0, r.stderr);
  const file = parseMedit(readFileSync(join(dir, 'torus.mesh'), 'utf8'));
  const m = mesh3d(s);
  assert.deepEqual(file.tetrahedra, m.tetrahedra.map((v) => v + 1));
  assert.deepEqual(file.vertices, m.vertices);
});

test('mesh3d errors: exit 1 naming the file and the line or the problem, exit 2 naming the option, never a panic, no file written', () => {
  const c = box(1);
  const cubeOff = offText(c);
  const lines = cubeOff.split('\n');
  const FILES = [
    // name, content, expected message
    ['bad-number.off', [...lines.slice(0, 4), '1 zero 0', ...lines.slice(5)].join('\n'), /bad-number\.off: line 5: /],
    ['truncated.off', lines.slice(0, 8).join('\n'), /truncated\.off: line \d+: /],
    ['bad-face.off', [...lines.slice(0, 10), '3 0 1 99', ...lines.slice(11)].join('\n'), /bad-face\.off: line 11: vertex id 99 is out of range/],
    ['open.off', offText({ vertices: c.vertices, triangles: c.triangles.slice(3) }), /open\.off: triangles: the surface is not closed/],
    ['inward.off', offText(reversed(c)), /inward\.off: triangles: the faces are oriented inward/],
    ['crossing.off', offText({ vertices: c.vertices.map((x, k) => (k === 23 ? -0.5 : x)), triangles: c.triangles }), /crossing\.off: triangles: self-intersection: triangles \d+/],
    ['huge.off', offText({ vertices: c.vertices.map((x, k) => (k === 3 ? 1e300 : x)), triangles: c.triangles }), /huge\.off: vertices\[3\] = 1e300 is outside the range/],
    ['points.off', 'OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n', /points\.off: no faces in the file \(3 vertices\)/],
    ['garbage.obj', Buffer.from(Array.from({ length: 64 }, (_, k) => (k * 167 + 13) & 255)), /garbage\.obj: line \d+: not text/],
  ];
  for (const [name, content, message] of FILES) {
    const dir = tmp();
    writeFileSync(join(dir, name), content);
    const r = run(['mesh3d', join(dir, name), '-o', join(dir, 'out.mesh')]);
    assert.equal(r.status, 1, `${name}: exit code ${r.status}: ${r.stderr}`);
    assert.match(r.stderr, message, name);
    assert.doesNotMatch(r.stderr, /panicked|RUST_BACKTRACE/, name);
    assert.deepEqual(readdirSync(dir), [name], `${name}: no output`);
  }
  const dir = tmp();
  writeFileSync(join(dir, 'cube.off'), cubeOff);
  writeFileSync(join(dir, 'cube.xyz'), '0 0 0\n1 0 0\n0 1 0\n0 0 1\n');
  const cube = join(dir, 'cube.off');
  const out = join(dir, 'out.mesh');
  const USAGE = [
    [[cube, '-o', out, '-q', '0.5'], /-q 0\.5: must be at least 1, got 0\.5/],
    [[cube, '-o', out, '-q0.5'], /-q 0\.5: must be at least 1/],
    [[cube, '-o', out, '-q', 'tight'], /-q "tight": expected a radius-edge bound/],
    [[cube, '-o', out, '-a', '-1'], /-a -1: must be positive, got -1/],
    [[cube, '-o', out, '-a', '0'], /-a 0: must be positive/],
    [[cube, '-o', out, '-a'], /-a needs a volume bound/],
    [[cube, '-o', out, '--odt', '-2'], /--odt "-2": expected a number of ODT iterations \(a non-negative integer\)/],
    [[cube, '-o', out, '--perturb', '1.5'], /--perturb "1\.5": expected .* \(a non-negative integer\)/],
    [[cube, '-o', out, '--format', 'vtk'], /--format "vtk": expected medit or tetgen/],
    [[cube, '-o', join(dir, 'out.off')], /-o .*out\.off: a Medit file ends in \.mesh \(or write TetGen's \.node and \.ele with --format tetgen\)/],
    [[cube, '-o', out, '--cocone'], /unknown option "--cocone"/],
    [[cube], /mesh3d needs an output file: -o OUT\.mesh/],
    [['-o', out], /mesh3d needs an input surface/],
    [[cube, cube, '-o', out], /mesh3d takes one input file/],
    [[join(dir, 'cube.xyz'), '-o', out], /cube\.xyz: mesh3d needs a surface file: \.off, \.ply or \.obj/],
  ];
  for (const [args, message] of USAGE) {
    const r = run(['mesh3d', ...args]);
    assert.equal(r.status, 2, `${args.join(' ')}: exit code ${r.status}: ${r.stderr}`);
    assert.match(r.stderr, message, args.join(' '));
    assert.match(r.stderr, /usage:/, `${args.join(' ')}: the usage text`);
  }
  const missing = run(['mesh3d', join(dir, 'missing.off'), '-o', out]);
  assert.equal(missing.status, 1);
  assert.match(missing.stderr, /missing\.off: No such file/);
  assert.deepEqual(readdirSync(dir).sort(), ['cube.off', 'cube.xyz'], 'no output after the errors');
  const help = run(['--help']);
  assert.match(help.stdout, /crustmesh mesh3d IN -o OUT\.mesh \[--format medit\|tetgen\]/);
});
