#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The lecture's "ray casting lacks computation coherence" and "bad memory behaviour",
# measured: raycast:embree's packets, its single rays in tile order and its
# single rays in a shuffled pixel order, beside raster:tiled, in instructions and data-cache
# misses per sample (valgrind's cachegrind) and in time (without valgrind). Prints the
# Markdown tables of bench/coherence/README.md, which says how to read them.
#   bench/coherence/coherence.sh [SCENE [WxH]]     defaults: scenes/bunny.json 640x480
# Every run is `rvr render SCENE --size WxH --threads 1`. One frame's counts are the
# difference of --repeat 3 and --repeat 1, halved (start-up, loading and the image write
# cancel). 8 runs under cachegrind, two at a time: about 8 minutes of CPU for the bunny.
# COHERENCE_SETUP=1 adds a second table, the work that grows with the pixels: the same
# difference at 16x16 for each renderer (its per-frame setup: the BVH build, the triangle
# setup) subtracted again; 4 runs more.
# COHERENCE_WORK=DIR keeps the runs' files in DIR (and reuses the cachegrind ones there).
# The last-level cache simulated is the one the kernel reports (sysfs, cpu0's index3), not
# cachegrind's own guess from cpuid, which a virtual machine can make far larger (64 MiB where
# the kernel says 8); COHERENCE_LL=size,ways,line sets it.
set -euo pipefail
cd "$(dirname "$0")/../.."
rvr=build/rvr
scene=${1:-scenes/bunny.json}
size=${2:-640x480}
small=16x16
rounds=${COHERENCE_ROUNDS:-5}  # timing rounds, each order once per round
[ -x "$rvr" ] || { echo "coherence: build rvr first (scripts/build.sh)" >&2; exit 1; }
command -v valgrind >/dev/null || {
  echo "coherence: valgrind is missing (scripts/setup.sh installs it)" >&2
  exit 1
}
if [ -n "${COHERENCE_WORK:-}" ]; then
  work=$COHERENCE_WORK
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

index3=/sys/devices/system/cpu/cpu0/cache/index3
if [ -z "${COHERENCE_LL:-}" ] && [ -r "$index3/size" ]; then
  ll_kib=$(sed 's/K$//' "$index3/size")
  COHERENCE_LL="$((ll_kib * 1024)),$(cat "$index3/ways_of_associativity"),$(cat "$index3/coherency_line_size")"
fi
ll_flag=()
[ -n "${COHERENCE_LL:-}" ] && ll_flag=(--LL="$COHERENCE_LL")

orders=(packets single shuffled tiled)
declare -A flags=(
  [packets]="-r raycast:embree --option mode=packet"
  [single]="-r raycast:embree --option mode=single"
  [shuffled]="-r raycast:embree --option mode=shuffled"
  [tiled]="-r raster:tiled"
)
# The order whose 16x16 frame is each order's per-frame setup: one per renderer (the three
# orders build the same BVH).
declare -A baseline=([packets]=packets [single]=packets [shuffled]=packets [tiled]=tiled)

# cachegrind on one order at one size and repeat count; counts are simulated, so the runs can
# share the cores without changing them.
cachegrind() {
  local name="$work/cg.$1.$2.$3"
  [ -s "$name.out" ] && return 0
  # shellcheck disable=SC2086  # the flags are words
  valgrind --tool=cachegrind --cache-sim=yes "${ll_flag[@]}" --cachegrind-out-file="$name.out" \
    "$rvr" render "$scene" ${flags[$1]} --size "$2" --threads 1 --repeat "$3" \
    --out "$name.png" >"$name.log" 2>&1 || { cat "$name.log" >&2; return 1; }
}
runs=()
for order in "${orders[@]}"; do runs+=("$order $size 1" "$order $size 3"); done
if [ "${COHERENCE_SETUP:-0}" = 1 ]; then
  for order in $(printf '%s\n' "${baseline[@]}" | sort -u); do
    runs+=("$order $small 1" "$order $small 3")
  done
fi
echo "coherence: ${#runs[@]} runs under cachegrind, two at a time" >&2
for run in "${runs[@]}"; do
  # shellcheck disable=SC2086  # order, size, repeat
  cachegrind $run &
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n; done

# Time without valgrind: the orders interleaved, round after round, so that the machine's
# load falls on all of them alike; each run's phases are the medians of its 5 repeats.
echo "coherence: timing, $rounds rounds" >&2
for round in $(seq "$rounds"); do
  for order in "${orders[@]}"; do
    # shellcheck disable=SC2086
    "$rvr" render "$scene" ${flags[$order]} --size "$size" --threads 1 --repeat 5 \
      --out "$work/t.png" --stats "$work/t.$order.$round.json" >/dev/null
  done
done

pairs=()
for order in "${orders[@]}"; do
  if [ "${COHERENCE_SETUP:-0}" = 1 ]; then pairs+=("$order:${baseline[$order]}"); else pairs+=("$order"); fi
done
python3 bench/coherence/coherence_table.py "$work" "$scene" "$size" "$small" "${pairs[@]}"
