// SPDX-License-Identifier: Apache-2.0
// rvr bench and rvr bench-one: the sweep's configurations, each measured in a child process
// (app/bench/measure.h), written as Google Benchmark JSON (app/bench/bench_results.h).
#include "app/bench/bench_command.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <ostream>
#include <sstream>

#include "app/bench/bench_progress.h"
#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "app/bench/crossover.h"
#include "app/bench/interleave.h"
#include "app/bench/measure.h"
#include "app/bench/repetitions.h"
#include "app/bench/samples_csv.h"
#include "app/bench/sweep.h"
#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "common/util/clock.h"
#include "common/util/error.h"

namespace rvr {

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A number as a command line takes it: "5", "2.5".
std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string bench_one_line(const std::string& exe, const BenchConfig& c, const std::string& out,
                           const Stability& stability) {
  std::string line = shell_quote(exe) + " bench-one --group " + shell_quote(c.group) + " --axis " +
                     c.axis + " --family " + shell_quote(c.family) + " --renderer " +
                     c.renderer_label() + " --n " + std::to_string(c.n) + " --size " +
                     c.size_text() + " --spp " + std::to_string(c.spp) + " --processes " +
                     std::to_string(c.processes) + " --frames " + std::to_string(c.frames) +
                     " --warmup " + std::to_string(c.warmup) + (c.stream ? " --stream" : "");
  if (stability.max_cv > 0)
    line += " --until-stable=" + number_text(stability.max_cv * 100.0) + " --stable-budget " +
            number_text(stability.budget_seconds);
  return line + " --out " + shell_quote(out);
}

// One configuration's measurement: its repetitions (one entry per child process, a failed one
// with error_occurred) and, when none failed, their aggregates.
struct Measured {
  BenchConfig config;
  std::vector<nlohmann::json> iterations;
  nlohmann::json aggregates = nlohmann::json::array();

  bool failed() const { return aggregates.empty(); }
  // What a crossover reads: the median of the repetitions, or the (last) failed entry.
  const nlohmann::json& representative() const {
    return failed() ? iterations.back() : aggregates.at(1);
  }
};

// Runs the sweep's configurations pair by pair (app/bench/interleave.h) and its crossovers'
// bisections, reusing what was measured.
class SweepRunner {
 public:
  SweepRunner(std::string exe, double timeout, uint64_t seed, Stability stability,
              BenchProgress& progress)
      : exe_(std::move(exe)),
        timeout_(timeout),
        seed_(seed),
        stability_(stability),
        progress_(progress) {}

  // Every configuration, the members of each pair interleaved.
  void run(const std::vector<BenchConfig>& configs) {
    for (const Pair& pair : pairs_of(configs)) {
      std::vector<BenchConfig> members;
      for (size_t i : pair.members) members.push_back(configs[i]);
      run_pair_of(members);
    }
  }

  // The representative entries of these configurations: measured ones where they are (any
  // entry of the same renderer, scene, size and spp, from any group), the others measured
  // now, together, as one pair.
  std::vector<nlohmann::json> entries_for(const std::vector<BenchConfig>& want) {
    std::vector<BenchConfig> missing;
    for (const BenchConfig& c : want)
      if (!find(c)) missing.push_back(c);
    for (const BenchConfig& c : missing)
      for (int k = 0; k < c.processes; ++k) progress_.expect(estimate_seconds(c));
    if (!missing.empty()) run_pair_of(missing);
    std::vector<nlohmann::json> out;
    for (const BenchConfig& c : want) out.push_back(find(c)->representative());
    return out;
  }

  void bisect(const Crossover& x) {
    bisect_crossover(x, [&](const std::vector<BenchConfig>& want) { return entries_for(want); });
  }

  // Each configuration's repetitions, then its aggregates, in the order they were measured.
  std::vector<nlohmann::json> entries() const {
    std::vector<nlohmann::json> out;
    for (const Measured& m : measured_) {
      out.insert(out.end(), m.iterations.begin(), m.iterations.end());
      for (const nlohmann::json& a : m.aggregates) out.push_back(a);
    }
    return out;
  }
  int failed() const {
    int n = 0;
    for (const Measured& m : measured_) n += m.failed() ? 1 : 0;
    return n;
  }

 private:
  const Measured* find(const BenchConfig& want) const {
    for (const Measured& m : measured_)
      if (m.config.renders_the_same_as(want)) return &m;
    return nullptr;
  }

  // The configurations of one pair (the same processes each), interleaved process by process.
  void run_pair_of(const std::vector<BenchConfig>& members) {
    const int64_t start = monotonic_ns();
    const int processes = members.front().processes;
    const std::vector<std::vector<nlohmann::json>> runs = run_pair(
        members.size(), processes, seed_, members.front().pair_key(), stability_,
        [&](size_t m, int k) { return run_process(members[m], k); },
        [&] { return double(monotonic_ns() - start) * 1e-9; });
    for (size_t m = 0; m < members.size(); ++m) {
      Measured done{members[m], runs[m]};
      const int count = int(done.iterations.size());
      bool any_failed = false;
      for (nlohmann::json& e : done.iterations) {
        e["repetitions"] = count;
        any_failed = any_failed || e.value("error_occurred", false);
      }
      if (!any_failed) done.aggregates = aggregate_entries(done.iterations);
      measured_.push_back(std::move(done));
    }
  }

  nlohmann::json run_process(const BenchConfig& c, int k) {
    if (k >= c.processes) progress_.expect(estimate_seconds(c));  // a round --until-stable added
    progress_.start(c.name() + " #" + std::to_string(k + 1), estimate_seconds(c));
    ChildResult child;
    nlohmann::json entry = measure(
        c, k, exe_, timeout_, [&](double elapsed) { progress_.tick(elapsed); }, child);
    entry["order_index"] = order_++;
    progress_.finish(summary(entry), child.wall_seconds);
    return entry;
  }

  std::string exe_;
  double timeout_;
  uint64_t seed_;
  Stability stability_;
  BenchProgress& progress_;
  std::vector<Measured> measured_;
  int order_ = 0;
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

// The run's own settings, in the results' context: the seed of its order, whether it was the
// quick sweep, and --until-stable's threshold and budget (null when off).
nlohmann::json run_context(uint64_t seed, bool quick, const Stability& stability) {
  return {{"seed", seed},
          {"quick", quick},
          {"until_stable_cv", stability.max_cv > 0 ? nlohmann::json(stability.max_cv) : nullptr},
          {"stable_budget_seconds", stability.budget_seconds}};
}

uint64_t seed_from_clock() {
  return uint64_t(std::chrono::system_clock::now().time_since_epoch().count());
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
  const Stability stability = stability_of(command.until_stable_percent, command.stable_budget);
  std::vector<Crossover> crossovers;
  for (const nlohmann::json& x : sweep.crossovers) crossovers.push_back(Crossover::from_json(x));
  const std::string out_dir = std::filesystem::absolute(command.out_dir).string();

  if (command.list) {
    // One line per configuration, each writing its own results file into the out folder.
    log << "# rvr bench --list: " << sweep_path << (command.quick ? " (quick)" : "") << "\n";
    for (const std::string& note : sweep.notes) log << "# " << note << "\n";
    for (const BenchConfig& c : sweep.configs)
      log << bench_one_line(exe, c, out_dir, stability) << "\n";
    for (const Crossover& x : crossovers) {
      log << "# " << x.name << ": a grid over n in place of the bisection (rvr bench bisects)\n";
      for (uint64_t n : x.grid())
        for (const std::string& label : {x.a, x.b})
          log << bench_one_line(exe, x.config(label, n), out_dir, stability) << "\n";
    }
    return kExitSuccess;
  }
  if (sweep.configs.empty() && crossovers.empty())
    throw_input_error(sweep_path + ": no configuration matches" +
                      (command.only.empty() ? std::string() : " --only '" + command.only + "'"));
  // Refuse an unwritable folder now, not after an hour of measuring.
  write_text_file(out_dir + "/.rvr-bench-writable", "");
  std::filesystem::remove(out_dir + "/.rvr-bench-writable");

  const uint64_t seed = command.seed ? *command.seed : seed_from_clock();
  log << "seed " << seed << " (--seed " << seed << " runs the same order)\n";
  for (const std::string& note : sweep.notes) log << "note: " << note << "\n";
  // Redrawn in place on a terminal outside CI, else plain lines into the log.
  const bool terminal = show_progress(ProgressMode::Auto);
  BenchProgress progress(terminal ? std::cerr : log, terminal);
  for (const BenchConfig& c : sweep.configs)
    for (int k = 0; k < c.processes; ++k) progress.expect(estimate_seconds(c));
  nlohmann::json context = bench_context(exe);
  context["rvr_run"] = run_context(seed, command.quick, stability);
  SweepRunner runner(exe, command.timeout_seconds, seed, stability, progress);
  runner.run(sweep.configs);
  for (const Crossover& x : crossovers) runner.bisect(x);
  progress.close();

  add_run_versions(context, runner.entries());
  // One file per group, in the order the groups first appear, and all of them together.
  std::vector<std::string> groups;
  std::map<std::string, nlohmann::json> by_group;
  nlohmann::json all = nlohmann::json::array();
  for (const nlohmann::json& e : runner.entries()) {
    const std::string g = e.at("rvr_config").at("group");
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
  write_text_file(out_dir + "/samples.csv", samples_csv(all));
  log << "wrote " << out_dir << "/results.json: " << all.size() << " entries in " << groups.size()
      << " groups (" << runner.failed() << " configurations failed), one file per group, and "
      << out_dir << "/samples.csv\n";
  return runner.failed() == 0 ? kExitSuccess : kExitFailure;
}

int run_bench_one(const BenchOneCommand& command, std::ostream& log) {
  const BenchConfig& c = command.config;
  const RendererRegistry registry = all_renderers();
  if (!registry.contains(c.renderer)) registry.create(c.renderer);  // throws, naming the known
  const Stability stability = stability_of(command.until_stable_percent, command.stable_budget);
  const std::string exe = this_executable();
  const std::string path = command.out_dir + "/" + c.file_stem() + ".json";
  write_text_file(path + ".rvr-writable", "");  // refuse an unwritable folder before measuring
  std::filesystem::remove(path + ".rvr-writable");
  BenchProgress progress(log, false);
  for (int k = 0; k < c.processes; ++k) progress.expect(estimate_seconds(c));
  nlohmann::json context = bench_context(exe);
  context["rvr_run"] = run_context(0, false, stability);
  SweepRunner runner(exe, command.timeout_seconds, 0, stability, progress);
  runner.run({c});
  const std::vector<nlohmann::json> entries = runner.entries();
  add_run_versions(context, entries);
  write_text_file(path, results_document(context, entries).dump(2) + "\n");
  log << "wrote " << path << "\n";
  return runner.failed() == 0 ? kExitSuccess : kExitFailure;
}

}  // namespace rvr
