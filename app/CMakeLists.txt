# app/: the `rvr` command. The logic is in rvr_app (linked by tests); main.cpp only parses.
add_library(rvr_app
  arguments.cpp
  bench_command.cpp
  bench_progress.cpp
  bench_results.cpp
  child_process.cpp
  compare.cpp
  crossover.cpp
  info.cpp
  perf_report_command.cpp
  progress_line.cpp
  render.cpp
  render_progress_display.cpp
  renderers.cpp
  report.cpp
  shared.cpp
  sweep.cpp
)
# Where `rvr bench` finds its default sweep file and `rvr report` its plotting script.
target_compile_definitions(rvr_app PRIVATE RVR_BENCH_DIR="${PROJECT_SOURCE_DIR}/bench")
target_link_libraries(rvr_app PUBLIC rvr_common rvr_raycast rvr_raster PRIVATE nlohmann_json::nlohmann_json)
if(RVR_WITH_GL)
  target_link_libraries(rvr_app PUBLIC rvr_gl)
  target_compile_definitions(rvr_app PRIVATE RVR_WITH_GL=1)
endif()

add_subdirectory(viz)

add_executable(rvr main.cpp bench_cli.cpp viz/viz_cli.cpp)
target_link_libraries(rvr PRIVATE rvr_app rvr_viz CLI11::CLI11)
set_target_properties(rvr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
