# SPDX-License-Identifier: Apache-2.0
# Across the loop orders: raster:tiled against the ray casters, through the full registry;
# with gl/, gl:llvmpipe against raster:tiled too (its mismatches named by pipeline_ties.h).
rvr_add_test(rvr_equivalence_tests
  SOURCES test_loop_orders.cpp test_frame_reuse.cpp test_phases.cpp test_views.cpp
    test_default_limits.cpp ../common/temp_files.cpp
    equivalence_cases.cpp pipeline_ties.cpp test_pipeline_ties.cpp
  LIBS rvr_app rvr_common
  SLOW Scenes/Equivalence.*
  THREADED FrameReuse.* LoopOrders.* DefaultLimits.*)
if(RVR_WITH_GL)
  target_compile_definitions(rvr_equivalence_tests PRIVATE RVR_WITH_GL=1)
endif()
