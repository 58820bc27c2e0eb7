// SPDX-License-Identifier: Apache-2.0
// rvr report: the sweep's result files merged (app/bench/bench_results.h), then report.md and
// a self-contained report.html written by bench/report/make_report.py (matplotlib's plots as
// inline SVG).
#include "app/bench/perf_report.h"

#include <filesystem>
#include <ostream>

#include "app/bench/bench_command.h"
#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "app/cli/exit_codes.h"
#include "common/util/error.h"

namespace rvr {

int run_perf_report(const PerfReportCommand& command, std::ostream& log) {
  const nlohmann::json merged = merge_result_files(command.results);
  const std::string script =
      command.script.empty() ? bench_source_dir() + "/report/make_report.py" : command.script;
  if (!std::filesystem::exists(script))
    throw_input_error(script, 0, "the report script is missing");
  if (!std::filesystem::exists(command.python))
    throw_input_error(command.python, 0,
                      "no such Python: the report needs Debian's python3-matplotlib "
                      "(scripts/setup.sh installs it)");
  const std::string dir = command.out_dir;
  const std::string merged_path = dir + "/results.json";
  write_text_file(merged_path, merged.dump(2) + "\n");
  log << "merged " << merged["benchmarks"].size() << " entries from " << command.results.size()
      << " files into " << merged_path << "\n";
  const std::string script_log = dir + "/make_report.log";
  const ChildResult child =
      run_child({command.python, script, merged_path, dir}, script_log, 600.0);
  if (child.exit_code != 0)
    throw_input_error(script + " failed (exit " + std::to_string(child.exit_code) + "); see " +
                      script_log);
  log << "wrote " << dir << "/report.md and " << dir << "/report.html\n";
  return kExitSuccess;
}

}  // namespace rvr
