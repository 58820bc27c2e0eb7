#pragma once
// The `rvr` subcommands as library functions, so tests drive them without a shell: one file
// each (render.cpp, info.cpp, compare.cpp). main.cpp only parses the command line into these
// structs (app/arguments.h). Bad input throws InputError. Exit codes (DESIGN.md): 0 success,
// 1 bad input, 2 a misused command line, 3 a comparison that failed its thresholds.
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "app/progress_line.h"
#include "common/compare/verdict.h"
#include "common/render/renderer.h"
#include "common/scene/load_warnings.h"

namespace rvr {

struct RenderCommand {
  std::string scene;
  std::string renderer = "raycast:embree";
  RenderSettings settings;
  bool shading_given = false;  // else the scene file's shading mode
  std::string out = "out/render.png";
  std::string depth_out;  // optional: raw depth per sample as EXR, or grey if not .exr
  std::string id_out;     // optional: raw ids per sample as EXR, or colours if not .exr
  std::string stats_out;  // optional: Stats as JSON
  int repeat = 1;
  bool stream = false;
  LoadOptions load;                            // --strict
  ProgressMode progress = ProgressMode::Auto;  // on stderr (app/render_progress_display.h)
};
int run_render(const RenderCommand& command, std::ostream& log);

struct InfoCommand {
  std::string scene;
  RenderSettings settings;
  bool json = false;  // the view contract as JSON instead of the text summary
  LoadOptions load;
};
int run_info(const InfoCommand& command, std::ostream& log);
// What another renderer needs to draw the scene's view at the settings' size and spp: the
// camera, its matrices (row-major), the viewport, the sample patterns, the shading
// contract's constants and the image encodings `rvr compare --image` reads.
nlohmann::json view_contract_json(const Scene& scene, const RenderSettings& settings);

struct CompareCommand {
  std::string scene;
  std::vector<std::string> renderers;  // empty: the fastest ray caster and rasterizer we have
  RenderSettings settings;
  bool shading_given = false;
  std::string out_dir = "out";
  Thresholds thresholds;  // each renderer against the first
  // An image rendered elsewhere, checked against one reference renderer instead of rendering
  // several; its ids and depths when given (encodings: common/image/image_file.h write_id_exr).
  std::string image, id_image, depth_image;
  LoadOptions load;
  ProgressMode progress = ProgressMode::Auto;  // each renderer's, on stderr
};
// The reference `rvr compare --image` checks against when --renderers names none.
inline constexpr const char* kDefaultReference = "raycast:embree";
inline constexpr int kExitComparisonFailed = 3;
// Returns 0 when every comparison passes or warns, kExitComparisonFailed when one fails.
int run_compare(const CompareCommand& command, std::ostream& log);

}  // namespace rvr
