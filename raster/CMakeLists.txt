# raster/: triangles-then-pixels. Depends on common/ only.
add_library(rvr_raster
  clip.cpp
  lines.cpp
  pipeline.cpp
  render_targets.cpp
  register.cpp
  serial_renderer.cpp
  setup.cpp
  tiled_renderer.cpp
  traverse_bbox.cpp
  traverse_full.cpp
  traverse_scanline.cpp
  wireframe.cpp
)
target_link_libraries(rvr_raster PUBLIC rvr_common PRIVATE TBB::tbb)
