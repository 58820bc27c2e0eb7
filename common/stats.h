#pragma once
// What a render measured: time per phase, counters, and a memory ledger by category.
#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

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
// Back-facing triangles that culling (common/culling.h) removed, and nothing else: triangles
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

enum class MemoryCategory { SceneGeometry, AccelerationStructure, Framebuffers, Bins, Scratch };
inline constexpr int kMemoryCategoryCount = 5;
std::string_view to_string(MemoryCategory category);

// Bytes by category, current and peak. Thread-safe: Embree's memory monitor callback reports
// from its build threads.
class MemoryLedger {
 public:
  MemoryLedger() = default;
  MemoryLedger(const MemoryLedger& other) { *this = other; }
  MemoryLedger& operator=(const MemoryLedger& other);  // a snapshot; not atomic as a whole
  void add(MemoryCategory category, int64_t bytes);    // negative to release
  void release(MemoryCategory category, int64_t bytes) { add(category, -bytes); }
  int64_t current(MemoryCategory category) const;
  int64_t peak(MemoryCategory category) const;
  int64_t current_total() const;
  int64_t peak_total() const;  // the peak of the sum, not the sum of peaks
  nlohmann::json to_json() const;
  void merge_peaks_from(const MemoryLedger& other);

 private:
  std::array<std::atomic<int64_t>, kMemoryCategoryCount> current_{};
  std::array<std::atomic<int64_t>, kMemoryCategoryCount> peak_{};
  std::atomic<int64_t> total_{0};
  std::atomic<int64_t> peak_total_{0};
};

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

int64_t monotonic_ns();

}  // namespace rvr
