// SPDX-License-Identifier: Apache-2.0
#include "app/bench/crossover.h"

#include <cmath>
#include <tuple>

#include "app/cli/arguments.h"
#include "common/util/error.h"

namespace rvr {

Crossover Crossover::from_json(const nlohmann::json& j) {
  Crossover x;
  try {
    j.at("name").get_to(x.name);
    j.at("scene").get_to(x.family);
    j.at("a").get_to(x.a);
    j.at("b").get_to(x.b);
    x.lo = uint64_t(j.at("n").at(0).get<double>());
    x.hi = uint64_t(j.at("n").at(1).get<double>());
    j.at("steps").get_to(x.steps);
    std::tie(x.width, x.height) = parse_size(j.at("size").get<std::string>());
    j.at("spp").get_to(x.spp);
    x.amortise_over = j.value("amortise_over", std::vector<int>{});
    x.repeats = {j.value("processes", 1), j.value("frames", 1), j.value("warmup", 0)};
  } catch (const std::exception& e) {
    throw_input_error("crossover " + j.dump() + ": " + e.what());
  }
  if (x.lo < 1 || x.hi <= x.lo || x.steps < 0 || x.steps > 20)
    throw_input_error("crossover " + x.name + ": needs n [lo, hi] with 1 <= lo < hi, 0-20 steps");
  check_repeats(x.repeats, "crossover " + x.name);
  return x;
}

BenchConfig Crossover::config(const std::string& label, uint64_t n) const {
  return BenchConfig({name, "triangles", family, repeats}, label, n, width, height, spp);
}

std::vector<uint64_t> Crossover::grid() const {
  std::vector<uint64_t> ns;
  const int points = steps + 2;
  for (int i = 0; i < points; ++i)
    ns.push_back(uint64_t(std::llround(std::exp(
        std::log(double(lo)) + (std::log(double(hi)) - std::log(double(lo))) * i / (points - 1)))));
  return ns;
}

namespace {

// a's frame (+ its build / k) minus b's frame (+ its build / k), in ms; NaN if one failed.
double difference(const Crossover& x, uint64_t n, double k, const EntriesFor& entries_for) {
  const std::vector<nlohmann::json> e = entries_for({x.config(x.a, n), x.config(x.b, n)});
  auto cost = [&](const nlohmann::json& entry) {
    if (entry.value("error_occurred", false)) return std::nan("");
    const double build =
        entry.value("build_per_scene", 0) == 1 ? entry.value("build_ms", 0.0) : 0.0;
    return entry["real_time"].get<double>() + (k > 0 ? build / k : 0.0);
  };
  return cost(e.at(0)) - cost(e.at(1));
}

}  // namespace

void bisect_crossover(const Crossover& x, const EntriesFor& entries_for) {
  std::vector<double> over = {0.0};  // 0: the frame alone
  for (int k : x.amortise_over) over.push_back(double(k));
  for (double k : over) {
    uint64_t lo = x.lo, hi = x.hi;
    const double f_lo = difference(x, lo, k, entries_for), f_hi = difference(x, hi, k, entries_for);
    if (std::isnan(f_lo) || std::isnan(f_hi) || (f_lo < 0) == (f_hi < 0)) continue;
    for (int step = 0; step < x.steps && hi > lo + 1; ++step) {
      const uint64_t mid = uint64_t(std::llround(std::sqrt(double(lo) * double(hi))));
      if (mid <= lo || mid >= hi) break;
      const double f = difference(x, mid, k, entries_for);
      if (std::isnan(f)) break;
      ((f < 0) == (f_lo < 0) ? lo : hi) = mid;
    }
  }
}

}  // namespace rvr
