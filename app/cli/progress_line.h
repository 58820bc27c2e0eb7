// SPDX-License-Identifier: Apache-2.0
#pragma once
// One line of progress on a terminal, redrawn in place: the piece every command that shows
// its progress draws with (`rvr bench`: app/bench/bench_progress.h; `rvr render` and `rvr
// compare`: app/cli/render_progress_display.h). Whether to show it at all is decided once, here:
// on a terminal and outside CI, unless --progress or --no-progress says otherwise.
#include <iosfwd>
#include <string>

namespace rvr {

class ProgressLine {
 public:
  explicit ProgressLine(std::ostream& out) : out_(out) {}
  // Replaces the line with `text`: a carriage return and clear-to-end-of-line, no newline.
  void draw(const std::string& text);
  // Erases the line if one was drawn, leaving the cursor at its start, so that what is
  // printed next reads as if no progress had been shown.
  void clear();
  // Ends the line with a newline instead, keeping its last text.
  void keep();
  bool drawn() const { return drawn_; }

  static std::string bar(double fraction, int width = 24);  // "[######..................]"
  static std::string duration(double seconds);              // "1h02m", "3m12s", "8s"

 private:
  std::ostream& out_;
  bool drawn_ = false;
};

// --progress (Always), --no-progress (Never), neither (Auto).
enum class ProgressMode { Auto, Always, Never };

// Whether to show progress: Auto shows it when stderr is a terminal and the CI variable is
// unset (or empty, "0" or "false"), so logs, pipes and CI get none.
bool show_progress(ProgressMode mode, bool stderr_is_terminal, const char* ci_variable);
// The same for this process: isatty(2) and getenv("CI").
bool show_progress(ProgressMode mode);

}  // namespace rvr
