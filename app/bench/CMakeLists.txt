# SPDX-License-Identifier: Apache-2.0
# app/bench/: the performance sweep: `rvr bench` (every configuration of bench/sweep.json, each
# in a child process), `rvr bench-one` (one of them) and `rvr report` (the results merged, and
# the report written by bench/report/make_report.py).
add_library(rvr_app_bench
  bench_cli.cpp
  bench_command.cpp
  bench_config.cpp
  bench_progress.cpp
  bench_results.cpp
  build_info.cpp
  child_process.cpp
  crossover.cpp
  interleave.cpp
  machine_info.cpp
  measure.cpp
  noise.cpp
  perf_report.cpp
  repetitions.cpp
  samples_csv.cpp
  sweep.cpp
)
# Where `rvr bench` finds its default sweep file and `rvr report` its plotting script: the
# installed share/rvr/bench (relative to the install prefix, which may move), else the source
# tree's bench/.
target_compile_definitions(rvr_app_bench PRIVATE RVR_BENCH_DIR="${PROJECT_SOURCE_DIR}/bench"
                           RVR_INSTALLED_BENCH_DIR="${RVR_INSTALLED_DATA_DIR}/bench")
target_link_libraries(rvr_app_bench PUBLIC rvr_app_cli nlohmann_json::nlohmann_json
  PRIVATE embree TBB::tbb OpenImageIO::OpenImageIO)  # their version macros (build_info.cpp)

# The build as the results' context describes it (build_info.h): the compiler and the flags
# every source is compiled with (the tree's git describe is app/cli/version.h's).
get_directory_property(_options DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _type)
list(JOIN _options " " _options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_type}} ${_options}" RVR_BUILD_FLAGS)
set(RVR_BUILD_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
configure_file(build_values.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/bench/build_values.h
               @ONLY)
target_include_directories(rvr_app_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
rvr_declare_room(app/bench rvr_app_bench USES app/cli)
