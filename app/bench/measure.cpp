// SPDX-License-Identifier: Apache-2.0
#include "app/bench/measure.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/bench/bench_results.h"
#include "app/bench/noise.h"
#include "app/bench/repetitions.h"
#include "app/bench/sweep.h"
#include "common/util/error.h"

namespace rvr {

namespace {

// The `rvr render` line that measures one configuration.
std::vector<std::string> render_arguments(const std::string& exe, const BenchConfig& c,
                                          const std::string& scratch) {
  std::vector<std::string> args = {exe,
                                   "render",
                                   c.scene,
                                   "--renderer",
                                   c.renderer,
                                   "--size",
                                   c.size_text(),
                                   "--spp",
                                   std::to_string(c.spp),
                                   "--repeat",
                                   std::to_string(c.frames),
                                   "--warmup",
                                   std::to_string(c.warmup),
                                   "--stats",
                                   scratch + "/stats.json",
                                   "--out",
                                   scratch + "/image.png",
                                   "--no-progress"};  // measured as no one watches
  if (c.deferred) args.emplace_back("--deferred");
  if (c.stream) args.emplace_back("--stream");
  return args;
}

// The last lines of a child's log, for a failed configuration's message.
std::string log_tail(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "(no output)" : last;
}

}  // namespace

double estimate_seconds(const BenchConfig& c) {
  const double triangles = double(scene_triangle_count(c.scene));
  const double samples = double(c.width) * double(c.height) * double(c.spp);
  return 0.3 + triangles * 3e-7 +
         (c.frames + c.warmup) * (0.01 + triangles * 3e-7 + samples * 2e-8);
}

nlohmann::json measure(const BenchConfig& c, int repetition, const std::string& exe,
                       double timeout_seconds, const std::function<void(double)>& while_waiting,
                       ChildResult& child) {
  char pattern[] = "/tmp/rvr-bench-XXXXXX";
  if (!mkdtemp(pattern)) throw_input_error("cannot make a scratch folder in /tmp");
  const std::string scratch = pattern;
  const std::string log = scratch + "/log.txt";
  nlohmann::json entry;
  const NoiseReading before = read_noise();
  child = run_child(render_arguments(exe, c, scratch), log, timeout_seconds, while_waiting);
  const NoiseReading after = read_noise();
  if (child.timed_out) {
    entry = failed_entry(c, "timed out after " + std::to_string(int(timeout_seconds)) + " s");
  } else if (child.exit_code != 0) {
    entry = failed_entry(
        c, child.signal ? "killed by signal " + std::to_string(child.signal) : log_tail(log));
  } else {
    std::ifstream stats_file(scratch + "/stats.json");
    try {
      entry = bench_entry(c, nlohmann::json::parse(stats_file), child);
    } catch (const std::exception& e) {  // a JSON error, or no timed frame in it
      entry = failed_entry(c, std::string("unreadable --stats: ") + e.what());
    }
  }
  entry["repetition_index"] = repetition;
  entry["noise"] = noise_json(before, after, child.wall_seconds, child.cpu_seconds);
  if (!entry.value("error_occurred", false)) {
    const std::string reason = noise_reason(entry);
    if (!reason.empty()) {
      entry["noisy"] = true;
      entry["noise_reason"] = reason;
    }
  }
  std::error_code ec;
  std::filesystem::remove_all(scratch, ec);
  return entry;
}

std::string summary(const nlohmann::json& entry) {
  if (entry.value("error_occurred", false)) return "failed: " + entry.value("error_message", "");
  std::ostringstream s;
  s.precision(3);
  s << entry["real_time"].get<double>() << " ms per frame";
  if (entry.value("build_per_scene", 0) == 1)
    s << ", build " << entry.value("build_ms", 0.0) << " ms";
  return s.str();
}

}  // namespace rvr
