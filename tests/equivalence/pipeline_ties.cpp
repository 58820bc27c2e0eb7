// SPDX-License-Identifier: Apache-2.0
#include "tests/equivalence/pipeline_ties.h"

#include <algorithm>
#include <cmath>

#include "common/compare/compare.h"
#include "common/frame/frame.h"
#include "raster/fixed_point.h"
#include "tests/equivalence/equivalence_cases.h"

namespace rvr::equivalence {

std::string_view to_string(PipelineTie tie) {
  switch (tie) {
    case PipelineTie::None: return "none";
    case PipelineTie::ViewportClip: return "viewport clip";
    case PipelineTie::RoundingBoundary: return "rounding boundary";
    case PipelineTie::DepthPrecision: return "depth precision";
  }
  return "";
}

glm::vec2 float_raster(const Camera& camera, glm::vec3 world) {
  const glm::vec4 clip = camera.clip_from_world() * glm::vec4(world, 1.0f);
  const float inv_w = 1.0f / clip.w;
  return camera.raster_from_ndc(glm::vec2(clip.x * inv_w, clip.y * inv_w));
}

bool gl_rounds_vertices_alike() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

bool near_rounding_boundary(float raster) {
  const float units = raster::to_fixed_units(raster);
  const double step = double(std::nextafter(std::abs(units), INFINITY) - std::abs(units));
  const double u = double(units);
  return std::abs(u - std::floor(u) - 0.5) <= kRoundingSlackSteps * step;
}

namespace {

// The float error of GL's clipper and viewport on a vertex, in pixels, on top of the snap's
// reach: 1/16 fixed unit, far above the few float steps either side computes with.
constexpr double kFloatSlackPixels = 1.0 / 4096.0;

PipelineTie coverage_tie(const Camera& camera, const Triangle& t, glm::dvec2 sample) {
  glm::dvec2 exact[3];
  glm::vec2 rvr[3];
  for (int k = 0; k < 3; ++k) {
    if (!(camera.depth_of(t.p[k]) > 0.0f)) return PipelineTie::None;  // behind: never drawn
    exact[k] = camera.project_to_raster_exact(glm::dvec3(t.p[k]));
    rvr[k] = float_raster(camera, t.p[k]);
  }
  auto outside_viewport = [&](glm::dvec2 p) {
    return p.x < 0.0 || p.y < 0.0 || p.x > camera.width() || p.y > camera.height();
  };
  PipelineTie found = PipelineTie::None;
  for (int j = 0; j < 3; ++j) {
    const int k = (j + 1) % 3;
    if (distance_to_segment(sample, exact[j], exact[k]) > kSnapReachPixels + kFloatSlackPixels)
      continue;
    if (outside_viewport(exact[j]) || outside_viewport(exact[k])) return PipelineTie::ViewportClip;
    for (int v : {j, k})
      if (near_rounding_boundary(rvr[v].x) || near_rounding_boundary(rvr[v].y))
        found = PipelineTie::RoundingBoundary;
  }
  return found;
}

}  // namespace

PipelineTie pipeline_tie(const Camera& camera, const Scene& scene, glm::dvec2 sample, uint32_t ia,
                         uint32_t ib) {
  auto valid = [&](uint32_t id) { return id != kNoTriangle && id < scene.mesh.triangle_count(); };
  for (uint32_t id : {ia, ib})
    if (valid(id))
      if (const PipelineTie tie = coverage_tie(camera, scene.mesh.triangle(id), sample);
          tie != PipelineTie::None)
        return tie;
  if (!valid(ia) || !valid(ib)) return PipelineTie::None;
  const Triangle a = scene.mesh.triangle(ia), b = scene.mesh.triangle(ib);
  auto reaches = [&](const Triangle& t) {
    return depth_along_sample(camera, t, sample) ||
           edge_distance_pixels(camera, t, sample) <= kSnapReachPixels + kFloatSlackPixels;
  };
  if (!reaches(a) || !reaches(b)) return PipelineTie::None;
  const auto da = plane_depth_along_sample(camera, a, sample),
             db = plane_depth_along_sample(camera, b, sample);
  if (da && db && *da > 0.0 && *db > 0.0) {
    // a float's step at the larger depth: 2^(e - 23) for a depth in [2^e, 2^(e+1))
    const double step = std::ldexp(1.0, std::ilogb(std::max(*da, *db)) - 23);
    if (std::abs(*da - *db) <= kDepthSteps * step) return PipelineTie::DepthPrecision;
  }
  return PipelineTie::None;
}

}  // namespace rvr::equivalence
