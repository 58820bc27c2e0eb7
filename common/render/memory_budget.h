// SPDX-License-Identifier: Apache-2.0
#pragma once
// The memory budget every render is checked against before it allocates (rvr's
// --max-memory): a renderer's estimate (Renderer::estimate_memory) for the scene and the
// settings, against RenderSettings::max_memory_bytes. A render that would not fit is
// refused with both figures named, instead of growing until the kernel kills it.
#include <cstdint>
#include <string>

#include "common/render/renderer.h"
#include "common/scene/load_warnings.h"
#include "common/util/memory_size.h"

namespace rvr {

// Throws InputError when `renderer`'s estimate for `scene` under `settings` exceeds
// settings.max_memory_bytes (0: default_memory_budget()).
void check_memory_budget(const Renderer& renderer, const EstimatedScene& scene,
                         const RenderSettings& settings);

// The most bytes a scene file may have to be read: the budget, and at most half the
// machine's memory whatever the budget (reading holds the file's text, or a decoded copy of
// it, beside the mesh it builds). `why` says which of the two it is, for the message.
struct ReadingLimit {
  uint64_t bytes = 0;
  std::string why;  // "the memory budget of 1.0 GiB (--max-memory)", ...
};
ReadingLimit reading_limit(const RenderSettings& settings);
// `load` with that limit on the files it reads (LoadOptions::max_file_bytes).
LoadOptions within_reading_limit(const LoadOptions& load, const RenderSettings& settings);

}  // namespace rvr
