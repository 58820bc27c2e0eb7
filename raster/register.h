// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "common/render/registry.h"

namespace rvr::raster {
// Adds this folder's renderers ("raster:...") to the registry.
void register_renderers(RendererRegistry& registry);
}  // namespace rvr::raster
