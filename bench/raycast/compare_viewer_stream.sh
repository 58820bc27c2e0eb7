#!/bin/sh
# Embree's own viewer_stream against raycast:embree on the same models and cameras, in one run
# (issue 3's frame-time target). Usage:
#   bench/raycast/compare_viewer_stream.sh [path/to/bench_raycast] [threads]
# Prints viewer_stream's average frame time per model, then bench_raycast's embree frames
# (full and bare) at the same size and thread count.
set -eu
bench=${1:-build/bench/raycast/bench_raycast}
threads=${2:-2}
command -v viewer_stream >/dev/null || { echo "viewer_stream not found (apt-get install embree-tools)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bench" --write-obj sphere1m "$tmp/sphere1m.obj"
for scene in bunny sphere1m; do
  if [ "$scene" = bunny ]; then model=/usr/share/glmark2/models/bunny.obj; else model="$tmp/sphere1m.obj"; fi
  # shellcheck disable=SC2046 # the camera arguments are meant to split into words
  fps=$(viewer_stream -i "$model" --size 1920 1080 $("$bench" --print-viewer-args "$scene") \
          --threads "$threads" --benchmark 4 16 2>&1 | awk '/BENCHMARK_RENDER_AVG /{print $2}')
  echo "viewer_stream/$scene/threads:$threads  $(awk -v f="$fps" 'BEGIN{printf "%.2f ms/frame (%.1f fps)", 1000/f, f}')"
done
"$bench" --benchmark_filter="^embree(_bare)?/.*/threads:$threads/" --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true
