// SPDX-License-Identifier: Apache-2.0
#pragma once
// The shading modes a scene file or the command line chooses, by name; what each one computes
// is common/shading/shading.h's.
#include <optional>
#include <string>
#include <string_view>

namespace rvr {

enum class ShadingMode { Flat, Gouraud, Phong, Normal, Depth, TriangleId, Barycentric };

std::string_view to_string(ShadingMode mode);
std::optional<ShadingMode> parse_shading_mode(std::string_view name);
std::string shading_mode_names();  // "flat, gouraud, ..." for help and error texts

}  // namespace rvr
