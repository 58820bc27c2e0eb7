// SPDX-License-Identifier: Apache-2.0
#pragma once
// `rvr render` as a library function, so tests drive it without a shell (render.cpp); its
// command line is render_cli.h. Bad input throws InputError.
#include <iosfwd>
#include <string>

#include "app/cli/progress_line.h"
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
  int warmup = 0;  // frames rendered before the timed ones, in no figure
  bool stream = false;
  LoadOptions load;                            // --strict
  ProgressMode progress = ProgressMode::Auto;  // on stderr (app/cli/render_progress_display.h)
};
// Returns kExitSuccess (app/cli/exit_codes.h).
int run_render(const RenderCommand& command, std::ostream& log);

}  // namespace rvr
