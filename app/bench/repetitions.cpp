// SPDX-License-Identifier: Apache-2.0
#include "app/bench/repetitions.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace rvr {

namespace {

// An iteration entry's fields that are not counters: Google Benchmark's own and rvr's
// descriptive ones. Every other number is a counter and gets its aggregates.
const std::set<std::string>& not_counters() {
  static const std::set<std::string> keys = {"name",
                                             "run_name",
                                             "run_type",
                                             "repetitions",
                                             "repetition_index",
                                             "threads",
                                             "iterations",
                                             "real_time",
                                             "cpu_time",
                                             "time_unit",
                                             "label",
                                             "rvr_config",
                                             "pair",
                                             "order_index",
                                             "frame_ms",
                                             "noise",
                                             "noisy",
                                             "noise_reason",
                                             "error_occurred",
                                             "error_message",
                                             "family_index",
                                             "per_family_instance_index"};
  return keys;
}

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << fraction * 100.0 << "%";
  return s.str();
}

}  // namespace

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / double(v.size());
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double stddev_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double squares = 0.0;
  for (double x : v) squares += (x - m) * (x - m);
  return std::sqrt(squares / double(v.size() - 1));
}

double cv_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  return m == 0.0 ? 0.0 : stddev_of(v) / m;
}

nlohmann::json aggregate_entries(const std::vector<nlohmann::json>& iterations) {
  const nlohmann::json& first = iterations.at(0);
  // Each number over the repetitions: real_time, cpu_time and the counters.
  std::vector<std::string> keys = {"real_time", "cpu_time"};
  for (const auto& [key, value] : first.items())
    if (value.is_number() && !not_counters().count(key)) keys.push_back(key);
  std::vector<std::vector<double>> values(keys.size());
  int noisy = 0;
  for (const nlohmann::json& it : iterations) {
    for (size_t k = 0; k < keys.size(); ++k) values[k].push_back(it.value(keys[k], 0.0));
    if (it.value("noisy", false)) ++noisy;
  }
  std::string reason;
  const double cv = cv_of(values[0]);
  if (cv > kNoisyCv)
    reason = "its " + std::to_string(iterations.size()) + " processes' frames vary by " +
             percent(cv) + " (CV over " + percent(kNoisyCv) + ")";
  else if (noisy > 0)
    reason =
        std::to_string(noisy) + " of its " + std::to_string(iterations.size()) + " processes noisy";

  struct Statistic {
    const char* name;
    const char* unit;
    double (*compute)(const std::vector<double>&);
  };
  const Statistic statistics[] = {
      {"mean", "time", mean_of},
      {"median", "time", [](const std::vector<double>& v) { return median_of(v); }},
      {"stddev", "time", stddev_of},
      {"cv", "percentage", cv_of}};
  nlohmann::json out = nlohmann::json::array();
  const std::string base = first.at("run_name");
  for (const Statistic& stat : statistics) {
    nlohmann::json e = {{"name", base + "_" + stat.name},
                        {"run_name", base},
                        {"run_type", "aggregate"},
                        {"repetitions", int(iterations.size())},
                        {"threads", first.value("threads", 1)},
                        {"aggregate_name", stat.name},
                        {"aggregate_unit", stat.unit},
                        {"iterations", int(iterations.size())},
                        {"time_unit", first.value("time_unit", "ms")}};
    for (size_t k = 0; k < keys.size(); ++k) e[keys[k]] = stat.compute(values[k]);
    for (const char* copied : {"label", "rvr_config", "pair"})
      if (first.contains(copied)) e[copied] = first[copied];
    if (!reason.empty()) {
      e["noisy"] = true;
      e["noise_reason"] = reason;
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::string noise_reason(const nlohmann::json& iteration) {
  std::vector<double> frames;
  for (const nlohmann::json& ms : iteration.value("frame_ms", nlohmann::json::array()))
    frames.push_back(ms.get<double>());
  const double cv = cv_of(frames);
  if (cv > kNoisyCv)
    return "its " + std::to_string(frames.size()) + " frames vary by " + percent(cv) +
           " (CV over " + percent(kNoisyCv) + ")";
  const double busy = iteration.value("cpu_utilisation", 0.0);
  const double threads = iteration.value("render_threads", 1.0);
  const double others = iteration.value("noise", nlohmann::json::object()).value("other_cpus", 0.0);
  if (busy < 0.5 * threads && others > 0.5) {
    std::ostringstream s;
    s.precision(2);
    s << "its frames kept " << busy << " CPUs busy of its " << threads
      << " threads while other processes kept " << others << " busy";
    return s.str();
  }
  return "";
}

}  // namespace rvr
