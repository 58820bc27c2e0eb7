#pragma once
// Which triangles a ray-casting render keeps (the back-face test is common/culling.h's).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/culling.h"
#include "common/scene.h"

namespace rvr::raycast {

// The ids of the triangles a render keeps: all of them, or the front-facing ones when culling.
std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye, bool cull_backfaces);

}  // namespace rvr::raycast
