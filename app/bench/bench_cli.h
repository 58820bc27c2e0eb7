// SPDX-License-Identifier: Apache-2.0
#pragma once
// The command line of `rvr bench`, `rvr bench-one` (app/bench/bench_command.h) and `rvr
// report` (app/bench/perf_report.h), added to the rvr command by main.cpp in one call.
#include <CLI/CLI.hpp>
#include <iosfwd>

#include "app/bench/bench_command.h"
#include "app/bench/perf_report.h"
#include "app/cli/subcommand.h"

namespace rvr {

class BenchCli : public Subcommand {
 public:
  explicit BenchCli(CLI::App& app);
  bool chosen() const override;  // one of its three subcommands
  int run(std::ostream& log) override;

 private:
  BenchCommand bench_;
  BenchOneCommand one_;
  // bench-one's configuration, built in run()
  BenchGroup one_group_;
  std::string one_renderer_, one_size_ = "1920x1080";
  uint64_t one_n_ = 0;
  int one_spp_ = 1;
  std::string bench_stable_, one_stable_;  // --until-stable's CV, as given
  PerfReportCommand report_;
  CLI::App *bench_cmd_, *one_cmd_, *report_cmd_;
};

}  // namespace rvr
