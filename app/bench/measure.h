// SPDX-License-Identifier: Apache-2.0
#pragma once
// One process of one configuration of the sweep: a child of its own (`rvr render ...
// --warmup W --repeat M --stats`, so that its peak resident set is its own), as a result
// entry (app/bench/bench_results.h): one of the configuration's repetitions, with the
// machine's noise around it (app/bench/noise.h).
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "app/bench/bench_config.h"
#include "app/bench/child_process.h"

namespace rvr {

// A rough cost of one process in seconds, for the progress estimate only: process start,
// loading (about proportional to triangles), and each frame (triangles and samples).
double estimate_seconds(const BenchConfig& config);

// Runs `exe render` for the configuration, at most `timeout_seconds`, calling `while_waiting`
// as run_child does; returns its iteration entry (repetition_index `repetition`, "noise",
// and "noisy" with "noise_reason" where repetitions.h says), or a failed entry when it failed
// (a timeout, a signal, an exit status, unreadable --stats). `child` is what the OS measured
// of it.
nlohmann::json measure(const BenchConfig& config, int repetition, const std::string& exe,
                       double timeout_seconds, const std::function<void(double)>& while_waiting,
                       ChildResult& child);

// "12.3 ms per frame, build 4.5 ms" or "failed: ...": an entry in a few words.
std::string summary(const nlohmann::json& entry);

}  // namespace rvr
