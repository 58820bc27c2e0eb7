#pragma once
// What the subcommands (render.cpp, compare.cpp, info.cpp) and the compare report share:
// rendering N times and keeping each phase's median, the one-line summary, the settings and
// phases as JSON, the number formats and file names.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "app/render_progress_display.h"
#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/scene/load_warnings.h"
#include "common/util/keep_heap.h"

namespace rvr {

double median(std::vector<double> v);
std::string megabytes(int64_t bytes);      // "18.8 MiB"
std::string milliseconds(double seconds);  // "5.66 ms"
// "raycast:embree" -> "raycast_embree", for the files a renderer's images go to.
std::string file_name_for(std::string_view renderer);

nlohmann::json settings_json(const RenderSettings& settings);
nlohmann::json phases_json(const std::array<double, kPhaseCount>& seconds);  // {"build": s, ...}

struct RenderResult {
  Frame frame;
  Stats stats;  // the last run's counters and memory
  std::array<double, kPhaseCount> median_seconds{};
};

// Calls render_once(stats, frame) `repeat` times, each with fresh Stats holding
// `resident_bytes` of scene geometry (loaded once, outside the render, but held all the while)
// and the same frame (so repeats after the first reuse its buffers, as frame after frame of a
// real-time renderer would; a streamed render makes a new frame each time), and keeps each
// phase's median and the last run's frame, counters and memory. `progress` (when given) is
// told of each frame done; the renderer counts within the frame through settings.progress.
template <class RenderOnce>
RenderResult render_repeated(int repeat, double load_seconds, int64_t resident_bytes,
                             RenderOnce&& render_once, RenderProgressDisplay* progress = nullptr) {
  RenderResult result;
  std::array<std::vector<double>, kPhaseCount> seconds;
  if (repeat > 1)
    keep_freed_memory_in_heap();  // time the frames, not page faults (the header says why)
  for (int r = 0; r < repeat; ++r) {
    Stats stats;
    stats.memory.add(MemoryCategory::SceneGeometry, resident_bytes);
    render_once(stats, result.frame);
    if (progress) progress->frame_done();
    for (int p = 0; p < kPhaseCount; ++p) seconds[p].push_back(stats.seconds[p]);
    if (r + 1 == repeat) {
      result.stats.counters = stats.counters;
      result.stats.text = stats.text;
      result.stats.seconds = stats.seconds;
      result.stats.memory.merge_peaks_from(stats.memory);
    }
  }
  for (int p = 0; p < kPhaseCount; ++p) result.median_seconds[p] = median(seconds[p]);
  // Opening the scene, once, and what a stream spends producing its triangles, every frame.
  result.median_seconds[int(Phase::Load)] += load_seconds;
  return result;
}

// load_scene(source), refused before any work when a renderer's memory estimate exceeds the
// budget (settings.max_memory_bytes, common/render/memory_budget.h): a generator's from its name,
// before generating; a file's once loaded, before rendering. Every command that renders a
// scene in memory loads it through this.
Scene load_scene_within_budget(const std::string& source,
                               const std::vector<const Renderer*>& renderers,
                               const RenderSettings& settings, const LoadOptions& load = {});

// The same for an in-memory scene.
RenderResult render_repeated(const Renderer& renderer, const Scene& scene,
                             const RenderSettings& settings, int repeat, double load_seconds,
                             RenderProgressDisplay* progress = nullptr);

// Each of the scene's load warnings as a line "rvr: warning: ..." on `err`.
void print_load_warnings(const Scene& scene, std::ostream& err);

// "raster:tiled: build 9.97 ms render 5.99 ms, memory peak 21.9 MiB"
void print_summary(std::ostream& log, std::string_view renderer, const RenderResult& result);

}  // namespace rvr
