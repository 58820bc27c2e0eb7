// SPDX-License-Identifier: Apache-2.0
#pragma once
// A configuration's repetitions (its child processes, one Google Benchmark "iteration" entry
// each) summed up as Google Benchmark does after `--benchmark_repetitions`: the aggregates
// NAME_mean, NAME_median, NAME_stddev and NAME_cv of real_time, cpu_time and every counter
// over the repetitions, so that its tools/compare.py reads them (its U test reads the
// repetitions themselves). And what makes an entry noisy.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rvr {

// Google Benchmark's statistics (its src/statistics.cc): the mean; the median (the mean of
// the two middle values for an even count); the sample standard deviation (n - 1; 0 for
// fewer than 2 values); the coefficient of variation, stddev / mean (0 for fewer than 2).
double mean_of(const std::vector<double>& v);
double median_of(std::vector<double> v);
double stddev_of(const std::vector<double>& v);
double cv_of(const std::vector<double>& v);

// The four aggregates of one configuration's iteration entries (all of one name, none
// failed; at least one): "run_type": "aggregate", "aggregate_name" mean/median/stddev/cv,
// "aggregate_unit" "time" ("percentage" for cv, whose times are fractions), "iterations" the
// repetitions' count, and the iterations' label, rvr_config and pair. A configuration whose
// repetitions vary by more than kNoisyCv, or any of whose repetitions is noisy, has "noisy"
// and "noise_reason" on each.
nlohmann::json aggregate_entries(const std::vector<nlohmann::json>& iterations);

// Over this coefficient of variation a figure is flagged noisy: 5%.
inline constexpr double kNoisyCv = 0.05;

// Why one repetition is noisy, or "" when it is not: the CV of its timed frames over
// kNoisyCv, or its frames' CPU time over wall time under half its render threads while other
// processes kept more than half a CPU busy (a loop that is serial by design, on a quiet
// machine, is not noise). Reads frame_ms, cpu_utilisation, render_threads and
// noise.other_cpus.
std::string noise_reason(const nlohmann::json& iteration);

}  // namespace rvr
