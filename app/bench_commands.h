#pragma once
// The performance sweep and its report as library functions (app/bench_command.cpp,
// app/perf_report_command.cpp), so tests drive them without a shell. Not to be confused with
// app/report.h, which writes the report of one `rvr compare`.
//
//   rvr bench [--quick] [--only PATTERN] [--sweep FILE] --out DIR   every configuration, here
//   rvr bench --list ... --out DIR         one self-contained command per configuration
//   rvr bench-one CONFIGURATION --out DIR  what each listed command runs: one configuration
//   rvr report RESULTS... --out DIR        merged results, report.md and report.html
#include <iosfwd>
#include <string>
#include <vector>

#include "app/sweep.h"

namespace rvr {

struct BenchCommand {
  std::string sweep;  // the sweep file (bench/sweep.json)
  bool quick = false;
  std::string only;  // a regular expression over configuration names
  std::string out_dir = "bench-results";
  bool list = false;
  double timeout_seconds = 900;  // per configuration
};
// Runs each configuration in a child process; writes DIR/GROUP.json per group and
// DIR/results.json with them all. Returns 0, or 1 when a configuration failed (each failed
// one is an entry with error_occurred, and the others are written all the same).
int run_bench(const BenchCommand& command, std::ostream& log);

struct BenchOneCommand {
  BenchConfig config;
  std::string out_dir = "bench-results";
  double timeout_seconds = 900;
};
// Writes DIR/<config.file_stem()>.json, a results file of one entry.
int run_bench_one(const BenchOneCommand& command, std::ostream& log);

struct PerfReportCommand {
  std::vector<std::string> results;  // result files, merged
  std::string out_dir = "bench-report";
  std::string script;                       // the report's writer (bench/report/make_report.py)
  std::string python = "/usr/bin/python3";  // Debian's, where python3-matplotlib lives
};
// Merges the results (refusing duplicates and other builds), writes DIR/results.json, then
// runs the script for report.md and report.html. Returns the script's exit status.
int run_perf_report(const PerfReportCommand& command, std::ostream& log);

// Where the source tree's bench/ folder was at build time (the default sweep and script).
std::string bench_source_dir();

}  // namespace rvr
