// SPDX-License-Identifier: Apache-2.0
#pragma once
// The memory budget every render is checked against before it allocates (rvr's
// --max-memory): a renderer's estimate (Renderer::estimate_memory) for the scene's size and
// the settings, against RenderSettings::max_memory_bytes. A render that would not fit is
// refused with both figures named, instead of growing until the kernel kills it.
#include "common/render/renderer.h"
#include "common/scene/scene_size.h"
#include "common/util/memory_size.h"

namespace rvr {

// Throws InputError when `renderer`'s estimate for a scene of `size` under `settings` exceeds
// settings.max_memory_bytes (0: default_memory_budget()). `streamed`: the triangles stream by
// and the mesh is never held (rvr render --stream).
void check_memory_budget(const Renderer& renderer, const SceneSize& size,
                         const RenderSettings& settings, bool streamed = false);

}  // namespace rvr
