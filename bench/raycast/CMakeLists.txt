# SPDX-License-Identifier: Apache-2.0
# Ray casting benchmarks: Mrays/s of brute / grid / embree, packets vs streams vs
# single rays, the bare intersect-only loop, BVH and grid build times.
add_executable(bench_raycast bench_raycast.cpp)
target_link_libraries(bench_raycast PRIVATE rvr_raycast rvr_common embree benchmark::benchmark)
