// SPDX-License-Identifier: Apache-2.0
#pragma once
// `rvr viz`: the teaching views, each a library function that writes pictures (the CLI in
// app/viz/viz_cli.cpp only parses into these structs). Bad input throws InputError.
//   cost    the work per pixel as a heat map           (cost_view.cpp)
//   cost-set  several renderers or measures on one scale (cost_view.cpp)
//   lines   naive, DDA and Bresenham on a star          (lines_view.cpp)
//   order   the two loop orders filling the image       (order_view.cpp)
//   memory  both renderers' memory beside the lecture's (memory_view.cpp)
//   clip    triangles cut by the near plane             (clip_view.cpp)
//   grid    one ray's march through the uniform grid    (grid_view.cpp)
//   mismatch  an `rvr compare` folder's comparison      (mismatch_view.cpp)
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/viz/counted_number.h"
#include "app/viz/view_style.h"
#include "common/render/renderer.h"
#include "common/view/camera.h"
#include "raycast/grid.h"

namespace rvr::viz {

// The colour scale of a cost picture: by default 0 to the largest value (logarithmic: the
// smallest non-zero value to the largest); --range fixes it, so that pictures made apart
// compare; values beyond it take the end colours.
struct CostScaleOptions {
  bool range = false;
  double range_min = 0, range_max = 0;
  bool log = false;
};
// Throws UsageError for a range that is empty, negative, or (logarithmic) below 1.
void check_cost_scale(const CostScaleOptions& scale);

struct CostCommand {
  std::string scene;
  std::string renderer = "raster:bbox";
  RenderSettings settings;  // collect_cost and cost_measure are set from here
  CostScaleOptions scale;
  std::string out = "out/cost.png";
  ViewStyle style;
};
// One panel of a cost set: what one renderer counts, forward or deferred.
struct CostPanel {
  std::string renderer;
  CostMeasure measure = CostMeasure::Default;  // Default: the renderer's first
  bool deferred = false;
};
// "RENDERER[/MEASURE][/deferred]": "raster:tiled/shaded/deferred". Throws UsageError.
CostPanel parse_cost_panel(std::string_view spec);
inline constexpr int kMaxCostPanels = 8;
// Several panels of one scene on one scale with one colour bar, in rows of up to four.
struct CostSetCommand {
  std::string scene;
  std::vector<CostPanel> panels;
  RenderSettings settings;  // the size, samples and threads of every panel
  CostScaleOptions scale;
  std::string out = "out/cost_set.png";
  ViewStyle style;
};
// The picture's size for `panels` frames of width x height, each enlarged `scale` times.
int cost_view_width(int width, int panels = 1, int scale = 1);
int cost_view_height(int height, int panels = 1, int scale = 1);
// The top-left corner of panel i's heat map in that picture.
glm::ivec2 cost_panel_origin(int width, int height, int panel, int scale = 1);
int run_cost(const CostCommand& command, std::ostream& log);  // a set of one panel
int run_cost_set(const CostSetCommand& command, std::ostream& log);

struct LinesCommand {
  std::string out = "out/lines.png";
  int radius = 12;  // the star's lines reach this far from the centre, in pixels
  int zoom = 16;    // canvas pixels per line pixel
  ViewStyle style;
};
// The operations one line costs an algorithm of raster/lines.h, counted as it runs.
OperationCounts count_line_operations(LineAlgorithm algorithm, glm::ivec2 a, glm::ivec2 b);
inline constexpr int kMinLinesRadius = 2, kMaxLinesRadius = 64;
inline constexpr int kMinLinesZoom = 2, kMaxLinesZoom = 32;
int run_lines(const LinesCommand& command, std::ostream& log);

inline constexpr double kMinOrderDelay = 0.02, kMaxOrderDelay = 60.0, kMaxOrderHold = 600.0;
struct OrderCommand {
  std::string scene;
  std::string out = "out/order.gif";  // beside it: out/order_000.png, ... one per frame
  int frames = 24;
  double delay = 1.0;  // seconds each frame is shown, a pace to talk over
  double hold = 5.0;   // seconds the last frame is shown
  int width = 160, height = 120;
  std::string raycaster = "raycast:embree", rasterizer = "raster:tiled";
  ViewStyle style;
};
// Per sample of a rasterizer's frame whose cost counted shaded samples under forward
// shading (the fragments that passed its depth test): the passes after its first, which
// overwrote it. They sum to depth_tests_passed less the samples written.
std::vector<uint32_t> overwrites_per_sample(const Frame& frame);
inline constexpr int kMinOrderFrames = 2, kMaxOrderFrames = 240;
inline constexpr int kMaxOrderSide = 1024;  // an animation's frames are held in memory
// Throws InputError for a frame count or size out of range.
void check_order_command(const OrderCommand& command);
// The PNG of frame i beside the animation: "dir/order.gif" -> "dir/order_007.png".
std::string order_frame_path(const std::string& animation, int frame);
int order_view_width(int width, int scale);
int order_view_height(int height, int scale);
int run_order(const OrderCommand& command, std::ostream& log);

struct MemoryCommand {
  std::string scene;
  int width = 1920, height = 1080, spp = 1;
  bool stream = false;  // add raster:tiled streaming, and a sweep of growing spheres
  std::string out = "out/memory.png";
  std::string rvr = "/proc/self/exe";  // the rvr binary each measured render runs in
  ViewStyle style;                     // its out may end in .svg
};
// The lecture's frame: 64-bit colour and 32-bit depth per sample.
uint64_t lecture_frame_bytes(int width, int height, int spp);
// rvr's Frame (common/frame/frame.h) per sample: colour, depth, triangle id.
uint64_t rvr_frame_bytes(int width, int height, int spp);
int run_memory(const MemoryCommand& command, std::ostream& log);

struct ClipCommand {
  std::string scene;
  int width = 320, height = 240;
  // The near plane's distance, above zero; by default through the middle of the scene's depth.
  std::optional<float> near;
  std::string out = "out/clip.png";
  ViewStyle style;
};
// What near-plane clipping did to a scene's triangles.
struct ClipCounts {
  uint64_t triangles = 0;
  uint64_t crossing = 0;      // cut by the near plane
  uint64_t pieces = 0;        // what the crossing ones became (the fans of their polygons)
  uint64_t in_front = 0;      // wholly between the eye and the near plane (or behind the eye)
  uint64_t outside_view = 0;  // wholly beyond a side of the view: rejected without clipping
};
ClipCounts count_near_clipping(const Scene& scene, const Camera& camera);
int run_clip(const ClipCommand& command, std::ostream& log);

struct GridCommand {
  std::string scene;
  int width = 240, height = 180;
  int pixel_x = -1, pixel_y = -1;  // the ray's pixel; -1: the one whose march is longest
  std::string out = "out/grid.png";
  ViewStyle style;
};
// Throws InputError for a pixel outside the image.
void check_grid_pixel(const GridCommand& command);
// The cells the ray through pixel (x, y) visits, in order, with the grid's resolution.
struct GridMarch {
  glm::ivec3 resolution{1};
  std::vector<glm::ivec3> cells;
  bool hit = false;
};
std::unique_ptr<raycast::UniformGrid> grid_of(
    const Scene& scene);  // raycast:grid's, every triangle
GridMarch march_through_pixel(const raycast::UniformGrid& grid, const Camera& camera, int x, int y);
int run_grid(const GridCommand& command, std::ostream& log);

struct MismatchCommand {
  std::string folder;      // rvr compare's --out: report.json and the images
  std::string comparison;  // "raycast:embree vs raster:tiled"; empty: the first
  std::string out = "out/mismatch.png";
  ViewStyle style;
};
int run_mismatch(const MismatchCommand& command, std::ostream& log);

}  // namespace rvr::viz
