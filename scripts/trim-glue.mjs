// Trims wasm-bindgen's JS glue for shipping: removes the doc comments it copies from the Rust
// sources (`/** ... */` blocks on lines of their own). The package's users never read the glue
// (web/src wraps it); its declarations, crustmesh.d.ts, keep every comment.
//   node scripts/trim-glue.mjs web/src/wasm/crustmesh.js
// Refuses (exit 1, the file unchanged) if a block does not close or the exports would change.

import { readFileSync, writeFileSync } from 'node:fs';

const file = process.argv[2];
const text = readFileSync(file, 'utf8');
const lines = text.split('\n');
const out = [];
let inside = false;
let blocks = 0;
for (const line of lines) {
  if (inside) {
    if (/^\s*\*\/\s*$/.test(line)) inside = false;
    continue;
  }
  if (/^\s*\/\*\*.*\*\/\s*$/.test(line)) {
    blocks++;
    continue;
  }
  if (/^\s*\/\*\*\s*$/.test(line)) {
    inside = true;
    blocks++;
    continue;
  }
  out.push(line);
}
const exports = (ls) => ls.filter((l) => l.startsWith('export ')).join('\n');
if (inside) {
  console.error(`trim-glue: ${file}: a doc comment does not close; left unchanged`);
  process.exit(1);
}
if (exports(out) !== exports(lines)) {
  console.error(`trim-glue: ${file}: trimming would change the exports; left unchanged`);
  process.exit(1);
}
const trimmed = out.join('\n');
writeFileSync(file, trimmed);
console.log(`trim-glue: ${file}: ${blocks} doc comments removed, ${text.length} -> ${trimmed.length} bytes`);
