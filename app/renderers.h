#pragma once
#include "common/registry.h"

namespace rvr {
// Every renderer the toolkit has: raycast:*, raster:* (and later gl).
RendererRegistry all_renderers();
}  // namespace rvr
