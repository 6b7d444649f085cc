#!/usr/bin/env bash
# Builds the npm package into dist/: the wasm module (cargo + wasm-bindgen, release) and the TypeScript API.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

# cargo and wasm-bindgen directly (what wasm-pack did, wasm-opt being off): wasm-pack cannot pass
# --experimental-reset-state-function, which generates `__wbg_reset_state` (a fresh instance of the
# compiled module, stale objects refused, their finalizers skipped) for web/src/raw.ts to restart
# the module after a panic.
cargo build --quiet --release --target wasm32-unknown-unknown -p crustmesh-wasm
# The names and producers sections only serve debuggers (the panic message comes from the panic
# hook, not from them); the glue's doc comments only its readers (crustmesh.d.ts keeps them).
wasm-bindgen --target web --out-dir web/src/wasm --out-name crustmesh --experimental-reset-state-function \
  --remove-name-section --remove-producers-section \
  target/wasm32-unknown-unknown/release/crustmesh_wasm.wasm
node scripts/trim-glue.mjs web/src/wasm/crustmesh.js
# The small module of 'crustmesh/delaunay' (crates/crustmesh-delaunay-wasm): the Delaunay family
# alone, release code generation like the full module's (built for size it runs 1.7 to 4.6 times slower:
# BENCHMARKS.md, "The small entry"), without the name section (a sixth of its bytes).
cargo build --quiet --release --target wasm32-unknown-unknown -p crustmesh-delaunay-wasm
wasm-bindgen --target web --out-dir web/src/wasm-delaunay --out-name crustmesh_delaunay --experimental-reset-state-function \
  --remove-name-section --remove-producers-section target/wasm32-unknown-unknown/release/crustmesh_delaunay_wasm.wasm
npx tsc -p tsconfig.json
mkdir -p dist/wasm
cp web/src/wasm/crustmesh.js web/src/wasm/crustmesh.d.ts \
   web/src/wasm/crustmesh_bg.wasm web/src/wasm/crustmesh_bg.wasm.d.ts dist/wasm/
mkdir -p dist/wasm-delaunay
cp web/src/wasm-delaunay/crustmesh_delaunay.js web/src/wasm-delaunay/crustmesh_delaunay.d.ts \
   web/src/wasm-delaunay/crustmesh_delaunay_bg.wasm web/src/wasm-delaunay/crustmesh_delaunay_bg.wasm.d.ts dist/wasm-delaunay/
# The course page (not part of the npm package): imports 'crustmesh' through index.html's import map.
npx tsc -p tsconfig.page.json
echo "build: dist/ ready ($(du -k dist/wasm/crustmesh_bg.wasm | cut -f1) KiB of wasm)"
