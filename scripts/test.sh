#!/usr/bin/env bash
# Installs the dependencies, checks the sources' format, then runs the test legs, each in a
# build folder of its own (scripts/build.sh):
#   release    Release build, every test (CTest)
#   sanitize   every test under AddressSanitizer + UndefinedBehaviorSanitizer (Debug -O1)
#   thread     the threaded renderers' tests under ThreadSanitizer (Debug -O1)
#   fuzz       each libFuzzer target for RVR_FUZZ_SECONDS (default 60) from its corpus
#              in tests/fuzz/ (scripts/fuzz.sh)
#   scripts/test.sh                  the release leg (what CI runs: .ci/run)
#   scripts/test.sh all              every leg, in that order
#   scripts/test.sh release fuzz     only the legs named
#   scripts/test.sh --sanitize       the sanitize leg (the same as `scripts/test.sh sanitize`)
# The first leg that fails stops the script with its exit code. The sanitizer, thread and fuzz
# legs join the default once a whole run of them on a clean clone is measured inside CI's
# time limit (README.md, "Tests").
set -euo pipefail
cd "$(dirname "$0")/.."

all_legs=(release sanitize thread fuzz)
legs=()
for a in "$@"; do
  case "$a" in
    --sanitize) legs+=(sanitize) ;;
    release | sanitize | thread | fuzz) legs+=("$a") ;;
    all) legs+=("${all_legs[@]}") ;;
    *) echo "test: unknown leg '$a' (known: ${all_legs[*]})" >&2; exit 2 ;;
  esac
done
[ ${#legs[@]} -eq 0 ] && legs=(release)

# The tests that run renderers on several threads (raycast:embree, raster:tiled, the shared
# memory ledger), for ThreadSanitizer; the rest are single-threaded and covered by ASan.
threaded_tests='Determinism|RaycastEmbree|RasterTiled|OneAndTwoThreads|LoopOrders|FrameReuse|IsSafeFromManyThreads|RasterStreaming'

run_ctest() {  # BUILD_DIR [ctest arguments...]
  local dir=$1; shift
  ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" "$@"
}

leg() {  # NAME: prints a header and the leg's wall time when it ends
  echo "test: === $1 ==="
  leg_start=$SECONDS
}
leg_done() { echo "test: --- $1 passed in $((SECONDS - leg_start)) s"; }

scripts/setup.sh
scripts/format.sh --check
for l in "${legs[@]}"; do
  leg "$l"
  case "$l" in
    release)
      scripts/build.sh
      run_ctest build ;;
    sanitize)
      scripts/build.sh --sanitize
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
        run_ctest build-sanitize ;;
    thread)
      # only the suites that hold threaded tests (CTest lists the others as not built,
      # which the filter leaves out)
      scripts/build.sh --thread rvr_common_tests rvr_raycast_tests rvr_raster_tests \
        rvr_equivalence_tests
      TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/scripts/tsan.supp" \
        run_ctest build-thread -R "$threaded_tests" ;;
    fuzz)
      for target in $(scripts/fuzz.sh --list); do
        scripts/fuzz.sh "$target" "${RVR_FUZZ_SECONDS:-60}"
      done ;;
  esac
  leg_done "$l"
done
