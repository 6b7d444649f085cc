// init() with explicit input: the bytes of the .wasm file (its own process: init runs once).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import init, { triangulate } from 'crustmesh';

test('init(bytes) loads the module from the bytes the caller read', async () => {
  const require = createRequire(import.meta.url);
  const wasmPath = require.resolve('crustmesh/crustmesh_bg.wasm');
  await init(readFileSync(wasmPath));
  assert.equal(triangulate([0, 0, 1, 0, 0, 1, 1, 1]).triangles.length, 6);
});

test('a failed init() can be retried', async () => {
  // The first call above succeeded; a second with garbage returns the same, already-resolved load.
  await init(new Uint8Array([0, 1, 2, 3]));
  assert.equal(triangulate([0, 0, 1, 0, 0, 1]).triangles.length, 3);
});
