#!/usr/bin/env bash
# Regenerates every picture and figure docs/lecture.md shows, into docs/lecture/, from
# scratch, with the rvr built in build/ (scripts/build.sh). Each command is the one the page
# names. The sweep and the coherence tables at the end take a while (the coherence tables
# alone over 10 minutes of CPU under valgrind); run them on a quiet machine, as their times
# are this machine's.
#   scripts/lecture.sh            all pictures, the sweep's report (docs/lecture/times/) and
#                                 the coherence tables (docs/lecture/coherence.md)
set -euo pipefail
cd "$(dirname "$0")/.."
rvr=build/rvr
out=docs/lecture
[ -x "$rvr" ] || { echo "lecture: build rvr first (scripts/build.sh)" >&2; exit 1; }
rm -rf "$out"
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
# Time against triangles and pixels, and the crossover: a small sweep of the two fast loop
# orders (bench/lecture_sweep.json) and its report.
sweep=$(mktemp -d)
trap 'rm -rf "$sweep"' EXIT
"$rvr" bench --sweep bench/lecture_sweep.json --out "$sweep"
"$rvr" report "$sweep/results.json" --out "$out/times"
# Coherence and memory behaviour: raycast:embree's three ray orders and raster:tiled under
# cachegrind, as bench/coherence/README.md reads them, with the table less the per-frame
# setup (the slowest step: 12 runs under valgrind, over 10 minutes of CPU).
COHERENCE_SETUP=1 bench/coherence/coherence.sh "$scene" 640x480 >"$out/coherence.md"
