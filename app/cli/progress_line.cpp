// SPDX-License-Identifier: Apache-2.0
#include "app/cli/progress_line.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ostream>

namespace rvr {

void ProgressLine::draw(const std::string& text) {
  out_ << "\r\033[K" << text << std::flush;
  drawn_ = true;
}

void ProgressLine::clear() {
  if (drawn_) out_ << "\r\033[K" << std::flush;
  drawn_ = false;
}

void ProgressLine::keep() {
  if (drawn_) out_ << "\n" << std::flush;
  drawn_ = false;
}

std::string ProgressLine::bar(double fraction, int width) {
  const int filled = int(std::clamp(fraction, 0.0, 1.0) * width);
  return "[" + std::string(size_t(filled), '#') + std::string(size_t(width - filled), '.') + "]";
}

std::string ProgressLine::duration(double seconds) {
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

bool show_progress(ProgressMode mode, bool stderr_is_terminal, const char* ci_variable) {
  if (mode != ProgressMode::Auto) return mode == ProgressMode::Always;
  const bool in_ci = ci_variable && *ci_variable && std::strcmp(ci_variable, "0") != 0 &&
                     std::strcmp(ci_variable, "false") != 0;
  return stderr_is_terminal && !in_ci;
}

bool show_progress(ProgressMode mode) {
  return show_progress(mode, isatty(STDERR_FILENO) != 0, std::getenv("CI"));
}

}  // namespace rvr
