// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "common/render/registry.h"

namespace rvr::raycast {
// Adds this folder's renderers ("raycast:...") to the registry.
void register_renderers(RendererRegistry& registry);
}  // namespace rvr::raycast
