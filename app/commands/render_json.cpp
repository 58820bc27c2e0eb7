// SPDX-License-Identifier: Apache-2.0
#include "app/commands/render_json.h"

#include <string>

#include "common/shading/shading.h"

namespace rvr {

nlohmann::json settings_json(const RenderSettings& s) {
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [k, v] : s.options) options[k] = v;
  return {{"width", s.width},
          {"height", s.height},
          {"spp", s.spp},
          {"shading", std::string(to_string(s.shading))},
          {"threads", s.threads},
          {"shadows", s.shadows},
          {"cull_backfaces", s.cull_backfaces},
          {"deferred", s.deferred},
          {"options", options}};
}

nlohmann::json phases_json(const std::array<double, kPhaseCount>& seconds) {
  nlohmann::json phases = nlohmann::json::object();
  for (int p = 0; p < kPhaseCount; ++p) phases[std::string(to_string(Phase(p)))] = seconds[p];
  return phases;
}

}  // namespace rvr
