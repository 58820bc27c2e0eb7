// SPDX-License-Identifier: Apache-2.0
#pragma once
// A batch of triangles the rasterizer works on: a range of an in-memory mesh, or a chunk read
// from a TriangleStream. Non-virtual: a branch on which kind, once per triangle.
#include <cstddef>
#include <cstdint>

#include "common/scene/scene.h"

namespace rvr::raster {

struct BatchView {
  const TriangleMesh* mesh = nullptr;  // in-memory: triangles [first, first + count) of it
  size_t first = 0;
  const Triangle* triangles = nullptr;  // streamed: count triangles with these global ids
  const uint32_t* ids = nullptr;
  size_t count = 0;

  uint32_t id(size_t local) const { return ids ? ids[local] : uint32_t(first + local); }

  void positions(size_t local, glm::vec3 p[3]) const {
    if (triangles) {
      for (int k = 0; k < 3; ++k) p[k] = triangles[local].p[k];
    } else {
      const glm::uvec3 i = mesh->indices[first + local];
      for (int k = 0; k < 3; ++k) p[k] = mesh->positions[i[k]];
    }
  }

  // All attributes, for shading.
  Triangle attributes(size_t local) const {
    return triangles ? triangles[local] : mesh->triangle(first + local);
  }
};

}  // namespace rvr::raster
