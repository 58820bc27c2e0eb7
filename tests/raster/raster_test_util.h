// SPDX-License-Identifier: Apache-2.0
#pragma once
// Helpers shared by the raster tests: render a scene with a named variant, compare frames bit
// for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/scene/scene.h"
#include "raster/renderers.h"

namespace rvr::raster::test {

std::unique_ptr<Renderer> make(std::string_view name);  // "full", "bbox", "scanline", "tiled"
inline constexpr const char* kVariants[] = {"full", "bbox", "scanline", "tiled"};

Frame render(std::string_view variant, const Scene& scene, const RenderSettings& settings,
             Stats* stats = nullptr);

// Exact equality of colour, depth and id (bit patterns, so +inf and -0 count too).
::testing::AssertionResult frames_identical(const Frame& a, const Frame& b);

}  // namespace rvr::raster::test
