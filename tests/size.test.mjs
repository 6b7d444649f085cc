// The full package's download size: the wasm module and its JS glue, as packed, gzip -9 (the
// sizes are deterministic: the same sources build the same bytes). BENCHMARKS.md ("The npm
// package's size") has the table and where the bytes go.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const dist = new URL('.', import.meta.resolve('crustmesh'));
const wasm = readFileSync(new URL('wasm/crustmesh_bg.wasm', dist));
const glue = readFileSync(new URL('wasm/crustmesh.js', dist));
const gzip9 = (bytes) => gzipSync(bytes, { level: 9 }).length;

// Budgets in bytes, gzip -9 (node:zlib level 9). The wasm module measured 758,533 before its names
// were stripped and 710,232 after; the goal of 450 KB is not reached without making the algorithms
// slower (BENCHMARKS.md, "The npm package's size": what each step measured). The glue measured
// 21,344 with wasm-bindgen's doc comments, 12,735 without.
const WASM_GZIP_BUDGET = 725_000;
const GLUE_GZIP_BUDGET = 15_000;

/** The custom sections of a wasm module, by name. */
function customSections(bytes) {
  assert.deepEqual([...bytes.subarray(0, 4)], [0, 0x61, 0x73, 0x6d], 'a wasm module');
  const names = [];
  let pos = 8;
  const leb = () => {
    let result = 0;
    for (let shift = 0; ; shift += 7) {
      const b = bytes[pos++];
      result += (b & 0x7f) * 2 ** shift;
      if (b < 0x80) return result;
    }
  };
  while (pos < bytes.length) {
    const id = bytes[pos++];
    const size = leb();
    const end = pos + size;
    if (id === 0) {
      const n = leb();
      names.push(bytes.toString('utf8', pos, pos + n));
    }
    pos = end;
  }
  assert.equal(pos, bytes.length, 'the sections end with the module');
  return names;
}

test(`the wasm module is at most ${WASM_GZIP_BUDGET} bytes gzip -9`, () => {
  const size = gzip9(wasm);
  console.log(`wasm: ${wasm.length} bytes, ${size} gzip -9`);
  assert.ok(size <= WASM_GZIP_BUDGET, `${size} bytes gzip -9, budget ${WASM_GZIP_BUDGET}`);
});

test('the wasm module ships no names, producers or debug sections', () => {
  const sections = customSections(wasm);
  for (const name of sections) {
    assert.ok(name !== 'name' && name !== 'producers' && !name.startsWith('.debug'), `custom section "${name}"`);
  }
});

test(`the JS glue is at most ${GLUE_GZIP_BUDGET} bytes gzip -9, without doc comments`, () => {
  const size = gzip9(glue);
  console.log(`glue: ${glue.length} bytes, ${size} gzip -9`);
  assert.ok(size <= GLUE_GZIP_BUDGET, `${size} bytes gzip -9, budget ${GLUE_GZIP_BUDGET}`);
  assert.ok(!/^\s*\/\*\*/m.test(glue.toString('utf8')), 'a doc comment left in the glue');
});
