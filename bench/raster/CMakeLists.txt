# raster benchmarks: variants on the bunny and a 1M-triangle sphere, the fill-rate sweep, and
# the streaming memory check (peak RSS of `rvr render --stream` child processes).
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE rvr_raster rvr_common benchmark::benchmark)
target_compile_definitions(bench_raster PRIVATE RVR_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Mesa's llvmpipe through OSMesa on the same scenes and camera, for raster:tiled's frame-time
# ratio (compare_llvmpipe.sh). Built only where libosmesa6-dev is installed.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND AND EXISTS "${OSMESA_INCLUDEDIR}/GL/gl.h" AND EXISTS "${OSMESA_INCLUDEDIR}/GL/glext.h")
  add_executable(bench_llvmpipe bench_llvmpipe.cpp)
  target_link_libraries(bench_llvmpipe PRIVATE rvr_raster rvr_common benchmark::benchmark PkgConfig::OSMESA)
else()
  message(STATUS "bench_llvmpipe: OSMesa (libosmesa6-dev) or GL/gl.h, GL/glext.h not found; not built")
endif()
