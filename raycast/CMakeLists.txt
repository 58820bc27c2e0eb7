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
  embree/pixel_order.cpp
)
# Embree stays private: only raycast/embree/embree_scene.h names its types, and the benchmarks
# that include it link embree themselves.
target_link_libraries(rvr_raycast PUBLIC rvr_common PRIVATE embree TBB::tbb)
