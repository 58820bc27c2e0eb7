// SPDX-License-Identifier: Apache-2.0
// rvr report: the sweep's result files merged (app/bench/bench_results.h), then report.md and
// a self-contained report.html written by bench/report/make_report.py (matplotlib's plots as
// inline SVG).
#include "app/bench/perf_report.h"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <set>

#include "app/bench/bench_command.h"
#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "app/cli/exit_codes.h"
#include "common/util/error.h"

namespace rvr {

namespace {

// The configurations of a merged document: its entries' run names (a configuration's
// repetitions share one).
std::set<std::string> configurations(const nlohmann::json& merged) {
  std::set<std::string> names;
  for (const nlohmann::json& e : merged["benchmarks"])
    if (e.value("run_type", "iteration") == "iteration")
      names.insert(e.value("run_name", e.value("name", "")));
  return names;
}

std::string joined(const std::vector<std::string>& paths) {
  std::string out;
  for (const std::string& p : paths) out += (out.empty() ? "" : " ") + p;
  return out;
}

}  // namespace

int run_perf_report(const PerfReportCommand& command, std::ostream& log) {
  const nlohmann::json merged = merge_result_files(command.results, command.allow_mixed);
  const std::string script =
      command.script.empty() ? bench_data_dir() + "/report/make_report.py" : command.script;
  if (!std::filesystem::exists(script))
    throw_input_error(script, 0, "the report script is missing");
  if (!std::filesystem::exists(command.python))
    throw_input_error(command.python, 0,
                      "no such Python: the report needs Debian's python3-matplotlib "
                      "(scripts/setup.sh installs it)");
  // The baseline merged alone: the two runs may come from different builds, which is the
  // point; checked before anything is written.
  nlohmann::json old;
  if (!command.baseline.empty()) {
    old = merge_result_files(command.baseline, command.allow_mixed);
    const std::set<std::string> ours = configurations(merged), theirs = configurations(old);
    if (std::none_of(ours.begin(), ours.end(),
                     [&](const std::string& name) { return theirs.contains(name); }))
      throw_input_error("no configuration is in both the baseline (" + joined(command.baseline) +
                        ") and the results (" + joined(command.results) + ")");
  }
  const std::string dir = command.out_dir;
  const std::string merged_path = dir + "/results.json";
  write_text_file(merged_path, merged.dump(2) + "\n");
  log << "merged " << merged["benchmarks"].size() << " entries from " << command.results.size()
      << " files into " << merged_path << "\n";
  std::vector<std::string> args = {command.python, script, merged_path, dir};
  if (!command.baseline.empty()) {
    const std::string baseline_path = dir + "/baseline.json";
    write_text_file(baseline_path, old.dump(2) + "\n");
    args.insert(args.end(), {"--baseline", baseline_path});
  }
  const std::string script_log = dir + "/make_report.log";
  const ChildResult child = run_child(args, script_log, 600.0);
  if (child.exit_code != 0)
    throw_input_error(script + " failed (exit " + std::to_string(child.exit_code) + "); see " +
                      script_log);
  log << "wrote " << dir << "/report.md, " << dir << "/report.html and " << dir << "/report.json\n";
  return kExitSuccess;
}

}  // namespace rvr
