#include "app/bench_progress.h"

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
       << duration_text(child_seconds) << ", about " << duration_text(seconds_left(0.0))
       << " left)\n"
       << std::flush;
}

void BenchProgress::close() {
  if (terminal_) out_ << "\n" << std::flush;
}

double BenchProgress::seconds_left(double running_child_seconds) const {
  // Until something finished, the estimates are taken as seconds.
  const double scale = done_estimate_ > 0 ? done_seconds_ / done_estimate_ : 1.0;
  const double to_come = std::max(0.0, total_estimate_ - done_estimate_) * scale;
  return std::max(0.0, to_come - running_child_seconds);
}

std::string BenchProgress::duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

void BenchProgress::draw(double child_seconds) {
  constexpr int kWidth = 24;
  const double fraction = total_estimate_ > 0 ? std::min(1.0, done_estimate_ / total_estimate_) : 0;
  const int filled = int(fraction * kWidth);
  std::string bar =
      "[" + std::string(size_t(filled), '#') + std::string(size_t(kWidth - filled), '.') + "]";
  std::string name = running_;
  constexpr size_t kNameWidth = 60;
  if (name.size() > kNameWidth) name = "..." + name.substr(name.size() - (kNameWidth - 3));
  // \r and clear-to-end-of-line: the line is redrawn in place.
  out_ << "\r\033[K" << bar << " " << done_count_ << "/" << total_count_ << " " << name << " "
       << duration_text(child_seconds) << ", " << duration_text(seconds_left(child_seconds))
       << " left" << std::flush;
}

}  // namespace rvr
