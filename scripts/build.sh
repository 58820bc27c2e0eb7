#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Configures and builds rvr into a build folder of its own per kind of build.
#   scripts/build.sh                       Release build in build/
#   scripts/build.sh --sanitize [TARGET]   Debug -O1 + AddressSanitizer/UBSan in build-sanitize/
#   scripts/build.sh --thread [TARGET]     Debug -O1 + ThreadSanitizer in build-thread/
#   scripts/build.sh --fuzz [TARGET]       clang, libFuzzer + ASan/UBSan in build-fuzz/
# The sanitizer and fuzz builds leave out the benchmarks (timing under a sanitizer means
# nothing). TARGETs build only those (default: everything). CMAKE_CXX_COMPILER_LAUNCHER in
# the environment (e.g. ccache) is honoured by CMake.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
case "${1:-}" in
  --sanitize)
    build_dir=build-sanitize
    cmake_args=(-DCMAKE_BUILD_TYPE=Debug -DRVR_SANITIZE=ON -DRVR_BUILD_BENCHMARKS=OFF)
    shift ;;
  --thread)
    build_dir=build-thread
    cmake_args=(-DCMAKE_BUILD_TYPE=Debug -DRVR_TSAN=ON -DRVR_BUILD_BENCHMARKS=OFF)
    shift ;;
  --fuzz)
    build_dir=build-fuzz
    cmake_args=(-DCMAKE_BUILD_TYPE=Debug -DRVR_FUZZ=ON -DRVR_BUILD_BENCHMARKS=OFF
                -DCMAKE_CXX_COMPILER=clang++)
    shift ;;
  --*)
    echo "build: unknown option '$1' (known: --sanitize, --thread, --fuzz)" >&2
    exit 2 ;;
esac
targets=()
for t in "$@"; do targets+=(--target "$t"); done

generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" "${generator[@]}" "${cmake_args[@]}" >/dev/null
else
  cmake -S . -B "$build_dir" "${cmake_args[@]}" >/dev/null
fi
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
