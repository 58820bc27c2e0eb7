// SPDX-License-Identifier: Apache-2.0
#pragma once
// `rvr report` as a library function (perf_report.cpp): the sweep's result files merged into
// one performance report. Its command line is bench_cli.h.
//
//   rvr report RESULTS... --out DIR        merged results, report.md and report.html
//   rvr report --out DIR --baseline OLD... -- NEW...
//                                          the same for NEW, each configuration of both
//                                          compared against OLD (any build)
#include <iosfwd>
#include <string>
#include <vector>

namespace rvr {

struct PerfReportCommand {
  std::vector<std::string> results;   // result files, merged
  std::vector<std::string> baseline;  // an older run's result files, merged; none: no comparison
  std::string out_dir = "bench-report";
  std::string script;                       // the report's writer (bench/report/make_report.py)
  std::string python = "/usr/bin/python3";  // Debian's, where python3-matplotlib lives
  bool allow_mixed = false;  // merge results of different machines or repeat settings
};
// Merges the results (refusing duplicates, other builds and, unless allow_mixed, other
// machines and repeat settings: bench_results.h), writes DIR/results.json (and the
// baseline's merge as DIR/baseline.json), then runs the script for report.md,
// report.html and report.json. Returns kExitSuccess; a failed script is an InputError naming
// its log, and so is a baseline without a configuration in common with the results.
int run_perf_report(const PerfReportCommand& command, std::ostream& log);

}  // namespace rvr
