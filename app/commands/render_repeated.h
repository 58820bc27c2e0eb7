// SPDX-License-Identifier: Apache-2.0
#pragma once
// Rendering a scene N times and keeping each phase's median, as `rvr render --repeat` and
// `rvr compare` do: the last run's frame, counters and memory beside the medians, and each
// timed frame's phases (the samples `rvr bench` keeps).
#include <array>
#include <cstdint>
#include <vector>

#include "app/cli/render_progress_display.h"
#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/util/clock.h"
#include "common/util/keep_heap.h"
#include "common/util/process_memory.h"

namespace rvr {

// The middle value (the mean of the two middle ones for an even count); 0 for none.
double median(std::vector<double> v);

struct RenderResult {
  Frame frame;
  Stats stats;  // the last run's counters and memory
  std::array<double, kPhaseCount> median_seconds{};
  // Each timed frame's phases, in order; the warm-up frames are not among them.
  std::vector<std::array<double, kPhaseCount>> frame_seconds;
  // The timed frames together: wall time, and the process's CPU time (every thread's) over it;
  // and the warm-up frames' wall time.
  double timed_wall_seconds = 0.0, timed_cpu_seconds = 0.0, warmup_wall_seconds = 0.0;
};

// Calls render_once(stats, frame) `warmup` times untimed (caches, the allocator and the
// frame's buffers warmed: a renderer's steady state), then `repeat` times, each with fresh
// Stats holding `resident_bytes` of scene geometry (loaded once, outside the render, but held all
// the while) and the same frame (so repeats after the first reuse its buffers, as frame after frame
// of a real-time renderer would; a streamed render makes a new frame each time), and keeps each
// phase's median and the last run's frame, counters and memory. `progress` (when given) is
// told of each frame done; the renderer counts within the frame through settings.progress.
template <class RenderOnce>
RenderResult render_repeated(int repeat, int warmup, double load_seconds, int64_t resident_bytes,
                             RenderOnce&& render_once, RenderProgressDisplay* progress = nullptr) {
  RenderResult result;
  std::array<std::vector<double>, kPhaseCount> seconds;
  if (repeat + warmup > 1)
    keep_freed_memory_in_heap();  // time the frames, not page faults (the header says why)
  // One frame: fresh Stats holding the scene's geometry, into the same frame.
  auto one_frame = [&] {
    Stats stats;
    stats.memory.add(MemoryCategory::SceneGeometry, resident_bytes);
    render_once(stats, result.frame);
    if (progress) progress->frame_done();
    return stats;
  };
  const int64_t warmup_start = monotonic_ns();
  for (int w = 0; w < warmup; ++w) result.stats.memory.merge_peaks_from(one_frame().memory);
  const int64_t timed_start = monotonic_ns();
  result.warmup_wall_seconds = double(timed_start - warmup_start) * 1e-9;
  const double cpu_start = process_cpu_seconds();
  for (int r = 0; r < repeat; ++r) {
    const Stats stats = one_frame();
    for (int p = 0; p < kPhaseCount; ++p) seconds[p].push_back(stats.seconds[p]);
    result.frame_seconds.push_back(stats.seconds);
    if (r + 1 == repeat) {
      result.stats.counters = stats.counters;
      result.stats.text = stats.text;
      result.stats.seconds = stats.seconds;
      result.stats.memory.merge_peaks_from(stats.memory);
    }
  }
  result.timed_cpu_seconds = process_cpu_seconds() - cpu_start;
  result.timed_wall_seconds = double(monotonic_ns() - timed_start) * 1e-9;
  for (int p = 0; p < kPhaseCount; ++p) result.median_seconds[p] = median(seconds[p]);
  // Opening the scene, once, and what a stream spends producing its triangles, every frame.
  result.median_seconds[int(Phase::Load)] += load_seconds;
  return result;
}

// render_repeated for an in-memory scene, rendered by `renderer`.
RenderResult render_repeated(const Renderer& renderer, const Scene& scene,
                             const RenderSettings& settings, int repeat, int warmup,
                             double load_seconds, RenderProgressDisplay* progress = nullptr);

}  // namespace rvr
