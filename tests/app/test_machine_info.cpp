// SPDX-License-Identifier: Apache-2.0
// app/bench/machine_info.h, build_info.h and noise.h: what the results say of the machine,
// the build and the machine's business around each process, read from this machine as Linux
// exposes it, and their parsers on known text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "app/bench/bench_results.h"
#include "app/bench/build_info.h"
#include "app/bench/machine_info.h"
#include "app/bench/noise.h"

namespace rvr {
namespace {

TEST(MachineInfo, ParsesCpuListsAndCacheSizes) {
  EXPECT_EQ(cpu_list_count("0"), 1);
  EXPECT_EQ(cpu_list_count("0-1"), 2);
  EXPECT_EQ(cpu_list_count("0-3,8,10-11"), 7);
  EXPECT_EQ(cpu_list_count(""), 0);
  EXPECT_EQ(cpu_list_count("x"), 0);
  EXPECT_EQ(cpu_list_count("3-1"), 0);
  EXPECT_EQ(cache_size_bytes("32K"), 32768);
  EXPECT_EQ(cache_size_bytes("1M"), 1 << 20);
  EXPECT_EQ(cache_size_bytes("512"), 512);
  EXPECT_EQ(cache_size_bytes("K"), -1);
  EXPECT_EQ(cache_size_bytes("4Q"), -1);
}

TEST(MachineInfo, DescribesThisMachineAsLinuxDoesAndNothingElse) {
  const nlohmann::json m = machine_json();
  EXPECT_EQ(m["threads"].get<unsigned>(), std::thread::hardware_concurrency());
  EXPECT_FALSE(m.value("cpu_model", "").empty());
  EXPECT_GT(m.value("memory_bytes", 0ll), 0);
  EXPECT_EQ(m.value("kernel", "").rfind("Linux ", 0), 0u) << m.dump();
  // Caches and the governor where /sys has them, and then only.
  const bool sys_caches = std::filesystem::exists("/sys/devices/system/cpu/cpu0/cache/index0");
  EXPECT_EQ(!caches_json().empty(), sys_caches);
  for (const nlohmann::json& c : caches_json()) {
    EXPECT_GE(c["level"].get<int>(), 1);
    EXPECT_GT(c["size"].get<long long>(), 0);
  }
  const bool governor =
      std::filesystem::exists("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor");
  EXPECT_EQ(m.contains("governor"), governor);
  const nlohmann::json context = bench_context("/proc/self/exe");
  EXPECT_EQ(context.contains("cpu_scaling_enabled"), governor);
  EXPECT_EQ(context.contains("caches"), sys_caches);
  EXPECT_EQ(context["rvr_machine"], m);
  EXPECT_EQ(machine_line(context).find(context["host_name"].get<std::string>() + ": "), 0u);
}

TEST(BuildInfo, NamesCompilerFlagsTreeAndLibraryVersions) {
  const nlohmann::json b = build_json();
  for (const char* key : {"compiler", "flags", "cmake_build_type", "git_describe"})
    EXPECT_FALSE(b.value(key, "").empty()) << key;
  EXPECT_NE(b["flags"].get<std::string>().find("-ffp-contract=off"), std::string::npos)
      << "the top CMakeLists.txt's options are among the flags";
  EXPECT_EQ(b["libraries"]["embree"].get<std::string>().rfind("3.", 0), 0u) << b.dump();
  EXPECT_FALSE(b["libraries"].value("tbb", "").empty());
  EXPECT_FALSE(b["libraries"].value("openimageio", "").empty());
  EXPECT_EQ(mesa_version_of("4.5 (Compatibility Profile) Mesa 22.3.6"), "22.3.6");
  EXPECT_EQ(mesa_version_of("4.5 (Core Profile) Mesa 23.1.0-devel (git-abc)"), "23.1.0-devel");
  EXPECT_EQ(mesa_version_of("4.6.0 NVIDIA 535.54"), "");
}

TEST(Noise, ReadsTheLoadTheCpusBusyTimeAndWhatOthersTook) {
  EXPECT_DOUBLE_EQ(busy_seconds_of_proc_stat_line("cpu  100 20 30 4000 50 6 7 8 0 0", 100.0),
                   (100 + 20 + 30 + 6 + 7 + 8) / 100.0)
      << "idle and iowait are not busy";
  EXPECT_EQ(busy_seconds_of_proc_stat_line("cpu0 1 2 3 4 5 6 7 8", 100.0), -1.0);
  EXPECT_EQ(busy_seconds_of_proc_stat_line("cpu 1 2", 100.0), -1.0);

  const NoiseReading now = read_noise();
  EXPECT_GE(now.load_avg[0], 0.0);
  EXPECT_GT(now.busy_cpu_seconds, 0.0);
  NoiseReading before = now, after = now;
  before.busy_cpu_seconds = 100.0;
  after.busy_cpu_seconds = 103.0;  // 3 s of CPU in 2 s of wall, 1 s of it the child's
  after.load_avg = {2.5, 1.0, 0.5};
  const nlohmann::json j = noise_json(before, after, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(j["other_cpu_ms"].get<double>(), 2000.0);
  EXPECT_DOUBLE_EQ(j["other_cpus"].get<double>(), 1.0);
  EXPECT_EQ(j["load_avg_after"][0], 2.5);
  EXPECT_EQ(j.contains("governor"), !now.governor.empty());
  EXPECT_EQ(j.contains("mhz_before"), now.mean_mhz.has_value());
  // ticks round the child's own time: never below nothing
  EXPECT_EQ(noise_json(before, before, 2.0, 0.5)["other_cpu_ms"], 0.0);
}

}  // namespace
}  // namespace rvr
