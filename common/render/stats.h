// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a render measured: time per phase, counters, and a memory ledger by category
// (common/util/memory_ledger.h).
#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "common/util/clock.h"
#include "common/util/memory_ledger.h"

namespace rvr {

enum class Phase { Load, Build, Render, Shade, Write };
inline constexpr int kPhaseCount = 5;
std::string_view to_string(Phase phase);

// Counter names, so every renderer spells them alike, each with one meaning in every
// renderer that reports it.
namespace counter {
inline constexpr std::string_view kSamples = "samples";  // width * height * spp
// Ray casting.
inline constexpr std::string_view kRays = "rays";               // camera rays cast
inline constexpr std::string_view kShadowRays = "shadow_rays";  // rays towards lights
inline constexpr std::string_view kRayTriangleTests =
    "ray_triangle_tests";  // intersections computed
inline constexpr std::string_view kGridCellsVisited = "grid_cells_visited";  // raycast:grid's march
// Both: triangles that entered, and back faces dropped (only when culling is asked).
inline constexpr std::string_view kTrianglesIn = "triangles_in";
// Back-facing triangles that culling (common/render/culling.h) removed, and nothing else: triangles
// off the screen or cut away by the near and far planes are not culled in this sense.
inline constexpr std::string_view kTrianglesCulled = "triangles_culled";
// Rasterization's front end.
inline constexpr std::string_view kTrianglesRejected =
    "triangles_rejected";  // wholly outside one frustum plane
inline constexpr std::string_view kTrianglesClipped = "triangles_clipped";  // cut by the clipper
inline constexpr std::string_view kTrianglesClippedAway =
    "triangles_clipped_away";  // clipper left nothing
inline constexpr std::string_view kTrianglesAfterClipping =
    "triangles_after_clipping";  // pieces set up
inline constexpr std::string_view kTrianglesDegenerate =
    "triangles_degenerate";  // zero area once snapped
// Rasterization's sample loop.
inline constexpr std::string_view kEdgeFunctionEvaluations = "edge_function_evaluations";
inline constexpr std::string_view kSamplesCovered = "samples_covered";  // fragments
inline constexpr std::string_view kDepthTestsPassed = "depth_tests_passed";
inline constexpr std::string_view kDepthTestsFailed = "depth_tests_failed";
// Both: samples given to shade(), forward (overdraw included) or deferred.
inline constexpr std::string_view kShadedSamples = "shaded_samples";
}  // namespace counter

struct Stats {
  std::array<double, kPhaseCount> seconds{};  // wall-clock seconds per phase
  std::map<std::string, uint64_t, std::less<>> counters;
  // Facts a renderer reports in words rather than counts, by name: gl:llvmpipe's
  // "gl_renderer", "gl_version" (GL_RENDERER, GL_VERSION) and "lp_num_threads"; in to_json()
  // as "text" when there are any.
  std::map<std::string, std::string, std::less<>> text;
  MemoryLedger memory;

  void add(std::string_view name, uint64_t n);
  uint64_t count(std::string_view name) const;  // 0 when absent
  double& time(Phase phase) { return seconds[int(phase)]; }
  double time(Phase phase) const { return seconds[int(phase)]; }
  nlohmann::json to_json() const;
};

// Adds the lifetime of the scope to one phase: `{ PhaseTimer t(stats, Phase::Build); ... }`.
class PhaseTimer {
 public:
  PhaseTimer(Stats& stats, Phase phase);
  ~PhaseTimer();
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  Stats& stats_;
  Phase phase_;
  int64_t start_ns_;
};

}  // namespace rvr
