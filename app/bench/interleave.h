// SPDX-License-Identifier: Apache-2.0
#pragma once
// The order in which `rvr bench` runs its child processes. The configurations of one paired
// comparison (BenchConfig::pair_key: one group's renderers at one scene, size and spp) run
// alternately, process by process: round k runs each one's k-th process, in an order
// shuffled anew each round from the run's seed, so that every renderer of the pair sees the
// same minutes of the machine and none is always first. With a stability threshold the
// rounds go on until the coefficient of variation of each one's repetitions falls under it,
// or a time budget ends (as the Phoronix Test Suite re-runs a test until its deviation falls
// under a threshold).
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench/bench_config.h"

namespace rvr {

// The configurations of one paired comparison: indices into the list it was made of.
struct Pair {
  std::string key;
  std::vector<size_t> members;
};
// The pairs of a list of configurations, each in the order its first member appears, its
// members in the list's order.
std::vector<Pair> pairs_of(const std::vector<BenchConfig>& configs);

// A permutation of 0..count-1: the order of round `round` of the pair `key`, the same for the
// same seed, key and round on any machine (its own generator, not the standard library's
// implementation-defined distributions), whichever other pairs ran.
std::vector<size_t> round_order(uint64_t seed, const std::string& key, int round, size_t count);

// --until-stable: more rounds until every member's coefficient of variation (of its
// repetitions' real_time) is under max_cv, for at most budget_seconds of the pair's time.
struct Stability {
  double max_cv = 0.0;  // 0: off (the configured processes only)
  double budget_seconds = 300.0;
};

// --until-stable=PERCENT and --stable-budget SECONDS as a Stability (PERCENT 0: off). Throws
// InputError naming the option for a CV outside 0 to 100 % or a budget not above 0.
Stability stability_of(double until_stable_percent, double budget_seconds);

// One child process of the pair's `member`, its `repetition`-th: its iteration entry (a failed
// one has "error_occurred").
using RunProcess = std::function<nlohmann::json(size_t member, int repetition)>;

// Runs a pair of `count` members: `processes` rounds, then more while `stability` asks for
// them; a member whose process failed runs no more. `seconds_now` is the clock the budget is
// measured on. Returns each member's iteration entries in the order they ran.
std::vector<std::vector<nlohmann::json>> run_pair(size_t count, int processes, uint64_t seed,
                                                  const std::string& key,
                                                  const Stability& stability,
                                                  const RunProcess& run_process,
                                                  const std::function<double()>& seconds_now);

}  // namespace rvr
