# SPDX-License-Identifier: Apache-2.0
# raster benchmarks: variants on the bunny and a 1M-triangle sphere, the fill-rate sweep, and
# the streaming memory check (peak RSS of `rvr render --stream` child processes).
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE rvr_raster rvr_common benchmark::benchmark)
target_compile_definitions(bench_raster PRIVATE RVR_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Mesa's llvmpipe through gl:llvmpipe (gl/) on the same scenes and camera, for raster:tiled's
# frame-time ratio (compare_llvmpipe.sh). Built with gl/, where OSMesa is found.
if(RVR_WITH_GL)
  add_executable(bench_llvmpipe bench_llvmpipe.cpp)
  target_link_libraries(bench_llvmpipe PRIVATE rvr_gl rvr_raster rvr_common benchmark::benchmark)
endif()
