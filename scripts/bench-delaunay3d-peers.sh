#!/usr/bin/env bash
# 3D Delaunay against TetGen and Qhull (scipy), side by side: see bench/delaunay3d-peers.py.
# Arguments are passed through (--cases, --runs, --no-build).
set -euo pipefail
cd "$(dirname "$0")/.."
exec python3 bench/delaunay3d-peers.py "$@"
