// SPDX-License-Identifier: Apache-2.0
#pragma once
// Comparing two frames of the same scene, camera and size: which samples see a different
// triangle, and how far apart the colours are. Disagreements on samples that lie on an edge
// within rounding distance are ties, not bugs; edge_distance_pixels tells which those are.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/frame/frame.h"
#include "common/scene/scene.h"
#include "common/view/camera.h"

namespace rvr {

struct Image;

// Why a pixel's samples see different triangles in the two frames: the worst of its samples,
// in this order (a pixel with one edge tie and one unexplained sample is Unexplained).
enum class PixelAgreement : uint8_t {
  Agree = 0,    // every sample sees the same triangle (or nothing) in both frames
  EdgeTie,      // a sample differs within the tie distance of an edge
  DepthTie,     // a sample differs off-edge, at one depth or on the near or far plane
  Unexplained,  // a sample differs and no tie explains it: a bug in one of the loops
};

// How far snapping a vertex to 1/256 pixel (raster/fixed_point.h) moves an edge at most: each
// end by 1/512 pixel per axis, so sqrt(2) / 512 pixel. A sample nearer an edge than this may
// be covered by a snapped triangle and not by the exact one, or the other way round; farther
// from every edge, no rasterizer's snap can move it across.
inline constexpr double kSnapReachPixels = 1.4142135623730951 / 512.0;
// How near an edge a mismatch is an edge tie: the snap's reach, with room to spare for the
// float arithmetic of each side (ray casters' ties lie far within it).
inline constexpr double kTieDistancePixels = 1.0 / 128.0;
static_assert(kTieDistancePixels > kSnapReachPixels);

struct FrameComparison {
  uint64_t samples = 0;
  uint64_t covered = 0;  // samples where either frame hit something
  // Of those, the samples within the tie distance of an edge of a triangle either frame sees
  // there: the most that edge ties can give to another triangle. Their share is the default
  // limit on mismatches (common/compare/verdict.h).
  uint64_t near_edge = 0;
  uint64_t id_mismatches = 0;           // samples whose triangle ids differ
  uint64_t id_mismatches_off_edge = 0;  // of those, farther than the tie distance from an edge
  uint64_t depth_ties = 0;            // of the off-edge ones: both at one depth, or on a clip plane
  uint64_t coplanar_ties = 0;         // of the depth ties: both triangles in one plane (duplicates)
  uint64_t crossing_ties = 0;         // of the depth ties: the two surfaces cross near the sample
  uint64_t unexplained = 0;           // off-edge and no depth tie: a bug in one of the loops
  std::string first_unexplained;      // where the first one is, for the failure message
  uint64_t depth_compared = 0;        // samples that see the same triangle in both frames
  double max_depth_difference = 0.0;  // of those, the largest |da - db| / max(da, db)
  std::string worst_depth;            // where it is, for the failure message
  uint64_t pixels_differing = 0;      // resolved pixels whose 8-bit sRGB values differ
  int max_channel_difference = 0;     // in 8-bit sRGB steps
  double rmse = 0.0;                  // over resolved linear RGB
  double psnr_db = 0.0;               // from 8-bit sRGB; +inf when identical
  std::vector<PixelAgreement> pixel_agreement;  // per pixel, row 0 at the top
  std::vector<uint8_t> pixel_difference;  // per pixel: largest channel difference, 8-bit steps
  nlohmann::json to_json() const;
};

// Samples whose ids differ are re-examined against the scene, in double precision: a
// mismatch within `tie_distance_pixels` of an edge of either candidate triangle is an edge
// tie; one where both candidates lie at the same depth within 1e-5, or cross within
// `tie_distance_pixels` of the sample (surfaces_cross_near), or one lies on the near or far
// plane, is a depth tie, and a coplanar tie too where the two triangles' planes coincide
// (still at one depth a pixel away along both axes). Anything else is unexplained.
FrameComparison compare_frames(const Frame& a, const Frame& b, const Scene& scene,
                               const Camera& camera,
                               double tie_distance_pixels = kTieDistancePixels);

// The picture of where and why two frames disagree: the reference's resolved colour dimmed to
// grey, and each pixel that is not PixelAgreement::Agree in its kind's colour.
Image mismatch_image(const Frame& reference, const FrameComparison& comparison);
glm::vec3 mismatch_colour(PixelAgreement kind);              // linear RGB
std::string_view mismatch_colour_name(PixelAgreement kind);  // "blue", for legends

// Distance in pixels, in double precision, from raster point `sample` to the nearest edge of
// the triangle's projection (infinite when it lies behind the eye). Tests use this to decide
// whether a disagreement is a documented tie.
double edge_distance_pixels(const Camera& camera, const Triangle& triangle, glm::dvec2 sample);
// Distance from p to the segment from a to b (to a where they coincide), in double.
double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b);

// The view depth at which the ray through raster point `sample` meets the triangle's plane
// inside the triangle, in double precision (Moeller-Trumbore with a 1e-9 slack); nullopt if
// it misses.
std::optional<double> depth_along_sample(const Camera& camera, const Triangle& triangle,
                                         glm::dvec2 sample);
// The same for the triangle's whole plane, inside the triangle or not; nullopt where the ray
// runs parallel to it.
std::optional<double> plane_depth_along_sample(const Camera& camera, const Triangle& triangle,
                                               glm::dvec2 sample);

// Whether the planes of two triangles change which is nearer within `distance_pixels` of
// raster point `sample` (their line of intersection passes that close), in double precision.
bool surfaces_cross_near(const Camera& camera, const Triangle& a, const Triangle& b,
                         glm::dvec2 sample, double distance_pixels);

}  // namespace rvr
