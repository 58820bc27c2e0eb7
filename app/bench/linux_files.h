// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reading what Linux says of the machine in /proc and /sys, one line at a time.
#include <fstream>
#include <string>

namespace rvr {

// The first line of a file such as /sys/devices/system/cpu/cpu0/cpufreq/scaling_governor;
// "" where it is missing or unreadable (a machine that does not expose it).
inline std::string first_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace rvr
