// SPDX-License-Identifier: Apache-2.0
// The memory budget (common/render/memory_budget.h): sizes as a user writes them, a render refused
// before it allocates when its estimate exceeds the budget, and estimates that are honest:
// not far below what the ledger books in a real render, for every renderer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/renderers.h"
#include "app/commands/render_repeated.h"
#include "app/commands/scene_within_budget.h"
#include "common/render/memory_budget.h"
#include "common/scene/scene_loader.h"
#include "common/util/process_memory.h"
#include "tests/common/expect_error.h"

namespace rvr {
namespace {

constexpr uint64_t kMiB = uint64_t(1) << 20, kGiB = uint64_t(1) << 30;

TEST(MemoryBudget, SizesTakeBinaryUnits) {
  EXPECT_EQ(parse_memory_size("4G"), 4 * kGiB);
  EXPECT_EQ(parse_memory_size("512M"), 512 * kMiB);
  EXPECT_EQ(parse_memory_size("512m"), 512 * kMiB);
  EXPECT_EQ(parse_memory_size("1.5GiB"), 3 * kGiB / 2);
  EXPECT_EQ(parse_memory_size("64k"), 64 * 1024u);
  EXPECT_EQ(parse_memory_size("2TB"), 2048 * kGiB);
  EXPECT_EQ(parse_memory_size("1048576"), kMiB);
  EXPECT_EQ(parse_memory_size("100B"), 100u);
}

TEST(MemoryBudget, BadSizesNameTheText) {
  for (const char* text : {"", "0", "-1G", "4X", "G", "nan", "inf", "1e30T", "4 G", "0.5", "4GG"})
    testing::expect_input_error([&] { parse_memory_size(text); },
                                {"--max-memory", "'" + std::string(text) + "'"});
}

TEST(MemoryBudget, SizesReadAsMessagesShowThem) {
  EXPECT_EQ(memory_size_text(900), "900 bytes");
  EXPECT_EQ(memory_size_text(512 * kMiB), "512.0 MiB");
  EXPECT_EQ(memory_size_text(4 * kGiB + 400 * kMiB), "4.4 GiB");
}

TEST(MemoryBudget, DefaultIsFourFifthsOfTheMachinesMemory) {
  const uint64_t memory = available_memory_bytes();
  ASSERT_GT(memory, 64 * kMiB);
  EXPECT_EQ(default_memory_budget(), memory / 5 * 4);
}

TEST(MemoryBudget, GeneratorsAreSizedFromTheirName) {
  const auto size = scene_size_from_name("gen:soup?tris=100000000");
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->triangles, 100'000'000u);
  EXPECT_EQ(size->vertices, 300'000'000u);
  EXPECT_FALSE(scene_size_from_name("scenes/cornell_box.obj").has_value());
  testing::expect_input_error([] { scene_size_from_name("gen:soup?tris=0"); }, {"tris"});
}

// A budget exactly at the estimate passes; a byte less refuses, naming renderer and figures.
TEST(MemoryBudget, EveryRendererIsRefusedJustOverItsEstimate) {
  const RendererRegistry registry = all_renderers();
  const SceneSize size{100'000, 60'000};
  for (const std::string& name : registry.names()) {
    SCOPED_TRACE(name);
    const auto renderer = registry.create(name);
    RenderSettings settings;
    const uint64_t estimate =
        renderer->estimate_memory(size.triangles, size.vertices, settings).total();
    settings.max_memory_bytes = estimate;
    EXPECT_NO_THROW(check_memory_budget(*renderer, size, settings));
    settings.max_memory_bytes = estimate - 1;
    testing::expect_input_error(
        [&] { check_memory_budget(*renderer, size, settings); },
        {name, "needs about " + memory_size_text(estimate),
         "memory budget of " + memory_size_text(estimate - 1), "--max-memory"});
  }
}

// A stream holds no mesh: only what the renderer itself allocates counts.
TEST(MemoryBudget, StreamsCountNoMesh) {
  const auto renderer = all_renderers().create("raster:tiled");
  RenderSettings settings;
  const SceneSize size{10'000'000, 30'000'000};
  const MemoryEstimate held = renderer->estimate_memory(size.triangles, size.vertices, settings);
  settings.max_memory_bytes = held.total() - held.scene_bytes;
  EXPECT_NO_THROW(check_memory_budget(*renderer, size, settings, true));
  EXPECT_THROW(check_memory_budget(*renderer, size, settings, false), InputError);
}

// 100M triangles for Embree at 16384x16384 is refused before the generator
// allocates its mesh (gigabytes): the process's peak resident set barely moves.
TEST(MemoryBudget, HugeGeneratedSceneIsRefusedBeforeAllocating) {
  const auto renderer = all_renderers().create("raycast:embree");
  RenderSettings settings;
  settings.width = settings.height = 16384;
  settings.max_memory_bytes = 1 * kGiB;
  const int64_t peak_before = process_peak_rss_bytes();
  testing::expect_input_error(
      [&] { load_scene_within_budget("gen:soup?tris=100000000", {renderer.get()}, settings); },
      {"raycast:embree", "memory budget of 1.0 GiB"});
  EXPECT_LT(process_peak_rss_bytes() - peak_before, int64_t(64 * kMiB));
}

// A loaded file is checked before rendering, against its loaded size.
TEST(MemoryBudget, LoadedFilesAreCheckedBeforeRendering) {
  const auto renderer = all_renderers().create("raster:bbox");
  RenderSettings settings;
  settings.max_memory_bytes = 64 * 1024;  // less than the framebuffers alone
  testing::expect_input_error(
      [&] {
        load_scene_within_budget(RVR_SOURCE_DIR "/scenes/cornell_box.obj", {renderer.get()},
                                 settings);
      },
      {"raster:bbox", "memory budget of 64.0 KiB"});
}

// Each renderer's estimate against the peak its ledger books rendering a small scene: an
// estimate far below it would let a render past the budget that then does not fit.
TEST(MemoryBudget, EstimatesAreNotBelowTheLedgersPeak) {
  const RendererRegistry registry = all_renderers();
  // small enough for the brute-force loops (every triangle times every sample)
  const Scene scene = load_scene("gen:sphere?tris=2000");
  for (const std::string& name : registry.names()) {
    for (int spp : {1, 4}) {
      SCOPED_TRACE(name + " at " + std::to_string(spp) + " spp");
      RenderSettings settings;
      settings.width = 160;
      settings.height = 120;
      settings.spp = spp;
      settings.threads = 2;
      const auto renderer = registry.create(name);
      const RenderResult result = render_repeated(*renderer, scene, settings, 1, 0.0);
      const MemoryEstimate e = renderer->estimate_memory(scene.mesh.triangle_count(),
                                                         scene.mesh.vertex_count(), settings);
      const int64_t peak = result.stats.memory.peak_total();
      EXPECT_GE(double(e.total()), 0.9 * double(peak));
      // and not so far above that the budget refuses what fits
      EXPECT_LE(double(e.total()), 3.0 * double(peak));
    }
  }
}

}  // namespace
}  // namespace rvr
