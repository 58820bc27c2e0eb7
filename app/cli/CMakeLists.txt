# app/cli/: what every subcommand's command line shares: values parsed from text and their checks, the render
# settings' options, the renderers by name, the exit codes, the progress line.
add_library(rvr_app_cli
  arguments.cpp
  exit_codes.cpp
  progress_line.cpp
  render_progress_display.cpp
  renderers.cpp
  settings_options.cpp
  subcommand.cpp
  value_checks.cpp
)
target_link_libraries(rvr_app_cli PUBLIC rvr_common rvr_raycast rvr_raster CLI11::CLI11)
if(RVR_WITH_GL)
  target_link_libraries(rvr_app_cli PUBLIC rvr_gl)
  target_compile_definitions(rvr_app_cli PRIVATE RVR_WITH_GL=1)
endif()
rvr_declare_room(app/cli rvr_app_cli)
