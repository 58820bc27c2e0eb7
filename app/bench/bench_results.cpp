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
#include <set>
#include <sstream>
#include <thread>

#include "app/bench/build_info.h"
#include "app/bench/machine_info.h"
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
  const nlohmann::json machine = machine_json();
  nlohmann::json build = build_json();
  build["id"] = build_id(executable);
  build["build_type"] = build_type;
  nlohmann::json context = {{"date", now_iso8601()},
                            {"host_name", host},
                            {"executable", executable},
                            {"num_cpus", std::thread::hardware_concurrency()},
                            {"mhz_per_cpu", int(cpu_mhz())},
                            {"load_avg", {load[0], load[1], load[2]}},
                            {"library_build_type", build_type},
                            {"rvr_machine", machine},
                            {"rvr_build", build}};
  // Google Benchmark's fields, where the machine says: scaling is on unless the governor
  // holds the frequency at its top ("performance"), as Google Benchmark judges it.
  if (machine.contains("governor"))
    context["cpu_scaling_enabled"] = machine["governor"] != "performance";
  if (const nlohmann::json caches = caches_json(); !caches.empty()) context["caches"] = caches;
  return context;
}

void add_run_versions(nlohmann::json& context, const nlohmann::json& entries) {
  for (const nlohmann::json& e : entries)
    if (e.contains("gl_version") && e["gl_version"].is_string()) {
      const std::string mesa = mesa_version_of(e["gl_version"]);
      if (!mesa.empty()) {
        context["rvr_build"]["libraries"]["mesa"] = mesa;
        return;
      }
    }
}

bool build_is_per_scene(const BenchConfig& config) {
  return config.renderer.starts_with("raycast:");
}

nlohmann::json bench_entry(const BenchConfig& c, const nlohmann::json& stats,
                           const ChildResult& child) {
  const bool per_scene = build_is_per_scene(c);
  // Each timed frame: render + shade, and a rasterizer's build, which it redoes every frame.
  const nlohmann::json& per_frame = stats.at("frame_seconds");
  nlohmann::json frame_ms = nlohmann::json::array();
  double sum_ms = 0.0;
  for (size_t i = 0; i < per_frame.at("render").size(); ++i) {
    const double seconds = per_frame.at("render").at(i).get<double>() +
                           per_frame.at("shade").at(i).get<double>() +
                           (per_scene ? 0.0 : per_frame.at("build").at(i).get<double>());
    frame_ms.push_back(seconds * 1e3);
    sum_ms += seconds * 1e3;
  }
  if (frame_ms.empty()) throw_input_error("--stats holds no timed frame");
  const int frames = int(frame_ms.size());
  const double timed_wall = stats.value("timed_wall_seconds", 0.0);
  const double timed_cpu = stats.value("timed_cpu_seconds", 0.0);
  const int64_t baseline = stats.value("process_baseline_rss_bytes", int64_t(-1));
  const int64_t peak = stats.value("render_peak_rss_bytes", int64_t(-1));
  nlohmann::json e = {
      {"name", c.name()},
      {"run_name", c.name()},
      {"run_type", "iteration"},
      {"repetitions", c.processes},
      {"repetition_index", 0},
      {"threads", 1},
      {"iterations", frames},
      // Google Benchmark's time per iteration: the mean of the timed frames
      {"real_time", sum_ms / frames},
      {"cpu_time", timed_cpu * 1e3 / frames},
      {"time_unit", "ms"},
      {"label", c.renderer_label()},
      {"triangles", stats.value("triangles", uint64_t(0))},
      {"pixels", uint64_t(c.width) * uint64_t(c.height)},
      {"spp", c.spp},
      {"n", c.n},
      {"build_per_scene", per_scene ? 1 : 0},
      {"frame_ms", frame_ms},
      {"warmup_frames", stats.value("warmup", 0)},
      // how many CPUs the timed frames kept busy
      {"cpu_utilisation", timed_wall > 0 ? timed_cpu / timed_wall : 0.0},
      {"child_wall_ms", child.wall_seconds * 1e3},
      {"child_cpu_ms", child.cpu_seconds * 1e3},
      {"rss_baseline_bytes", baseline},
      {"rss_peak_bytes", peak},
      {"rss_above_baseline_bytes", baseline >= 0 && peak >= 0 ? peak - baseline : -1}};
  // Each phase (load, build, render, shade, write, and any other --stats names) in ms: the
  // median of the timed frames, and loading and writing once.
  for (const auto& [phase, seconds] : stats.at("seconds").items())
    e[phase + "_ms"] = seconds.get<double>() * 1e3;
  const double once = seconds_field(stats, "load") + seconds_field(stats, "write");
  // Starting the process (the loader, the libraries' constructors), before any phase.
  const double startup = std::max(0.0, stats.value("process_startup_seconds", 0.0));
  e["startup_ms"] = startup * 1e3;
  // What the child's wall time holds beyond starting, loading, its frames (warm-up and
  // timed) and writing: its exit (freeing, unmapping), writing --stats.
  const double frames_wall = timed_wall + stats.value("warmup_wall_seconds", 0.0);
  e["unaccounted_ms"] = (child.wall_seconds - startup - once - frames_wall) * 1e3;
  for (const auto& [category, bytes] : stats.at("memory").items())
    e["ledger_" + category + "_peak_bytes"] = bytes.at("peak_bytes");
  for (const auto& [counter, value] : stats.at("counters").items()) e[counter] = value;
  // The renderer's own words (gl:llvmpipe's GL_RENDERER and GL_VERSION, ...), as strings.
  const nlohmann::json text = stats.value("text", nlohmann::json::object());
  for (const auto& [key, value] : text.items()) e[key] = value;
  // The threads the renderer ran with (0 in the settings: every core), so a peer's count is named.
  const int threads = stats.value("settings", nlohmann::json::object()).value("threads", 0);
  e["render_threads"] = threads > 0 ? unsigned(threads) : std::thread::hardware_concurrency();
  e["rvr_config"] = c.to_json();
  // the pair in the configuration, where the report reads it, and beside it
  e["rvr_config"]["pair"] = e["pair"] = c.pair_key();
  return e;
}

nlohmann::json failed_entry(const BenchConfig& c, const std::string& message) {
  nlohmann::json config = c.to_json();
  config["pair"] = c.pair_key();
  return {{"name", c.name()},
          {"run_name", c.name()},
          {"run_type", "iteration"},
          {"repetitions", c.processes},
          {"repetition_index", 0},
          {"threads", 1},
          {"iterations", 0},
          {"real_time", 0.0},
          {"cpu_time", 0.0},
          {"time_unit", "ms"},
          {"error_occurred", true},
          {"error_message", message},
          {"label", c.renderer_label()},
          {"rvr_config", config},
          {"pair", c.pair_key()}};
}

nlohmann::json results_document(const nlohmann::json& context, const nlohmann::json& entries) {
  nlohmann::json document = {{"context", context}, {"benchmarks", entries}};
  add_document_header(document, kBenchResultsSchemaVersion);
  return document;
}

namespace {

// One file's repeat settings for a group: its processes, frames and warm-up (from its
// entries' rvr_config) and --until-stable's threshold (from its context).
std::string repeat_settings(const nlohmann::json& config, const nlohmann::json& context) {
  std::string text = std::to_string(config.value("processes", 1)) + " processes x " +
                     std::to_string(config.value("frames", 1)) + " frames after " +
                     std::to_string(config.value("warmup", 0)) + " warm-up";
  const nlohmann::json run = context.value("rvr_run", nlohmann::json::object());
  if (run.contains("until_stable_cv") && run["until_stable_cv"].is_number()) {
    std::ostringstream cv;
    cv << run["until_stable_cv"].get<double>() * 100.0;
    text += ", until stable under " + cv.str() + "%";
  }
  return text;
}

}  // namespace

nlohmann::json merge_result_files(const std::vector<std::string>& paths, bool allow_mixed) {
  if (paths.empty()) throw_input_error("no result files given");
  nlohmann::json merged = nlohmann::json::array();
  nlohmann::json context;
  std::string first_path, first_id, first_machine;
  std::map<std::string, std::string> file_of;  // entry name -> the file it came from
  // group -> (its repeat settings, the file that set them)
  std::map<std::string, std::pair<std::string, std::string>> settings_of;
  std::vector<std::string> machines;
  for (const std::string& path : paths) {
    const nlohmann::json doc =
        parse_json_file(path, "a results file (results.json, as rvr bench writes it)");
    if (!doc.is_object() || !doc.contains("benchmarks") || !doc["benchmarks"].is_array() ||
        !doc.contains("context"))
      throw_input_error(path, 0, "not a results file: expected \"context\" and \"benchmarks\"");
    const nlohmann::json& file_context = doc["context"];
    const std::string id =
        file_context.value("rvr_build", nlohmann::json::object()).value("id", "");
    if (id.empty()) throw_input_error(path, 0, "not an rvr results file: no context.rvr_build.id");
    const std::string machine = machine_line(file_context);
    if (first_path.empty()) {
      first_path = path;
      first_id = id;
      first_machine = machine;
      context = file_context;
    } else if (id != first_id) {
      throw_input_error(path + " comes from another build (" + id + ") than " + first_path + " (" +
                        first_id + "): results of different builds are not comparable");
    } else if (machine != first_machine && !allow_mixed) {
      throw_input_error(path + " comes from another machine (" + machine + ") than " + first_path +
                        " (" + first_machine +
                        "): --allow-mixed merges them, naming the machine of each entry");
    }
    // this file's machine, and those of the files a merged file was made of
    std::vector<std::string> its = {machine};
    for (const nlohmann::json& m : file_context.value("rvr_machines", nlohmann::json::array()))
      if (m.is_string()) its.push_back(m);
    for (const std::string& m : its)
      if (std::find(machines.begin(), machines.end(), m) == machines.end()) machines.push_back(m);
    std::set<std::string> names_here;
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
      if (e.value("run_type", "") == "iteration" && e.contains("repetition_index") &&
          e.contains("rvr_config") && e["rvr_config"].is_object()) {
        const std::string group = e["rvr_config"].value("group", "");
        const std::string mine = repeat_settings(e["rvr_config"], file_context);
        const auto [set, first] = settings_of.emplace(group, std::make_pair(mine, path));
        if (!first && set->second.first != mine && !allow_mixed)
          throw_input_error(path + " measured group " + group + " as " + mine + ", " +
                            set->second.second + " as " + set->second.first +
                            ": results of different repeat settings are not comparable "
                            "(--allow-mixed merges them)");
      }
      nlohmann::json entry = e;
      if (!entry.contains("rvr_machine")) entry["rvr_machine"] = machine;  // kept from a merge
      merged.push_back(std::move(entry));
    }
  }
  context["merged_from"] = paths;
  context["rvr_machines"] = machines;
  context["allow_mixed"] = allow_mixed;
  return results_document(context, merged);
}

void write_text_file(const std::string& path, const std::string& text) {
  OutputFile out(path);
  out.write(text);
  out.commit();
}

}  // namespace rvr
