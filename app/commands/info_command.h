// SPDX-License-Identifier: Apache-2.0
#pragma once
// `rvr info` as a library function, so tests drive it without a shell (info.cpp); its command
// line is info_cli.h. Bad input throws InputError.
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "common/render/renderer.h"
#include "common/scene/load_warnings.h"

namespace rvr {

struct InfoCommand {
  std::string scene;
  RenderSettings settings;
  bool json = false;  // the view contract as JSON instead of the text summary
  LoadOptions load;
};
// Returns kExitSuccess (app/cli/exit_codes.h).
int run_info(const InfoCommand& command, std::ostream& log);
// What another renderer needs to draw the scene's view at the settings' size and spp: the
// camera, its matrices (row-major), the viewport, the sample patterns, the shading
// contract's constants and the image encodings `rvr compare --image` reads.
nlohmann::json view_contract_json(const Scene& scene, const RenderSettings& settings);

}  // namespace rvr
