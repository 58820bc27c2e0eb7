# SPDX-License-Identifier: Apache-2.0
# The rvr command end to end: exit codes, messages, files written.
rvr_add_test(rvr_app_tests
  SOURCES test_cli.cpp test_error_cases.cpp test_external_image.cpp test_memory_budget.cpp test_memory_estimates.cpp test_shading_on_images.cpp test_bench.cpp test_crossover.cpp test_perf_report.cpp test_report_python.cpp test_progress.cpp test_install.cpp test_version.cpp test_json_schemas.cpp test_render_repeated.cpp test_repetitions.cpp test_interleave.cpp test_machine_info.cpp ../common/temp_files.cpp ../common/small_filesystem.cpp ../common/run_rvr.cpp
  LIBS rvr_app
  # Each of these runs the rvr binary many times: end to end, too slow for the inner loop.
  SLOW
    Cli.* ErrorCases.* ProgressOnTheCommandLine.* CompareImage.* PerfReport.* ReportPython.*
    JsonSchemas.* Install.* MemoryEstimates.*
    BenchRun.* BenchList.* BenchOne.* BenchMerge.RefusesOtherMachinesAndRepeatSettingsUnlessAllowedMixed)
target_compile_definitions(rvr_app_tests PRIVATE RVR_BINARY="$<TARGET_FILE:rvr>"
                           RVR_PROJECT_VERSION="${PROJECT_VERSION}"
                           RVR_CMAKE_COMMAND="${CMAKE_COMMAND}" RVR_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(rvr_app_tests rvr)
