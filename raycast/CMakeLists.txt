# raycast/: pixels-then-triangles. Depends on common/ only.
add_library(rvr_raycast
  brute_renderer.cpp
  cast_frame.cpp
  culling.cpp
  register.cpp
  settings_check.cpp
  shadow_ray.cpp
)
target_link_libraries(rvr_raycast PUBLIC rvr_common PRIVATE embree TBB::tbb)
