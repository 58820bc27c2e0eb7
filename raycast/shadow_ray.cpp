// SPDX-License-Identifier: Apache-2.0
#include "raycast/shadow_ray.h"

#include <algorithm>
#include <limits>

namespace rvr::raycast {

float shadow_offset(const Bounds& bounds) {
  if (bounds.empty()) return kShadowOffsetScale;
  const glm::vec3 m = glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi));
  const glm::vec3 e = bounds.extent();
  const float scale = std::max({m.x, m.y, m.z, e.x, e.y, e.z, 1e-30f});
  return kShadowOffsetScale * scale;
}

SurfacePoint surface_point(const TriangleMesh& mesh, uint32_t triangle, float b1, float b2) {
  const glm::uvec3 v = mesh.indices[triangle];
  const glm::vec3 p0 = mesh.positions[v[0]], p1 = mesh.positions[v[1]], p2 = mesh.positions[v[2]];
  return {(1.0f - b1 - b2) * p0 + b1 * p1 + b2 * p2, glm::cross(p1 - p0, p2 - p0)};
}

ShadowRay make_shadow_ray(const Light& light, glm::vec3 point, glm::vec3 normal, float offset) {
  ShadowRay ray;
  // Step 1: the direction to the light and where the light sits along it.
  if (light.type == Light::Type::Directional) {
    ray.direction = -light.direction;
    ray.t_far = std::numeric_limits<float>::infinity();
  } else {
    ray.direction = light.position - point;
    ray.t_far = 1.0f;
  }
  // Step 2: lift the origin off the surface on the light's side, so the ray cannot hit the
  // triangle it starts on (nor, at grazing angles, its neighbours) through rounding.
  const float len = glm::length(normal);
  glm::vec3 lift(0.0f);
  if (len > 0.0f) {
    const glm::vec3 n = normal / len;
    lift = (glm::dot(n, ray.direction) >= 0.0f ? offset : -offset) * n;
  }
  ray.origin = point + lift;
  if (light.type == Light::Type::Point) ray.direction = light.position - ray.origin;
  return ray;
}

}  // namespace rvr::raycast
