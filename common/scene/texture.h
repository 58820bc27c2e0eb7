// SPDX-License-Identifier: Apache-2.0
#pragma once
// Textures for map_Kd: read through OpenImageIO into linear RGB, sampled bilinearly.
#include <glm/glm.hpp>
#include <string>

#include "common/scene/scene.h"

namespace rvr {

// Throws InputError naming the file when it is missing or unreadable.
Texture load_texture(const std::string& path);

// Bilinear lookup with wrap-around; uv (0, 0) is the bottom-left of the image (OBJ).
glm::vec3 sample_bilinear(const Texture& texture, glm::vec2 uv);

}  // namespace rvr
