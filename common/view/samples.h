// SPDX-License-Identifier: Apache-2.0
#pragma once
// Sample positions inside a pixel: one fixed pattern per sample count, used by every renderer.
// Offsets are multiples of 1/16 pixel, so they are exact in float and in the rasterizer's
// 8-bit sub-pixel fixed point. spp = 1 samples the pixel centre (x + 0.5, y + 0.5).
// 4 and 16 use Direct3D's standard multisample patterns (rotated grid, well-spread 16).
#include <glm/glm.hpp>
#include <span>

namespace rvr {

// The sample counts we define patterns for.
bool is_supported_spp(int spp);  // 1, 4, 16

// Offsets in [0, 1)^2 from the pixel's top-left corner, in 1/16 pixel units (0..15).
std::span<const glm::ivec2> sample_pattern_sixteenths(int spp);

// Sample s of pixel (x, y) in raster space.
inline glm::vec2 sample_position(int x, int y, glm::ivec2 offset_sixteenths) {
  return {float(x) + float(offset_sixteenths.x) / 16.0f,
          float(y) + float(offset_sixteenths.y) / 16.0f};
}

}  // namespace rvr
