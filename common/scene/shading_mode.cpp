// SPDX-License-Identifier: Apache-2.0
#include "common/scene/shading_mode.h"

#include <array>
#include <utility>

namespace rvr {

namespace {
constexpr std::array<std::pair<ShadingMode, std::string_view>, 7> kModeNames{{
    {ShadingMode::Flat, "flat"},
    {ShadingMode::Gouraud, "gouraud"},
    {ShadingMode::Phong, "phong"},
    {ShadingMode::Normal, "normal"},
    {ShadingMode::Depth, "depth"},
    {ShadingMode::TriangleId, "id"},
    {ShadingMode::Barycentric, "barycentric"},
}};
}  // namespace

std::string_view to_string(ShadingMode mode) {
  for (const auto& [m, name] : kModeNames)
    if (m == mode) return name;
  return "?";
}

std::optional<ShadingMode> parse_shading_mode(std::string_view name) {
  for (const auto& [m, n] : kModeNames)
    if (n == name) return m;
  return std::nullopt;
}

std::string shading_mode_names() {
  std::string out;
  for (const auto& [m, name] : kModeNames) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace rvr
