// SPDX-License-Identifier: Apache-2.0
#pragma once
// The equivalence suite's one table: which scenes, which views of each, and which pairs of
// renderers must agree under which contract. Every pair is judged on every view of every
// scene, so another pair is one more row of renderer_pairs() (raster:tiled against
// gl:llvmpipe is one, built with gl/, judged on the views where the near plane cuts nothing).
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "common/compare/compare.h"
#include "common/compare/verdict.h"
#include "common/frame/frame.h"
#include "common/scene/scene.h"
#include "common/view/camera.h"

namespace rvr::equivalence {

// One scene of the suite and the size its views are rendered at.
struct SceneCase {
  std::string source;
  int width, height;
};

// Every built-in generator, the bunny and the Cornell box, each at a size where its
// triangles cover enough samples for a flat 0.5%: a rasterizer's snapping moves every
// edge within a band of fixed width (kSnapReachPixels, common/compare/compare.h), so the share of
// covered samples that may change hands falls as triangles grow in pixels. At 128x96 the bunny's
// triangles are about a pixel each and up to 1.21% of a view's covered samples tied; the generators
// at their parameters below came to 0.58%.
std::vector<SceneCase> scene_cases();
// "gen:stack at 256x192", for the test names' parameters
void PrintTo(const SceneCase& scene_case, std::ostream* out);

struct View {
  std::string name;  // "outside", "random 7", ...
  CameraParams camera;
  int spp = 1;
  ShadingMode mode = ShadingMode::Phong;
  bool near_plane_cuts = false;  // some triangle has corners on both sides of the near plane
};

// The fixed views (the scene's own camera; outside; inside, at the centre of the bounds;
// grazing two principal planes; the near plane through the middle of the scene) and
// `random_views` seeded random ones, at width x height. Shading modes and spp 1 and 4 take
// turns along the list, so that every mode and both counts meet every scene; visibility
// does not depend on the mode.
std::vector<View> views_of(const Scene& scene, int width, int height, int random_views,
                           uint64_t seed);

// The share of a frame's samples a view must cover for its mismatch percent to be judged:
// below it the few covered samples are mostly silhouette, where every sample is near an
// edge, and the percent says nothing (its unexplained mismatches are still judged).
inline constexpr double kMinCoveredShareForPercent = 0.05;

// A view a pair holds to another mismatch percent than its contract's, for a reason that is
// no bug, with the figure that needs it (the suite fails an exception the view no longer
// needs).
struct ViewException {
  std::string scene;  // the source's file name: "bunny.obj"
  std::string view;   // View::name
  double max_mismatch_percent;
  std::string why;
};

struct PairContract {
  std::string reference, other;
  // The verdict of `rvr compare` with these thresholds must not be FAIL on any view (the
  // mismatch percent, per view, only where the view covers kMinCoveredShareForPercent, but
  // see below). Colour is judged on the pixels where the ids agree, every mode alike.
  Thresholds thresholds;
  // Judged only on the views where the near plane cuts nothing (a renderer that clips in
  // clip space against one that cuts in view space).
  bool uncut_views_only = false;
  // Non-zero: every view's mismatch percent is judged, whatever share of the frame it
  // covers, but a view whose percent limit allows fewer mismatches than this (too few
  // covered samples: at 0.01%, fewer than 10000 per mismatch) is judged by this count.
  uint64_t mismatch_count_floor = 0;
  // Every mismatch within 1/128 pixel of an edge: not even a depth tie.
  bool edge_ties_only = false;
  // Every mismatch one that pipeline_tie (tests/equivalence/pipeline_ties.h) names: two
  // snapping pipelines, one of them llvmpipe.
  bool pipeline_ties_only = false;
  std::string why;  // the contract in words, for the failure message
  std::vector<ViewException> exceptions = {};
};

std::vector<PairContract> renderer_pairs();

}  // namespace rvr::equivalence
