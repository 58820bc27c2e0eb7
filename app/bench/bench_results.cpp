// SPDX-License-Identifier: Apache-2.0
#include "app/bench/bench_results.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <thread>

#include "app/cli/json_document.h"
#include "common/util/error.h"
#include "common/util/json_text.h"
#include "common/util/output_file.h"

namespace rvr {

namespace {

// FNV-1a over the executable's bytes: the same binary on any machine, another one otherwise.
std::string build_id(const std::string& executable) {
  std::ifstream in(executable, std::ios::binary);
  uint64_t h = 14695981039346656037ull;
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), std::streamsize(buffer.size())) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= uint8_t(buffer[size_t(i)]);
      h *= 1099511628211ull;
    }
  }
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

double cpu_mhz() {
  std::ifstream info("/proc/cpuinfo");
  std::string line;
  while (std::getline(info, line))
    if (line.rfind("cpu MHz", 0) == 0 && line.find(':') != std::string::npos)
      return std::atof(line.c_str() + line.find(':') + 1);
  return 0.0;
}

std::string now_iso8601() {
  const std::time_t t = std::time(nullptr);
  std::tm local{};
  localtime_r(&t, &local);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S%z", &local);
  return text;
}

double seconds_field(const nlohmann::json& stats, const char* phase) {
  return stats.at("seconds").value(phase, 0.0);
}

}  // namespace

nlohmann::json bench_context(const std::string& executable) {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
#ifdef NDEBUG
  const char* build_type = "release";
#else
  const char* build_type = "debug";
#endif
  return {{"date", now_iso8601()},
          {"host_name", host},
          {"executable", executable},
          {"num_cpus", std::thread::hardware_concurrency()},
          {"mhz_per_cpu", int(cpu_mhz())},
          {"cpu_scaling_enabled", false},
          {"caches", nlohmann::json::array()},
          {"load_avg", {load[0], load[1], load[2]}},
          {"library_build_type", build_type},
          {"rvr_build",
           {{"id", build_id(executable)}, {"compiler", __VERSION__}, {"build_type", build_type}}}};
}

bool build_is_per_scene(const BenchConfig& config) {
  return config.renderer.starts_with("raycast:");
}

nlohmann::json bench_entry(const BenchConfig& c, const nlohmann::json& stats,
                           const ChildResult& child) {
  const double build = seconds_field(stats, "build"), render = seconds_field(stats, "render"),
               shade = seconds_field(stats, "shade");
  const double frame = render + shade + (build_is_per_scene(c) ? 0.0 : build);
  const int64_t baseline = stats.value("process_baseline_rss_bytes", int64_t(-1));
  const int64_t peak = stats.value("render_peak_rss_bytes", int64_t(-1));
  nlohmann::json e = {
      {"name", c.name()},
      {"run_name", c.name()},
      {"run_type", "iteration"},
      {"repetitions", 1},
      {"repetition_index", 0},
      {"threads", 1},
      {"iterations", c.repeat},
      {"real_time", frame * 1e3},
      {"cpu_time", stats.value("render_cpu_seconds_per_frame", 0.0) * 1e3},
      {"time_unit", "ms"},
      {"label", c.renderer_label()},
      {"triangles", stats.value("triangles", uint64_t(0))},
      {"pixels", uint64_t(c.width) * uint64_t(c.height)},
      {"spp", c.spp},
      {"n", c.n},
      {"build_per_scene", build_is_per_scene(c) ? 1 : 0},
      {"frame_ms", frame * 1e3},
      {"child_wall_ms", child.wall_seconds * 1e3},
      {"child_cpu_ms", child.cpu_seconds * 1e3},
      {"rss_baseline_bytes", baseline},
      {"rss_peak_bytes", peak},
      {"rss_above_baseline_bytes", baseline >= 0 && peak >= 0 ? peak - baseline : -1}};
  // Each phase (load, build, render, shade, write, and any other --stats names) in ms.
  double phases = 0.0;
  for (const auto& [phase, seconds] : stats.at("seconds").items()) {
    e[phase + "_ms"] = seconds.get<double>() * 1e3;
    phases += seconds.get<double>() * (phase == "load" || phase == "write" ? 1.0 : c.repeat);
  }
  // Starting the process (the loader, the libraries' constructors), before any phase.
  const double startup = std::max(0.0, stats.value("process_startup_seconds", 0.0));
  e["startup_ms"] = startup * 1e3;
  // What the child's wall time holds beyond starting and its phases: its exit (freeing,
  // unmapping), writing --stats, the repeats' bookkeeping.
  e["unaccounted_ms"] = (child.wall_seconds - startup - phases) * 1e3;
  for (const auto& [category, bytes] : stats.at("memory").items())
    e["ledger_" + category + "_peak_bytes"] = bytes.at("peak_bytes");
  for (const auto& [counter, value] : stats.at("counters").items()) e[counter] = value;
  // The threads the renderer ran with (0 in the settings: every core), so a peer's count is named.
  const int threads = stats.value("settings", nlohmann::json::object()).value("threads", 0);
  e["render_threads"] = threads > 0 ? unsigned(threads) : std::thread::hardware_concurrency();
  e["rvr_config"] = c.to_json();
  return e;
}

nlohmann::json failed_entry(const BenchConfig& c, const std::string& message) {
  return {{"name", c.name()},
          {"run_name", c.name()},
          {"run_type", "iteration"},
          {"repetitions", 1},
          {"repetition_index", 0},
          {"threads", 1},
          {"iterations", 0},
          {"real_time", 0.0},
          {"cpu_time", 0.0},
          {"time_unit", "ms"},
          {"error_occurred", true},
          {"error_message", message},
          {"label", c.renderer_label()},
          {"rvr_config", c.to_json()}};
}

nlohmann::json results_document(const nlohmann::json& context, const nlohmann::json& entries) {
  nlohmann::json document = {{"context", context}, {"benchmarks", entries}};
  add_document_header(document, kBenchResultsSchemaVersion);
  return document;
}

nlohmann::json merge_result_files(const std::vector<std::string>& paths) {
  if (paths.empty()) throw_input_error("no result files given");
  nlohmann::json merged = nlohmann::json::array();
  nlohmann::json context;
  std::string first_path, first_id;
  std::map<std::string, std::string> file_of;  // entry name -> the file it came from
  for (const std::string& path : paths) {
    const nlohmann::json doc =
        parse_json_file(path, "a results file (results.json, as rvr bench writes it)");
    if (!doc.is_object() || !doc.contains("benchmarks") || !doc["benchmarks"].is_array() ||
        !doc.contains("context"))
      throw_input_error(path, 0, "not a results file: expected \"context\" and \"benchmarks\"");
    const std::string id =
        doc["context"].value("rvr_build", nlohmann::json::object()).value("id", "");
    if (id.empty()) throw_input_error(path, 0, "not an rvr results file: no context.rvr_build.id");
    if (first_path.empty()) {
      first_path = path;
      first_id = id;
      context = doc["context"];
    } else if (id != first_id) {
      throw_input_error(path + " comes from another build (" + id + ") than " + first_path + " (" +
                        first_id + "): results of different builds are not comparable");
    }
    for (const nlohmann::json& e : doc["benchmarks"]) {
      const std::string name = e.value("name", "");
      if (name.empty()) throw_input_error(path, 0, "an entry without a name");
      // A configuration's repetitions share its name (Google Benchmark's schema): one entry
      // per repetition index.
      const std::string key =
          name + (e.contains("repetition_index")
                      ? " (repetition " + std::to_string(e.value("repetition_index", 0)) + ")"
                      : "");
      const auto [it, fresh] = file_of.emplace(key, path);
      if (!fresh)
        throw_input_error(key + " is in " + it->second + " and again in " + path +
                          ": each configuration once");
      merged.push_back(e);
    }
  }
  context["merged_from"] = paths;
  return results_document(context, merged);
}

void write_text_file(const std::string& path, const std::string& text) {
  OutputFile out(path);
  out.write(text);
  out.commit();
}

}  // namespace rvr
