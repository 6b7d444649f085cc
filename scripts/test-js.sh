#!/usr/bin/env bash
# The JS test layers alone (after scripts/build.sh): pack the npm package, install the tarball into
# a temporary app, and run the node:test suites there, so `import ... from 'crustmesh'` resolves to
# the packed package exactly as a user's app would. Arguments narrow the suites (file names).
# CRUSTMESH_TARBALL=path.tgz installs that package instead of packing this checkout (e.g. to
# regenerate tests/fixtures/golden-npm.json from a saved package: with CRUSTMESH_BLESS=1).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
step() { echo; echo "==== $* ===="; }

step "npm pack, install the tarball into a temporary app"
app=$(mktemp -d)
trap 'rm -rf "$app"' EXIT
if [ -n "${CRUSTMESH_TARBALL:-}" ]; then
  tarball=$(cd "$(dirname "$CRUSTMESH_TARBALL")" && pwd)/$(basename "$CRUSTMESH_TARBALL")
else
  npm pack --silent --pack-destination "$app" >/dev/null
  tarball=$(ls "$app"/crustmesh-*.tgz)
fi
mkdir -p "$app/app/tests"
printf '{ "name": "crustmesh-test-app", "private": true, "type": "module" }\n' > "$app/app/package.json"
(cd "$app/app" && npm install --no-audit --no-fund --silent "$tarball")
# The test peers (delaunator, d3-delaunay, robust-predicates, playwright-core, fast-check) come from
# the repo.
for peer in delaunator d3-delaunay robust-predicates playwright-core fast-check; do
  ln -s "$repo/node_modules/$peer" "$app/app/node_modules/$peer"
done
cp tests/*.mjs tests/*.ts "$app/app/tests/"

step "node:test against the packed package"
export CRUSTMESH_REPO="$repo"
export CRUSTMESH_CLI="${CRUSTMESH_CLI:-$repo/target/interop/crustmesh}"
export TRIANGLE_BIN="$repo/.cache/triangle/triangle"
suites=("$@")
[ ${#suites[@]} -gt 0 ] || suites=(tests/*.test.mjs)
(cd "$app/app" && node --test --test-reporter=spec "${suites[@]}")
