// SPDX-License-Identifier: Apache-2.0
#pragma once
// What `rvr render` and `rvr compare` show on stderr while they render, when show_progress()
// (app/cli/progress_line.h) says so: nothing for the first second (a short run prints nothing
// extra), then one line redrawn in place at most ten times a second, with the frame, the
// tiles or triangles of it done (as the renderer counts them, common/render/render_progress.h), the
// time so far and an estimate of the time left; cleared when the stage ends, so that the
// command's own output reads as without it:
//
//   [#########...............] frame 3/8, tiles 3400/7500, 4s, about 6s left
//   raycast:brute 2/3 [####....................] tiles 1200/7500, 4s, about 20s left
//   loading the scene, 3s
//
// A stage is one renderer's frames, and the time left is the stage's: rvr compare's
// renderers differ too much in speed for one to predict the next.
//
// RVR_PROGRESS_DELAY_MS in the environment sets the wait before the first line, in
// milliseconds (0: at once), so that a test sees the line whatever the machine's speed.
#include <condition_variable>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>
#include <thread>

#include "app/cli/progress_line.h"
#include "common/render/render_progress.h"

namespace rvr {

// The stage before the first frame, when loading takes long enough to show.
inline constexpr const char* kLoadingStage = "loading the scene";

struct ProgressTiming {
  double delay = 1.0;     // seconds from the display's construction before its first line
  double interval = 0.1;  // seconds at least between two lines
  // The defaults, with the delay RVR_PROGRESS_DELAY_MS gives when it holds a count of
  // milliseconds (anything else is ignored).
  static ProgressTiming from_environment();
};

class RenderProgressDisplay {
 public:
  using Clock = std::function<double()>;  // seconds from any fixed origin, never decreasing
  static double steady_seconds();

  // `enabled` false: a display that shows and counts nothing (counter() is null).
  RenderProgressDisplay(std::ostream& out, bool enabled, Clock clock = steady_seconds,
                        ProgressTiming timing = ProgressTiming::from_environment());
  ~RenderProgressDisplay();  // clears the line
  RenderProgressDisplay(const RenderProgressDisplay&) = delete;
  RenderProgressDisplay& operator=(const RenderProgressDisplay&) = delete;

  bool enabled() const { return enabled_; }
  // Where the renderer counts (RenderSettings::progress): null when disabled.
  RenderProgress* counter() { return enabled_ ? &counter_ : nullptr; }

  // `label` names the stage on the line (empty: none), `frames` the frames it renders; 0
  // frames: a stage that renders none (loading the scene), shown by its label and time only.
  void begin_stage(const std::string& label, int frames);
  void frame_done();  // and draws, if a line is due
  void end_stage();   // clears the line
  // Draws the line if one is due: past the delay, and the interval after the last one.
  void update();

  // The line at time `now` (what update() draws).
  std::string text(double now) const;

 private:
  std::string text_locked(double now) const;

  mutable std::mutex mutex_;
  ProgressLine line_;
  const bool enabled_;
  const Clock clock_;
  const ProgressTiming timing_;
  const double created_;
  RenderProgress counter_;
  bool in_stage_ = false;
  std::string label_;
  int frames_ = 1, frames_done_ = 0;
  double stage_start_ = 0, last_draw_ = 0;
};

// Calls display.update() every `interval` seconds on a thread of its own while it lives, so
// the line moves while the renderer works (when the display is disabled, starts nothing).
class ProgressTicker {
 public:
  explicit ProgressTicker(RenderProgressDisplay& display, double interval = 0.1);
  ~ProgressTicker();
  ProgressTicker(const ProgressTicker&) = delete;
  ProgressTicker& operator=(const ProgressTicker&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace rvr
