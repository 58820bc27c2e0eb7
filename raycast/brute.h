// SPDX-License-Identifier: Apache-2.0
#pragma once
// raycast:brute, the lecture's loop as written:
//
//   for each sample:
//     for each triangle:
//       watertight ray/triangle test (Woop, Benthin, Wald 2013: raycast/watertight.h)
//       keep the closest hit with t in [t_near, t_far]
//
// Every ray meets every triangle, so ray_triangle_tests == rays x triangles. Readable above all;
// raycast:grid and raycast:embree are tested against it.
#include <cstdint>
#include <string_view>
#include <vector>

#include "common/render/renderer.h"
#include "raycast/cast_frame.h"
#include "raycast/watertight.h"

namespace rvr::raycast {

// The inner loop of cast_frame.h over every kept triangle (all, or the front-facing ones).
class BruteTracer {
 public:
  BruteTracer(const TriangleMesh& mesh, std::vector<uint32_t> triangles)
      : mesh_(mesh), triangles_(std::move(triangles)) {}

  void closest_hit(const Ray& ray, Hit& hit, RayCounters& counters) const {
    const WatertightRay wray = prepare_watertight_ray(ray.origin, ray.direction);
    counters.tests += triangles_.size();
    for (const uint32_t id : triangles_) {
      const glm::uvec3 v = mesh_.indices[id];
      TriangleHit h;
      // A hit counts when it lies in [t_near, t_far] and is closer than the best so far
      // (at an equal distance the lower id wins: raycast/watertight.h, closer()).
      if (intersect_watertight(wray, mesh_.positions[v[0]], mesh_.positions[v[1]],
                               mesh_.positions[v[2]], ray.t_near, ray.t_far, h) &&
          closer(h.t, id, hit.depth, hit.triangle))
        hit = Hit{id, h.b1, h.b2, h.t};
    }
  }

  bool occluded(const ShadowRay& ray, RayCounters& counters) const {
    const WatertightRay wray = prepare_watertight_ray(ray.origin, ray.direction);
    for (const uint32_t id : triangles_) {
      const glm::uvec3 v = mesh_.indices[id];
      TriangleHit h;
      ++counters.tests;
      // Any hit between the surface and the light puts the sample in shadow.
      if (intersect_watertight(wray, mesh_.positions[v[0]], mesh_.positions[v[1]],
                               mesh_.positions[v[2]], 0.0f, ray.t_far, h))
        return true;
    }
    return false;
  }

  size_t bytes() const { return triangles_.capacity() * sizeof(uint32_t); }

 private:
  const TriangleMesh& mesh_;
  std::vector<uint32_t> triangles_;  // ids in ascending order
};

}  // namespace rvr::raycast
