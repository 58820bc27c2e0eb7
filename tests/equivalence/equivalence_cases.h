#pragma once
// The equivalence suite's one table: which scenes, which views of each, and which pairs of
// renderers must agree under which contract. Every pair is judged on every view of every
// scene, so another pair is one more row of renderer_pairs() (raster:tiled against
// gl:llvmpipe is one, built with gl/, judged on the views where the near plane cuts nothing).
#include <cstdint>
#include <string>
#include <vector>

#include "common/camera.h"
#include "common/scene.h"
#include "common/verdict.h"

namespace rvr::equivalence {

// Every built-in generator, the bunny and the Cornell box.
std::vector<std::string> scene_sources();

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

struct PairContract {
  std::string reference, other;
  // The verdict of `rvr compare` with these thresholds must not be FAIL on any view (the
  // mismatch percent only where the view covers kMinCoveredShareForPercent). Colour is
  // judged on the pixels where the ids agree, in every shading mode alike.
  Thresholds thresholds;
  // Judged only on the views where the near plane cuts nothing (a renderer that clips in
  // clip space against one that cuts in view space).
  bool uncut_views_only = false;
  // Judge the mismatch percent pooled over the scene's judged views instead of per view
  // (thresholds.max_mismatch_percent is then the pooled limit; each view's unexplained
  // mismatches are still judged): where one edge tie is 0.01% to 0.1% of a small view's
  // covered samples, a per-view 0.01% would demand none at all.
  bool pooled_mismatch_percent = false;
  std::string why;  // the contract in words, for the failure message
};

std::vector<PairContract> renderer_pairs();

}  // namespace rvr::equivalence
