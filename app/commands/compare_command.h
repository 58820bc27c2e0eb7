// SPDX-License-Identifier: Apache-2.0
#pragma once
// `rvr compare` as a library function, so tests drive it without a shell (compare.cpp); its
// command line is compare_cli.h. Bad input throws InputError.
#include <iosfwd>
#include <string>
#include <vector>

#include "app/cli/progress_line.h"
#include "common/compare/verdict.h"
#include "common/render/renderer.h"
#include "common/scene/load_warnings.h"

namespace rvr {

struct CompareCommand {
  std::string scene;
  std::vector<std::string> renderers;  // empty: the fastest ray caster and rasterizer we have
  RenderSettings settings;
  bool shading_given = false;
  std::string out_dir = "out";
  Thresholds thresholds;  // each renderer against the first
  // A comparison in which no sample of either frame sees a triangle compares nothing, and
  // fails unless this allows it.
  bool allow_empty = false;
  // An image rendered elsewhere, checked against one reference renderer instead of rendering
  // several; its ids and depths when given (encodings: common/frame/frame_files.h write_id_exr).
  std::string image, id_image, depth_image;
  LoadOptions load;
  ProgressMode progress = ProgressMode::Auto;  // each renderer's, on stderr
};
// The reference `rvr compare --image` checks against when --renderers names none.
inline constexpr const char* kDefaultReference = "raycast:embree";
// Returns kExitSuccess when every comparison passes or warns, kExitComparisonFailed when one
// fails (app/cli/exit_codes.h).
int run_compare(const CompareCommand& command, std::ostream& log);

}  // namespace rvr
