// SPDX-License-Identifier: Apache-2.0
#include "common/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/util/error.h"

namespace rvr {

size_t TriangleMesh::bytes() const {
  return positions.capacity() * sizeof(glm::vec3) + normals.capacity() * sizeof(glm::vec3) +
         uvs.capacity() * sizeof(glm::vec2) + indices.capacity() * sizeof(glm::uvec3) +
         materials.capacity() * sizeof(uint32_t);
}

Bounds Scene::bounds() const {
  if (mesh.positions.empty()) return streamed_bounds;
  Bounds b;
  for (const glm::vec3& p : mesh.positions) b.grow(p);
  return b;
}

std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::uvec3>& triangles) {
  std::vector<glm::vec3> sum(positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3& t : triangles) {
    const glm::vec3 face =
        glm::cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    const float length = glm::length(face);
    if (!(length > 0.0f)) continue;  // degenerate: no direction to contribute
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 a = positions[t[(k + 1) % 3]] - positions[t[k]];
      const glm::vec3 b = positions[t[(k + 2) % 3]] - positions[t[k]];
      const float la = glm::length(a), lb = glm::length(b);
      if (!(la > 0.0f && lb > 0.0f)) continue;
      const float angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
      sum[t[k]] += angle * (face / length);
    }
  }
  for (glm::vec3& n : sum) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return sum;
}

void generate_smooth_normals(TriangleMesh& mesh) {
  mesh.normals = smooth_normals(mesh.positions, mesh.indices);
}

int view_axis(glm::vec3 extent) {
  // z unless another axis is less than half as deep: a near-cube keeps the usual view, and
  // a flat scene (a polygon in the plane x = const) is seen face-on, not edge-on.
  int axis = 2;
  for (int a : {1, 0})
    if (extent[a] < 0.5f * extent[2] && extent[a] < extent[axis]) axis = a;
  return axis;
}

CameraParams frame_bounds(const Bounds& bounds) {
  CameraParams camera;
  if (bounds.empty()) return camera;
  const glm::vec3 center = bounds.center();
  const float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-6f);
  // Far enough that the bounding sphere fits the vertical field of view, with a margin.
  const float distance = radius / std::sin(glm::radians(camera.fov_y_degrees) * 0.5f) * 1.1f;
  const int axis = view_axis(bounds.extent());
  glm::vec3 toward_eye(0.0f);
  toward_eye[axis] = 1.0f;
  camera.target = center;
  camera.eye = center + distance * toward_eye;
  // Looking down y, -z is up in the image (a map's north); otherwise y is up.
  camera.up = axis == 1 ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  camera.near = std::max({distance - 2.0f * radius, distance * 1e-3f, float(kMinNear)});
  camera.far = std::max(distance + 2.0f * radius, 2.0f * camera.near);
  return camera;
}

void validate_mesh(const TriangleMesh& mesh, size_t material_count, const std::string& source) {
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) ||
        std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate ||
        std::abs(p.z) > kMaxCoordinate)
      throw_input_error(source, 0,
                        "vertex " + std::to_string(i) + " is not finite or beyond +-1e9 (" +
                            std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                            std::to_string(p.z) + ")");
  }
  for (size_t t = 0; t < mesh.indices.size(); ++t) {
    for (int k = 0; k < 3; ++k)
      if (mesh.indices[t][k] >= mesh.positions.size())
        throw_input_error(source, 0,
                          "triangle " + std::to_string(t) + " refers to vertex " +
                              std::to_string(mesh.indices[t][k]) + " of " +
                              std::to_string(mesh.positions.size()));
    if (mesh.materials[t] >= material_count)
      throw_input_error(source, 0,
                        "triangle " + std::to_string(t) + " has material " +
                            std::to_string(mesh.materials[t]) + " of " +
                            std::to_string(material_count));
  }
  if (mesh.normals.size() != mesh.positions.size() ||
      (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()) ||
      mesh.materials.size() != mesh.indices.size())
    throw_input_error(source, 0, "inconsistent mesh arrays");
}

}  // namespace rvr
