// SPDX-License-Identifier: Apache-2.0
#pragma once
// The hit a sample should see on a given triangle, in double precision, for checking a
// renderer's barycentrics, depth and shading against the contract rather than against
// another renderer's rounding.
#include <optional>

#include "common/scene/scene.h"
#include "common/shading/hit.h"
#include "common/view/camera.h"

namespace rvr::testing {

// The ray through raster point `sample` against the triangle's plane (Moeller-Trumbore in
// double): barycentrics and view depth, rounded once to float. Nothing when the ray is
// parallel to the plane.
inline std::optional<Hit> exact_hit(const Camera& camera, const Triangle& t, uint32_t id,
                                    glm::dvec2 sample) {
  const Ray ray = camera.ray_through(glm::vec2(sample));
  const glm::dvec3 o(ray.origin), d(ray.direction), p0(t.p[0]);
  const glm::dvec3 e1 = glm::dvec3(t.p[1]) - p0, e2 = glm::dvec3(t.p[2]) - p0;
  const glm::dvec3 pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  if (det == 0.0) return std::nullopt;
  const glm::dvec3 tv = o - p0, qv = glm::cross(tv, e1);
  Hit hit;
  hit.triangle = id;
  hit.b1 = float(glm::dot(tv, pv) / det);
  hit.b2 = float(glm::dot(d, qv) / det);
  hit.depth = float(glm::dot(e2, qv) / det);  // t along d, and dot(d, forward) == 1
  return hit;
}

}  // namespace rvr::testing
