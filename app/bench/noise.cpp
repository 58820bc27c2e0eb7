// SPDX-License-Identifier: Apache-2.0
#include "app/bench/noise.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/bench/linux_files.h"

namespace rvr {

namespace {

// The CPUs' current frequency in MHz, averaged: cpufreq's scaling_cur_freq (kHz) where the
// kernel has it, else /proc/cpuinfo's "cpu MHz" lines; none where neither says.
std::optional<double> mean_mhz() {
  const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
  double sum = 0.0;
  int count = 0;
  for (unsigned i = 0; i < cpus; ++i) {
    const std::string khz = first_line_of("/sys/devices/system/cpu/cpu" + std::to_string(i) +
                                          "/cpufreq/scaling_cur_freq");
    if (khz.empty()) continue;
    sum += std::atof(khz.c_str()) / 1e3;
    ++count;
  }
  if (count == 0) {
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);)
      if (line.rfind("cpu MHz", 0) == 0 && line.find(':') != std::string::npos) {
        sum += std::atof(line.c_str() + line.find(':') + 1);
        ++count;
      }
  }
  if (count == 0 || sum <= 0.0) return std::nullopt;
  return sum / count;
}

}  // namespace

double busy_seconds_of_proc_stat_line(const std::string& line, double ticks_per_second) {
  std::istringstream in(line);
  std::string label;
  in >> label;
  if (label != "cpu") return -1.0;
  // user nice system idle iowait irq softirq steal (guest times are inside user and nice)
  double field[8] = {};
  for (double& f : field)
    if (!(in >> f)) return -1.0;
  const double busy = field[0] + field[1] + field[2] + field[5] + field[6] + field[7];
  return busy / ticks_per_second;
}

NoiseReading read_noise() {
  NoiseReading r;
  double load[3] = {-1, -1, -1};
  if (getloadavg(load, 3) == 3)
    r.load_avg = {load[0], load[1], load[2]};
  else
    r.load_avg = {-1, -1, -1};
  r.busy_cpu_seconds =
      busy_seconds_of_proc_stat_line(first_line_of("/proc/stat"), double(sysconf(_SC_CLK_TCK)));
  r.governor = first_line_of("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor");
  r.mean_mhz = mean_mhz();
  return r;
}

nlohmann::json noise_json(const NoiseReading& before, const NoiseReading& after,
                          double child_wall_seconds, double child_cpu_seconds) {
  nlohmann::json j = {{"load_avg_before", before.load_avg}, {"load_avg_after", after.load_avg}};
  if (before.busy_cpu_seconds >= 0 && after.busy_cpu_seconds >= 0) {
    // Clock ticks round each CPU's time, so a quiet machine can read a little below zero.
    const double others =
        std::max(0.0, after.busy_cpu_seconds - before.busy_cpu_seconds - child_cpu_seconds);
    j["other_cpu_ms"] = others * 1e3;
    j["other_cpus"] = child_wall_seconds > 0 ? others / child_wall_seconds : 0.0;
  }
  if (!before.governor.empty()) j["governor"] = before.governor;
  if (before.mean_mhz) j["mhz_before"] = *before.mean_mhz;
  if (after.mean_mhz) j["mhz_after"] = *after.mean_mhz;
  return j;
}

}  // namespace rvr
