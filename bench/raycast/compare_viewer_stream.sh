#!/bin/sh
# Embree's own viewer_stream against raycast:embree on the same models and cameras (issue 3's
# frame-time target), interleaved: each round runs viewer_stream, then bench_raycast's frames of
# the default mode (full, store and bare), per model; the table shows each one's best round,
# since other work on a shared machine only ever adds time. store/bare is what writing the frame
# costs, without any shading (bench_raycast.cpp). Usage:
#   bench/raycast/compare_viewer_stream.sh [path/to/bench_raycast] [threads] [rounds]
set -eu
bench=${1:-build/bench/raycast/bench_raycast}
threads=${2:-2}
rounds=${3:-3}
command -v viewer_stream >/dev/null || { echo "viewer_stream not found (apt-get install embree-tools)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bench" --write-obj sphere1m "$tmp/sphere1m.obj"
: > "$tmp/times"
round=1
while [ "$round" -le "$rounds" ]; do
  for scene in bunny sphere1m; do
    if [ "$scene" = bunny ]; then model=/usr/share/glmark2/models/bunny.obj; else model="$tmp/sphere1m.obj"; fi
    # shellcheck disable=SC2046 # the camera arguments are meant to split into words
    viewer_stream -i "$model" --size 1920 1080 $("$bench" --print-viewer-args "$scene") \
        --threads "$threads" --benchmark 4 16 2>&1 |
      awk -v s="$scene" -v t="$threads" '/BENCHMARK_RENDER_AVG /{printf "viewer_stream/%s/threads:%s %.3f\n", s, t, 1000/$2}' >> "$tmp/times"
    "$bench" --benchmark_filter="^embree(_bare|_store)?/$scene/packet16/threads:$threads/" 2>/dev/null |
      awk '/^embree/{sub("/min_time.*$", "", $1); print $1, $2}' >> "$tmp/times"
  done
  round=$((round + 1))
done
echo "best of $rounds rounds, ms per 1920x1080 frame ($threads threads):"
awk -v t="$threads" '
  { if (!($1 in best) || $2 < best[$1]) best[$1] = $2 }
  END {
    printf "  %-9s %14s %8s %8s %8s %14s %12s %12s\n", "model", "viewer_stream", "embree", "store",
           "bare", "embree/viewer", "embree/bare", "store/bare"
    split("bunny sphere1m", models, " ")
    for (m = 1; m <= 2; ++m) {
      vs = "viewer_stream/" models[m] "/threads:" t
      full = "embree/" models[m] "/packet16/threads:" t
      store = "embree_store/" models[m] "/packet16/threads:" t
      bare = "embree_bare/" models[m] "/packet16/threads:" t
      if (!(vs in best) || !(full in best) || !(store in best) || !(bare in best)) {
        printf "  %-9s missing\n", models[m]; continue
      }
      printf "  %-9s %14.2f %8.2f %8.2f %8.2f %14.2f %12.2f %12.2f\n", models[m], best[vs],
             best[full], best[store], best[bare], best[full] / best[vs], best[full] / best[bare],
             best[store] / best[bare]
    }
  }' "$tmp/times"
echo "targets at 2 threads: embree/viewer <= 1.00, embree/bare <= 1.15"
