// SPDX-License-Identifier: Apache-2.0
#pragma once
// How many triangles and vertices a scene holds, known before (or instead of) loading it.
#include <cstdint>
#include <optional>
#include <string>

namespace rvr {

// How much a scene holds, for estimates made before (or instead of) loading it.
struct SceneSize {
  uint64_t triangles = 0;
  uint64_t vertices = 0;
};
// The size of a scene known from its name alone: a generator's (gen:...), without generating
// it; nullopt for files, whose size is known once loaded. Throws InputError for a bad URI.
std::optional<SceneSize> scene_size_from_name(const std::string& source);

}  // namespace rvr
