# SPDX-License-Identifier: Apache-2.0
# raster/ tests: the pipeline's pieces (fixed point, clipping, fill rule, lines) and the four
# variants against each other.
rvr_add_test(rvr_raster_tests
  SOURCES test_lines.cpp test_setup.cpp test_simd.cpp test_variants.cpp raster_test_util.cpp
  LIBS rvr_raster rvr_common
  THREADED RasterTiled.* RasterStreaming.*)
