#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian 12 package rvr needs to build, test and benchmark: glmark2-data for
# the Stanford bunny (/usr/share/glmark2/models/bunny.obj) that the tests, the benchmarks and
# the demo render, libbenchmark-tools for Google Benchmark's compare.py (two sweeps side by
# side, README.md), embree-tools for Embree's viewer_stream (bench/raycast/
# compare_viewer_stream.sh), python3-matplotlib for the performance report's plots
# (bench/report/make_report.py), libbenchmark-tools and python3-scipy for Google Benchmark's
# tools/compare.py, which tests/app/test_bench.cpp runs on rvr bench's results, chromium for
# the test that opens the report page headless (tests/app/test_perf_report.cpp), clang and libclang-rt-14-dev (libFuzzer and clang's
# sanitizer runtimes, which clang only recommends) for scripts/fuzz.sh, valgrind for
# cachegrind's cache misses (bench/coherence/coherence.sh), python3-jsonschema for the test
# that validates rvr's JSON outputs against docs/schemas/ (tests/app/test_json_schemas.cpp),
# libfreetype-dev and fonts-dejavu-core for the teaching views' text (app/viz/font.h),
# libexpat1-dev for the test that reads their SVG back (tests/viz/test_svg.cpp).
# The scene files of scenes/ are in the repository (NOTICE names where the Cornell box comes
# from); the data rvr reads from packages must lie outside the folders that slim images keep
# dpkg from unpacking (docs, man and info pages, locales), which
# tests/common/test_scene_files.cpp checks.
# Idempotent: does nothing when everything is already installed.
set -euo pipefail

packages=(
  cmake g++ make pkg-config clang-format clang-tidy
  libembree-dev libglm-dev libopenimageio-dev openimageio-tools libtinyobjloader-dev
  libbenchmark-dev libbenchmark-tools libgtest-dev libtbb-dev nlohmann-json3-dev libcli11-dev
  libosmesa6-dev
  glmark2-data embree-tools
  python3-matplotlib python3-jsonschema chromium python3-scipy
  clang libclang-rt-14-dev
  valgrind
  libfreetype-dev fonts-dejavu-core libexpat1-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "setup: these packages are missing and installing them needs root: ${missing[*]}" >&2
    echo "setup: run this script as root, or install them with apt-get yourself." >&2
    exit 1
  fi
else
  SUDO=
fi

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get update -qq >/dev/null; then
  echo "setup: 'apt-get update' failed: is Debian's package archive reachable?" >&2
  exit 1
fi
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; then
  echo "setup: 'apt-get install' failed for: ${missing[*]}" >&2
  exit 1
fi
echo "setup: done"
