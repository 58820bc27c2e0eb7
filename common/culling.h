#pragma once
// Back-face culling, defined once for every renderer (DESIGN.md: no culling unless asked,
// then in all of them alike). A triangle is back-facing when its geometric normal
// n = (p1 - p0) x (p2 - p0) points away from the eye:
//
//     back-facing  <=>  dot(n, p0 - eye) >= 0      (edge-on and degenerate triangles too)
//
// i.e. it is wound clockwise as the eye sees it. For a pinhole camera this is a property of
// the triangle, not of the ray or the sample (every point q of the triangle gives the same
// dot(n, q - eye)), so ray casters can decide it once per frame and rasterizers once per
// triangle, and they decide it identically.
#include <glm/glm.hpp>

namespace rvr {

inline bool is_back_facing(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 eye) {
  return glm::dot(glm::cross(p1 - p0, p2 - p0), p0 - eye) >= 0.0f;
}

}  // namespace rvr
