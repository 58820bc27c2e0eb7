// The one idea, tested: the same scene, camera and samples through both loop orders give the
// same triangle at every sample, except ties. raster:tiled (triangles, then samples; snapped
// to 1/256 pixel) against raycast:embree (samples, then triangles; robust mode): ids may
// differ only within 1/128 pixel of an edge, where the snap moves an edge, and such samples
// stay under 0.5% of the covered ones. Each case prints its figures; the worst is reported.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/renderers.h"
#include "common/compare.h"
#include "common/scene_loader.h"

namespace rvr {
namespace {

struct Worst {
  double fraction = 0.0;  // of covered samples, id mismatches (all of them)
  std::string where;
} worst;

void expect_loop_orders_agree(const std::string& source, int spp,
                              const std::string& caster = "raycast:embree") {
  SCOPED_TRACE(source + " spp " + std::to_string(spp) + " vs " + caster);
  const RendererRegistry registry = all_renderers();
  if (!registry.contains(caster)) GTEST_SKIP() << caster << " not registered";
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
  ASSERT_GT(c.covered, 0u) << "the view shows nothing";
  const double fraction = double(c.id_mismatches) / double(c.covered);
  std::printf("[ figures  ] %-15s %-34s spp %2d: covered %7llu, id mismatches %5llu (%.4f%%), "
              "off-edge %llu\n",
              caster.c_str(), source.c_str(), spp, (unsigned long long)c.covered,
              (unsigned long long)c.id_mismatches, 100.0 * fraction,
              (unsigned long long)c.id_mismatches_off_edge);
  if (fraction >= worst.fraction)
    worst = {fraction, source + " spp " + std::to_string(spp) + " vs " + caster};
  EXPECT_EQ(c.id_mismatches_off_edge, 0u)
      << "samples farther than 1/128 pixel from any edge see different triangles";
  EXPECT_LT(fraction, 0.005) << "edge ties above 0.5% of covered samples";
}

TEST(LoopOrders, RasterTiledAgreesWithEmbreeOnEveryBuiltInScene) {
  for (const char* source : {"gen:sphere?tris=20000", "gen:soup?tris=1000&seed=1",
                             "gen:terrain?tris=20000&seed=1", "gen:stack?layers=4",
                             "gen:plane?tris=20000"})
    for (int spp : {1, 4}) expect_loop_orders_agree(source, spp);
}

TEST(LoopOrders, RasterTiledAgreesWithTheGridOnEveryBuiltInScene) {
  for (const char* source : {"gen:sphere?tris=20000", "gen:soup?tris=1000&seed=1",
                             "gen:terrain?tris=20000&seed=1", "gen:stack?layers=4",
                             "gen:plane?tris=20000"})
    expect_loop_orders_agree(source, 1, "raycast:grid");
}

TEST(LoopOrders, RasterTiledAgreesWithEmbreeOnTheBunny) {
  const std::string bunny = "/usr/share/glmark2/models/bunny.obj";
  if (!std::ifstream(bunny)) GTEST_SKIP() << bunny << " missing (apt-get install glmark2-data)";
  expect_loop_orders_agree(bunny, 1);
  expect_loop_orders_agree(bunny, 4);
  expect_loop_orders_agree(bunny, 1, "raycast:grid");
}

TEST(LoopOrders, ZWorstFigure) {
  std::printf("[ figures  ] worst id mismatch: %.4f%% of covered samples (%s)\n",
              100.0 * worst.fraction, worst.where.c_str());
  RecordProperty("worst_mismatch_percent", std::to_string(100.0 * worst.fraction));
}

}  // namespace
}  // namespace rvr
