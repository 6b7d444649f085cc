#!/usr/bin/env bash
# Builds the npm package into dist/: the wasm module (wasm-pack, release) and the TypeScript API.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

wasm-pack --quiet build crates/crustmesh-wasm --release --target web \
  --out-dir ../../web/src/wasm --out-name crustmesh --no-pack
npx tsc -p tsconfig.json
mkdir -p dist/wasm
cp web/src/wasm/crustmesh.js web/src/wasm/crustmesh.d.ts \
   web/src/wasm/crustmesh_bg.wasm web/src/wasm/crustmesh_bg.wasm.d.ts dist/wasm/
# The course page (not part of the npm package): imports 'crustmesh' through index.html's import map.
npx tsc -p tsconfig.page.json
echo "build: dist/ ready ($(du -k dist/wasm/crustmesh_bg.wasm | cut -f1) KiB of wasm)"
