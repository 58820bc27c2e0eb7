#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds one libFuzzer target (clang, ASan + UBSan, in build-fuzz/) and runs it for a while.
#   scripts/fuzz.sh --list                     the targets, one a line
#   scripts/fuzz.sh TARGET SECONDS [ARGS...]   run TARGET (obj, json, generator) for SECONDS;
#                                              ARGS go to libFuzzer (e.g. -jobs=2)
# It starts from the seed corpus in tests/fuzz/corpus/TARGET/ and keeps what it finds in
# build-fuzz/corpus/TARGET/; a crash is written to build-fuzz/crashes/ and ends the run with
# exit 1. Turn each crash into a regression test in the normal suite (tests/fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."

targets=(obj json generator)
if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${targets[@]}"
  exit 0
fi
if [ $# -lt 2 ] || ! [[ " ${targets[*]} " == *" $1 "* ]] || ! [[ "$2" =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer args]  (TARGET: ${targets[*]})" >&2
  exit 2
fi
target=$1
seconds=$2
shift 2

scripts/build.sh --fuzz "fuzz_$target" >/dev/null
corpus=build-fuzz/corpus/$target
mkdir -p "$corpus" build-fuzz/crashes
echo "fuzz: $target for $seconds s (seeds tests/fuzz/corpus/$target, finds in $corpus)"
# Each input gets 10 s and 2 GiB: a slower or bigger one is a finding too (a hang, a
# blow-up), which rvr promises never to give for bad input.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "build-fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build-fuzz/crashes/$target-" \
  "$@" "$corpus" "tests/fuzz/corpus/$target"
