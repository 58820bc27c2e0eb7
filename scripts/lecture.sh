#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Regenerates every picture and figure docs/lecture.md shows, from scratch, with the rvr
# built in build/ (scripts/build.sh): the pictures and the coherence tables into
# docs/lecture/, the small sweep's report into docs/generated/lecture_sweep/. Each command is
# the one the page names. The sweep and the coherence tables at the end take a while (the
# coherence tables alone over 10 minutes of CPU under valgrind); run them on a quiet machine,
# as their times are this machine's.
#   scripts/lecture.sh            all pictures, the sweep's report
#                                 (docs/generated/lecture_sweep/report.md, report.html) and
#                                 the coherence tables (docs/lecture/coherence.md)
#   scripts/lecture.sh --pictures the pictures only, leaving the report and tables as they are
set -euo pipefail
cd "$(dirname "$0")/.."
rvr=build/rvr
out=docs/lecture
[ -x "$rvr" ] || { echo "lecture: build rvr first (scripts/build.sh)" >&2; exit 1; }
sweep_report=docs/generated/lecture_sweep
pictures_only=false
[ "${1:-}" = --pictures ] && pictures_only=true
if $pictures_only; then
  rm -f "$out"/*.png "$out"/*.gif
else
  rm -rf "$out" "$sweep_report"
fi
mkdir -p "$out"
scene=scenes/bunny.json
size=320x240

# Scan conversion: edge-function evaluations per pixel for the four raster traversals, on
# one scale (logarithmic: raster:full's count at every pixel is far above the others').
"$rvr" viz cost-set "$scene" raster:full raster:bbox raster:scanline raster:tiled --measure edges \
  --log --size "$size" --out "$out/cost_edges.png"
# Overdraw and depth complexity on one scale: depth tests, shading forward and deferred.
"$rvr" viz cost-set "$scene" raster:tiled/depth raster:tiled/shaded raster:tiled/shaded/deferred \
  --size "$size" --out "$out/cost_overdraw.png"
# Ray casting's inner loop: brute force against the grid.
"$rvr" viz cost "$scene" -r raycast:brute --size 160x120 --out "$out/cost_brute_tests.png"
"$rvr" viz cost "$scene" -r raycast:grid --measure tests --size "$size" --out "$out/cost_grid_tests.png"
"$rvr" viz cost "$scene" -r raycast:grid --measure cells --size "$size" --out "$out/cost_grid_cells.png"
# The other views.
"$rvr" viz lines --out "$out/lines.png"
"$rvr" viz order "$scene" --frames 12 --delay 1 --hold 5 --out "$out/order.gif"
"$rvr" viz clip "$scene" --out "$out/clip.png"
"$rvr" viz grid "$scene" --out "$out/grid.png"
"$rvr" viz memory gen:sphere?tris=20000 --size 1920x1080 --stream --out "$out/memory.png"
# What ray casting gets for free: a shadow ray per shaded sample and light. Raster refuses.
for s in off on; do
  flag=$([ "$s" = on ] && echo --shadows || true)
  # shellcheck disable=SC2086 # an empty flag is no argument
  "$rvr" render scenes/shadows.json -r raycast:embree --size "$size" $flag \
    --out "$out/shadows_$s.png" > /dev/null
done
$pictures_only && exit 0
# Time against triangles and pixels, and the crossover: a small sweep of the two fast loop
# orders (bench/lecture_sweep.json) and its report.
sweep=$(mktemp -d)
trap 'rm -rf "$sweep"' EXIT
"$rvr" bench --sweep bench/lecture_sweep.json --out "$sweep"
"$rvr" report "$sweep/results.json" --out "$sweep_report"
# Coherence and memory behaviour: raycast:embree's three ray orders and raster:tiled under
# cachegrind, as bench/coherence/README.md reads them, with the table less the per-frame
# setup (the slowest step: 12 runs under valgrind, over 10 minutes of CPU).
COHERENCE_SETUP=1 bench/coherence/coherence.sh "$scene" 640x480 >"$out/coherence.md"
