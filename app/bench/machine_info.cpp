// SPDX-License-Identifier: Apache-2.0
#include "app/bench/machine_info.h"

#include <sys/utsname.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <utility>

#include "app/bench/linux_files.h"

namespace rvr {

namespace {

// "key<tab>: value" lines of /proc/cpuinfo's first processor and the (physical id, core id)
// pairs of all of them.
struct CpuInfo {
  std::string model;
  int threads = 0;
  std::set<std::pair<std::string, std::string>> cores;
};

CpuInfo read_cpuinfo() {
  CpuInfo info;
  std::ifstream in("/proc/cpuinfo");
  std::string physical = "0";
  for (std::string line; std::getline(in, line);) {
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (key == "processor") ++info.threads;
    if (key == "model name" && info.model.empty()) info.model = value;
    if (key == "physical id") physical = value;
    if (key == "core id") info.cores.insert({physical, value});
  }
  return info;
}

std::string os_release_name() {
  std::ifstream in("/etc/os-release");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("PRETTY_NAME=", 0) == 0) {
      std::string v = line.substr(12);
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
      return v;
    }
  return "";
}

long long memory_bytes() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("MemTotal:", 0) == 0) return std::atoll(line.c_str() + 9) * 1024;
  return -1;
}

}  // namespace

int cpu_list_count(const std::string& list) {
  int count = 0;
  std::istringstream in(list);
  for (std::string part; std::getline(in, part, ',');) {
    if (part.empty()) return 0;
    const size_t dash = part.find('-');
    char* end = nullptr;
    const long lo = std::strtol(part.c_str(), &end, 10);
    if (end == part.c_str()) return 0;
    if (dash == std::string::npos) {
      if (*end != '\0') return 0;
      ++count;
      continue;
    }
    const long hi = std::strtol(part.c_str() + dash + 1, &end, 10);
    if (*end != '\0' || hi < lo) return 0;
    count += int(hi - lo + 1);
  }
  return count;
}

long long cache_size_bytes(const std::string& text) {
  char* end = nullptr;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || n < 0) return -1;
  const std::string unit = end;
  if (unit.empty()) return n;
  if (unit == "K") return n << 10;
  if (unit == "M") return n << 20;
  if (unit == "G") return n << 30;
  return -1;
}

nlohmann::json caches_json() {
  nlohmann::json caches = nlohmann::json::array();
  const std::string dir = "/sys/devices/system/cpu/cpu0/cache";
  std::error_code ec;
  for (int i = 0; std::filesystem::exists(dir + "/index" + std::to_string(i), ec); ++i) {
    const std::string index = dir + "/index" + std::to_string(i) + "/";
    const long long size = cache_size_bytes(first_line_of(index + "size"));
    const std::string level = first_line_of(index + "level");
    if (size < 0 || level.empty()) continue;
    caches.push_back({{"type", first_line_of(index + "type")},
                      {"level", std::atoi(level.c_str())},
                      {"size", size},
                      {"num_sharing", cpu_list_count(first_line_of(index + "shared_cpu_list"))}});
  }
  return caches;
}

nlohmann::json machine_json() {
  const CpuInfo cpu = read_cpuinfo();
  nlohmann::json m = nlohmann::json::object();
  if (!cpu.model.empty()) m["cpu_model"] = cpu.model;
  if (!cpu.cores.empty()) m["cores"] = cpu.cores.size();
  m["threads"] = cpu.threads > 0 ? unsigned(cpu.threads) : std::thread::hardware_concurrency();
  if (const long long bytes = memory_bytes(); bytes > 0) m["memory_bytes"] = bytes;
  utsname u{};
  if (uname(&u) == 0)
    m["kernel"] = std::string(u.sysname) + " " + u.release + " " + u.version + " " + u.machine;
  if (const std::string os = os_release_name(); !os.empty()) m["distribution"] = os;
  const std::string governor =
      first_line_of("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor");
  if (!governor.empty()) m["governor"] = governor;
  return m;
}

std::string machine_line(const nlohmann::json& context) {
  const nlohmann::json m = context.value("rvr_machine", nlohmann::json::object());
  std::ostringstream s;
  s << context.value("host_name", "?") << ": " << m.value("cpu_model", "?") << ", "
    << m.value("threads", 0) << " threads";
  if (m.contains("memory_bytes"))
    s << ", " << (m["memory_bytes"].get<long long>() + (1ll << 29)) / (1ll << 30) << " GiB";
  return s.str();
}

}  // namespace rvr
