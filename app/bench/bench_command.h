// SPDX-License-Identifier: Apache-2.0
#pragma once
// `rvr bench` and `rvr bench-one` as library functions (bench_command.cpp), so tests drive them
// without a shell; their command line is bench_cli.h.
//
//   rvr bench [--quick] [--only PATTERN] [--sweep FILE] --out DIR   every configuration, here
//   rvr bench --list ... --out DIR         one self-contained command per configuration
//   rvr bench-one CONFIGURATION --out DIR  what each listed command runs: one configuration
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "app/bench/bench_config.h"

namespace rvr {

struct BenchCommand {
  std::string sweep;  // the sweep file (bench/sweep.json)
  bool quick = false;
  std::string only;  // a regular expression over configuration names
  std::string out_dir = "bench-results";
  bool list = false;
  double timeout_seconds = 900;  // per child process
  std::optional<uint64_t>
      seed;  // of the interleaved order (app/bench/interleave.h); default: the clock
  double until_stable_percent = 0;  // --until-stable: the CV (%) to reach; 0: off
  double stable_budget = 300;       // seconds per pair for --until-stable's extra rounds
};
// Runs each configuration as its processes (child processes), the configurations of each pair
// interleaved; writes DIR/GROUP.json per group, DIR/results.json with them all and
// DIR/samples.csv with every timed frame. Returns kExitSuccess, or kExitFailure when a
// configuration failed (each failed process is an entry with error_occurred, and the others
// are written all the same).
int run_bench(const BenchCommand& command, std::ostream& log);

struct BenchOneCommand {
  BenchConfig config;
  std::string out_dir = "bench-results";
  double timeout_seconds = 900;  // per child process
  double until_stable_percent = 0;
  double stable_budget = 300;
};
// Writes DIR/<config.file_stem()>.json, a results file of one configuration: its repetitions
// and their aggregates.
int run_bench_one(const BenchOneCommand& command, std::ostream& log);

// The folder holding the default sweep, peers.sh and the report's scripts: an installed rvr's
// share/rvr/bench beside its bin/ (found from the executable's own path, so that the install
// may move), else the source tree's bench/ as it was at build time.
std::string bench_data_dir();

}  // namespace rvr
