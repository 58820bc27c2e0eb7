#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Formats the C++ sources with .clang-format (Debian 12's clang-format).
#   scripts/format.sh            rewrite every .cpp and .h of the project in place
#   scripts/format.sh --check    change nothing; list the files that differ, exit 1 if any
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v clang-format >/dev/null 2>&1; then
  echo "format: clang-format is missing (scripts/setup.sh installs it)" >&2
  exit 1
fi
# The project's sources: in a git checkout those git tracks or would track (new files too,
# not ignored build output); elsewhere (an unpacked tarball, a machine without git) every
# .cpp and .h outside the build folders.
list_sources() {
  if command -v git >/dev/null 2>&1 && git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files --cached --others --exclude-standard '*.cpp' '*.h'
  else
    find . \( -path './build*' -o -path './.git' \) -prune -o -type f \( -name '*.cpp' -o -name '*.h' \) \
      -print | sed 's|^\./||' | sort
  fi
}
mapfile -t files < <(list_sources)
if [ ${#files[@]} -eq 0 ]; then
  echo "format: no sources found" >&2
  exit 1
fi
if [ "${1:-}" = "--check" ]; then
  differ=()
  for f in "${files[@]}"; do
    clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || differ+=("$f")
  done
  if [ ${#differ[@]} -gt 0 ]; then
    echo "format: ${#differ[@]} files differ from .clang-format (run scripts/format.sh):" >&2
    printf '  %s\n' "${differ[@]}" >&2
    exit 1
  fi
  echo "format: ${#files[@]} files follow .clang-format"
else
  clang-format -i "${files[@]}"
fi
