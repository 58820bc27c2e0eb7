#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the dependencies, checks the sources' format, then runs the test legs, each in a
# build folder of its own (scripts/build.sh). Each leg chooses its tests by their CTest
# labels (tests/CMakeLists.txt, rvr_add_test: fast or slow, threads, asan-heavy, the suite's):
#   release    Release build, every test (CTest)
#   sanitize   every test under AddressSanitizer + UndefinedBehaviorSanitizer (Debug -O1),
#              less those labelled asan-heavy
#   thread     the tests labelled threads under ThreadSanitizer (Debug -O1)
#   fuzz       each libFuzzer target for RVR_FUZZ_SECONDS (default 60) from its corpus
#              in tests/fuzz/ (scripts/fuzz.sh)
#   tidy       clang-tidy with .clang-tidy's checks over every source the build compiles
#              (scripts/tidy.sh --check: any finding fails it; needs only a configured build/)
#   fast       Release build, the tests labelled fast: the inner loop while you work (not a
#              CI leg: the release leg runs them all); by hand, `ctest --test-dir build -L fast`
#   scripts/test.sh                  on a developer's machine: the release leg (minutes);
#                                    with CI=true (what .ci/run gets): the legs in ci_legs
#   scripts/test.sh fast             the fast tests only
#   scripts/test.sh all              every CI leg, in that order
#   scripts/test.sh release fuzz     only the legs named
#   scripts/test.sh --sanitize       the sanitize leg (the same as `scripts/test.sh sanitize`)
# A leg that fails does not stop the ones after it (so that one CI run shows every leg's
# findings); the script then exits 1. Each leg ends with a line "test: --- LEG passed (or
# FAILED) in N s"; the run ends with those lines again and "test: N passed, N failed", the
# CTest counts of every leg added up.
set -euo pipefail
cd "$(dirname "$0")/.."

all_legs=(release sanitize thread fuzz tidy)
legs=()
for a in "$@"; do
  case "$a" in
    --sanitize) legs+=(sanitize) ;;
    release | sanitize | thread | fuzz | tidy | fast) legs+=("$a") ;;
    all) legs+=("${all_legs[@]}") ;;
    *) echo "test: unknown leg '$a' (known: ${all_legs[*]} fast)" >&2; exit 2 ;;
  esac
done
# What CI runs: the legs known to pass from a fresh build folder inside CI's 90 minutes on
# two cores, judged by their CPU time over two cores where the machine was shared (the
# commit bodies have the figures).
ci_legs=(release sanitize thread fuzz tidy)
if [ ${#legs[@]} -eq 0 ]; then
  if [ "${CI:-}" = true ]; then legs=("${ci_legs[@]}"); else legs=(release); fi
fi

# The labels are regular expressions to CTest: anchored, so that one matches only itself.
# asan-heavy: raycast:brute's pixels x triangles loops over every built-in scene (the bunny
# included) and over random views; under ASan at -O1 on a loaded machine the first ran past
# CTest's limit and the second came near it. The same renderers and loaders run under ASan
# in the smaller agreement tests (odd tile sizes, 4 samples, culling) and their own suites;
# the release leg runs these two in full.
# threads: the tests that run renderers on several threads (raycast:embree, raster:tiled, the
# shared memory ledger, raster:tiled's cost view, whose tiles once raced on their
# neighbours' samples), for ThreadSanitizer; the rest are single-threaded and covered by ASan.

counts=$(mktemp)
trap 'rm -f "$counts"' EXIT
run_ctest() {  # BUILD_DIR [ctest arguments...]: appends "PASSED FAILED" to $counts
  local dir=$1 log status=0 summary total bad
  shift
  log=$(mktemp)
  ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" "$@" | tee "$log" || status=$?
  # CTest's summary: "100% tests passed, 0 tests failed out of 352"
  summary=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1)
  rm -f "$log"
  if [ -n "$summary" ]; then
    bad=$(sed -E 's/.* ([0-9]+) tests? failed.*/\1/' <<<"$summary")
    total=$(sed -E 's/.* out of ([0-9]+).*/\1/' <<<"$summary")
    echo "$((total - bad)) $bad" >>"$counts"
  fi
  return "$status"
}

scripts/setup.sh
scripts/format.sh --check
scripts/spdx.sh --check
timings=()
exit_status=0
for l in "${legs[@]}"; do
  echo "test: === $l ==="
  leg_start=$SECONDS
  set +e
  (
    set -e
    case "$l" in
      release)
        scripts/build.sh
        run_ctest build ;;
      sanitize)
        scripts/build.sh --sanitize
        # scripts/lsan.supp: leaks inside Mesa and OpenImageIO, each with its reason; not
        # printed, as the CLI tests count the lines rvr writes
        ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
          LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0" \
          run_ctest build-sanitize -LE '^asan-heavy$' ;;
      thread)
        # only the suites that hold threaded tests (CTest lists the others as not built,
        # unlabelled, which the filter leaves out)
        scripts/build.sh --thread rvr_common_tests rvr_raycast_tests rvr_raster_tests \
          rvr_equivalence_tests rvr_viz_tests
        # history_size=7: the longest history TSan keeps, so that it can still show where an
        # old write was (scripts/tsan.supp matches TBB's own frames on either side of a race)
        TSAN_OPTIONS="halt_on_error=1 history_size=7 second_deadlock_stack=1 suppressions=$PWD/scripts/tsan.supp" \
          run_ctest build-thread -L '^threads$' ;;
      fast)
        scripts/build.sh
        run_ctest build -L '^fast$' ;;
      fuzz)
        for target in $(scripts/fuzz.sh --list); do
          scripts/fuzz.sh "$target" "${RVR_FUZZ_SECONDS:-60}"
        done ;;
      tidy)
        scripts/tidy.sh --check ;;
    esac
  )
  leg_status=$?
  set -e
  verdict=passed
  if [ "$leg_status" -ne 0 ]; then verdict="FAILED (exit $leg_status)"; exit_status=1; fi
  timings+=("test: --- $l $verdict in $((SECONDS - leg_start)) s")
  echo "${timings[-1]}"
done
printf '%s\n' "${timings[@]}"
awk '{ p += $1; f += $2 } END { printf "test: %d passed, %d failed\n", p, f }' "$counts"
exit "$exit_status"
