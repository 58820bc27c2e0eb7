# SPDX-License-Identifier: Apache-2.0
# raycast/: pixels-then-triangles. Depends on common/ only.
#   brute   every triangle per ray (the teaching path)
#   grid    uniform grid, Amanatides-Woo 3D-DDA
#   embree/ Embree 3 BVH, packets / streams / single rays over 16x16 tiles, or single rays in a
#           shuffled pixel order (the fast path; the teaching paths include nothing from it)
add_library(rvr_raycast
  brute_renderer.cpp
  cast_frame.cpp
  grid.cpp
  grid_renderer.cpp
  register.cpp
  settings_check.cpp
  shadow_ray.cpp
  embree/embree_renderer.cpp
  embree/embree_scene.cpp
  embree/frame_job.cpp
  embree/pixel_order.cpp
  embree/tile_driver.cpp
  embree/trace_modes.cpp
)
# Embree stays private: only the headers of raycast/embree/ name its types, and the benchmarks
# that include them link embree themselves.
target_link_libraries(rvr_raycast PUBLIC rvr_common PRIVATE embree TBB::tbb)
