#pragma once
// The command line of `rvr bench`, `rvr bench-one` and `rvr report` (app/bench_commands.h),
// added to main.cpp's CLI11 app in one call.
#include <CLI/CLI.hpp>
#include <iosfwd>

#include "app/bench_commands.h"

namespace rvr {

class BenchCli {
 public:
  explicit BenchCli(CLI::App& app);
  bool selected() const;  // after parsing: whether one of its subcommands was given
  int run(std::ostream& log);

 private:
  BenchCommand bench_;
  BenchOneCommand one_;
  std::string one_size_ = "1920x1080", one_renderer_;
  PerfReportCommand report_;
  CLI::App *bench_cmd_, *one_cmd_, *report_cmd_;
};

}  // namespace rvr
