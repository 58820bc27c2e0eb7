#pragma once
// `rvr viz`: the teaching views, each a library function that writes pictures (the CLI in
// app/viz/viz_cli.cpp only parses into these structs). Bad input throws InputError.
//   cost    the work per pixel as a heat map           (cost_view.cpp)
//   lines   naive, DDA and Bresenham on a star          (lines_view.cpp)
//   order   the two loop orders filling the image       (order_view.cpp)
//   memory  both renderers' memory beside the lecture's (memory_view.cpp)
//   clip    triangles cut by the near plane             (clip_view.cpp)
//   grid    one ray's march through the uniform grid    (grid_view.cpp)
#include <iosfwd>
#include <string>

#include "common/renderer.h"

namespace rvr::viz {

struct CostCommand {
  std::string scene;
  std::string renderer = "raster:bbox";
  RenderSettings settings;  // collect_cost and cost_measure are set from here
  std::string out = "out/cost.png";
};
// The picture's size for a frame of width x height.
int cost_view_width(int width);
int cost_view_height(int height);
int run_cost(const CostCommand& command, std::ostream& log);

struct LinesCommand {
  std::string out = "out/lines.png";
  int radius = 12;  // the star's lines reach this far from the centre, in pixels
  int zoom = 10;    // canvas pixels per line pixel
};
int run_lines(const LinesCommand& command, std::ostream& log);

}  // namespace rvr::viz
