#include "raycast/settings_check.h"

#include <algorithm>

#include "common/error.h"
#include "common/frame.h"

namespace rvr::raycast {

namespace {
std::string join(std::initializer_list<std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out.empty() ? "(none)" : out;
}
}  // namespace

void check_settings(const RenderSettings& settings, std::string_view renderer,
                    std::initializer_list<std::string_view> known_options) {
  check_render_settings(settings);  // size, spp, threads
  for (const auto& [key, value] : settings.options) {
    if (std::find(known_options.begin(), known_options.end(), key) == known_options.end())
      throw_input_error(std::string(renderer) + ": unknown option '" + key + "' (=" + value +
                        "); valid options: " + join(known_options));
  }
  if (settings.wireframe != LineAlgorithm::None)
    throw_input_error(std::string(renderer) +
                      ": wireframe drawing is a raster option; ray casters do not draw lines");
}

std::string option_choice(const RenderSettings& settings, std::string_view renderer,
                          std::string_view key, std::string_view fallback,
                          std::initializer_list<std::string_view> allowed) {
  const auto it = settings.options.find(key);
  if (it == settings.options.end()) return std::string(fallback);
  if (std::find(allowed.begin(), allowed.end(), it->second) == allowed.end())
    throw_input_error(std::string(renderer) + ": option " + std::string(key) + "='" + it->second +
                      "' is not valid; choose one of: " + join(allowed));
  return it->second;
}

}  // namespace rvr::raycast
