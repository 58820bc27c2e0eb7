#pragma once
// The equivalence suite's one table: which scenes, which views of each, and which pairs of
// renderers must agree under which contract. Every pair is judged on every view of every
// scene, so another pair is one more row of renderer_pairs() (e.g. raster:tiled against
// gl:llvmpipe, whose contract holds on the views where the near plane cuts nothing).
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
  // mismatch percent only where the view covers kMinCoveredShareForPercent).
  Thresholds thresholds;
  // The same for the barycentric view, which shows the raw barycentrics: a rasterizer's come
  // from vertices snapped to its sub-pixel grid, off by up to snap / triangle size, which
  // 8-bit sRGB magnifies near black (12.92 steps per step of linear 1/255).
  Thresholds barycentric_thresholds;
  // Judged only on the views where the near plane cuts nothing (a renderer that clips in
  // clip space against one that cuts in view space).
  bool uncut_views_only = false;
  std::string why;  // the contract in words, for the failure message
};

std::vector<PairContract> renderer_pairs();

}  // namespace rvr::equivalence
