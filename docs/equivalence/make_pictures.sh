#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Renders the pictures of docs/equivalence.md, into docs/equivalence/: each an rvr compare
# run drawn by `rvr viz mismatch` (the reference's image, the other's, and the mismatch
# picture, each pixel enlarged, under a title with the scene, size and counts, and a legend).
#   docs/equivalence/make_pictures.sh [build/rvr]
# In the mismatch picture the reference (raycast:embree) is dimmed to grey, blue where a
# sample ties on an edge, yellow where it ties in depth, red where nothing explains it.
# Exit code 3 (a failed verdict) is expected for coplanar.json and the spoiled image: their
# point is the failure.
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
rvr=${1:-build/rvr}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
draw() {  # NAME: the comparison in $out/NAME as docs/equivalence/NAME.png
  "$rvr" viz mismatch "$out/$1" --out "docs/equivalence/$1.png" >/dev/null
}
picture() {  # NAME SCENE OPTIONS...
  local name=$1 scene=$2
  shift 2
  "$rvr" compare "$scene" "$@" --out "$out/$name" | tail -n 1
  draw "$name"
}
picture edge_ties gen:stack --size 160x120 --shading id
picture snapping 'gen:sphere?tris=2000' --size 160x120 --spp 4 --shading id
picture coplanar docs/equivalence/coplanar.json --size 160x120
picture near_plane docs/equivalence/near_plane.json --size 160x120 --spp 16

# An image made elsewhere, spoiled: raster:tiled through rvr render, in the files another
# renderer would write (colour PNG, ids and depths as EXR, one channel per sample), with the
# ids of a 40x30 block of pixels set to triangle 0, as a renderer with a bug might write them.
"$rvr" render gen:soup -r raster:tiled --size 160x120 --spp 4 --out "$out/image.png" \
  --id-out "$out/ids.exr" --depth-out "$out/depth.exr" >/dev/null
oiiotool "$out/ids.exr" --fill:color=0,0,0,0 40x30+60+45 -d uint32 -o "$out/ids_spoiled.exr"
"$rvr" compare gen:soup --size 160x120 --spp 4 --image "$out/image.png" \
  --id-image "$out/ids_spoiled.exr" --depth-image "$out/depth.exr" --out "$out/external" |
  tail -n 1
draw external

# A renderer of another origin: gl:llvmpipe, Mesa's OpenGL, where the build has gl/.
if "$rvr" --help | grep -c 'gl:llvmpipe' >/dev/null; then  # -c reads all: no SIGPIPE
  "$rvr" render gen:soup --renderer gl:llvmpipe --size 160x120 --spp 4 --out "$out/gl.png" \
    --id-out "$out/gl_ids.exr" --depth-out "$out/gl_depth.exr" >/dev/null
  "$rvr" compare gen:soup --size 160x120 --spp 4 --image "$out/gl.png" \
    --id-image "$out/gl_ids.exr" --depth-image "$out/gl_depth.exr" --out "$out/gl_llvmpipe" |
    tail -n 1
  draw gl_llvmpipe
else
  echo "gl:llvmpipe not built: docs/equivalence/gl_llvmpipe.png left as it is" >&2
fi
