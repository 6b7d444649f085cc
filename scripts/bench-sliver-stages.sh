#!/usr/bin/env bash
# The sliver stages of 3D meshing side by side, in one run: for each test domain and each choice of
# stages (none, ODT, ODT + perturbation, ODT + perturbation + exudation, exudation alone), the
# CPU time of the whole `mesh3d` call (examples/mesh3d_file.rs), the tetrahedra, the smallest
# dihedral angle and the tetrahedra with an angle below 10 degrees. The time of the sliver stages is
# the row's time less the "none" row's. Prints a Markdown table.
# Usage: bash scripts/bench-sliver-stages.sh [RADIUS_EDGE (default 1.414)] [RUNS (default 3)]
set -euo pipefail
cd "$(dirname "$0")/.."
bound=${1:-1.414}
runs=${2:-3}
cargo build --release -q -p crustmesh --example mesh3d_file
bin=target/release/examples/mesh3d_file
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin" write "$dir" > /dev/null
echo "| domain, radius-edge $bound | stages | tetrahedra | CPU s (best of $runs) | sliver stages s | min dihedral | tets with an angle < 10 |"
echo "| --- | --- | ---: | ---: | ---: | ---: | ---: |"
for domain in sphere torus; do
  base=""
  for stages in - o op ope e; do
    best=""
    for _ in $(seq "$runs"); do
      line=$("$bin" mesh "$dir/$domain.off" "$bound" inf "$stages")
      s=$(awk '{for (i = 1; i < NF; i++) if ($i == "seconds") print $(i + 1)}' <<< "$line")
      if [ -z "$best" ] || awk -v a="$s" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$s; keep=$line; fi
    done
    [ "$stages" = "-" ] && base=$best
    field() { awk -v k="$1" '{for (i = 1; i < NF; i++) if ($i == k) print $(i + 1)}' <<< "$keep"; }
    name=$(case $stages in -) echo "DR";; o) echo "DR + ODT";; op) echo "DR + ODT + perturbation";;
      ope) echo "DR + ODT + perturbation + exudation";; e) echo "DR + exudation";; esac)
    extra=$(awk -v a="$best" -v b="$base" 'BEGIN { printf "%.3f", a - b }')
    echo "| $domain | $name | $(field tetrahedra) | $best | $extra | $(field min_dihedral) | $(field slivers10) |"
  done
done
