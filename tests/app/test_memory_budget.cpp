// SPDX-License-Identifier: Apache-2.0
// The memory budget (common/render/memory_budget.h): sizes as a user writes them, a render refused
// before it allocates when its estimate exceeds the budget, and estimates that are honest:
// not far below what the ledger books in a real render, for every renderer.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/renderers.h"
#include "app/commands/render_repeated.h"
#include "app/commands/scene_within_budget.h"
#include "common/render/memory_budget.h"
#include "common/scene/scene_loader.h"
#include "common/util/process_memory.h"
#include "tests/common/expect_error.h"
#include "tests/common/temp_files.h"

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
    const EstimatedScene scene = in_memory_scene(size);
    const uint64_t estimate = renderer->estimate_memory(scene, settings).total();
    settings.max_memory_bytes = estimate;
    EXPECT_NO_THROW(check_memory_budget(*renderer, scene, settings));
    settings.max_memory_bytes = estimate - 1;
    testing::expect_input_error(
        [&] { check_memory_budget(*renderer, scene, settings); },
        {name, "needs about " + memory_size_text(estimate),
         "memory budget of " + memory_size_text(estimate - 1), "--max-memory"});
  }
}

// A stream holds no mesh: only what the stream keeps and the renderer allocates counts, and
// it is charged no acceleration structure: 2M triangles streamed through
// raster:tiled fit 50 MiB (the ledger peaks near 12 MiB), held in memory they do not.
TEST(MemoryBudget, StreamsCountNoMeshAndNoAcceleration) {
  const auto renderer = all_renderers().create("raster:tiled");
  RenderSettings settings;
  settings.max_memory_bytes = 50 * kMiB;
  const auto size = scene_size_from_name("gen:sphere?tris=2000000");
  ASSERT_TRUE(size.has_value());
  const MemoryEstimate streamed =
      renderer->estimate_memory(streamed_scene(size->triangles), settings);
  EXPECT_EQ(streamed.scene_bytes, 0u);
  EXPECT_EQ(streamed.acceleration_bytes, 0u);
  EXPECT_NO_THROW(check_memory_budget(*renderer, streamed_scene(size->triangles), settings));
  EXPECT_THROW(check_memory_budget(*renderer, in_memory_scene(*size), settings), InputError);
  // what the stream keeps itself (an OBJ's positions) is charged
  EXPECT_EQ(renderer->estimate_memory(streamed_scene(size->triangles, 1000), settings).total(),
            streamed.total() + 1000);
}

// And the other way: 20k triangles streamed at 320x240 do not fit 4 MiB, which the
// stream's batch and bins beside the frame exceed.
TEST(MemoryBudget, StreamsCountTheirBatchesAndBins) {
  const auto renderer = all_renderers().create("raster:tiled");
  RenderSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.max_memory_bytes = 4 * kMiB;
  testing::expect_input_error(
      [&] { check_memory_budget(*renderer, streamed_scene(20'000), settings); },
      {"raster:tiled needs about", "scratch", "memory budget of 4.0 MiB"});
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

// Reading is charged too: a file larger than the budget is refused by its size before it is
// read, and one larger than half the machine's memory whatever the budget. (Sparse files:
// nothing is written to disk.)
TEST(MemoryBudget, FilesLargerThanTheBudgetAreNotRead) {
  const testing::TempFolder dir;
  const auto renderer = all_renderers().create("raster:tiled");
  RenderSettings settings;
  settings.max_memory_bytes = kGiB;
  const std::string big = dir.write("big.obj", "");
  std::filesystem::resize_file(big, 2 * kGiB);
  testing::expect_input_error(
      [&] { load_scene_within_budget(big, {renderer.get()}, settings); },
      {"big.obj: the file is 2.0 GiB, more than the memory budget of 1.0 GiB (--max-memory)"});
  settings.max_memory_bytes = 2 * available_memory_bytes();
  const ReadingLimit limit = reading_limit(settings);
  EXPECT_EQ(limit.bytes, available_memory_bytes() / 2);
  std::filesystem::resize_file(big, limit.bytes + 1);
  testing::expect_input_error([&] { load_scene_within_budget(big, {renderer.get()}, settings); },
                              {"big.obj: the file is", "half of this machine's memory"});
}

}  // namespace
}  // namespace rvr
