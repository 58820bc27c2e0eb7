// SPDX-License-Identifier: Apache-2.0
// Every renderer's memory estimate (Renderer::estimate_memory) against the peak its ledger
// books in a real render, in memory and streamed (where the renderer streams), on every
// generator at three sizes: never below the peak (the budget would let a render through that
// then does not fit), and within kSlack of it (or the renderer's stated bound below), so that
// the budget does not refuse what fits.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/renderers.h"
#include "app/commands/render_repeated.h"
#include "common/scene/generators.h"
#include "common/scene/scene_loader.h"

namespace rvr {
namespace {

// The estimate may exceed the ledger's peak by this share of it.
constexpr double kSlack = 0.10;

// A renderer whose estimate cannot be that close, and why. raycast:embree's BVH is Embree's
// own, of a size that depends on the geometry and that the memory monitor reports only as it
// builds: the estimate takes one figure per triangle above every scene measured (116 to 145
// bytes a triangle, with Embree's copies of the arrays, from 500 to 1M triangles), which is
// up to a third above the smaller and flatter scenes.
struct LooserBound {
  const char* renderer;
  double slack;
};
constexpr LooserBound kLooserBounds[] = {{"raycast:embree", 0.5}};

double slack_of(const std::string& renderer) {
  for (const LooserBound& b : kLooserBounds)
    if (renderer == b.renderer) return b.slack;
  return kSlack;
}

struct Case {
  std::string generator;
  uint64_t triangles;
};

void PrintTo(const Case& c, std::ostream* out) {
  *out << "gen:" << c.generator << "?tris=" << c.triangles;
}

std::vector<Case> cases() {
  std::vector<Case> all;
  // One batch of a stream and of a teaching rasterizer, and more than two (raster/pipeline.h:
  // 65536 triangles); the largest still quick for the brute-force loops at this size.
  for (const GeneratorKind& kind : generator_kinds())
    for (const uint64_t triangles : {500u, 20'000u, 150'000u})
      all.push_back({kind.name, triangles});
  return all;
}

class MemoryEstimates : public ::testing::TestWithParam<Case> {};

TEST_P(MemoryEstimates, AreNeverBelowTheLedgersPeakAndCloseToIt) {
  const std::string source =
      "gen:" + GetParam().generator + "?tris=" + std::to_string(GetParam().triangles);
  const Scene scene = load_scene(source);
  const RendererRegistry registry = all_renderers();
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.threads = 2;
  for (const std::string& name : registry.names()) {
    const auto renderer = registry.create(name);
    for (const bool streamed : {false, true}) {
      if (streamed && !renderer->can_stream()) continue;
      SCOPED_TRACE(name + (streamed ? " streamed" : " in memory") + " on " + source);
      RenderResult result;
      MemoryEstimate e;
      if (streamed) {
        StreamedScene stream = open_scene_stream(source);
        const uint64_t resident = stream.triangles->resident_bytes();
        e = renderer->estimate_memory(streamed_scene(stream.triangles->size_hint(), resident),
                                      settings);
        result = render_repeated(1, 0, 0.0, int64_t(resident), [&](Stats& stats, Frame& frame) {
          frame = renderer->render_stream(stream.environment, *stream.triangles, settings, stats);
        });
      } else {
        e = renderer->estimate_memory(loaded_scene(scene), settings);
        result = render_repeated(*renderer, scene, settings, 1, 0, 0.0);
      }
      const int64_t peak = result.stats.memory.peak_total();
      std::printf("[ estimate ] %-16s %-9s %-26s estimate %10llu ledger %10llu (%+.1f%%)\n",
                  name.c_str(), streamed ? "streamed" : "in memory", source.c_str(),
                  (unsigned long long)e.total(), (unsigned long long)peak,
                  100.0 * (double(e.total()) / double(peak) - 1.0));
      ASSERT_GT(peak, 0);
      EXPECT_GE(e.total(), uint64_t(peak)) << "the estimate is below what the render books";
      EXPECT_LE(double(e.total()), (1.0 + slack_of(name)) * double(peak))
          << "the estimate is more than " << 100.0 * slack_of(name) << "% above the ledger";
    }
  }
}

std::string test_name(const ::testing::TestParamInfo<Case>& info) {
  return info.param.generator + "_" + std::to_string(info.param.triangles);
}

INSTANTIATE_TEST_SUITE_P(Generators, MemoryEstimates, ::testing::ValuesIn(cases()), test_name);

}  // namespace
}  // namespace rvr
