// SPDX-License-Identifier: Apache-2.0
#pragma once
// Loading a scene that every renderer chosen can render within the memory budget: the one way
// the subcommands that render a scene in memory (render, compare) load it.
#include <string>
#include <vector>

#include "common/render/renderer.h"
#include "common/scene/load_warnings.h"

namespace rvr {

// load_scene(source), refused before any work when a renderer's memory estimate exceeds the
// budget (settings.max_memory_bytes, common/render/memory_budget.h): a generator's from its name,
// before generating; a file's once loaded, before rendering; and a file larger than the budget
// allows reading (reading_limit) before it is read.
Scene load_scene_within_budget(const std::string& source,
                               const std::vector<const Renderer*>& renderers,
                               const RenderSettings& settings, const LoadOptions& load = {});

}  // namespace rvr
