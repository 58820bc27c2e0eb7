// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "common/render/stats.h"

namespace rvr {
namespace {

TEST(MemoryLedger, TracksCurrentAndPeakPerCategoryAndInTotal) {
  MemoryLedger ledger;
  ledger.add(MemoryCategory::SceneGeometry, 100);
  ledger.add(MemoryCategory::Framebuffers, 50);
  ledger.release(MemoryCategory::SceneGeometry, 100);
  ledger.add(MemoryCategory::Bins, 30);
  EXPECT_EQ(ledger.current(MemoryCategory::SceneGeometry), 0);
  EXPECT_EQ(ledger.peak(MemoryCategory::SceneGeometry), 100);
  EXPECT_EQ(ledger.current_total(), 80);
  EXPECT_EQ(ledger.peak_total(), 150);  // the peak of the sum, not the sum of peaks (180)
  const nlohmann::json j = ledger.to_json();
  EXPECT_EQ(j["bins"]["peak_bytes"], 30);
  EXPECT_EQ(j["total"]["peak_bytes"], 150);
}

TEST(MemoryLedger, IsSafeFromManyThreads) {
  // Embree's memory monitor calls from its build threads.
  MemoryLedger ledger;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 10000; ++i) {
        ledger.add(MemoryCategory::AccelerationStructure, 8);
        ledger.release(MemoryCategory::AccelerationStructure, 8);
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(ledger.current(MemoryCategory::AccelerationStructure), 0);
  EXPECT_GE(ledger.peak(MemoryCategory::AccelerationStructure), 8);
  EXPECT_LE(ledger.peak(MemoryCategory::AccelerationStructure), 32);
}

TEST(Stats, CountersAddUpAndPhasesAccumulate) {
  Stats stats;
  stats.add(counter::kRays, 5);
  stats.add(counter::kRays, 7);
  EXPECT_EQ(stats.count(counter::kRays), 12u);
  EXPECT_EQ(stats.count("never_added"), 0u);
  {
    PhaseTimer timer(stats, Phase::Build);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_GT(stats.time(Phase::Build), 0.001);
  EXPECT_EQ(stats.time(Phase::Render), 0.0);
  const nlohmann::json j = stats.to_json();
  EXPECT_EQ(j["counters"]["rays"], 12);
  EXPECT_TRUE(j["seconds"].contains("build"));
  EXPECT_TRUE(j["memory"].contains("framebuffers"));
  EXPECT_FALSE(j.contains("text")) << "no text unless a renderer reports some";
}

TEST(Stats, TextFactsGoToJson) {
  Stats stats;
  stats.text["gl_renderer"] = "llvmpipe";
  const nlohmann::json j = stats.to_json();
  EXPECT_EQ(j["text"]["gl_renderer"], "llvmpipe");
}

}  // namespace
}  // namespace rvr
