# raycast/: pixels-then-triangles. Depends on common/ only.
add_library(rvr_raycast
  register.cpp
)
target_link_libraries(rvr_raycast PUBLIC rvr_common PRIVATE embree TBB::tbb)
