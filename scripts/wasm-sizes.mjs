// Where the bytes of a wasm module go: its sections, then its functions' code grouped by the crate
// that defines them (from the name section, so run it on the module before its names are stripped:
// target/wasm32-unknown-unknown/<profile>/crustmesh_wasm.wasm), and the largest functions.
//   node scripts/wasm-sizes.mjs <module.wasm> [--top N] [--same-as <other.wasm>]
// --same-as says, section by section, whether the other module's bytes are the same (a stripped
// module whose code and data sections equal the original's runs exactly the same code).
// Each size is raw bytes; "gzip" is gzip -9 of the section or of the crate's function bodies
// concatenated (gzip sizes do not add up exactly: each group compresses on its own).

import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const args = process.argv.slice(2);
const file = args.find((a, i) => !a.startsWith('--') && !['--top', '--same-as'].includes(args[i - 1]));
const top = Number(args[args.indexOf('--top') + 1]) || (args.includes('--top') ? 30 : 20);
const other = args.includes('--same-as') ? args[args.indexOf('--same-as') + 1] : null;
if (!file) {
  console.error('usage: node scripts/wasm-sizes.mjs <module.wasm> [--top N]');
  process.exit(2);
}
const bytes = readFileSync(file);
const gz = (b) => gzipSync(b, { level: 9 }).length;

let pos = 8;
function leb() {
  let result = 0;
  let shift = 0;
  for (;;) {
    const b = bytes[pos++];
    result += (b & 0x7f) * 2 ** shift;
    shift += 7;
    if (b < 0x80) return result;
  }
}
function name() {
  const n = leb();
  const s = bytes.toString('utf8', pos, pos + n);
  pos += n;
  return s;
}

const SECTIONS = ['custom', 'type', 'import', 'function', 'table', 'memory', 'global', 'export', 'start', 'element', 'code', 'data', 'datacount', 'tag'];
const sections = [];
let importedFunctions = 0;
let bodies = [];
const names = new Map();
while (pos < bytes.length) {
  const id = bytes[pos++];
  const size = leb();
  const start = pos;
  const end = start + size;
  let label = SECTIONS[id] ?? `section ${id}`;
  if (id === 0) {
    label = `custom "${name()}"`;
    if (label === 'custom "name"') {
      while (pos < end) {
        const sub = bytes[pos++];
        const subSize = leb();
        const subEnd = pos + subSize;
        if (sub === 1) {
          const count = leb();
          for (let i = 0; i < count; i++) {
            const index = leb();
            names.set(index, name());
          }
        }
        pos = subEnd;
      }
    }
  } else if (id === 2) {
    const count = leb();
    for (let i = 0; i < count; i++) {
      name();
      name();
      const kind = bytes[pos++];
      if (kind === 0) {
        leb();
        importedFunctions++;
      } else if (kind === 1) {
        pos++;
        const flags = leb();
        leb();
        if (flags & 1) leb();
      } else if (kind === 2) {
        const flags = leb();
        leb();
        if (flags & 1) leb();
      } else if (kind === 3) {
        pos += 2;
      } else if (kind === 4) {
        pos++;
        leb();
      }
    }
  } else if (id === 10) {
    const count = leb();
    for (let i = 0; i < count; i++) {
      const n = leb();
      bodies.push({ index: importedFunctions + i, start: pos, size: n });
      pos += n;
    }
  }
  sections.push({ label, size: end - start, gzip: gz(bytes.subarray(start, end)), bytes: bytes.subarray(start, end) });
  pos = end;
}

const kb = (n) => (n / 1024).toFixed(1);
console.log(`${file}: ${kb(bytes.length)} KiB raw, ${kb(gz(bytes))} KiB gzip -9`);
console.log('\n| section | raw (KiB) | gzip -9 (KiB) |\n| --- | ---: | ---: |');
for (const s of sections) console.log(`| ${s.label} | ${kb(s.size)} | ${kb(s.gzip)} |`);

if (other) {
  // The other module's sections, by label (the same walk, without the details).
  const b = readFileSync(other);
  const theirs = new Map();
  for (let p = 8; p < b.length; ) {
    const id = b[p++];
    let size = 0;
    for (let shift = 0; ; shift += 7) {
      const x = b[p++];
      size += (x & 0x7f) * 2 ** shift;
      if (x < 0x80) break;
    }
    let label = SECTIONS[id] ?? `section ${id}`;
    if (id === 0) {
      const n = b[p];
      label = `custom "${b.toString('utf8', p + 1, p + 1 + n)}"`;
    }
    theirs.set(label, b.subarray(p, p + size));
    p += size;
  }
  console.log(`\n| section | the same bytes in ${other} |\n| --- | --- |`);
  for (const label of new Set([...sections.map((s) => s.label), ...theirs.keys()])) {
    const mine = sections.find((s) => s.label === label)?.bytes;
    const t = theirs.get(label);
    console.log(`| ${label} | ${!mine ? 'only there' : !t ? 'only here' : Buffer.compare(mine, t) === 0 ? 'yes' : 'no'} |`);
  }
}

if (names.size === 0) {
  console.log('\n(no name section: function sizes by crate need the module before its names are stripped)');
  process.exit(0);
}

/** The crate that defines a function, from its demangled name: `<a::B as c::D>::m` is a's. */
function crateOf(n) {
  // The standard library's own compiled code is named with its crate's hash: `core[0123...]::`.
  const s = n.replace(/\[[0-9a-f]{16}\]/g, '').replace(/^<(u8|u16|u32|u64|u128|usize|i8|i16|i32|i64|i128|isize|f32|f64|str)>::/, 'core::').replace(/^(<|&|mut |dyn |\[|\(|\*const |\*mut )+/, '');
  const m = /^([A-Za-z_][A-Za-z0-9_]*)::/.exec(s);
  if (!m) return /^_?_?[a-z]/.test(s) && !s.includes('::') ? '(no path: C symbols, wasm-bindgen shims)' : '(other)';
  const c = m[1];
  return ['core', 'alloc', 'std', 'compiler_builtins', 'dlmalloc', 'hashbrown', 'rustc_demangle', 'addr2line', 'gimli', 'miniz_oxide', 'object'].includes(c) && c !== 'miniz_oxide'
    ? (s.startsWith('core::fmt') || n.includes('core::fmt::') ? 'core::fmt (formatting)' : `std (${c})`)
    : c;
}
const groups = new Map();
for (const b of bodies) {
  const n = names.get(b.index) ?? `func ${b.index}`;
  b.name = n;
  const c = crateOf(n);
  const g = groups.get(c) ?? { crate: c, size: 0, count: 0, parts: [] };
  g.size += b.size;
  g.count++;
  g.parts.push(bytes.subarray(b.start, b.start + b.size));
  groups.set(c, g);
}
const total = bodies.reduce((a, b) => a + b.size, 0);
console.log(`\n| crate (defining the function) | functions | code (KiB) | share | gzip -9 (KiB) |\n| --- | ---: | ---: | ---: | ---: |`);
for (const g of [...groups.values()].sort((a, b) => b.size - a.size)) {
  console.log(`| ${g.crate} | ${g.count} | ${kb(g.size)} | ${((100 * g.size) / total).toFixed(1)}% | ${kb(gz(Buffer.concat(g.parts)))} |`);
}
// Generic code mentioning a crate anywhere in its name (monomorphizations included).
console.log('\n| name mentions | functions | code (KiB) | gzip -9 (KiB) |\n| --- | ---: | ---: | ---: |');
for (const word of ['core::slice::sort', 'serde', 'Deserialize', 'serde_wasm_bindgen', 'core::fmt', 'panic', 'wasm_bindgen', 'js_sys', 'tiny_skia', 'png', 'spade', 'robust', 'crustmesh_render', 'mesh3d', 'formats']) {
  const hit = bodies.filter((b) => b.name.includes(word));
  const code = Buffer.concat(hit.map((b) => bytes.subarray(b.start, b.start + b.size)));
  console.log(`| ${word} | ${hit.length} | ${kb(code.length)} | ${kb(gz(code))} |`);
}
console.log(`\nlargest ${top} functions:`);
for (const b of [...bodies].sort((a, b) => b.size - a.size).slice(0, top)) console.log(`${String(b.size).padStart(8)}  ${b.name.slice(0, 150)}`);
