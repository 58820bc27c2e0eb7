// SPDX-License-Identifier: Apache-2.0
// raycast:embree's frame job (EmbreeFrameJob, embree_renderer.h): what a frame prepares once,
// from the camera and the sample directions to the pixels the scene can cover at all.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/util/parallel.h"
#include "raycast/embree/embree_renderer.h"
#include "raycast/embree/pixel_order.h"
#include "raycast/embree/tile_scratch.h"
#include "raycast/embree/trace_modes.h"
#include "raycast/shadow_ray.h"

namespace rvr::raycast {

namespace {

// The pixels the box of everything Embree holds can reach: the bounding rectangle of its eight
// projected corners, widened by kCoverMargin pixels for the rounding of the projection
// (common/view/camera.h: 1e-3 pixel). The whole image when a corner is not in front of the eye.
constexpr int kCoverMargin = 2;

glm::ivec4 covered_pixels(const EmbreeScene& accel, const Camera& camera) {
  const glm::ivec4 all(0, 0, camera.width(), camera.height());
  RTCBounds b;
  rtcGetSceneBounds(accel.handle(), &b);
  if (!(b.lower_x <= b.upper_x && b.lower_y <= b.upper_y && b.lower_z <= b.upper_z))
    return glm::ivec4(0);  // empty scene: nothing to hit anywhere
  glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p(corner & 1 ? b.upper_x : b.lower_x, corner & 2 ? b.upper_y : b.lower_y,
                      corner & 4 ? b.upper_z : b.lower_z);
    if (!(camera.depth_of(p) > 1e-3f * camera.params().near)) return all;
    const glm::vec2 r = camera.project_to_raster(p);
    lo = glm::min(lo, r);
    hi = glm::max(hi, r);
  }
  if (!(std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(hi.x) && std::isfinite(hi.y)))
    return all;
  auto clamp_x = [&](float v) { return int(std::clamp(v, 0.0f, float(camera.width()))); };
  auto clamp_y = [&](float v) { return int(std::clamp(v, 0.0f, float(camera.height()))); };
  return {clamp_x(std::floor(lo.x) - kCoverMargin), clamp_y(std::floor(lo.y) - kCoverMargin),
          clamp_x(std::ceil(hi.x) + kCoverMargin), clamp_y(std::ceil(hi.y) + kCoverMargin)};
}

}  // namespace

EmbreeFrameJob::EmbreeFrameJob(const EmbreeScene& accel_, const Scene& scene_,
                               const RenderSettings& settings, EmbreeMode mode_)
    : accel(accel_),
      scene(scene_),
      camera(make_camera(scene_, settings)),
      shading(make_shading_context(scene_, camera, settings.shading)),
      pattern(sample_pattern_sixteenths(settings.spp)),
      directions(camera, pattern, camera.width(), camera.height(), kEmbreeTileSize),
      mode(resolve_mode(mode_, accel_.native_packet_width())),
      pixel_order(mode == EmbreeMode::Shuffled
                      ? shuffled_pixel_order(camera.width(), camera.height())
                      : std::vector<uint32_t>{}),
      shadows(settings.shadows),
      shadow_offset(raycast::shadow_offset(scene_.bounds())),
      threads(resolve_thread_count(settings.threads)),
      covered(covered_pixels(accel_, camera)),
      progress(settings.progress) {}

}  // namespace rvr::raycast
