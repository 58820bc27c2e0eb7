// SPDX-License-Identifier: Apache-2.0
#include "app/bench/interleave.h"

#include <map>
#include <sstream>

#include "app/bench/repetitions.h"
#include "common/util/error.h"

namespace rvr {

namespace {

// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014): a small generator whose sequence is fixed by its seed everywhere.
uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

uint64_t fnv1a(const std::string& text) {
  uint64_t h = 14695981039346656037ull;
  for (char c : text) {
    h ^= uint8_t(c);
    h *= 1099511628211ull;
  }
  return h;
}

bool failed(const nlohmann::json& entry) { return entry.value("error_occurred", false); }

}  // namespace

Stability stability_of(double until_stable_percent, double budget_seconds) {
  auto text = [](double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  };
  if (!(until_stable_percent >= 0 && until_stable_percent <= 100))
    throw_input_error("--until-stable must be a CV of 0 to 100 (%), got " +
                      text(until_stable_percent));
  if (!(budget_seconds > 0))
    throw_input_error("--stable-budget must be more than 0 seconds, got " + text(budget_seconds));
  return {until_stable_percent / 100.0, budget_seconds};
}

std::vector<Pair> pairs_of(const std::vector<BenchConfig>& configs) {
  std::vector<Pair> pairs;
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < configs.size(); ++i) {
    const std::string key = configs[i].pair_key();
    const auto [it, fresh] = index.emplace(key, pairs.size());
    if (fresh) pairs.push_back({key, {}});
    pairs[it->second].members.push_back(i);
  }
  return pairs;
}

std::vector<size_t> round_order(uint64_t seed, const std::string& key, int round, size_t count) {
  uint64_t state = seed ^ fnv1a(key) ^ (uint64_t(round) * 0xd1b54a32d192ed03ull);
  std::vector<size_t> order(count);
  for (size_t i = 0; i < count; ++i) order[i] = i;
  // Fisher-Yates, from the top down.
  for (size_t i = count; i > 1; --i) std::swap(order[i - 1], order[splitmix64(state) % i]);
  return order;
}

std::vector<std::vector<nlohmann::json>> run_pair(size_t count, int processes, uint64_t seed,
                                                  const std::string& key,
                                                  const Stability& stability,
                                                  const RunProcess& run_process,
                                                  const std::function<double()>& seconds_now) {
  std::vector<std::vector<nlohmann::json>> runs(count);
  std::vector<bool> stopped(count, false);
  const double start = seconds_now();
  // Whether a member's repetitions still vary by the threshold or more.
  auto unstable = [&](size_t m) {
    if (stopped[m]) return false;
    std::vector<double> times;
    for (const nlohmann::json& e : runs[m]) times.push_back(e.at("real_time").get<double>());
    return cv_of(times) >= stability.max_cv;
  };
  for (int round = 0;; ++round) {
    if (round >= processes) {
      if (stability.max_cv <= 0.0 || seconds_now() - start >= stability.budget_seconds) break;
      bool any = false;
      for (size_t m = 0; m < count; ++m) any = any || unstable(m);
      if (!any) break;
    }
    bool ran = false;
    for (size_t m : round_order(seed, key, round, count)) {
      if (stopped[m]) continue;
      nlohmann::json entry = run_process(m, round);
      ran = true;
      if (failed(entry)) stopped[m] = true;
      runs[m].push_back(std::move(entry));
    }
    if (!ran) break;  // every member failed
  }
  return runs;
}

}  // namespace rvr
