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
  int steps = 0, width = 0, height = 0, spp = 1, repeat = 3;
  std::vector<int> amortise_over;

  // Throws InputError naming the crossover for a missing or malformed field.
  static Crossover from_json(const nlohmann::json& j, int default_repeat);
  BenchConfig config(const std::string& label, uint64_t n) const;
  // The n values --list gives in place of the bisection: steps + 2 points, evenly in log n.
  std::vector<uint64_t> grid() const;
};

// The measured entry (bench_results.h) of a configuration: one already measured, or a new
// measurement. A failed one has "error_occurred".
using EntryFor = std::function<const nlohmann::json&(const BenchConfig&)>;

// For the frame alone and for each k of amortise_over: where a's frame (+ its build / k)
// minus b's changes sign between lo and hi, halved geometrically `steps` times. Every point
// is asked of entry_for, which is where they are measured and kept (the report interpolates
// between them); criteria whose ends have the same sign, or a failed point, stop there.
void bisect_crossover(const Crossover& x, const EntryFor& entry_for);

}  // namespace rvr
