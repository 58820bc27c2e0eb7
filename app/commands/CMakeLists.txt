# SPDX-License-Identifier: Apache-2.0
# app/commands/: `rvr render`, `rvr compare` and `rvr info`, each a library function (so tests
# drive it without a shell) and a command line of its own, and what they share: rendering N
# times, loading within the memory budget, the compare report.
add_library(rvr_app_commands
  compare.cpp
  compare_cli.cpp
  compare_report.cpp
  info.cpp
  info_cli.cpp
  log_lines.cpp
  number_text.cpp
  render.cpp
  render_cli.cpp
  render_json.cpp
  render_repeated.cpp
  scene_within_budget.cpp
)
target_link_libraries(rvr_app_commands PUBLIC rvr_app_cli nlohmann_json::nlohmann_json)
rvr_declare_room(app/commands rvr_app_commands USES app/cli)
