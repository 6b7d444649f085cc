#!/usr/bin/env bash
# `npm run bench`: the JS benchmarks (crustmesh against its peers, one Node process), then the
# native ones (cargo bench; the refinement one runs beside bench/refine.mjs, which reads the inputs
# it writes). Numbers go to BENCHMARKS.md with the command that produced them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --browser --triangle
bash scripts/build.sh
echo "## npm: crustmesh vs delaunator (node bench/triangulate.mjs)"
node bench/triangulate.mjs
echo
echo "## the small entry crustmesh/delaunay beside the full module, CPU time (node bench/delaunay-entry.mjs; sizes and the builds tried: bash scripts/size-delaunay.sh)"
node bench/delaunay-entry.mjs
echo
echo "## curve reconstruction: crust and NN-crust beside triangulate, in wasm, then natively (node bench/reconstruct.mjs; cargo bench -p crustmesh --bench reconstruct)"
node bench/reconstruct.mjs
cargo bench -q -p crustmesh --bench reconstruct
echo
echo "## where the crust and NN-crust start to fail (cargo run --release -p crustmesh-render --example reconstruction_onset)"
cargo run -q --release -p crustmesh-render --example reconstruction_onset
echo
echo "## rendering: crustmesh-render in wasm vs Canvas2D in Chromium (node bench/render.mjs)"
node bench/render.mjs
echo
echo "## the course page: dragging a point in a 5k-point set (node bench/page-drag.mjs)"
node bench/page-drag.mjs
echo
echo "## quality meshing: crustmesh natively vs Triangle and spade, then in wasm vs cdt2d and earcut (cargo bench -p crustmesh --bench refine, which writes the inputs; node bench/refine.mjs)"
cargo bench -q -p crustmesh --bench refine
node bench/refine.mjs
echo
echo "## 2D refinement against Triangle, whole processes writing their files (bash scripts/bench-refine-peers.sh)"
bash scripts/bench-refine-peers.sh
echo
echo "## native (cargo bench -p crustmesh --bench triangulate; cargo bench -p crustmesh-render --bench frame)"
cargo bench -q -p crustmesh --bench triangulate
cargo bench -q -p crustmesh-render --bench frame
echo
echo "## mesh optimisation and finite elements: natively, then in wasm beside d3-delaunay's Lloyd step (cargo bench -p crustmesh --bench optimize; cargo bench -p crustmesh --bench fem; node bench/optimize.mjs)"
cargo bench -q -p crustmesh --bench optimize
cargo bench -q -p crustmesh --bench fem
node bench/optimize.mjs
echo
echo "## 3D Delaunay (cargo bench -p crustmesh --bench delaunay3d)"
cargo bench -q -p crustmesh --bench delaunay3d
echo
echo "## 3D Delaunay against TetGen and Qhull, same points, CPU time (bash scripts/bench-delaunay3d-peers.sh; a peer not installed is skipped)"
bash scripts/bench-delaunay3d-peers.sh --timeout 60
echo
echo "## 3D meshing against TetGen, same surfaces, CPU time (bash scripts/bench-mesh3d-peers.sh; wasm from dist/; TetGen skipped if not installed)"
bash scripts/bench-mesh3d-peers.sh --timeout 120
echo
echo "## The sliver stages of 3D meshing side by side (bash scripts/bench-sliver-stages.sh 1.414 3)"
bash scripts/bench-sliver-stages.sh 1.414 3
echo
echo "## 3D reconstruction and the 3D view, natively (cargo bench -p crustmesh --bench reconstruct3d; cargo bench -p crustmesh-render --bench view3d), then in wasm (node bench/space.mjs)"
cargo bench -q -p crustmesh --bench reconstruct3d
cargo bench -q -p crustmesh-render --bench view3d
node bench/space.mjs
echo
echo "## the course page: 1M points triangulated in its Web Worker vs on the main thread, frame times meanwhile (node bench/page-worker.mjs)"
node bench/page-worker.mjs
