// SPDX-License-Identifier: Apache-2.0
// The one idea, tested: the same scene, camera and samples through both loop orders give the
// same triangle at every sample, except ties. raster:tiled (triangles, then samples; snapped
// to 1/256 pixel) against raycast:embree (samples, then triangles; robust mode): ids may
// differ only within 1/128 pixel of an edge, where the snap moves an edge, and such samples
// stay under 0.5% of the covered ones. Each case prints its figures; the worst is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/renderers.h"
#include "common/compare/compare.h"
#include "common/scene/scene_loader.h"

namespace rvr {
namespace {

// Renders one case both ways and checks it; returns the mismatch fraction of covered samples.
double expect_loop_orders_agree(const RendererRegistry& registry, const std::string& source,
                                int spp, const std::string& caster) {
  SCOPED_TRACE(source + " spp " + std::to_string(spp) + " vs " + caster);
  const Scene scene = load_scene(source);
  RenderSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.spp = spp;
  settings.shading = ShadingMode::TriangleId;
  settings.threads = 2;
  Stats raster_stats, raycast_stats;
  const Frame raster = registry.create("raster:tiled")->render(scene, settings, raster_stats);
  const Frame raycast = registry.create(caster)->render(scene, settings, raycast_stats);
  const Camera camera = make_camera(scene, settings);
  const FrameComparison c = compare_frames(raster, raycast, scene, camera, 1.0 / 128.0);
  EXPECT_GT(c.covered, 0u) << "the view shows nothing";
  const double fraction = c.covered ? double(c.id_mismatches) / double(c.covered) : 0.0;
  std::printf(
      "[ figures  ] %-15s %-46s spp %2d: covered %7llu, id mismatches %5llu (%.4f%%), "
      "off-edge %llu\n",
      caster.c_str(), source.c_str(), spp, (unsigned long long)c.covered,
      (unsigned long long)c.id_mismatches, 100.0 * fraction,
      (unsigned long long)c.id_mismatches_off_edge);
  EXPECT_EQ(c.id_mismatches_off_edge, 0u)
      << "samples farther than 1/128 pixel from any edge see different triangles: "
      << c.first_unexplained;
  EXPECT_LT(fraction, 0.005) << "edge ties above 0.5% of covered samples";
  return fraction;
}

// One test over every case, so that the worst figure is taken over all of them (CTest runs
// each TEST in its own process).
TEST(LoopOrders, RasterTiledAgreesWithTheRayCastersOnEveryScene) {
  const RendererRegistry registry = all_renderers();
  std::vector<std::string> sources = {"gen:sphere?tris=20000", "gen:soup?tris=1000&seed=1",
                                      "gen:terrain?tris=20000&seed=1", "gen:stack?layers=4",
                                      "gen:plane?tris=20000"};
  for (const char* mesh :
       {"/usr/share/glmark2/models/bunny.obj", RVR_SOURCE_DIR "/scenes/cornell_box.json"}) {
    // The setup script installs the bunny and the Cornell box is ours (scenes/): a missing
    // one is a broken installation or checkout, not a skip.
    EXPECT_TRUE(std::ifstream(mesh).good()) << mesh << " missing: run scripts/setup.sh";
    sources.push_back(mesh);
  }
  double worst = 0.0;
  std::string where;
  for (const std::string& source : sources)
    for (const auto& [caster, spp] : {std::pair<const char*, int>{"raycast:embree", 1},
                                      {"raycast:embree", 4},
                                      {"raycast:grid", 1}}) {
      if (!std::ifstream(source).good() && !source.starts_with("gen:")) continue;
      const double fraction = expect_loop_orders_agree(registry, source, spp, caster);
      if (fraction >= worst) {
        worst = fraction;
        where = source + " spp " + std::to_string(spp) + " vs " + caster;
      }
    }
  std::printf("[ figures  ] worst id mismatch: %.4f%% of covered samples (%s)\n", 100.0 * worst,
              where.c_str());
  RecordProperty("worst_mismatch_percent", std::to_string(100.0 * worst));
}

}  // namespace
}  // namespace rvr
