// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "common/render/registry.h"

namespace rvr::gl {
// Adds this folder's renderer ("gl:llvmpipe") to the registry.
void register_renderers(RendererRegistry& registry);
}  // namespace rvr::gl
