#!/usr/bin/env bash
# The small module of 'crustmesh/delaunay' (crates/crustmesh-delaunay-wasm): its size as shipped
# and in the builds that were tried, beside the speed of each, for BENCHMARKS.md ("The small entry").
# After scripts/build.sh (dist/ holds the shipped build). Builds, in target/ and a temporary folder:
#   shipped   release (opt-level 3), no name section: what scripts/build.sh ships
#   cdt       the same with the constrained triangulation (the `cdt` feature)
#   opt-s     opt-level "s"  (CARGO_PROFILE_RELEASE_OPT_LEVEL: every dependency rebuilt, minutes)
#   opt-z     opt-level "z"
# then prints, for each, the wasm's bytes and gzip -9 (node:zlib, as tests/delaunay-entry.test.mjs),
# the entry's JS (gzip -9, every file it imports), where the shipped wasm's bytes go (its name
# section, scripts/wasm-sizes.py), and the speed of every build beside the full module
# (bench/delaunay-entry.mjs, CPU time). `--quick`: shipped and cdt only.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
wasm=target/wasm32-unknown-unknown/release/crustmesh_delaunay_wasm.wasm

bindgen() { # name [wasm-bindgen flags...]
  local name=$1; shift
  wasm-bindgen --target web --out-dir "$out/$name" --out-name crustmesh_delaunay --experimental-reset-state-function "$@" "$wasm"
}
build() { # name opt-level [cargo flags...]
  local name=$1 level=$2; shift 2
  local start=$SECONDS
  CARGO_PROFILE_RELEASE_OPT_LEVEL=$level cargo build --quiet --release --target wasm32-unknown-unknown -p crustmesh-delaunay-wasm "$@"
  bindgen "$name" --remove-name-section --remove-producers-section
  echo "built $name (opt-level $level $*) in $((SECONDS - start)) s"
}

build cdt 3 --features cdt
variants=(cdt)
if [ "${1:-}" != "--quick" ]; then
  build opt-s s
  build opt-z z
  variants+=(opt-s opt-z)
fi
build shipped 3
bindgen names  # the shipped build with its name section, for the breakdown
cmp -s "$out/shipped/crustmesh_delaunay_bg.wasm" dist/wasm-delaunay/crustmesh_delaunay_bg.wasm ||
  { echo "dist/ is not the shipped build: run scripts/build.sh first" >&2; exit 1; }

echo
node --input-type=module - "$out" shipped "${variants[@]}" <<'JS'
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { fileURLToPath, pathToFileURL } from 'node:url';
const [dir, ...names] = process.argv.slice(2);
const gz = (b) => gzipSync(b, { level: 9 }).length;
// The entry's JS: every file dist/delaunay-entry.js imports, transitively (the wasm left out).
const seen = new Set();
const queue = [pathToFileURL('dist/delaunay-entry.js').href];
while (queue.length) {
  const href = queue.pop();
  if (seen.has(href) || !href.endsWith('.js')) continue;
  seen.add(href);
  const text = readFileSync(fileURLToPath(href), 'utf8');
  for (const m of text.matchAll(/(?:^|[;\n])\s*(?:import|export)\b[^'"`;]*?(?:from\s*)?['"](\.{1,2}\/[^'"]+)['"]/g)) queue.push(new URL(m[1], href).href);
}
const wrappers = [...seen].filter((h) => !h.endsWith('/crustmesh_delaunay.js'));
const wrapperGz = wrappers.reduce((s, h) => s + gz(readFileSync(fileURLToPath(h))), 0);
console.log(`JS wrappers of the entry (${wrappers.length} files, each gzip -9): ${wrapperGz} B`);
console.log('| build | wasm (B) | wasm gzip -9 (B) | glue JS gzip -9 (B) | + wrappers: total gzip -9 (B) |');
console.log('| --- | ---: | ---: | ---: | ---: |');
for (const name of names) {
  const w = readFileSync(`${dir}/${name}/crustmesh_delaunay_bg.wasm`);
  const glue = gz(readFileSync(`${dir}/${name}/crustmesh_delaunay.js`));
  console.log(`| ${name} | ${w.length} | ${gz(w)} | ${glue} | ${gz(w) + glue + wrapperGz} |`);
}
const fullWasm = readFileSync('dist/wasm/crustmesh_bg.wasm');
console.log(`| the full module (dist/wasm) | ${fullWasm.length} | ${gz(fullWasm)} | ${gz(readFileSync('dist/wasm/crustmesh.js'))} | |`);
JS
echo
python3 scripts/wasm-sizes.py "$out/names/crustmesh_delaunay_bg.wasm" 12
echo
vdirs=()
for v in "${variants[@]}"; do [ "$v" = cdt ] || vdirs+=("$out/$v"); done
node bench/delaunay-entry.mjs "${vdirs[@]}"
