#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the dependencies, builds, and runs the main job: the default scene (the Stanford
# bunny) rendered by ray casting and by rasterization, compared, with the images and a
# report written to out/. Extra arguments go to `rvr compare` (e.g. --size 1920x1080).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
scripts/build.sh
build/rvr compare /usr/share/glmark2/models/bunny.obj --out out "$@"
echo "open out/report.md (and the .png images beside it)"
