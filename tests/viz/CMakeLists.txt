# SPDX-License-Identifier: Apache-2.0
# app/viz/ tests: the drawing layer (font, colour map, canvas), the per-pixel cost counts
# the cost view draws, every view's layout and SVG, and the `rvr viz` views end to end.
find_package(EXPAT REQUIRED)  # libexpat1-dev: test_svg.cpp reads the SVG back
rvr_add_test(rvr_viz_tests
  SOURCES test_drawing.cpp test_cost_counts.cpp test_layout.cpp test_svg.cpp test_view_figures.cpp
          test_viz_cli.cpp
          ../common/temp_files.cpp ../common/run_rvr.cpp
  LIBS rvr_viz EXPAT::EXPAT
  SLOW VizCli.* Themes/EveryView.* Svg.TheMemoryChart*  # each runs the rvr binary
  THREADED CostCounts.*)
target_compile_definitions(rvr_viz_tests PRIVATE RVR_BINARY="$<TARGET_FILE:rvr>")
add_dependencies(rvr_viz_tests rvr)
