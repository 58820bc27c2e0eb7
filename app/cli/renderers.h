// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "common/render/registry.h"

namespace rvr {
// Every renderer the toolkit has: raycast:*, raster:*, and gl:llvmpipe where OSMesa is built.
RendererRegistry all_renderers();
}  // namespace rvr
