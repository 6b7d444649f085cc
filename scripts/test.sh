#!/usr/bin/env bash
# `npm test`: the same set-up as `npm start` (plus Chromium and Triangle), then every test layer:
#   1. cargo test --workspace                      native unit, property and doc tests
#   2. cargo fmt --check; cargo clippy (native and wasm32), warnings as errors
#   3. wasm-pack test --node and --headless --chrome  the binding crate inside wasm
#   4. node:test suites against the packed package  npm pack, installed into a temporary app,
#                                                   imported by name
#   5. a real browser (Debian's Chromium via playwright-core) against the course page
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
export PATH="$HOME/.cargo/bin:$PATH"
started=$SECONDS
last=
# Each step says how long the previous one took, so a CI log shows where the time goes.
step() {
  echo
  [ -z "$last" ] || echo "(previous step: $((SECONDS - last)) s)"
  last=$SECONDS
  echo "==== $* ===="
}

step "set-up"
bash scripts/setup.sh --browser --triangle --bundlers
step "build"
bash scripts/build.sh

step "cargo test"
CRUSTMESH_REQUIRE_TRIANGLE=1 cargo test --workspace --quiet
step "cargo fmt --check, cargo clippy"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
cargo clippy -p crustmesh-wasm --tests --target wasm32-unknown-unknown --quiet -- -D warnings

step "wasm-pack test --node"
(cd crates/crustmesh-wasm && wasm-pack test --node)
step "wasm-pack test --headless --chrome"
(cd crates/crustmesh-wasm && wasm-pack test --headless --chrome --chromedriver "$(command -v chromedriver)" -- --features browser)

step "CLI (the interop profile: release code generation without whole-program optimisation)"
cargo build --profile interop --quiet -p crustmesh-cli

step "JS layers"
bash scripts/test-js.sh
echo
echo "(previous step: $((SECONDS - last)) s)"
echo "all test layers passed in $((SECONDS - started)) s"
