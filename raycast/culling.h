#pragma once
// Which triangles a ray-casting render keeps (the back-face test is common/culling.h's).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/culling.h"
#include "common/scene.h"
#include "common/stats.h"

namespace rvr::raycast {

// The ids of the triangles a render keeps: all of them, or the front-facing ones when culling.
std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye, bool cull_backfaces);
// The same for a render: counts triangles_in and triangles_culled in `stats`.
std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye, bool cull_backfaces,
                                     Stats& stats);

}  // namespace rvr::raycast
