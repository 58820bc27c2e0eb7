// SPDX-License-Identifier: Apache-2.0
#include "raster_test_util.h"

namespace rvr::raster::test {

std::unique_ptr<Renderer> make(std::string_view name) {
  if (name == "full") return make_serial_renderer(Traversal::Full);
  if (name == "bbox") return make_serial_renderer(Traversal::BoundingBox);
  if (name == "scanline") return make_serial_renderer(Traversal::Scanline);
  return make_tiled_renderer();
}

Frame render(std::string_view variant, const Scene& scene, const RenderSettings& settings,
             Stats* stats) {
  Stats local;
  return make(variant)->render(scene, settings, stats ? *stats : local);
}

::testing::AssertionResult frames_identical(const Frame& a, const Frame& b) {
  if (a.width != b.width || a.height != b.height || a.spp != b.spp)
    return ::testing::AssertionFailure() << "sizes differ";
  size_t first = a.sample_count(), count = 0;
  for (size_t i = 0; i < a.sample_count(); ++i) {
    const bool same = a.triangle[i] == b.triangle[i] &&
                      std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) == 0 &&
                      std::memcmp(&a.color[i], &b.color[i], sizeof(glm::vec3)) == 0;
    if (!same) {
      if (count == 0) first = i;
      ++count;
    }
  }
  if (count == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << count << " of " << a.sample_count() << " samples differ; first at sample " << first
         << " (pixel " << (first / a.spp) % a.width << "," << (first / a.spp) / a.width << "): ids "
         << a.triangle[first] << " vs " << b.triangle[first] << ", depth " << a.depth[first]
         << " vs " << b.depth[first];
}

}  // namespace rvr::raster::test
