# SPDX-License-Identifier: Apache-2.0
# app/cli/: what every subcommand's command line shares: values parsed from text and their checks, the render
# settings' options, the renderers by name, the exit codes, the progress line.
add_library(rvr_app_cli
  arguments.cpp
  exit_codes.cpp
  json_document.cpp
  progress_line.cpp
  render_progress_display.cpp
  renderers.cpp
  settings_options.cpp
  subcommand.cpp
  version.cpp
  value_checks.cpp
)
target_link_libraries(rvr_app_cli PUBLIC rvr_common rvr_raycast rvr_raster CLI11::CLI11)
if(RVR_WITH_GL)
  target_link_libraries(rvr_app_cli PUBLIC rvr_gl)
  target_compile_definitions(rvr_app_cli PRIVATE RVR_WITH_GL=1)
endif()
rvr_declare_room(app/cli rvr_app_cli)

# version.cpp's header names this build (cmake/build_version.cmake): written now, so that the
# tools that read compile_commands.json find it, and again at every build, so that the git
# describe follows commits and edits.
find_package(Git QUIET)
set(_version_header "${CMAKE_CURRENT_BINARY_DIR}/generated/rvr_build_version.h")
set(_version_script
  "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DVERSION=${PROJECT_VERSION}"
  "-DGIT_EXECUTABLE=${GIT_EXECUTABLE}" "-DOUTPUT=${_version_header}"
  -P "${PROJECT_SOURCE_DIR}/cmake/build_version.cmake")
execute_process(COMMAND ${_version_script} COMMAND_ERROR_IS_FATAL ANY)
add_custom_target(rvr_build_version COMMAND ${_version_script} BYPRODUCTS "${_version_header}"
                  COMMENT "Naming this build (git describe)" VERBATIM)
add_dependencies(rvr_app_cli rvr_build_version)
target_include_directories(rvr_app_cli PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
