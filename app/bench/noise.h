// SPDX-License-Identifier: Apache-2.0
#pragma once
// How busy the machine was around one measured child process: the load average, every CPU's
// busy time (/proc/stat), and the CPU frequency governor and current frequency where Linux
// exposes them (/sys/devices/system/cpu/cpu*/cpufreq). Read before and after each child, the
// two readings give what the other processes took meanwhile.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace rvr {

struct NoiseReading {
  std::array<double, 3> load_avg{};  // 1, 5 and 15 minutes; -1 where unreadable
  // Every CPU's busy time since boot (user, nice, system, irq, softirq, steal), in seconds;
  // -1 where /proc/stat is unreadable.
  double busy_cpu_seconds = -1.0;
  std::string governor;            // cpu0's scaling governor; empty where not exposed
  std::optional<double> mean_mhz;  // the CPUs' current frequency, averaged, where exposed
};

NoiseReading read_noise();

// What one child's surroundings were: "load_avg_before" and "load_avg_after" ([1, 5, 15]
// minutes), "other_cpu_ms" (every CPU's busy time between the readings less the child's own
// CPU time) and "other_cpus" (that over the child's wall time: how many CPUs the other
// processes kept busy on average), "governor", "mhz_before" and "mhz_after" where exposed.
nlohmann::json noise_json(const NoiseReading& before, const NoiseReading& after,
                          double child_wall_seconds, double child_cpu_seconds);

// /proc/stat's first line ("cpu  user nice system idle iowait irq softirq steal ...") as busy
// seconds at `ticks_per_second`; -1 for a line that is not one.
double busy_seconds_of_proc_stat_line(const std::string& line, double ticks_per_second);

}  // namespace rvr
