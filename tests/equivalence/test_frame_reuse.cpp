// SPDX-License-Identifier: Apache-2.0
// Renderer::render_into reuses a frame's buffers: whatever the frame held before (another
// scene, another size, other settings), every registered renderer draws the image that a
// fresh render() gives, to the bit.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "app/cli/renderers.h"
#include "common/scene/scene_loader.h"

namespace rvr {
namespace {

template <class T, class A>
bool same_bytes(const std::vector<T, A>& a, const std::vector<T, A>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

RenderSettings settings_of(int width, int height, int spp, ShadingMode shading) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  s.shading = shading;
  s.threads = 2;
  return s;
}

TEST(FrameReuse, EveryRendererDrawsTheFreshImageIntoAUsedFrame) {
  const RendererRegistry registry = all_renderers();
  const Scene sphere = load_scene("gen:sphere?tris=2000");
  const Scene terrain = load_scene("gen:terrain?tris=2000&seed=3");
  for (const std::string& name : registry.names()) {
    SCOPED_TRACE(name);
    const auto renderer = registry.create(name);
    // raster:full tests every sample for every triangle: keep its images small.
    const int w = name == "raster:full" ? 40 : 96, h = name == "raster:full" ? 30 : 64;
    Stats stats;
    const Frame fresh = renderer->render(terrain, settings_of(w, h, 1, ShadingMode::Phong), stats);
    // Used first for a larger frame at 4 spp of another scene, then for a smaller one.
    Frame used;
    renderer->render_into(sphere, settings_of(w + 13, h + 7, 4, ShadingMode::Normal), stats, used);
    renderer->render_into(terrain, settings_of(w, h, 1, ShadingMode::Phong), stats, used);
    EXPECT_EQ(used.width, w);
    EXPECT_EQ(used.height, h);
    EXPECT_EQ(used.spp, 1);
    EXPECT_TRUE(same_bytes(used.color, fresh.color));
    EXPECT_TRUE(same_bytes(used.depth, fresh.depth));
    EXPECT_TRUE(same_bytes(used.triangle, fresh.triangle));
    // And again at the same size, over its own last image.
    renderer->render_into(sphere, settings_of(w, h, 1, ShadingMode::Phong), stats, used);
    const Frame sphere_fresh =
        renderer->render(sphere, settings_of(w, h, 1, ShadingMode::Phong), stats);
    EXPECT_TRUE(same_bytes(used.color, sphere_fresh.color));
    EXPECT_TRUE(same_bytes(used.triangle, sphere_fresh.triangle));
    // And a scene with nothing in it over that image: every sample must be written back to
    // the background, also where a renderer skips work (raycast:embree's tiles off the
    // scene's bounds, raster:tiled's tiles without triangles).
    Scene empty = sphere;
    empty.mesh = TriangleMesh{};
    renderer->render_into(empty, settings_of(w, h, 1, ShadingMode::Phong), stats, used);
    const Frame empty_fresh =
        renderer->render(empty, settings_of(w, h, 1, ShadingMode::Phong), stats);
    EXPECT_TRUE(same_bytes(used.color, empty_fresh.color));
    EXPECT_TRUE(same_bytes(used.depth, empty_fresh.depth));
    EXPECT_TRUE(same_bytes(used.triangle, empty_fresh.triangle));
    for (const uint32_t id : used.triangle) ASSERT_EQ(id, kNoTriangle);
  }
}

}  // namespace
}  // namespace rvr
