// SPDX-License-Identifier: Apache-2.0
#include "common/render/memory_budget.h"

#include <algorithm>

#include "common/util/error.h"

namespace rvr {

namespace {

uint64_t budget_of(const RenderSettings& settings) {
  return settings.max_memory_bytes ? settings.max_memory_bytes : default_memory_budget();
}

std::string budget_text(const RenderSettings& settings) {
  return "the memory budget of " + memory_size_text(budget_of(settings)) +
         (settings.max_memory_bytes ? " (--max-memory)"
                                    : " (80% of this machine's memory; --max-memory sets another)");
}

}  // namespace

void check_memory_budget(const Renderer& renderer, const EstimatedScene& scene,
                         const RenderSettings& settings) {
  const MemoryEstimate e = renderer.estimate_memory(scene, settings);
  if (e.total() <= budget_of(settings)) return;
  std::string parts = "scene " + memory_size_text(e.scene_bytes);
  if (e.acceleration_bytes) parts += ", acceleration " + memory_size_text(e.acceleration_bytes);
  parts += ", framebuffers " + memory_size_text(e.framebuffer_bytes);
  if (e.scratch_bytes) parts += ", scratch " + memory_size_text(e.scratch_bytes);
  throw_input_error(std::string(renderer.name()) + " needs about " + memory_size_text(e.total()) +
                    " for this render (" + parts + "), more than " + budget_text(settings));
}

ReadingLimit reading_limit(const RenderSettings& settings) {
  const uint64_t half = available_memory_bytes() / 2;
  if (budget_of(settings) <= half) return {budget_of(settings), budget_text(settings)};
  return {half, "half of this machine's memory (" + memory_size_text(half) + ")"};
}

LoadOptions within_reading_limit(const LoadOptions& load, const RenderSettings& settings) {
  const ReadingLimit limit = reading_limit(settings);
  LoadOptions out = load;
  out.max_file_bytes = limit.bytes;
  out.max_file_why = limit.why;
  return out;
}

}  // namespace rvr
