// SPDX-License-Identifier: Apache-2.0
#include "common/render/memory_budget.h"

#include "common/util/error.h"

namespace rvr {

void check_memory_budget(const Renderer& renderer, const SceneSize& size,
                         const RenderSettings& settings, bool streamed) {
  const uint64_t budget =
      settings.max_memory_bytes ? settings.max_memory_bytes : default_memory_budget();
  // A stream holds no mesh (what it keeps itself, e.g. an OBJ's positions, is its own).
  MemoryEstimate e =
      renderer.estimate_memory(size.triangles, streamed ? 0 : size.vertices, settings);
  if (streamed) e.scene_bytes = 0;
  if (e.total() <= budget) return;
  throw_input_error(std::string(renderer.name()) + " needs about " + memory_size_text(e.total()) +
                    " for this render (scene " + memory_size_text(e.scene_bytes) +
                    ", acceleration " + memory_size_text(e.acceleration_bytes) + ", framebuffers " +
                    memory_size_text(e.framebuffer_bytes) + "), more than the memory budget of " +
                    memory_size_text(budget) +
                    (settings.max_memory_bytes ? " (--max-memory)"
                                               : " (80% of this machine's memory; --max-memory "
                                                 "sets another)"));
}

}  // namespace rvr
