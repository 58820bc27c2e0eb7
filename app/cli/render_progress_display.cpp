// SPDX-License-Identifier: Apache-2.0
#include "app/cli/render_progress_display.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rvr {

namespace {

// "7500", "65.5K", "3.15M", "100M": a count that fits the line.
std::string count_text(uint64_t n) {
  if (n < 10000) return std::to_string(n);
  const char* suffix = "K";
  double v = double(n) / 1e3;
  if (n >= 1000000000) {
    suffix = "G";
    v = double(n) / 1e9;
  } else if (n >= 1000000) {
    suffix = "M";
    v = double(n) / 1e6;
  }
  char text[32];
  std::snprintf(text, sizeof text, v < 10 ? "%.2f%s" : v < 100 ? "%.1f%s" : "%.0f%s", v, suffix);
  return text;
}

const char* unit_name(ProgressUnit unit) {
  return unit == ProgressUnit::Tiles ? "tiles" : "triangles";
}

}  // namespace

ProgressTiming ProgressTiming::from_environment() {
  ProgressTiming timing;
  const char* text = std::getenv("RVR_PROGRESS_DELAY_MS");
  if (!text) return timing;
  const char* end = text + std::strlen(text);
  unsigned milliseconds = 0;
  const auto [stop, error] = std::from_chars(text, end, milliseconds);
  if (error == std::errc() && stop == end) timing.delay = 1e-3 * milliseconds;
  return timing;
}

double RenderProgressDisplay::steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

RenderProgressDisplay::RenderProgressDisplay(std::ostream& out, bool enabled, Clock clock,
                                             ProgressTiming timing)
    : line_(out),
      enabled_(enabled),
      clock_(std::move(clock)),
      timing_(timing),
      created_(clock_()) {}

RenderProgressDisplay::~RenderProgressDisplay() {
  const std::lock_guard lock(mutex_);
  line_.clear();
}

void RenderProgressDisplay::begin_stage(const std::string& label, int frames) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  in_stage_ = true;
  label_ = label;
  frames_ = std::max(0, frames);
  frames_done_ = 0;
  stage_start_ = clock_();
  counter_.begin(ProgressUnit::None, 0);
}

void RenderProgressDisplay::frame_done() {
  if (!enabled_) return;
  {
    const std::lock_guard lock(mutex_);
    ++frames_done_;
    // The next frame's renderer says what it counts; until then its frame shows none.
    counter_.begin(ProgressUnit::None, 0);
  }
  update();
}

void RenderProgressDisplay::end_stage() {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  in_stage_ = false;
  line_.clear();
}

void RenderProgressDisplay::update() {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  const double now = clock_();
  if (!in_stage_ || now < created_ + timing_.delay) return;
  if (line_.drawn() && now < last_draw_ + timing_.interval) return;
  line_.draw(text_locked(now));
  last_draw_ = now;
}

std::string RenderProgressDisplay::text(double now) const {
  const std::lock_guard lock(mutex_);
  return text_locked(now);
}

std::string RenderProgressDisplay::text_locked(double now) const {
  const double elapsed = std::max(0.0, now - stage_start_);
  if (frames_ == 0) return label_ + ", " + ProgressLine::duration(elapsed);
  const RenderProgress::Snapshot units = counter_.snapshot();
  const uint64_t done = units.total > 0 ? std::min(units.done, units.total) : units.done;
  // The stage's fraction: the frames done and the part of this one its units say.
  const double in_frame = units.unit != ProgressUnit::None && units.total > 0
                              ? double(done) / double(units.total)
                              : 0.0;
  const double fraction = std::min(1.0, (frames_done_ + in_frame) / frames_);

  std::string text = label_.empty() ? "" : label_ + " ";
  text += ProgressLine::bar(fraction);
  std::string parts;
  if (frames_ > 1)
    parts += "frame " + std::to_string(std::min(frames_done_ + 1, frames_)) + "/" +
             std::to_string(frames_);
  if (units.unit != ProgressUnit::None) {
    if (!parts.empty()) parts += ", ";
    parts += std::string(unit_name(units.unit)) + " " + count_text(done);
    if (units.total > 0) parts += "/" + count_text(units.total);
  }
  if (!parts.empty()) text += " " + parts + ",";
  text += " " + ProgressLine::duration(elapsed);
  // Until something is done there is nothing to extrapolate from.
  if (fraction > 0)
    text += ", about " + ProgressLine::duration(elapsed * (1 - fraction) / fraction) + " left";
  return text;
}

ProgressTicker::ProgressTicker(RenderProgressDisplay& display, double interval) {
  if (!display.enabled()) return;
  thread_ = std::thread([this, &display, interval] {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::duration<double>(interval), [&] { return stop_; }))
      display.update();
  });
}

ProgressTicker::~ProgressTicker() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

}  // namespace rvr
