# raster/: triangles-then-pixels. Depends on common/ only.
add_library(rvr_raster
  register.cpp
)
target_link_libraries(rvr_raster PUBLIC rvr_common PRIVATE TBB::tbb)
