// SPDX-License-Identifier: Apache-2.0
#include "raycast/settings_check.h"

#include "common/frame/frame.h"
#include "common/util/error.h"

namespace rvr::raycast {

OptionValues check_settings(const RenderSettings& settings, const Renderer& renderer) {
  check_render_settings(settings);  // size, spp, threads
  OptionValues values = renderer.options().parse(settings.options, renderer.name());
  if (settings.wireframe != LineAlgorithm::None)
    throw_input_error(std::string(renderer.name()) +
                      ": wireframe drawing is a raster option; ray casters do not draw lines");
  return values;
}

}  // namespace rvr::raycast
