# SPDX-License-Identifier: Apache-2.0
# gl:llvmpipe: its own contracts (modes, samples, refusals, fill rule). Its equivalence with
# raster:tiled is a row of the equivalence suite (tests/equivalence/equivalence_cases.h).
# Built with gl/, where OSMesa is found.
rvr_add_test(rvr_gl_tests
  SOURCES test_app_frame.cpp test_gl_renderer.cpp
  LIBS rvr_gl rvr_app rvr_common
  LABELS gl)
target_include_directories(rvr_gl_tests PRIVATE ${PROJECT_SOURCE_DIR})
