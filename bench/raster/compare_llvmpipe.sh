#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Mesa's llvmpipe (OSMesa) against raster:tiled on the same scenes, camera, 1920x1080 image and
# Phong shading (the target of bench/README.md: raster:tiled at 2 threads within half of llvmpipe's frame
# time), interleaved: each round runs bench_llvmpipe with LP_NUM_THREADS=1 and =2 (llvmpipe
# fixes its thread count per process), then bench_raster's Render/tiled for bunny and sphere1M
# at 1 and 2 threads; the table shows each one's best round, since other work on a shared
# machine only ever adds time. Usage:
#   bench/raster/compare_llvmpipe.sh [folder with bench_raster and bench_llvmpipe] [rounds]
set -eu
dir=${1:-build/bench/raster}
rounds=${2:-3}
for b in bench_raster bench_llvmpipe; do
  [ -x "$dir/$b" ] || { echo "$dir/$b not found (build it; bench_llvmpipe needs libosmesa6-dev)" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: > "$tmp/times"
# CSV rows: "name/process_time/real_time",iterations,real_time,cpu_time,ms,...  ->  name wall cpu
keep() { awk -F, '/^"/ && $3 != "" { gsub("\"", "", $1); sub("/process_time.*$", "", $1); print $1, $3, $4 }' >> "$tmp/times"; }
round=1
while [ "$round" -le "$rounds" ]; do
  for threads in 1 2; do
    GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=$threads "$dir/bench_llvmpipe" --benchmark_format=csv \
        --benchmark_filter='/(bunny|sphere1M)/' 2>/dev/null | keep
  done
  "$dir/bench_raster" --benchmark_format=csv \
      --benchmark_filter='^Render/tiled/(bunny|sphere1M)/1920x1080/threads:[12]/' 2>/dev/null | keep
  round=$((round + 1))
done
echo "best of $rounds rounds, ms per 1920x1080 frame, wall-clock (process CPU in parentheses):"
awk '
  { if (!($1 in best) || $2 < best[$1]) { best[$1] = $2; cpu[$1] = $3 } }
  END {
    printf "  %-9s %-7s %18s %18s %18s %11s %11s\n", "scene", "threads", "llvmpipe_app",
           "gl:llvmpipe", "raster:tiled", "tiled/app", "tiled/gl"
    split("bunny sphere1M", scenes, " ")
    for (s = 1; s <= 2; ++s) for (t = 1; t <= 2; ++t) {
      app = "llvmpipe_app/" scenes[s] "/1920x1080/threads:" t
      lp = "llvmpipe/" scenes[s] "/1920x1080/threads:" t
      ti = "Render/tiled/" scenes[s] "/1920x1080/threads:" t
      if (!(app in best) || !(lp in best) || !(ti in best)) { printf "  %-9s %-7s missing\n", scenes[s], t; continue }
      printf "  %-9s %-7s %8.2f (%7.2f) %8.2f (%7.2f) %8.2f (%7.2f) %11.2f %11.2f\n", scenes[s], t,
             best[app], cpu[app], best[lp], cpu[lp], best[ti], cpu[ti], best[ti] / best[app],
             best[ti] / best[lp]
    }
  }' "$tmp/times"
echo "target: tiled/app <= 0.50 at 2 threads (llvmpipe_app: llvmpipe at its best, gl/app_frame.h;"
echo "gl:llvmpipe: the witness, which also keeps ids and float depth)"
