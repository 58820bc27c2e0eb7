# gl:llvmpipe: its contracts (modes, samples, refusals, fill rule) and its equivalence with
# raster:tiled. Built with gl/, where OSMesa is found.
rvr_add_test(rvr_gl_tests
  SOURCES test_gl_renderer.cpp test_gl_equivalence.cpp
  LIBS rvr_gl rvr_app rvr_common)
target_include_directories(rvr_gl_tests PRIVATE ${PROJECT_SOURCE_DIR})
