// SPDX-License-Identifier: Apache-2.0
#pragma once
// A crossover of the sweep file (bench/sweep.json's "crossovers"): two renderers, a and b, at
// one size and spp, over the triangle count n; and the bisection over n that finds where a's
// frame becomes faster than b's, alone and with a's and b's builds spread over k frames.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench/bench_config.h"

namespace rvr {

struct Crossover {
  std::string name, family, a, b;
  uint64_t lo = 0, hi = 0;
  int steps = 0, width = 0, height = 0, spp = 1;
  Repeats repeats;
  std::vector<int> amortise_over;

  // Throws InputError naming the crossover for a missing or malformed field.
  static Crossover from_json(const nlohmann::json& j);
  BenchConfig config(const std::string& label, uint64_t n) const;
  // The n values --list gives in place of the bisection: steps + 2 points, evenly in log n.
  std::vector<uint64_t> grid() const;
};

// The measured entries (bench_results.h) of configurations, one per configuration asked, in
// order: each the median of its processes (Google Benchmark's "_median" aggregate), already
// measured or measured now, the configurations asked together interleaved as one pair. A
// failed one has "error_occurred".
using EntriesFor = std::function<std::vector<nlohmann::json>(const std::vector<BenchConfig>&)>;

// For the frame alone and for each k of amortise_over: where a's frame (+ its build / k)
// minus b's changes sign between lo and hi, halved geometrically `steps` times. Every point
// (a and b at one n, asked together) is asked of entries_for, which is where they are
// measured and kept (the report interpolates between them); criteria whose ends have the same
// sign, or a failed point, stop there.
void bisect_crossover(const Crossover& x, const EntriesFor& entries_for);

}  // namespace rvr
