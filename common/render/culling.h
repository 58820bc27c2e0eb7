// SPDX-License-Identifier: Apache-2.0
#pragma once
// Back-face culling, defined once for every renderer (docs/design.md: no culling unless asked,
// then in all of them alike). A triangle is back-facing when its geometric normal
// n = (p1 - p0) x (p2 - p0) points away from the eye:
//
//     back-facing  <=>  dot(n, p0 - eye) >= 0      (edge-on and degenerate triangles too)
//
// i.e. it is wound clockwise as the eye sees it. For a pinhole camera this is a property of
// the triangle, not of the ray or the sample (every point q of the triangle gives the same
// dot(n, q - eye)), so ray casters can decide it once per frame and rasterizers once per
// triangle, and they decide it identically.
//
// What a render culls is counted as counter::kTrianglesCulled: the back faces, nothing else.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/render/stats.h"
#include "common/scene/scene.h"

namespace rvr {

inline bool is_back_facing(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 eye) {
  return glm::dot(glm::cross(p1 - p0, p2 - p0), p0 - eye) >= 0.0f;
}

// The ids of the triangles a render keeps, ascending: all of them, or the front-facing ones
// when culling. For the renderers that cull once per frame, before they build (the ray
// casters).
inline std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye,
                                            bool cull_backfaces) {
  std::vector<uint32_t> kept;
  kept.reserve(mesh.triangle_count());
  for (size_t id = 0; id < mesh.triangle_count(); ++id) {
    const glm::uvec3 i = mesh.indices[id];
    if (cull_backfaces &&
        is_back_facing(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]], eye))
      continue;
    kept.push_back(uint32_t(id));
  }
  return kept;
}

// The same for a render: counts triangles_in and triangles_culled in `stats`.
inline std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye,
                                            bool cull_backfaces, Stats& stats) {
  std::vector<uint32_t> kept = kept_triangles(mesh, eye, cull_backfaces);
  stats.add(counter::kTrianglesIn, mesh.triangle_count());
  stats.add(counter::kTrianglesCulled, mesh.triangle_count() - kept.size());
  return kept;
}

}  // namespace rvr
