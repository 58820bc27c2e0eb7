# SPDX-License-Identifier: Apache-2.0
# app/: the `rvr` command, in rooms, each a library that uses only the rooms above it here:
#   cli/       the command line every subcommand shares: values, settings, exit codes, progress
#   commands/  render, compare and info: each one's logic and its command line
#   bench/     the performance sweep: bench, bench-one and report
#   viz/       the teaching views and their drawing layer
# main.cpp only dispatches to the subcommands; rvr_app is every room, for it and the tests.
add_subdirectory(cli)
add_subdirectory(commands)
add_subdirectory(bench)
add_subdirectory(viz)

add_library(rvr_app INTERFACE)
target_link_libraries(rvr_app INTERFACE rvr_app_cli rvr_app_commands rvr_app_bench rvr_viz)

add_executable(rvr main.cpp)
target_link_libraries(rvr PRIVATE rvr_app)
set_target_properties(rvr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
