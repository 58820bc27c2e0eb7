#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs clang-tidy with .clang-tidy's checks over our sources, using the compile commands of
# the Release build folder (build/; configured here if it is not yet, nothing is built).
#   scripts/tidy.sh                    every source file the build compiles; shows findings
#   scripts/tidy.sh FILE...            those files only
#   scripts/tidy.sh --check [FILE...]  the same, exiting 1 on any finding (scripts/test.sh)
# Headers are checked through the sources that include them (.clang-tidy's HeaderFilterRegex).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v clang-tidy-14 >/dev/null 2>&1; then
  echo "tidy: clang-tidy-14 is missing (scripts/setup.sh installs it)" >&2
  exit 1
fi
werror=()
if [ "${1:-}" = --check ]; then
  werror=(-warnings-as-errors='*')
  shift
fi
if [ ! -f build/compile_commands.json ]; then
  generator=()
  command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  mapfile -t files < <(python3 -c '
import json, os
root = os.getcwd() + "/"
for f in sorted({e["file"] for e in json.load(open("build/compile_commands.json"))}):
    if f.startswith(root) and not f.startswith(root + "build"):
        print(f[len(root):])')
fi
# One clang-tidy per file, nproc at a time, each file's findings printed together, less
# clang-tidy's counts of what it left out. The compile commands are GCC's: its own warning
# flags, unknown to clang, pass, and clang is given the sized deallocation GCC has by default
# (common/frame/frame.h's allocator calls it).
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 1 sh -c '
  out=$(clang-tidy-14 -p build --quiet --extra-arg=-Wno-unknown-warning-option \
    --extra-arg=-fsized-deallocation "$@" 2>&1)
  status=$?
  printf "%s\n" "$out" |
    grep -v -E "^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.\$|^Suppressed [0-9]+ warnings|^Use -header-filter|^\$" || true
  exit $status' tidy "${werror[@]}" || { echo "tidy: findings above (.clang-tidy)" >&2; exit 1; }
