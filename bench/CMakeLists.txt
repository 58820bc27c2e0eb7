# SPDX-License-Identifier: Apache-2.0
# Google Benchmark suites (run with --benchmark_format=json for the report generator).
# Not run by CTest: timing is never a pass/fail test.
add_subdirectory(raycast)
add_subdirectory(raster)
