#!/bin/sh
# The peers that are not renderers in rvr's registry, measured for the report's targets and
# written as a results file `rvr report` merges with the sweep's: Embree's own viewer_stream
# (embree-tools) on the same OBJ, camera and size as raycast:embree (bench/raycast/
# compare_viewer_stream.sh's approach), and bench_raycast's embree_store and embree_bare frames
# (the full frame's stores without shading, and the bare intersect loop). Each is the best of
# ROUNDS runs at THREADS threads, as the compare scripts take it (other work on a shared
# machine only ever adds time). gl:llvmpipe needs nothing here: it is in the registry, and the
# sweep's peers groups measure it beside raster:tiled.
#
#   bench/report/peers.sh SWEEP_RESULTS.json OUT.json [build folder] [threads] [rounds]
#
# SWEEP_RESULTS.json: any results file of the same rvr build, whose context (and build id)
# OUT.json takes, so that `rvr report` accepts the two together.
set -eu
results=$1
out=$2
build=${3:-build}
threads=${4:-2}
rounds=${5:-3}
bench="$build/bench/raycast/bench_raycast"
[ -x "$bench" ] || { echo "$bench not found (ninja -C $build bench_raycast)" >&2; exit 1; }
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
      awk -v s="$scene" '/BENCHMARK_RENDER_AVG /{printf "viewer_stream %s %.4f\n", s, 1000/$2}' >> "$tmp/times"
    "$bench" --benchmark_filter="^embree(_bare|_store)?/$scene/packet16/threads:$threads/" 2>/dev/null |
      awk -v s="$scene" '/^embree/{split($1, p, "/"); print p[1], s, $2}' >> "$tmp/times"
  done
  round=$((round + 1))
done
/usr/bin/python3 - "$results" "$out" "$tmp/times" "$threads" <<'EOF'
import json, sys
results, out, times, threads = sys.argv[1:5]
context = json.load(open(results))["context"]
scenes = {"bunny": "/usr/share/glmark2/models/bunny.obj", "sphere1m": "gen:sphere?tris=1000000"}
best = {}
for line in open(times):
    who, scene, ms = line.split()
    best[(who, scene)] = min(float(ms), best.get((who, scene), float("inf")))
entries = []
for (who, scene), ms in sorted(best.items()):
    # bench_raycast's full frame, beside its store and bare frames of the same run
    who = {"embree": "embree_full"}.get(who, who)
    name = f"peers_external/{who}/{scenes[scene]}/1920x1080/spp:1/threads:{threads}"
    entries.append({"name": name, "run_name": name, "run_type": "iteration", "iterations": 1,
                    "real_time": ms, "cpu_time": ms, "time_unit": "ms", "label": who,
                    "rvr_config": {"group": "peers_external", "axis": "peers", "family": scenes[scene],
                                   "renderer": who, "deferred": False, "n": 1, "scene": scenes[scene],
                                   "width": 1920, "height": 1080, "spp": 1, "repeat": 1,
                                   "stream": False, "threads": int(threads)}})
json.dump({"context": context, "benchmarks": entries}, open(out, "w"), indent=2)
print(f"wrote {out}: {len(entries)} entries")
EOF
