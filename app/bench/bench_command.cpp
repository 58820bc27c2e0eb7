// SPDX-License-Identifier: Apache-2.0
// rvr bench and rvr bench-one: the sweep's configurations, each measured in a child process
// (app/bench/measure.h), written as Google Benchmark JSON (app/bench/bench_results.h).
#include "app/bench/bench_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <ostream>

#include "app/bench/bench_progress.h"
#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "app/bench/crossover.h"
#include "app/bench/measure.h"
#include "app/bench/sweep.h"
#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "common/util/error.h"

namespace rvr {

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string bench_one_line(const std::string& exe, const BenchConfig& c, const std::string& out) {
  std::string line = shell_quote(exe) + " bench-one --group " + shell_quote(c.group) + " --axis " +
                     c.axis + " --family " + shell_quote(c.family) + " --renderer " +
                     c.renderer_label() + " --n " + std::to_string(c.n) + " --size " +
                     c.size_text() + " --spp " + std::to_string(c.spp) + " --repeat " +
                     std::to_string(c.repeat) + (c.stream ? " --stream" : "") + " --out " +
                     shell_quote(out);
  return line;
}

// Runs the sweep's entries and its crossovers' bisections, reusing what was measured.
class SweepRunner {
 public:
  SweepRunner(std::string exe, double timeout, BenchProgress& progress)
      : exe_(std::move(exe)), timeout_(timeout), progress_(progress) {}

  const nlohmann::json& run(const BenchConfig& c) {
    progress_.start(c.name(), estimate_seconds(c));
    ChildResult child;
    nlohmann::json entry = measure(
        c, exe_, timeout_, [&](double elapsed) { progress_.tick(elapsed); }, child);
    progress_.finish(summary(entry), child.wall_seconds);
    if (entry.value("error_occurred", false)) ++failed_;
    entries_.push_back(std::move(entry));
    return entries_.back();
  }

  void bisect(const Crossover& x) {
    bisect_crossover(x, [&](const BenchConfig& c) -> const nlohmann::json& { return measured(c); });
  }

  const std::vector<nlohmann::json>& entries() const { return entries_; }
  int failed() const { return failed_; }

 private:
  // An entry of the same renderer, scene, size and spp from any group, else a new one.
  const nlohmann::json& measured(const BenchConfig& want) {
    for (const nlohmann::json& e : entries_)
      if (BenchConfig::from_json(e["rvr_config"]).renders_the_same_as(want)) return e;
    progress_.expect(estimate_seconds(want));
    return run(want);
  }

  std::string exe_;
  double timeout_;
  BenchProgress& progress_;
  std::vector<nlohmann::json> entries_;
  int failed_ = 0;
};

// bench/report/peers.sh with this build's benchmarks (the folder that holds this rvr), at the
// sweep's threads and rounds; its entries, or none (with a note naming its log) when it fails,
// e.g. where embree-tools' viewer_stream is missing: the report's targets then say which peer
// is missing.
nlohmann::json measure_peers(const std::string& exe, const std::string& out_dir,
                             const nlohmann::json& peers, std::ostream& log) {
  const std::string build = std::filesystem::path(exe).parent_path().string();
  const std::string out = out_dir + "/" + std::string(kPeersGroup) + ".json";
  const std::string log_path = out_dir + "/" + std::string(kPeersGroup) + ".log";
  const int threads = peers["threads"], rounds = peers["rounds"];
  log << "peers: bench/report/peers.sh, " << threads << " threads, best of " << rounds
      << " rounds (log: " << log_path << ")\n";
  const ChildResult child =
      run_child({"/bin/sh", bench_data_dir() + "/report/peers.sh", out_dir + "/results.json", out,
                 build, std::to_string(threads), std::to_string(rounds)},
                log_path, 3600.0);
  std::ifstream in(out);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (child.exit_code != 0 || doc.is_discarded() || !doc.contains("benchmarks")) {
    log << "note: the peers were not measured (peers.sh exit " << child.exit_code << ", see "
        << log_path << ")\n";
    return nlohmann::json::array();
  }
  log << "peers: " << doc["benchmarks"].size() << " entries in " << child.wall_seconds << " s\n";
  return doc["benchmarks"];
}

int default_repeat(const std::string& sweep_path) {
  std::ifstream in(sweep_path);
  const nlohmann::json root = nlohmann::json::parse(in, nullptr, false);
  if (root.is_discarded()) return 3;
  return root.value("defaults", nlohmann::json::object()).value("repeat", 3);
}

}  // namespace

std::string bench_data_dir() {
  const std::filesystem::path installed =
      std::filesystem::path(this_executable()).parent_path().parent_path() /
      RVR_INSTALLED_BENCH_DIR;
  std::error_code error;
  if (std::filesystem::is_regular_file(installed / "sweep.json", error)) return installed.string();
  return RVR_BENCH_DIR;
}

int run_bench(const BenchCommand& command, std::ostream& log) {
  const std::string exe = this_executable();
  const std::string sweep_path =
      command.sweep.empty() ? bench_data_dir() + "/sweep.json" : command.sweep;
  const RendererRegistry registry = all_renderers();
  const Sweep sweep = load_sweep(sweep_path, command.quick, command.only, registry);
  std::vector<Crossover> crossovers;
  for (const nlohmann::json& x : sweep.crossovers)
    crossovers.push_back(Crossover::from_json(x, default_repeat(sweep_path)));
  const std::string out_dir = std::filesystem::absolute(command.out_dir).string();

  if (command.list) {
    // One line per configuration, each writing its own results file into the out folder.
    log << "# rvr bench --list: " << sweep_path << (command.quick ? " (quick)" : "") << "\n";
    for (const std::string& note : sweep.notes) log << "# " << note << "\n";
    for (const BenchConfig& c : sweep.configs) log << bench_one_line(exe, c, out_dir) << "\n";
    for (const Crossover& x : crossovers) {
      log << "# " << x.name << ": a grid over n in place of the bisection (rvr bench bisects)\n";
      for (uint64_t n : x.grid())
        for (const std::string& label : {x.a, x.b})
          log << bench_one_line(exe, x.config(label, n), out_dir) << "\n";
    }
    return kExitSuccess;
  }
  if (sweep.configs.empty() && crossovers.empty())
    throw_input_error(sweep_path + ": no configuration matches" +
                      (command.only.empty() ? std::string() : " --only '" + command.only + "'"));
  // Refuse an unwritable folder now, not after an hour of measuring.
  write_text_file(out_dir + "/.rvr-bench-writable", "");
  std::filesystem::remove(out_dir + "/.rvr-bench-writable");

  for (const std::string& note : sweep.notes) log << "note: " << note << "\n";
  // Redrawn in place on a terminal outside CI, else plain lines into the log.
  const bool terminal = show_progress(ProgressMode::Auto);
  BenchProgress progress(terminal ? std::cerr : log, terminal);
  for (const BenchConfig& c : sweep.configs) progress.expect(estimate_seconds(c));
  const nlohmann::json context = bench_context(exe);
  SweepRunner runner(exe, command.timeout_seconds, progress);
  for (const BenchConfig& c : sweep.configs) runner.run(c);
  for (const Crossover& x : crossovers) runner.bisect(x);
  progress.close();

  // One file per group, in the order the groups first appear, and all of them together.
  std::vector<std::string> groups;
  std::map<std::string, nlohmann::json> by_group;
  nlohmann::json all = nlohmann::json::array();
  for (const nlohmann::json& e : runner.entries()) {
    const std::string g = BenchConfig::from_json(e["rvr_config"]).group;
    if (!by_group.count(g)) groups.push_back(g);
    by_group[g].push_back(e);
    all.push_back(e);
  }
  write_text_file(out_dir + "/results.json", results_document(context, all).dump(2) + "\n");
  if (!sweep.peers.is_null()) {
    // The peers outside the registry, in the same run: peers.sh reads results.json's context
    // and writes their entries, which join the sweep's.
    nlohmann::json peers = measure_peers(exe, out_dir, sweep.peers, log);
    if (!peers.empty()) {
      groups.emplace_back(kPeersGroup);
      for (nlohmann::json& e : peers) {
        by_group[std::string(kPeersGroup)].push_back(e);
        all.push_back(std::move(e));
      }
      write_text_file(out_dir + "/results.json", results_document(context, all).dump(2) + "\n");
    }
  }
  for (const std::string& g : groups)
    write_text_file(out_dir + "/" + g + ".json",
                    results_document(context, by_group[g]).dump(2) + "\n");
  log << "wrote " << out_dir << "/results.json: " << all.size() << " entries in " << groups.size()
      << " groups (" << runner.failed() << " failed), and one file per group\n";
  return runner.failed() == 0 ? kExitSuccess : kExitFailure;
}

int run_bench_one(const BenchOneCommand& command, std::ostream& log) {
  const BenchConfig& c = command.config;
  const RendererRegistry registry = all_renderers();
  if (!registry.contains(c.renderer)) registry.create(c.renderer);  // throws, naming the known
  const std::string exe = this_executable();
  const std::string path = command.out_dir + "/" + c.file_stem() + ".json";
  write_text_file(path + ".rvr-writable", "");  // refuse an unwritable folder before measuring
  std::filesystem::remove(path + ".rvr-writable");
  ChildResult child;
  const nlohmann::json entry = measure(c, exe, command.timeout_seconds, nullptr, child);
  write_text_file(
      path, results_document(bench_context(exe), nlohmann::json::array({entry})).dump(2) + "\n");
  log << c.name() << ": " << summary(entry) << "\nwrote " << path << "\n";
  return entry.value("error_occurred", false) ? kExitFailure : kExitSuccess;
}

}  // namespace rvr
