// SPDX-License-Identifier: Apache-2.0
#pragma once
// The machine a sweep ran on, as Linux describes it, for the results' context: what a reader
// needs to know before comparing figures (and what `rvr report` compares before merging).
// Only what the machine exposes: a field it does not is left out, never made up.
#include <nlohmann/json.hpp>
#include <string>

namespace rvr {

// {"cpu_model", "cores" (physical), "threads" (logical CPUs), "memory_bytes", "kernel"
//  (uname), "distribution" (/etc/os-release), "governor" (cpufreq, where exposed)}.
nlohmann::json machine_json();

// Google Benchmark's "caches" ([{"type", "level", "size", "num_sharing"}] from
// /sys/devices/system/cpu/cpu0/cache/index*), empty where /sys has none.
nlohmann::json caches_json();

// "1-3,8" -> 4: the CPUs of a Linux CPU list (shared_cpu_list); 0 for text that is not one.
int cpu_list_count(const std::string& list);
// "32K" -> 32768, "1M" -> 1048576, "512" -> 512; -1 for text that is not a size.
long long cache_size_bytes(const std::string& text);

// Who ran it, in one line for a report: "host: CPU model, T threads, M GiB". Results of one
// machine have the same line; rvr report refuses to merge different ones unless told.
std::string machine_line(const nlohmann::json& context);

}  // namespace rvr
