// init() with explicit input, failed loads and their retry (its own process: init runs once). The
// tests run in order: nothing is loaded until the third.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import init, { triangulate } from 'crustmesh';

const require = createRequire(import.meta.url);
const wasmPath = require.resolve('crustmesh/crustmesh_bg.wasm');

test('before init(), a call says to call init() first', () => {
  assert.throws(() => triangulate([0, 0, 1, 0, 0, 1]), /call `await init\(\)`/);
});

test('a failed init() rejects and can be retried: bad bytes, a missing file, then the module', async () => {
  await assert.rejects(init(new Uint8Array([0, 1, 2, 3])), 'four bytes are not a wasm module');
  assert.throws(() => triangulate([0, 0, 1, 0, 0, 1]), /call `await init\(\)`/, 'nothing was loaded');
  await assert.rejects(init(join(tmpdir(), 'crustmesh-no-such-file.wasm')), /ENOENT/);
  assert.throws(() => triangulate([0, 0, 1, 0, 0, 1]), /call `await init\(\)`/, 'still nothing loaded');
  await init(readFileSync(wasmPath)); // init(bytes): the module from the bytes the caller read
  assert.equal(triangulate([0, 0, 1, 0, 0, 1, 1, 1]).triangles.length, 6);
});

test('after a successful init(), later calls return the same load, whatever their input', async () => {
  await init(new Uint8Array([0, 1, 2, 3]));
  assert.equal(triangulate([0, 0, 1, 0, 0, 1]).triangles.length, 3);
});
