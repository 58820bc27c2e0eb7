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
  child_process.cpp
  crossover.cpp
  measure.cpp
  perf_report.cpp
  sweep.cpp
)
# Where `rvr bench` finds its default sweep file and `rvr report` its plotting script: the
# installed share/rvr/bench (relative to the install prefix, which may move), else the source
# tree's bench/.
target_compile_definitions(rvr_app_bench PRIVATE RVR_BENCH_DIR="${PROJECT_SOURCE_DIR}/bench"
                           RVR_INSTALLED_BENCH_DIR="${RVR_INSTALLED_DATA_DIR}/bench")
target_link_libraries(rvr_app_bench PUBLIC rvr_app_cli nlohmann_json::nlohmann_json)
rvr_declare_room(app/bench rvr_app_bench USES app/cli)
