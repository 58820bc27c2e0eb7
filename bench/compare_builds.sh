#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# One interleaved before/after run of a benchmark binary from two builds:
#   bench/compare_builds.sh OLD_BINARY NEW_BINARY [FILTER] [ROUNDS]
# Runs the two binaries in turn ROUNDS times (default 3) with --benchmark_filter=FILTER,
# keeps each benchmark's best round (other work on a shared machine only adds time) and
# prints old ms, new ms and new/old. Benchmarks present in only one build are listed apart.
set -euo pipefail
old=$1 new=$2 filter=${3:-.} rounds=${4:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$rounds"); do
  for side in old new; do
    bin=$old; [ "$side" = new ] && bin=$new
    "$bin" --benchmark_filter="$filter" --benchmark_format=json >"$out/$side.$r.json" 2>/dev/null
  done
done
python3 - "$out" "$rounds" <<'PY'
import json, sys, glob
folder, rounds = sys.argv[1], int(sys.argv[2])
best = {"old": {}, "new": {}}
for side in best:
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{folder}/{side}.{r}.json"))["benchmarks"]:
            if b.get("run_type") == "aggregate" or "error_occurred" in b: continue
            scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
            t = b["real_time"] * scale
            best[side][b["name"]] = min(t, best[side].get(b["name"], t))
print(f"{'benchmark':<60} {'old ms':>10} {'new ms':>10} {'new/old':>8}")
for name in best["old"]:
    if name in best["new"]:
        o, n = best["old"][name], best["new"][name]
        print(f"{name:<60} {o:>10.3f} {n:>10.3f} {n / o:>8.3f}")
for side in best:
    for name in best[side]:
        if name not in best["new" if side == "old" else "old"]: print(f"only in {side}: {name}")
PY
