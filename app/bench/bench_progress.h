// SPDX-License-Identifier: Apache-2.0
#pragma once
// What `rvr bench` shows while it runs: on a terminal, one line redrawn in place, with a bar,
// the configuration running and an estimate of the time left; otherwise (a log, a pipe) one
// plain line per finished configuration. The line is drawn by app/cli/progress_line.h.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "app/cli/progress_line.h"

namespace rvr {

class BenchProgress {
 public:
  // `terminal`: redraw in place on `out`; else plain lines.
  BenchProgress(std::ostream& out, bool terminal) : out_(out), line_(out), terminal_(terminal) {}

  // Adds work to come, in estimated seconds (any unit works: only ratios are used).
  void expect(double estimate) {
    total_estimate_ += estimate;
    ++total_count_;
  }
  void start(const std::string& name, double estimate);
  // While the child runs: redraws the line (terminal only).
  void tick(double child_seconds);
  // `result` is a short text: "12.3 ms per frame" or "failed: ...".
  void finish(const std::string& result, double child_seconds);
  void close();  // ends the terminal line

  // Seconds left: the estimates still to come, scaled by how the finished ones compared.
  double seconds_left(double running_child_seconds) const;

 private:
  void draw(double child_seconds);
  std::ostream& out_;
  ProgressLine line_;
  bool terminal_;
  double total_estimate_ = 0, done_estimate_ = 0, done_seconds_ = 0, running_estimate_ = 0;
  int total_count_ = 0, done_count_ = 0;
  std::string running_;
};

}  // namespace rvr
