#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Renders the pictures of docs/equivalence.md with rvr compare, into docs/equivalence/.
#   docs/equivalence/make_pictures.sh [build/rvr]
# Each is rvr compare's mismatch picture: the reference (raycast:embree) dimmed to grey, blue
# where a sample ties on an edge, yellow where it ties in depth, red where nothing explains it.
# Exit code 3 (a failed verdict) is expected for coplanar.json: its point is the failure.
set -uo pipefail
cd "$(dirname "$0")/../.."
rvr=${1:-build/rvr}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
picture() {  # NAME SCENE OPTIONS...
  local name=$1 scene=$2
  shift 2
  "$rvr" compare "$scene" "$@" --out "$out/$name" | tail -n 1
  cp "$out/$name/raycast_embree_vs_"*_mismatch.png "docs/equivalence/$name.png"
}
picture edge_ties gen:stack --size 160x120 --shading id
picture snapping 'gen:sphere?tris=2000' --size 160x120 --spp 4 --shading id
picture coplanar docs/equivalence/coplanar.json --size 160x120
picture near_plane docs/equivalence/near_plane.json --size 160x120 --spp 16

# An image made elsewhere: here raster:tiled through rvr render, in the files another
# renderer would write (colour PNG, ids and depths as EXR, one channel per sample).
"$rvr" render gen:soup -r raster:tiled --size 160x120 --spp 4 --out "$out/image.png" \
  --id-out "$out/ids.exr" --depth-out "$out/depth.exr" >/dev/null
"$rvr" compare gen:soup --size 160x120 --spp 4 --image "$out/image.png" \
  --id-image "$out/ids.exr" --depth-image "$out/depth.exr" --out "$out/external" | tail -n 1
cp "$out/external/raycast_embree_vs_image_mismatch.png" docs/equivalence/external.png

# A renderer of another origin: gl:llvmpipe, Mesa's OpenGL, where the build has gl/.
if "$rvr" --help | grep -q 'gl:llvmpipe'; then
  "$rvr" render gen:soup --renderer gl:llvmpipe --size 160x120 --spp 4 --out "$out/gl.png" \
    --id-out "$out/gl_ids.exr" --depth-out "$out/gl_depth.exr" >/dev/null
  "$rvr" compare gen:soup --size 160x120 --spp 4 --image "$out/gl.png" \
    --id-image "$out/gl_ids.exr" --depth-image "$out/gl_depth.exr" --out "$out/gl" | tail -n 1
  cp "$out/gl/raycast_embree_vs_image_mismatch.png" docs/equivalence/gl_llvmpipe.png
else
  echo "gl:llvmpipe not built: docs/equivalence/gl_llvmpipe.png left as it is" >&2
fi
