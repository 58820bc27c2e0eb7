// SPDX-License-Identifier: Apache-2.0
// app/crossover.h: the bisection over n that finds where raycast:embree's frame becomes faster
// than raster:tiled's, on made-up cost curves whose crossings are known.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/bench/crossover.h"
#include "common/util/error.h"

namespace rvr {
namespace {

// Frame and build in ms for the two renderers: a (the ray caster) costs 5 + 1e-5 n a frame
// and 1e-3 n to build, b (the rasterizer) 1e-4 n a frame and nothing to build. The frames
// cross at n = 5 / 9e-5 = 55556; with a's build over 100 frames, 5 + 2e-5 n = 1e-4 n at
// n = 62500; with the build over one frame a never wins.
struct MadeUpSweep {
  std::set<uint64_t> fail_at;  // n where a's measurement fails
  std::map<std::pair<std::string, uint64_t>, size_t> index;
  std::deque<nlohmann::json> entries;
  std::vector<size_t> asked_together;  // how many configurations each call asked for

  std::vector<nlohmann::json> entries_for(const std::vector<BenchConfig>& want) {
    asked_together.push_back(want.size());
    std::vector<nlohmann::json> out;
    for (const BenchConfig& c : want) out.push_back(entry_for(c));
    return out;
  }

  const nlohmann::json& entry_for(const BenchConfig& c) {
    const std::string label = c.renderer_label();
    const auto key = std::make_pair(label, c.n);
    if (auto it = index.find(key); it != index.end()) return entries[it->second];
    const double n = double(c.n);
    nlohmann::json e;
    if (label == "raycast:embree") {
      e = {{"real_time", 5.0 + 1e-5 * n}, {"build_ms", 1e-3 * n}, {"build_per_scene", 1}};
      if (fail_at.count(c.n)) e = {{"error_occurred", true}};
    } else {
      e = {{"real_time", 1e-4 * n}, {"build_ms", 0.0}, {"build_per_scene", 0}};
    }
    index[key] = entries.size();
    entries.push_back(e);
    return entries.back();
  }
  std::set<uint64_t> measured(const std::string& label) const {
    std::set<uint64_t> ns;
    for (const auto& [key, i] : index)
      if (key.first == label) ns.insert(key.second);
    return ns;
  }
};

Crossover spheres(int steps, std::vector<int> amortise_over = {1, 100}) {
  return Crossover::from_json({{"name", "crossover_sphere"},
                               {"scene", "gen:sphere?tris={n}"},
                               {"a", "raycast:embree"},
                               {"b", "raster:tiled"},
                               {"n", {100, 10000000}},
                               {"steps", steps},
                               {"size", "1920x1080"},
                               {"spp", 1},
                               {"amortise_over", amortise_over}});
}

// The tightest measured bracket around `n`: the nearest measured points below and above.
std::pair<uint64_t, uint64_t> bracket(const std::set<uint64_t>& ns, double n) {
  uint64_t below = 0, above = 0;
  for (uint64_t m : ns) {
    if (double(m) < n) below = m;
    if (double(m) > n && !above) above = m;
  }
  return {below, above};
}

TEST(Crossover, BisectionClosesInOnEachCrossingItMeasures) {
  MadeUpSweep sweep;
  const Crossover x = spheres(8);
  bisect_crossover(x, [&](const std::vector<BenchConfig>& c) { return sweep.entries_for(c); });
  const std::set<uint64_t> ns = sweep.measured("raycast:embree");
  EXPECT_EQ(ns, sweep.measured("raster:tiled")) << "both renderers at every point";
  // each point's two renderers asked together, so that they are measured as one pair
  for (size_t count : sweep.asked_together) EXPECT_EQ(count, 2u);
  // 8 halvings of [100, 1e7] in log n leave a bracket of (1e5)^(1/256), about 1.046x.
  for (const double crossing : {5.0 / 9e-5, 62500.0}) {
    SCOPED_TRACE(crossing);
    const auto [below, above] = bracket(ns, crossing);
    ASSERT_GT(below, 0u);
    ASSERT_GT(above, 0u);
    EXPECT_LE(double(above) / double(below), 1.05) << below << " .. " << above;
  }
  // At most the ends and 8 points per crossing (the two bisections share their first points).
  EXPECT_TRUE(ns.count(100) && ns.count(10000000));
  EXPECT_LE(ns.size(), 2u + 8u + 8u);
}

TEST(Crossover, ACriterionWithNoCrossingMeasuresOnlyTheEnds) {
  // With the build over one frame a never wins: that criterion adds no point to the others.
  auto measured = [](const Crossover& x) {
    MadeUpSweep sweep;
    bisect_crossover(x, [&](const std::vector<BenchConfig>& c) { return sweep.entries_for(c); });
    return sweep.measured("raycast:embree");
  };
  EXPECT_EQ(measured(spheres(8, {1, 100})), measured(spheres(8, {100})));
  EXPECT_EQ(measured(spheres(8, {1})).size(), 2u + 8u) << "the frame's bisection only";
}

TEST(Crossover, AFailedEndLeavesThatBisectionOut) {
  MadeUpSweep sweep;
  sweep.fail_at = {10000000};
  bisect_crossover(spheres(8),
                   [&](const std::vector<BenchConfig>& c) { return sweep.entries_for(c); });
  EXPECT_EQ(sweep.measured("raycast:embree"), (std::set<uint64_t>{100, 10000000}));
}

TEST(Crossover, ItsRepeatsAreItsOwnAndChecked) {
  nlohmann::json j = {{"name", "x"},
                      {"scene", "gen:sphere?tris={n}"},
                      {"a", "raycast:embree"},
                      {"b", "raster:tiled"},
                      {"n", {100, 1000}},
                      {"steps", 2},
                      {"size", "64x48"},
                      {"spp", 1},
                      {"processes", 4},
                      {"frames", 3},
                      {"warmup", 2}};
  const Crossover x = Crossover::from_json(j);
  const BenchConfig c = x.config("raster:tiled", 300);
  EXPECT_EQ(c.processes, 4);
  EXPECT_EQ(c.frames, 3);
  EXPECT_EQ(c.warmup, 2);
  EXPECT_EQ(c.pair_key(), x.config("raycast:embree", 300).pair_key());
  j["processes"] = 0;
  EXPECT_THROW(Crossover::from_json(j), InputError);
}

TEST(Crossover, TheGridForListSpansTheRangeEvenlyInLogN) {
  const std::vector<uint64_t> grid = spheres(3).grid();
  EXPECT_EQ(grid, (std::vector<uint64_t>{100, 1778, 31623, 562341, 10000000})) << "steps + 2";
}

}  // namespace
}  // namespace rvr
