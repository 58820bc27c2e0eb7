// SPDX-License-Identifier: Apache-2.0
#pragma once
// raycast:grid: a uniform grid over the scene, marched cell by cell along each ray.
//   John Amanatides, Andrew Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing",
//   Eurographics 1987: the 3D-DDA, i.e. line rasterization in 3D.
//   Grid resolution after John G. Cleary, Geoff Wyvill, "Analysis of an algorithm for fast ray
//   tracing using uniform space subdivision", The Visual Computer 4(2), 1988: about
//   lambda * N cells for N triangles, cells as close to cubes as the scene's extent allows.
//
// Build: each triangle goes into every cell its bounding box overlaps (slightly enlarged, so
// that rounding at a cell face never loses it); cells hold triangle ids in ascending order, in
// one array indexed by a prefix sum (compressed rows).
//
// Traversal: cells in the order the ray crosses them. A hit found in a cell may lie beyond the
// cell (the triangle reaches into later cells); it is kept as the best so far, but marching stops
// only once the best hit lies before the current cell's exit. Every triangle that could be hit
// nearer lies in a cell already visited, so the result is brute force's, tie-break included
// (raycast/watertight.h, closer()).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "common/render/renderer.h"
#include "raycast/cast_frame.h"
#include "raycast/watertight.h"

namespace rvr::raycast {

// lambda: cells per triangle. 2 is the middle of the range the literature recommends (1 to 4
// for triangle meshes; options density=L overrides it).
inline constexpr float kDefaultGridDensity = 2.0f;
inline constexpr int kMaxGridAxis = 1024;                 // cells along one axis
inline constexpr uint64_t kMaxGridCells = 1u << 26;       // 64M cells (256 MiB of offsets)
inline constexpr uint64_t kMaxGridReferences = 1u << 28;  // 1 GiB of uint32 references

// Where a grid over some triangles lies and how it is cut: its box, padded so that no
// triangle lies on its faces; about density * N cells shaped like the box; and each
// triangle's range of cells. `triangles` must not be empty.
struct GridLayout {
  GridLayout(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles, float density);
  // The cells triangle `id`'s bounding box overlaps, grown by a thousandth of a cell, so that a
  // hit the DDA places a rounding error beyond a cell face still finds the triangle there.
  void cell_range(const TriangleMesh& mesh, uint32_t id, glm::ivec3& c0, glm::ivec3& c1) const;
  uint64_t cell_count() const { return uint64_t(resolution.x) * resolution.y * resolution.z; }
  // The references the triangles make in all: one per cell of each one's range.
  uint64_t references(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles) const;

  glm::vec3 lo, hi;
  glm::ivec3 resolution;
  glm::vec3 cell_size, inv_cell_size;
};

// The bytes a grid over every triangle of `mesh` would hold (its offsets and references, as
// UniformGrid::bytes() counts them), found without building it.
uint64_t grid_bytes(const TriangleMesh& mesh, float density);

class UniformGrid {
 public:
  // Throws InputError when the grid would exceed kMaxGridReferences, before counting any cell.
  UniformGrid(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles, float density);

  glm::ivec3 resolution() const { return resolution_; }
  uint64_t cell_count() const { return uint64_t(resolution_.x) * resolution_.y * resolution_.z; }
  uint64_t reference_count() const { return cell_triangles_.size(); }
  uint32_t triangles_in_cell(int x, int y, int z) const {
    const size_t cell = (size_t(z) * resolution_.y + y) * resolution_.x + x;
    return cell_start_[cell + 1] - cell_start_[cell];
  }
  size_t bytes() const {
    return cell_start_.capacity() * sizeof(uint32_t) +
           cell_triangles_.capacity() * sizeof(uint32_t);
  }

  // The Tracer interface of raycast/cast_frame.h. on_cell(x, y, z) is told each cell the
  // march visits, in order (teaching views; a no-op otherwise).
  struct NoCellObserver {
    void operator()(int, int, int) const {}
  };
  template <class OnCell = NoCellObserver>
  void closest_hit(const Ray& ray, Hit& hit, RayCounters& counters,
                   OnCell&& on_cell = NoCellObserver{}) const;
  bool occluded(const ShadowRay& ray, RayCounters& counters) const;

 private:
  // Visits the cells the ray crosses within [t_near, t_far], in order, calling
  // visit(cell, t_exit) with the ray parameter where it leaves the cell; visit returns false
  // to stop.
  template <class Visit>
  void march(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far, Visit&& visit) const;

  const TriangleMesh& mesh_;
  glm::vec3 lo_{0.0f}, hi_{0.0f};  // the grid's box
  glm::vec3 cell_size_{1.0f}, inv_cell_size_{1.0f};
  glm::ivec3 resolution_{1, 1, 1};
  bool empty_ = true;
  std::vector<uint32_t> cell_start_;      // cell_count() + 1 offsets into cell_triangles_
  std::vector<uint32_t> cell_triangles_;  // ids, ascending within each cell
};

template <class Visit>
void UniformGrid::march(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far,
                        Visit&& visit) const {
  if (empty_) return;
  // Step 1: clip the ray to the grid's box (slabs); an axis the ray runs parallel to
  // constrains nothing, unless the origin lies outside that slab.
  float t0 = t_near, t1 = t_far;
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0.0f) {
      if (origin[a] < lo_[a] || origin[a] > hi_[a]) return;
      continue;
    }
    const float inv = 1.0f / direction[a];
    float ta = (lo_[a] - origin[a]) * inv, tb = (hi_[a] - origin[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return;

  // Step 2: the cell where the ray enters, and per axis the step (+1, -1 or 0).
  const glm::vec3 entry = origin + t0 * direction;
  glm::ivec3 cell, step;
  for (int a = 0; a < 3; ++a) {
    cell[a] =
        std::clamp(int(std::floor((entry[a] - lo_[a]) * inv_cell_size_[a])), 0, resolution_[a] - 1);
    step[a] = direction[a] > 0.0f ? 1 : direction[a] < 0.0f ? -1 : 0;
  }

  // Step 3: march. t_max[a] is where the ray crosses the next cell face on axis a; it is
  // recomputed from the integer cell index rather than accumulated (the paper adds t_delta),
  // so rounding cannot drift over a long march.
  auto face_t = [&](int a) {
    if (step[a] == 0) return std::numeric_limits<float>::infinity();
    const float face = lo_[a] + float(cell[a] + (step[a] > 0 ? 1 : 0)) * cell_size_[a];
    return (face - origin[a]) / direction[a];
  };
  glm::vec3 t_max(face_t(0), face_t(1), face_t(2));
  for (;;) {
    // The axis whose face comes first is the one the ray steps along.
    const int a = (t_max.x < t_max.y) ? (t_max.x < t_max.z ? 0 : 2) : (t_max.y < t_max.z ? 1 : 2);
    const float t_exit = t_max[a];
    const uint32_t index = uint32_t((cell.z * resolution_.y + cell.y) * resolution_.x + cell.x);
    if (!visit(index, t_exit)) return;
    if (t_exit > t1) return;  // the ray leaves the grid (or its range) in this cell
    cell[a] += step[a];
    if (cell[a] < 0 || cell[a] >= resolution_[a]) return;
    t_max[a] = face_t(a);
  }
}

template <class OnCell>
void UniformGrid::closest_hit(const Ray& ray, Hit& hit, RayCounters& counters,
                              OnCell&& on_cell) const {
  const WatertightRay wray = prepare_watertight_ray(ray.origin, ray.direction);
  march(ray.origin, ray.direction, ray.t_near, ray.t_far, [&](uint32_t cell, float t_exit) {
    ++counters.cells;
    on_cell(int(cell % uint32_t(resolution_.x)),
            int(cell / uint32_t(resolution_.x) % uint32_t(resolution_.y)),
            int(cell / (uint32_t(resolution_.x) * uint32_t(resolution_.y))));
    for (uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const uint32_t id = cell_triangles_[k];
      const glm::uvec3 v = mesh_.indices[id];
      TriangleHit h;
      ++counters.tests;
      if (intersect_watertight(wray, mesh_.positions[v[0]], mesh_.positions[v[1]],
                               mesh_.positions[v[2]], ray.t_near, ray.t_far, h) &&
          closer(h.t, id, hit.depth, hit.triangle))
        hit = Hit{id, h.b1, h.b2, h.t};
    }
    // Stop once the best hit lies before this cell's exit: anything nearer is in a cell
    // already visited. At exactly t_exit a triangle of the next cell could tie; look there too.
    return !(hit.depth < t_exit);
  });
}

inline bool UniformGrid::occluded(const ShadowRay& ray, RayCounters& counters) const {
  const WatertightRay wray = prepare_watertight_ray(ray.origin, ray.direction);
  bool blocked = false;
  march(ray.origin, ray.direction, 0.0f, ray.t_far, [&](uint32_t cell, float) {
    ++counters.cells;
    for (uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const glm::uvec3 v = mesh_.indices[cell_triangles_[k]];
      TriangleHit h;
      ++counters.tests;
      // Any hit between the surface and the light, in any cell, is a shadow.
      if (intersect_watertight(wray, mesh_.positions[v[0]], mesh_.positions[v[1]],
                               mesh_.positions[v[2]], 0.0f, ray.t_far, h)) {
        blocked = true;
        return false;
      }
    }
    return true;
  });
  return blocked;
}

}  // namespace rvr::raycast
