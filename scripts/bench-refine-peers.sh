#!/usr/bin/env bash
# 2D refinement against Triangle, whole processes writing their files (native CLI, Triangle 1.6):
# the lake and the square with holes of `cargo bench -p crustmesh --bench refine` (which writes
# them to target/bench-poly/), at 30 degrees with area bounds giving about 10^5 and 10^6 vertices.
# Median wall time of RUNS alternating runs (default 3) and the peak memory (maxrss) of each process.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-3}
triangle=${TRIANGLE_BIN:-.cache/triangle/triangle}
cli=target/release/crustmesh
cargo build --release --quiet -p crustmesh-cli
[ -x "$triangle" ] || { echo "Triangle not found (bash scripts/setup.sh --triangle)"; exit 1; }
[ -f target/bench-poly/lake.poly ] || { echo "no inputs: run cargo bench -p crustmesh --bench refine first"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Wall seconds and maxrss KiB of one process.
measure() { /usr/bin/time -f "%e %M" -o "$work/time" "$@" >/dev/null 2>&1; cat "$work/time"; }
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
echo "| input | max area | crustmesh vertices | Triangle vertices | crustmesh (s) | Triangle (s) | crustmesh / Triangle | crustmesh maxrss (MB) | Triangle maxrss (MB) |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for spec in "lake 0.004" "lake 0.00025" "square-with-holes 0.00066" "square-with-holes 0.000066"; do
  set -- $spec
  name=$1 area=$2
  cp "target/bench-poly/$name.poly" "$work/c.poly"
  cp "target/bench-poly/$name.poly" "$work/t.poly"
  : > "$work/ct"; : > "$work/tt"
  for _ in $(seq "$runs"); do
    measure "$cli" refine "$work/c.poly" -q30 -a"$area" --quiet >> "$work/ct"
    measure "$triangle" -pq30a"$area"Q "$work/t.poly" >> "$work/tt"
  done
  ct=$(cut -d' ' -f1 "$work/ct" | median); tt=$(cut -d' ' -f1 "$work/tt" | median)
  cm=$(cut -d' ' -f2 "$work/ct" | median); tm=$(cut -d' ' -f2 "$work/tt" | median)
  cv=$(head -1 "$work/c.1.node" | awk '{ print $1 }'); tv=$(head -1 "$work/t.1.node" | awk '{ print $1 }')
  echo "| $name | $area | $cv | $tv | $ct | $tt | $(awk -v a="$ct" -v b="$tt" 'BEGIN { printf "%.2f", a / b }') | $((cm / 1024)) | $((tm / 1024)) |"
done
