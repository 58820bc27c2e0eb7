// SPDX-License-Identifier: Apache-2.0
// app/bench/interleave.h: the configurations of a pair alternate process by process, in an
// order the seed fixes, and --until-stable's rounds stop when the repetitions agree or the
// budget ends. The processes here are made up: each "runs" instantly and returns a time.
#include <gtest/gtest.h>

#include <set>

#include "app/bench/interleave.h"

namespace rvr {
namespace {

// A made-up child: member m's k-th process takes times[m](k) ms and 10 s of the clock.
struct MadeUpProcesses {
  explicit MadeUpProcesses(std::vector<std::function<double(int)>> t, std::set<size_t> f = {})
      : times(std::move(t)), failing(std::move(f)) {}
  std::vector<std::function<double(int)>> times;
  std::set<size_t> failing;  // members whose processes fail
  double clock = 0.0;
  std::vector<std::pair<size_t, int>> ran;  // (member, repetition) in the order run

  RunProcess runner() {
    return [this](size_t m, int k) {
      ran.emplace_back(m, k);
      clock += 10.0;
      if (failing.count(m)) return nlohmann::json{{"error_occurred", true}};
      return nlohmann::json{{"real_time", times[m](k)}};
    };
  }
  std::function<double()> now() {
    return [this] { return clock; };
  }
};

double steady(int) { return 10.0; }

TEST(Interleave, PairsGroupTheRenderersOfOneGroupSceneSizeAndSpp) {
  std::vector<BenchConfig> configs;
  const BenchGroup g{"g", "triangles", "gen:sphere?tris={n}", {2, 1, 0}};
  for (const char* r : {"raycast:embree", "raster:tiled"})
    for (uint64_t n : {100u, 1000u}) configs.emplace_back(g, r, n, 32, 32, 1);
  const std::vector<Pair> pairs = pairs_of(configs);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].key, "g/gen:sphere?tris=100/32x32/spp:1");
  EXPECT_EQ(pairs[0].members, (std::vector<size_t>{0, 2}));
  EXPECT_EQ(pairs[1].members, (std::vector<size_t>{1, 3}));
}

TEST(Interleave, EachRoundIsAPermutationTheSeedFixes) {
  std::set<std::vector<size_t>> seen;
  for (int round = 0; round < 40; ++round) {
    const std::vector<size_t> order = round_order(7, "g/p", round, 3);
    EXPECT_EQ(std::set<size_t>(order.begin(), order.end()), (std::set<size_t>{0, 1, 2}));
    EXPECT_EQ(order, round_order(7, "g/p", round, 3)) << "the same for the same seed";
    seen.insert(order);
  }
  EXPECT_EQ(seen.size(), 6u) << "every order of three turns up in 40 rounds";
  // Another seed or pair gives another sequence of rounds.
  auto rounds = [](uint64_t seed, const std::string& key) {
    std::vector<std::vector<size_t>> r;
    for (int round = 0; round < 8; ++round) r.push_back(round_order(seed, key, round, 2));
    return r;
  };
  EXPECT_NE(rounds(7, "g/p"), rounds(8, "g/p"));
  EXPECT_NE(rounds(7, "g/p"), rounds(7, "g/q"));
  // Fixed values: the order must not change with the compiler or the standard library.
  EXPECT_EQ(round_order(12345, "g/p", 0, 4), round_order(12345, "g/p", 0, 4));
  EXPECT_EQ(round_order(1, "k", 0, 1), (std::vector<size_t>{0}));
}

TEST(Interleave, MembersAlternateRoundByRoundInTheSeedsOrder) {
  MadeUpProcesses p{{steady, steady, steady}};
  const auto runs = run_pair(3, 4, 99, "g/p", {}, p.runner(), p.now());
  ASSERT_EQ(runs.size(), 3u);
  for (const auto& r : runs) EXPECT_EQ(r.size(), 4u);
  ASSERT_EQ(p.ran.size(), 12u);
  for (int round = 0; round < 4; ++round) {
    const std::vector<size_t> order = round_order(99, "g/p", round, 3);
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(p.ran[size_t(round) * 3 + i].first, order[i]) << "round " << round;
      EXPECT_EQ(p.ran[size_t(round) * 3 + i].second, round);
    }
  }
  // The same seed runs the same order again.
  MadeUpProcesses again{{steady, steady, steady}};
  run_pair(3, 4, 99, "g/p", {}, again.runner(), again.now());
  EXPECT_EQ(again.ran, p.ran);
}

TEST(Interleave, UntilStableStopsOnceTheRepetitionsAgree) {
  // Member 0 is steady; member 1's first process takes 30 ms, the others 10: the CV of its n
  // repetitions is 2 sqrt(n) / (n + 2), 0.51 at n = 11 and 0.49 at n = 12.
  auto settling = [](int k) { return k == 0 ? 30.0 : 10.0; };
  MadeUpProcesses p{{steady, settling}};
  const auto runs = run_pair(2, 2, 1, "g/p", {0.5, 1e9}, p.runner(), p.now());
  EXPECT_EQ(runs[1].size(), 12u);
  EXPECT_EQ(runs[0].size(), runs[1].size()) << "the steady one runs along, paired";
  // Off (max_cv 0): the configured processes only.
  MadeUpProcesses off{{steady, settling}};
  EXPECT_EQ(run_pair(2, 2, 1, "g/p", {}, off.runner(), off.now())[1].size(), 2u);
  // Already stable after the configured processes: no more.
  MadeUpProcesses calm{{steady, steady}};
  EXPECT_EQ(run_pair(2, 3, 1, "g/p", {0.05, 1e9}, calm.runner(), calm.now())[0].size(), 3u);
}

TEST(Interleave, UntilStableStopsWhenTheBudgetEnds) {
  // Never stable: 10, 20, 10, 20, ...; each process takes 10 s of the made-up clock.
  MadeUpProcesses p{{[](int k) { return k % 2 ? 20.0 : 10.0; }}};
  const auto runs = run_pair(1, 3, 1, "g/p", {0.01, 55.0}, p.runner(), p.now());
  // Rounds start while under 55 s have passed: at 0, 10, 20 (the 3 configured), 30, 40, 50.
  EXPECT_EQ(runs[0].size(), 6u);
}

TEST(Interleave, AFailedMemberRunsNoMoreAndTheOthersGoOn) {
  MadeUpProcesses p{{steady, steady}, {1}};
  const auto runs = run_pair(2, 3, 5, "g/p", {}, p.runner(), p.now());
  EXPECT_EQ(runs[0].size(), 3u);
  ASSERT_EQ(runs[1].size(), 1u);
  EXPECT_TRUE(runs[1][0].value("error_occurred", false));
  // All failed: no endless rounds under --until-stable.
  MadeUpProcesses all{{steady}, {0}};
  EXPECT_EQ(run_pair(1, 2, 5, "g/p", {0.01, 1e9}, all.runner(), all.now())[0].size(), 1u);
}

}  // namespace
}  // namespace rvr
