#pragma once
// The memory budget every render is checked against before it allocates (rvr's
// --max-memory): a renderer's estimate (Renderer::estimate_memory) for the scene's size and
// the settings, against RenderSettings::max_memory_bytes. A render that would not fit is
// refused with both figures named, instead of growing until the kernel kills it.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/renderer.h"

namespace rvr {

// What the machine gives this process: physical memory, or the cgroup's limit when lower.
uint64_t available_memory_bytes();
// The budget when none is given: 80% of available_memory_bytes().
uint64_t default_memory_budget();

// "4G", "512M", "1.5GiB", "64k", "1048576" (bytes) -> bytes; units are binary (1K = 1024).
// Throws InputError naming the text.
uint64_t parse_memory_size(std::string_view text);
// "18.4 GiB", "512.0 MiB", "900 bytes": how messages show a size.
std::string memory_size_text(uint64_t bytes);

// How much a scene holds, for estimates made before (or instead of) loading it.
struct SceneSize {
  uint64_t triangles = 0;
  uint64_t vertices = 0;
};
// The size of a scene known from its name alone: a generator's (gen:...), without generating
// it; nullopt for files, whose size is known once loaded. Throws InputError for a bad URI.
std::optional<SceneSize> scene_size_from_name(const std::string& source);

// Throws InputError when `renderer`'s estimate for a scene of `size` under `settings` exceeds
// settings.max_memory_bytes (0: default_memory_budget()). `streamed`: the triangles stream by
// and the mesh is never held (rvr render --stream).
void check_memory_budget(const Renderer& renderer, const SceneSize& size,
                         const RenderSettings& settings, bool streamed = false);

}  // namespace rvr
