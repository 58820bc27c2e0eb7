# raster benchmarks: variants on the bunny and a 1M-triangle sphere, the fill-rate sweep, and
# the streaming memory check (peak RSS of `rvr render --stream` child processes).
add_executable(bench_raster bench_raster.cpp)
target_link_libraries(bench_raster PRIVATE rvr_raster rvr_common benchmark::benchmark)
target_compile_definitions(bench_raster PRIVATE RVR_BINARY_DIR="${PROJECT_BINARY_DIR}")
