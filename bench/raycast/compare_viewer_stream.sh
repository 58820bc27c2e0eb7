#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Embree's own viewer_stream against raycast:embree on the same models and cameras (the
# frame-time target of bench/README.md), interleaved: each round runs viewer_stream, then bench_raycast's frames of
# the default mode (full, store and bare), per model; the table shows each one's best round,
# since other work on a shared machine only ever adds time. store/bare is what writing the frame
# costs, without any shading (bench_raycast.cpp). Usage:
#   bench/raycast/compare_viewer_stream.sh [path/to/bench_raycast] [threads] [rounds]
set -eu
bench=${1:-build/bench/raycast/bench_raycast}
threads=${2:-2}
rounds=${3:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: > "$tmp/times"
"$(dirname "$0")/viewer_stream_rounds.sh" "$bench" "$threads" "$rounds" "$tmp/times"
echo "best of $rounds rounds, ms per 1920x1080 frame ($threads threads):"
awk -v t="$threads" '
  { key = $1 "/" $2; if (!(key in best) || $3 < best[key]) best[key] = $3 }
  END {
    printf "  %-9s %14s %8s %8s %8s %14s %12s %12s\n", "model", "viewer_stream", "embree", "store",
           "bare", "embree/viewer", "embree/bare", "store/bare"
    n = split("bunny sphere1m sphere4m", models, " ")
    for (m = 1; m <= n; ++m) {
      vs = "viewer_stream/" models[m]
      full = "embree/" models[m]
      store = "embree_store/" models[m]
      bare = "embree_bare/" models[m]
      if (!(vs in best) || !(full in best) || !(store in best) || !(bare in best)) {
        printf "  %-9s missing\n", models[m]; continue
      }
      printf "  %-9s %14.2f %8.2f %8.2f %8.2f %14.2f %12.2f %12.2f\n", models[m], best[vs],
             best[full], best[store], best[bare], best[full] / best[vs], best[full] / best[bare],
             best[store] / best[bare]
    }
  }' "$tmp/times"
echo "targets at 2 threads: embree/viewer <= 1.00, embree/store <= 1.15 (embree/bare: the bare loop, for reference)"
