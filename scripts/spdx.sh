#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Keeps the one-line licence header (LICENSE: Apache-2.0) at the top of every source: C++,
# CMake, shell and Python files, after a shebang where there is one.
#   scripts/spdx.sh            add the header to each source that lacks it
#   scripts/spdx.sh --check    change nothing; list the sources without it, exit 1 if any
set -euo pipefail
cd "$(dirname "$0")/.."

readonly tag="SPDX-License-Identifier: Apache-2.0"
# The sources: in a git checkout those git tracks or would track; elsewhere every such file
# outside the build folders.
list_sources() {
  if command -v git >/dev/null 2>&1 && git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files --cached --others --exclude-standard \
      '*.cpp' '*.h' '*.cmake' '*CMakeLists.txt' '*.sh' '*.py' '.ci/run'
  else
    find . \( -path './build*' -o -path './.git' \) -prune -o -type f \
      \( -name '*.cpp' -o -name '*.h' -o -name '*.cmake' -o -name CMakeLists.txt -o -name '*.sh' \
      -o -name '*.py' -o -path ./.ci/run \) -print | sed 's|^\./||' | sort
  fi
}

# The header within the first two lines (a shebang may come first).
has_header() { head -n 2 "$1" | grep -q "$tag"; }

comment_for() {
  case "$1" in
    *.cpp | *.h) echo "// $tag" ;;
    *) echo "# $tag" ;;
  esac
}

mapfile -t files < <(list_sources)
missing=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  has_header "$f" || missing+=("$f")
done
if [ "${1:-}" = "--check" ]; then
  if [ ${#missing[@]} -gt 0 ]; then
    echo "spdx: ${#missing[@]} sources lack '$tag' (run scripts/spdx.sh):" >&2
    printf '  %s\n' "${missing[@]}" >&2
    exit 1
  fi
  echo "spdx: ${#files[@]} sources carry the licence header"
  exit 0
fi
for f in "${missing[@]}"; do
  line=$(comment_for "$f")
  if head -n 1 "$f" | grep -q '^#!'; then
    sed -i "1a $line" "$f"
  else
    sed -i "1i $line" "$f"
  fi
done
echo "spdx: added the header to ${#missing[@]} sources"
