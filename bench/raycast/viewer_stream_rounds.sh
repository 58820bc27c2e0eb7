#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# The measurement behind compare_viewer_stream.sh and bench/report/peers.sh: ROUNDS rounds,
# each running Embree's own viewer_stream (embree-tools) and then bench_raycast's full, store
# and bare frames on the bunny and the 1M and 4M spheres, same OBJ, camera and 1920x1080
# image, at THREADS threads, in raycast:embree's default mode: packets of the native width
# (`bench_raycast --print-native-mode`: packet8 on AVX2, where 16-ray packets are not native,
# packet16 on AVX-512). Appends one line per run to TIMES:
#   WHO SCENE MS    WHO: viewer_stream, embree, embree_store or embree_bare; SCENE: bunny,
#                   sphere1m or sphere4m; MS: milliseconds per frame
# Callers keep each one's best round (other work on a shared machine only ever adds time).
#   bench/raycast/viewer_stream_rounds.sh BENCH_RAYCAST THREADS ROUNDS TIMES
set -eu
bench=$1
threads=$2
rounds=$3
times=$4
[ -x "$bench" ] || { echo "$bench not found (ninja -C build bench_raycast)" >&2; exit 1; }
command -v viewer_stream >/dev/null || { echo "viewer_stream not found (apt-get install embree-tools)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mode=$("$bench" --print-native-mode)
"$bench" --write-obj sphere1m "$tmp/sphere1m.obj"
"$bench" --write-obj sphere4m "$tmp/sphere4m.obj"
round=1
while [ "$round" -le "$rounds" ]; do
  for scene in bunny sphere1m sphere4m; do
    if [ "$scene" = bunny ]; then model=/usr/share/glmark2/models/bunny.obj; else model="$tmp/$scene.obj"; fi
    # shellcheck disable=SC2046 # the camera arguments are meant to split into words
    viewer_stream -i "$model" --size 1920 1080 $("$bench" --print-viewer-args "$scene") \
        --threads "$threads" --benchmark 4 16 2>&1 |
      awk -v s="$scene" '/BENCHMARK_RENDER_AVG /{printf "viewer_stream %s %.4f\n", s, 1000/$2}' >> "$times"
    "$bench" --benchmark_filter="^embree(_bare|_store)?/$scene/$mode/threads:$threads/" 2>/dev/null |
      awk -v s="$scene" '/^embree/{split($1, p, "/"); print p[1], s, $2}' >> "$times"
  done
  round=$((round + 1))
done
