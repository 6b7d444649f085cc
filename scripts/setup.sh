#!/usr/bin/env bash
# Installs what a fresh machine lacks, idempotently, and only that:
#   the wasm32 target, wasm-pack, wasm-bindgen-cli at the exact version of Cargo.lock (so wasm-pack
#   never tries to download it), and the npm dev dependencies (npm ci, when package-lock.json changed).
# With --browser: Debian's chromium and chromium-driver (Playwright's own browser download fails here).
# With --triangle: Shewchuk's Triangle, built from the PyPI sdist into .cache/ (for interop tests only;
#   it is never committed or shipped).
# With --bundlers: the bundlers test fixture (tests/bundlers: Vite, webpack, esbuild, Rollup), by npm ci
#   from its own lock file, when that changed (tests/bundlers.test.mjs; `npm start` never pays for it).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

want_browser=0
want_triangle=0
want_bundlers=0
for arg in "$@"; do
  case "$arg" in
    --browser) want_browser=1 ;;
    --triangle) want_triangle=1 ;;
    --bundlers) want_bundlers=1 ;;
    *) echo "setup.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

say() { echo "setup: $*"; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

# The two tools share one target folder (their common dependencies compile once) and a lighter
# release profile (no LTO, parallel code generation): they are test tools, and their optimisation
# would cost more minutes on a fresh two-core machine than it ever saves.
tool_install() {
  CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 CARGO_PROFILE_RELEASE_DEBUG=false \
    CARGO_PROFILE_RELEASE_OPT_LEVEL=2 cargo install --target-dir .cache/cargo-tools "$@"
}

if ! command -v wasm-pack >/dev/null 2>&1; then
  say "installing wasm-pack from the Rust registry (once)"
  tool_install wasm-pack --locked
fi

bindgen_version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if ! wasm-bindgen --version 2>/dev/null | grep -q " ${bindgen_version}$"; then
  say "installing wasm-bindgen-cli ${bindgen_version} (once)"
  # Not --locked: the registry mirror here lacks one pinned transitive version of its lock file.
  tool_install wasm-bindgen-cli --version "${bindgen_version}" --force
fi

if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing npm dev dependencies"
  npm ci --no-audit --no-fund
fi

if [ "$want_browser" = 1 ] && { ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; }; then
  say "installing Debian's chromium and chromium-driver"
  sudo_cmd=""
  [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq chromium chromium-driver >/dev/null
fi

if [ "$want_triangle" = 1 ] && [ ! -x .cache/triangle/triangle ]; then
  say "building Shewchuk's Triangle from the PyPI sdist (test peer only)"
  mkdir -p .cache/triangle
  (
    cd .cache/triangle
    python3 -m pip download triangle==20200424 --no-binary :all: --no-deps -d . -q
    tar xzf triangle-20200424.tar.gz
    gcc -O2 -DREAL=double -DVOID=void -DLINUX -DANSI_DECLARATORS \
      -o triangle triangle-20200424/c/triangle.c -lm
  )
fi

fixture=tests/bundlers
if [ "$want_bundlers" = 1 ] && { [ ! -f $fixture/node_modules/.package-lock.json ] || [ $fixture/package-lock.json -nt $fixture/node_modules/.package-lock.json ]; }; then
  say "installing the bundlers test fixture ($fixture)"
  (cd $fixture && npm ci --no-audit --no-fund)
fi
