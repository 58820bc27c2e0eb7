# SPDX-License-Identifier: Apache-2.0
# app/viz/: `rvr viz`, the teaching views, and the small drawing layer they share (canvas,
# font, colour map, charts); viz_cli.cpp is its command line.
add_library(rvr_viz
  canvas.cpp
  chart.cpp
  clip_view.cpp
  colormap.cpp
  cost_view.cpp
  font.cpp
  grid_view.cpp
  lines_view.cpp
  memory_view.cpp
  mismatch_view.cpp
  order_view.cpp
  theme.cpp
  viz_cli.cpp
)
target_link_libraries(rvr_viz PUBLIC rvr_app_cli rvr_app_commands rvr_common rvr_raster rvr_raycast
  PRIVATE nlohmann_json::nlohmann_json Freetype::Freetype)
target_compile_definitions(rvr_viz PRIVATE RVR_FONT="${RVR_FONT}")
rvr_declare_room(app/viz rvr_viz USES app/cli app/commands)
