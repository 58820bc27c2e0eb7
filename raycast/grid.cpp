// SPDX-License-Identifier: Apache-2.0
#include "raycast/grid.h"

#include <numeric>
#include <string>

#include "common/util/error.h"

namespace rvr::raycast {

namespace {

// The resolution for `count` triangles in a box of extent `e`: about density * count cells,
// as cubic as the extent allows. Flat axes (extent ~0, e.g. a plane) get one cell and the
// cells are shared out over the others.
glm::ivec3 grid_resolution(glm::vec3 e, size_t count, float density) {
  const float longest = std::max({e.x, e.y, e.z});
  float volume = 1.0f;
  int dims = 0;
  for (int a = 0; a < 3; ++a)
    if (e[a] > 1e-3f * longest) {
      volume *= e[a];
      ++dims;
    }
  if (dims == 0) return {1, 1, 1};
  const double target = std::min<double>(double(density) * double(count), double(kMaxGridCells));
  const double per_unit = std::pow(target / double(volume), 1.0 / dims);  // cells per unit length
  glm::ivec3 r;
  for (int a = 0; a < 3; ++a)
    r[a] = (e[a] > 1e-3f * longest)
               ? std::clamp(int(std::lround(double(e[a]) * per_unit)), 1, kMaxGridAxis)
               : 1;
  return r;
}

}  // namespace

GridLayout::GridLayout(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles,
                       float density) {
  // Step 1: the box of the triangles, padded so that no triangle lies on its faces.
  Bounds box;
  for (const uint32_t id : triangles)
    for (int k = 0; k < 3; ++k) box.grow(mesh.positions[mesh.indices[id][k]]);
  const glm::vec3 e = box.extent();
  const float pad = 1e-4f * std::max({e.x, e.y, e.z, 1e-20f}) +
                    1e-6f * std::max({std::abs(box.lo.x), std::abs(box.lo.y), std::abs(box.lo.z),
                                      std::abs(box.hi.x), std::abs(box.hi.y), std::abs(box.hi.z)});
  lo = box.lo - glm::vec3(pad);
  hi = box.hi + glm::vec3(pad);

  // Step 2: the resolution, lambda * N cells shaped like the scene.
  resolution = grid_resolution(hi - lo, triangles.size(), density);
  cell_size = (hi - lo) / glm::vec3(resolution);
  inv_cell_size = 1.0f / cell_size;
}

void GridLayout::cell_range(const TriangleMesh& mesh, uint32_t id, glm::ivec3& c0,
                            glm::ivec3& c1) const {
  Bounds b;
  for (int k = 0; k < 3; ++k) b.grow(mesh.positions[mesh.indices[id][k]]);
  const glm::vec3 margin = 1e-3f * cell_size;
  for (int a = 0; a < 3; ++a) {
    c0[a] = std::clamp(int(std::floor((b.lo[a] - margin[a] - lo[a]) * inv_cell_size[a])), 0,
                       resolution[a] - 1);
    c1[a] = std::clamp(int(std::floor((b.hi[a] + margin[a] - lo[a]) * inv_cell_size[a])), 0,
                       resolution[a] - 1);
  }
}

uint64_t GridLayout::references(const TriangleMesh& mesh,
                                const std::vector<uint32_t>& triangles) const {
  uint64_t references = 0;
  for (const uint32_t id : triangles) {
    glm::ivec3 c0, c1;
    cell_range(mesh, id, c0, c1);
    references += uint64_t(c1.x - c0.x + 1) * uint64_t(c1.y - c0.y + 1) * uint64_t(c1.z - c0.z + 1);
  }
  return references;
}

uint64_t grid_bytes(const TriangleMesh& mesh, float density) {
  std::vector<uint32_t> all(mesh.triangle_count());
  std::iota(all.begin(), all.end(), 0u);
  if (all.empty()) return 2 * sizeof(uint32_t);
  const GridLayout layout(mesh, all, density);
  return (layout.cell_count() + 1 + layout.references(mesh, all)) * sizeof(uint32_t);
}

UniformGrid::UniformGrid(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles,
                         float density)
    : mesh_(mesh) {
  if (triangles.empty()) {
    cell_start_.assign(2, 0);
    return;
  }
  empty_ = false;

  // Steps 1 and 2: the box and the resolution (GridLayout).
  const GridLayout layout(mesh, triangles, density);
  lo_ = layout.lo;
  hi_ = layout.hi;
  resolution_ = layout.resolution;
  cell_size_ = layout.cell_size;
  inv_cell_size_ = layout.inv_cell_size;
  auto cell_range = [&](uint32_t id, glm::ivec3& c0, glm::ivec3& c1) {
    layout.cell_range(mesh, id, c0, c1);
  };
  auto cell_index = [&](int x, int y, int z) {
    return (size_t(z) * size_t(resolution_.y) + size_t(y)) * size_t(resolution_.x) + size_t(x);
  };

  // Step 3: the references in all, from each triangle's cell range, checked against the limit
  // before any cell is counted or allocated, so a scene over it is refused at once.
  const uint64_t references = layout.references(mesh, triangles);
  static_assert(kMaxGridReferences == uint64_t(1) << 28, "the message names the limit as 2^28");
  if (references > kMaxGridReferences)
    throw_input_error(
        "raycast:grid: the grid would hold " + std::to_string(references) +
        " triangle references, over its limit of 2^28 = " + std::to_string(kMaxGridReferences) +
        " (large triangles over many cells); lower options density or use "
        "raycast:embree");

  // Step 4: count the references per cell.
  const size_t cells = size_t(cell_count());
  cell_start_.assign(cells + 1, 0);
  for (const uint32_t id : triangles) {
    glm::ivec3 c0, c1;
    cell_range(id, c0, c1);
    for (int z = c0.z; z <= c1.z; ++z)
      for (int y = c0.y; y <= c1.y; ++y)
        for (int x = c0.x; x <= c1.x; ++x) ++cell_start_[cell_index(x, y, z) + 1];
  }

  // Step 5: prefix sum -> offsets; then fill, in ascending id order.
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_triangles_.resize(size_t(references));
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (const uint32_t id : triangles) {
    glm::ivec3 c0, c1;
    cell_range(id, c0, c1);
    for (int z = c0.z; z <= c1.z; ++z)
      for (int y = c0.y; y <= c1.y; ++y)
        for (int x = c0.x; x <= c1.x; ++x) cell_triangles_[fill[cell_index(x, y, z)]++] = id;
  }
}

}  // namespace rvr::raycast
