# SPDX-License-Identifier: Apache-2.0
# raster/: triangles-then-pixels. Depends on common/ only.
#   the teaching core: clip, setup, the z-buffer, fragment.h and unsnapped (interpolation),
#     traverse_{full,bbox,scanline}, spans.h, lines and the wireframe, serial_renderer
#     (raster:full, bbox, scanline)
#   tiled/: raster:tiled, the fast path: SIMD vertex stage, bins, tile rasterizer, batched
#     shading. Nothing in the teaching core includes it.
add_library(rvr_raster
  clip.cpp
  lines.cpp
  pipeline.cpp
  render_targets.cpp
  register.cpp
  serial_renderer.cpp
  setup.cpp
  traverse_bbox.cpp
  traverse_full.cpp
  traverse_scanline.cpp
  unsnapped.cpp
  wireframe.cpp
  tiled/bins.cpp
  tiled/tiled_renderer.cpp
  tiled/vertex_stage.cpp
)
target_link_libraries(rvr_raster PUBLIC rvr_common PRIVATE TBB::tbb)
