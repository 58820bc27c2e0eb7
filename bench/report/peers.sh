#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# The peers that are not renderers in rvr's registry, measured for the report's targets and
# written as a results file `rvr report` merges with the sweep's: Embree's own viewer_stream
# (embree-tools) on the same OBJ, camera and size as raycast:embree, and bench_raycast's
# embree_store and embree_bare frames (the full frame's stores without shading, and the bare
# intersect loop), measured by bench/raycast/viewer_stream_rounds.sh as
# compare_viewer_stream.sh measures them; and llvmpipe at its best, bench_llvmpipe's
# llvmpipe_app frames (gl/app_frame.h: the same image drawn as an application draws for speed,
# LP_NUM_THREADS=THREADS, freed memory kept in the heap), on the bunny and the 1M and 4M
# spheres. Each is the best of ROUNDS runs at THREADS threads, as the compare scripts take it
# (other work on a shared machine only ever adds time). gl:llvmpipe itself, the witness, is in
# the registry: the sweep's peers groups measure it beside raster:tiled.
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
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: > "$tmp/times"
"$(dirname "$0")/../raycast/viewer_stream_rounds.sh" "$build/bench/raycast/bench_raycast" \
  "$threads" "$rounds" "$tmp/times"
llvmpipe=$build/bench/raster/bench_llvmpipe
[ -x "$llvmpipe" ] || { echo "$llvmpipe not found (ninja -C $build bench_llvmpipe; needs libosmesa6-dev)" >&2; exit 1; }
round=1
while [ "$round" -le "$rounds" ]; do
  # CSV rows: "llvmpipe_app/SCENE/1920x1080/threads:N/process_time/real_time",iterations,real_time,...
  "$llvmpipe" --threads "$threads" --benchmark_filter='^llvmpipe_app/' --benchmark_format=csv 2>/dev/null |
    awk -F, '/^"llvmpipe_app\// { gsub("\"", "", $1); split($1, p, "/"); print p[1], tolower(p[2]), $3 }' >> "$tmp/times"
  round=$((round + 1))
done
/usr/bin/python3 - "$results" "$out" "$tmp/times" "$threads" <<'EOF'
import json, sys
results, out, times, threads = sys.argv[1:5]
source = json.load(open(results))
context = source["context"]
scenes = {"bunny": "/usr/share/glmark2/models/bunny.obj", "sphere1m": "gen:sphere?tris=1000000",
          "sphere4m": "gen:sphere?tris=4000000"}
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
                                   "width": 1920, "height": 1080, "spp": 1,
                                   "processes": 1, "frames": 1, "warmup": 0,
                                   "stream": False, "threads": int(threads)}})
# The header of the results it joins (docs/schemas/bench-results.schema.json); strict JSON.
header = {k: source[k] for k in ("rvr_version", "rvr_git_describe", "schema_version") if k in source}
json.dump({**header, "context": context, "benchmarks": entries}, open(out, "w"), indent=2,
          allow_nan=False)
print(f"wrote {out}: {len(entries)} entries")
EOF
