#!/usr/bin/env bash
# 3D meshing against TetGen, side by side (native, wasm through dist/, TetGen): see bench/mesh3d-peers.py.
# Arguments are passed through (--domains, --settings, --runs, --timeout, --max-volume, --no-build).
set -euo pipefail
cd "$(dirname "$0")/.."
exec python3 bench/mesh3d-peers.py "$@"
