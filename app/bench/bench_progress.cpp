// SPDX-License-Identifier: Apache-2.0
#include "app/bench/bench_progress.h"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace rvr {

void BenchProgress::start(const std::string& name, double estimate) {
  running_ = name;
  running_estimate_ = estimate;
  if (terminal_) draw(0.0);
}

void BenchProgress::tick(double child_seconds) {
  if (terminal_) draw(child_seconds);
}

void BenchProgress::finish(const std::string& result, double child_seconds) {
  ++done_count_;
  done_estimate_ += running_estimate_;
  done_seconds_ += child_seconds;
  running_estimate_ = 0;
  if (terminal_) {
    draw(0.0);
    return;
  }
  out_ << "[" << done_count_ << "/" << total_count_ << "] " << running_ << ": " << result << " ("
       << ProgressLine::duration(child_seconds) << ", about "
       << ProgressLine::duration(seconds_left(0.0)) << " left)\n"
       << std::flush;
}

void BenchProgress::close() { line_.keep(); }

double BenchProgress::seconds_left(double running_child_seconds) const {
  // Until something finished, the estimates are taken as seconds.
  const double scale = done_estimate_ > 0 ? done_seconds_ / done_estimate_ : 1.0;
  const double to_come = std::max(0.0, total_estimate_ - done_estimate_) * scale;
  return std::max(0.0, to_come - running_child_seconds);
}

void BenchProgress::draw(double child_seconds) {
  const double fraction = total_estimate_ > 0 ? std::min(1.0, done_estimate_ / total_estimate_) : 0;
  std::string name = running_;
  constexpr size_t kNameWidth = 60;
  if (name.size() > kNameWidth) name = "..." + name.substr(name.size() - (kNameWidth - 3));
  line_.draw(ProgressLine::bar(fraction) + " " + std::to_string(done_count_) + "/" +
             std::to_string(total_count_) + " " + name + " " +
             ProgressLine::duration(child_seconds) + ", " +
             ProgressLine::duration(seconds_left(child_seconds)) + " left");
}

}  // namespace rvr
