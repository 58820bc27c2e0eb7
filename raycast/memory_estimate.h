#pragma once
// Byte counts the ray casters' estimate_memory() share.
#include <cstdint>

#include "common/render/renderer.h"

namespace rvr::raycast {

// The mesh arrays a ray caster reads (positions, normals, uvs, indices, materials).
inline uint64_t mesh_bytes(uint64_t triangles, uint64_t vertices) {
  return vertices * (12 + 12 + 8) + triangles * (12 + 4);
}

// A Frame's colour, depth and id per sample (+ cost when collected).
inline uint64_t frame_bytes(const RenderSettings& settings) {
  const uint64_t samples =
      uint64_t(settings.width) * uint64_t(settings.height) * uint64_t(settings.spp);
  return samples * (12 + 4 + 4 + (settings.collect_cost ? 4 : 0));
}

}  // namespace rvr::raycast
