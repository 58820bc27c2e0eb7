// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a renderer hands to shading: which triangle, where on it, how far. Nothing else.
#include <cstdint>
#include <limits>

#include "common/scene/triangle_id.h"

namespace rvr {

struct Hit {
  uint32_t triangle = kNoTriangle;  // global triangle id (Scene::mesh index), kNoTriangle on a miss
  float b1 = 0.0f;                  // barycentric weight of vertex 1; vertex 0 gets 1 - b1 - b2
  float b2 = 0.0f;                  // barycentric weight of vertex 2 (Embree's u, v)
  float depth = std::numeric_limits<float>::infinity();  // view depth along forward (camera.h)

  bool valid() const { return triangle != kNoTriangle; }
};

}  // namespace rvr
