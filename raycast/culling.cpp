#include "raycast/culling.h"

namespace rvr::raycast {

std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye, bool cull_backfaces) {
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

std::vector<uint32_t> kept_triangles(const TriangleMesh& mesh, glm::vec3 eye, bool cull_backfaces,
                                     Stats& stats) {
  std::vector<uint32_t> kept = kept_triangles(mesh, eye, cull_backfaces);
  stats.add(counter::kTrianglesIn, mesh.triangle_count());
  stats.add(counter::kTrianglesCulled, mesh.triangle_count() - kept.size());
  return kept;
}

}  // namespace rvr::raycast
