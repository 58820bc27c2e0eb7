// SPDX-License-Identifier: Apache-2.0
#include "app/bench/bench_cli.h"

#include <cstdlib>

#include "app/bench/interleave.h"
#include "app/cli/arguments.h"
#include "common/util/error.h"

namespace rvr {

namespace {

// --until-stable[=CV] and --stable-budget SECONDS, for bench and bench-one alike. The CV
// comes as text (CLI11 reads a number given to a flag as a whole one): stability_percent()
// reads it.
void add_stability_options(CLI::App& cmd, std::string& percent, double& budget) {
  cmd.add_flag("--until-stable{5}", percent,
               "more processes until the CV of a configuration's repetitions is under CV % "
               "(default 5), or the budget ends");
  cmd.add_option("--stable-budget", budget, "seconds of --until-stable's rounds per pair")
      ->capture_default_str();
}

// --until-stable's text as a number: 0 (off) when not given.
double stability_percent(const std::string& text) {
  if (text.empty()) return 0.0;
  char* end = nullptr;
  const double percent = std::strtod(text.c_str(), &end);
  if (*end != '\0') throw_input_error("--until-stable expects a CV in %, got '" + text + "'");
  return percent;
}

}  // namespace

BenchCli::BenchCli(CLI::App& app) {
  bench_cmd_ =
      app.add_subcommand("bench",
                         "run the performance sweep (bench/sweep.json), one child process per "
                         "configuration, into Google Benchmark JSON");
  bench_cmd_->add_flag("--quick", bench_.quick, "the quick sweep: under 5 minutes");
  bench_cmd_->add_option("--only", bench_.only,
                         "only configurations whose name matches this regular expression");
  bench_cmd_->add_option("--sweep", bench_.sweep, "the sweep file (default: bench/sweep.json)");
  bench_cmd_->add_option("--out,-o", bench_.out_dir, "folder for the results")
      ->capture_default_str();
  bench_cmd_->add_flag("--list", bench_.list,
                       "print one self-contained command per configuration instead (for GNU "
                       "parallel or a job array; bench/README.md)");
  bench_cmd_->add_option("--timeout", bench_.timeout_seconds, "seconds per child process")
      ->capture_default_str();
  bench_cmd_->add_option("--seed", bench_.seed,
                         "the seed of the interleaved order (default: from the clock, printed)");
  add_stability_options(*bench_cmd_, bench_stable_, bench_.stable_budget);

  one_cmd_ = app.add_subcommand(
      "bench-one", "measure one configuration of the sweep (what `rvr bench --list` prints)");
  BenchGroup& g = one_group_;
  one_cmd_->add_option("--group", g.name, "the sweep group")->required();
  one_cmd_->add_option("--axis", g.axis, "what the group varies: triangles, pixels, spp, layers")
      ->required();
  one_cmd_->add_option("--family", g.family, "the scene, with {n} for --n")->required();
  one_cmd_->add_option("--renderer", one_renderer_, "a renderer, optionally +deferred")->required();
  one_cmd_->add_option("--n", one_n_, "the value of {n}")->required();
  one_cmd_->add_option("--size", one_size_, "WIDTHxHEIGHT")->capture_default_str();
  one_cmd_->add_option("--spp", one_spp_, "samples per pixel")->capture_default_str();
  one_cmd_->add_option("--processes", g.repeats.processes, "child processes (repetitions)")
      ->capture_default_str();
  one_cmd_->add_option("--frames", g.repeats.frames, "timed frames per process")
      ->capture_default_str();
  one_cmd_->add_option("--warmup", g.repeats.warmup, "untimed frames per process, first")
      ->capture_default_str();
  one_cmd_->add_flag("--stream", g.stream, "stream the triangles (raster)");
  one_cmd_->add_option("--out,-o", one_.out_dir, "folder for the results file")
      ->capture_default_str();
  one_cmd_->add_option("--timeout", one_.timeout_seconds, "seconds per child process")
      ->capture_default_str();
  add_stability_options(*one_cmd_, one_stable_, one_.stable_budget);

  report_cmd_ = app.add_subcommand(
      "report", "merge sweep results and write the performance report (report.md, report.html)");
  report_cmd_->add_option("results", report_.results, "result files of rvr bench or bench-one")
      ->required();
  report_cmd_->add_option("--baseline", report_.baseline,
                          "an older run's result files (any build) to compare against; end "
                          "them with -- before the results: --baseline OLD... -- NEW...");
  report_cmd_->add_option("--out,-o", report_.out_dir, "output folder")->capture_default_str();
  report_cmd_->add_option("--script", report_.script,
                          "the report writer (default: bench/report/make_report.py)");
  report_cmd_->add_option("--python", report_.python, "the Python with matplotlib")
      ->capture_default_str();
  report_cmd_->add_flag("--allow-mixed", report_.allow_mixed,
                        "merge results of different machines or repeat settings (the report "
                        "names each entry's machine)");
}

bool BenchCli::chosen() const { return *bench_cmd_ || *one_cmd_ || *report_cmd_; }

int BenchCli::run(std::ostream& log) {
  if (*bench_cmd_) {
    as_usage_error([&] {
      bench_.until_stable_percent = stability_percent(bench_stable_);
      stability_of(bench_.until_stable_percent, bench_.stable_budget);
    });
    return run_bench(bench_, log);
  }
  if (*report_cmd_) return run_perf_report(report_, log);
  const auto [width, height] = parse_size(one_size_);
  if (one_spp_ != 1 && one_spp_ != 4 && one_spp_ != 16)
    throw_input_error("--spp must be 1, 4 or 16, got " + std::to_string(one_spp_));
  as_usage_error([&] {
    check_repeats(one_group_.repeats, "bench-one");
    one_.until_stable_percent = stability_percent(one_stable_);
    stability_of(one_.until_stable_percent, one_.stable_budget);
  });
  one_.config = BenchConfig(one_group_, one_renderer_, one_n_, width, height, one_spp_);
  return run_bench_one(one_, log);
}

}  // namespace rvr
