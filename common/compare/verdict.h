// SPDX-License-Identifier: Apache-2.0
#pragma once
// Whether two frames agree well enough: PASS, WARN or FAIL, from thresholds on visibility and
// on colour.
//
// Visibility is judged on samples: the share of covered samples whose triangle ids differ, and
// the count of those that no edge or depth tie explains (common/compare/compare.h). The share
// leaves out the depth ties of coplanar triangles (where no single image is right) and of
// crossing ones (along their line of intersection, which the depth rule explains as the edge
// rule explains an edge), and its limit is by default the share of covered samples within
// the tie distance of an edge (FrameComparison::near_edge): as many samples as edge ties can
// give to another triangle, measured on the frames judged, so that a scene of large triangles
// is held to few ties and one that lines its edges up with samples (a cube split on its
// diagonals) is not failed for ties that the rules explain.
//
// Colour is judged as OpenImageIO's idiff judges it, with its names and meaning, on the pixels
// where visibility agrees (every sample sees the same triangle, or nothing, in both frames):
// a pixel whose visibility differs has its own thresholds above, and its colour would differ
// by whatever the two triangles' shading does. Differences are of the written 8-bit sRGB
// values, scaled to [0, 1]. A pixel fails where any channel differs by more than `fail`, and
// warns where one differs by more than `warn` (a failing pixel warns too). Then, as in idiff:
//   FAIL  when (failing pixels > allow_failures and failing percent > fail_percent)
//         or the largest difference > hard_fail;
//   WARN  else, when warning pixels > 0 and their percent > warn_percent;
//   PASS  else.
// Depth is judged on the samples that see the same triangle in both frames: FAIL when one's
// depths differ by more than depth_tolerance of the larger (checked after visibility, before
// colour).
// Percents are of the pixels judged. Every comparison is "more than": a figure exactly at its
// limit passes.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rvr {

struct FrameComparison;

struct Thresholds {
  // Colour (idiff's --fail, --failpercent, --hardfail, --allowfailures, --warn, --warnpercent).
  // The defaults let raycast:embree and raster:tiled pass on the default scene: both shade
  // with one function, so where they see the same triangles their colours differ by float
  // rounding only, which 8-bit encoding turns into a step or two.
  double fail = 0.008;        // a pixel fails where a channel differs by more (just over 2/255)
  double fail_percent = 0.0;  // the comparison fails only above this percent of failing pixels
  double hard_fail = std::numeric_limits<double>::infinity();  // any one pixel over this fails
  uint64_t allow_failures = 0;  // and only above this many failing pixels
  double warn = 0.004;          // a pixel warns where a channel differs by more (just over 1/255)
  double warn_percent = 0.0;    // the comparison warns only above this percent of warning pixels
  // Visibility.
  // Of covered samples that may see another triangle; nullopt: the share within reach of an
  // edge, measured (above).
  std::optional<double> max_mismatch_percent;
  uint64_t max_unexplained = 0;  // mismatches that no edge or depth tie explains
  // Depth, relative. A rasterizer's depth is that of its triangle with the vertices snapped
  // to the sub-pixel grid: where a surface is seen at a grazing angle, depth changes fast
  // across the image, and a shift of 1/512 pixel moves it by a few parts in a thousand. A
  // wrong depth convention is off by far more: NDC z everywhere, the ray's length by
  // 1 / cos of the angle off the axis (about 8% at the corners of a 45 degree view).
  double depth_tolerance = 1e-2;

  nlohmann::json to_json() const;  // keyed by the command line's names: "failpercent", ...
};

// What the thresholds judge. Which pixels fail or warn depends on Thresholds::fail and ::warn.
struct VerdictFigures {
  uint64_t covered_samples = 0;    // samples where either frame hit something
  uint64_t near_edge_samples = 0;  // of those, within the tie distance of an edge
  uint64_t id_mismatches = 0;      // of those, samples whose triangle ids differ
  uint64_t coplanar_ties = 0;      // of the mismatches, depth ties of triangles in one plane
  uint64_t crossing_ties = 0;      // and of triangles that cross near the sample
  uint64_t unexplained = 0;        // of those, mismatches no tie explains
  std::string first_unexplained;
  uint64_t depth_compared = 0;        // samples that see the same triangle in both
  double max_depth_difference = 0.0;  // of those, the largest relative depth difference
  std::string worst_depth;
  uint64_t pixels_judged = 0;   // pixels where visibility agrees (background included)
  uint64_t pixels_failing = 0;  // of those, differing by more than `fail`
  uint64_t pixels_warning = 0;  // of those, differing by more than `warn`
  double max_difference = 0.0;  // the largest channel difference among them, in [0, 1]

  // The mismatches but coplanar and crossing ties, and their percent of covered samples (0 when
  // none is covered).
  uint64_t judged_mismatches() const { return id_mismatches - coplanar_ties - crossing_ties; }
  double mismatch_percent() const;
  double near_edge_percent() const;  // of covered samples
  nlohmann::json to_json() const;
};

VerdictFigures verdict_figures(const FrameComparison& comparison, const Thresholds& thresholds);

enum class VerdictLevel { Pass, Warn, Fail };    // in order: a greater level is worse
std::string_view to_string(VerdictLevel level);  // "PASS", "WARN", "FAIL"

struct Verdict {
  VerdictLevel level = VerdictLevel::Pass;
  std::string reason;  // the figure that decided it, with its limit
  Thresholds thresholds;
  VerdictFigures figures;
  double mismatch_limit_percent = 0.0;  // the limit the mismatch percent was held to

  std::string line() const;  // "FAIL: 12.3% of covered samples see another triangle (limit 0.5%)"
  nlohmann::json to_json() const;  // level, reason, thresholds and figures
};

// Visibility first (unexplained mismatches, then the mismatch percent), then colour as the
// header says; the reason names the first threshold exceeded, or for a pass the figures.
Verdict judge(const VerdictFigures& figures, const Thresholds& thresholds);
Verdict judge(const FrameComparison& comparison, const Thresholds& thresholds);

// The index of the worst verdict (the first of equals); `verdicts` must not be empty.
size_t worst_verdict(std::span<const Verdict> verdicts);

}  // namespace rvr
