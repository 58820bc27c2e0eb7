// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shadow rays: one per light from a visible hit, the same ray for every ray caster (brute and
// grid test it with their own loops, Embree with rtcOccluded), so all three agree on shadows.
#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace rvr::raycast {

struct ShadowRay {
  glm::vec3 origin;
  glm::vec3 direction;  // towards the light, not normalised
  float t_far;          // the light sits at t = 1 (point) or at infinity (directional)
};

// How far a shadow ray's origin is lifted off the surface, relative to the scene's size:
// about 1000 times float's rounding of the scene's coordinates, enough to leave the hit
// triangle and small enough not to leap over thin occluders.
inline constexpr float kShadowOffsetScale = 1e-4f;

// The offset for a scene: kShadowOffsetScale times the largest coordinate magnitude or extent.
float shadow_offset(const Bounds& bounds);

// Where a hit lies and the geometric normal there: the start of its shadow rays. Computed from
// the mesh's positions the same way by every ray caster.
struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 normal;  // (p1 - p0) x (p2 - p0), not normalised
};
SurfacePoint surface_point(const TriangleMesh& mesh, uint32_t triangle, float b1, float b2);

// The shadow ray from `point` (on a triangle with geometric normal `normal`, any length)
// towards `light`. The origin moves `offset` along the normal, to the light's side.
ShadowRay make_shadow_ray(const Light& light, glm::vec3 point, glm::vec3 normal, float offset);

}  // namespace rvr::raycast
