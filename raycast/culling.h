#pragma once
// Back-face culling, defined once for ray casting and in the same terms as the rasterizer:
// a triangle is back-facing when its projected winding is clockwise in raster space, i.e. its
// geometric normal n = (p1 - p0) x (p2 - p0) points away from the eye:
//
//     back-facing  <=>  dot(n, p0 - eye) >= 0      (edge-on triangles count as back-facing)
//
// For a pinhole camera this is a property of the triangle, not of the ray (every point q of
// the triangle has dot(n, q - eye) == dot(n, p0 - eye)), so ray casters decide it once per
// frame and leave the culled triangles out of the whole render, shadow rays included.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene.h"

namespace rvr::raycast {

inline bool is_back_facing(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 eye) {
  const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
  return glm::dot(n, p0 - eye) >= 0.0f;
}

// The ids of the triangles a render keeps: all of them, or the front-facing ones when culling.
std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye, bool cull_backfaces);

}  // namespace rvr::raycast
