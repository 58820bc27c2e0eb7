// SPDX-License-Identifier: Apache-2.0
#pragma once
// Triangle ids: the index of a triangle in Scene::mesh, one global space for every mesh of a
// scene. kNoTriangle marks a sample that sees nothing, so no scene may hold that many.
#include <cstdint>
#include <limits>

namespace rvr {

inline constexpr uint32_t kNoTriangle = std::numeric_limits<uint32_t>::max();

}  // namespace rvr
