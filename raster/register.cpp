// SPDX-License-Identifier: Apache-2.0
#include "raster/register.h"

#include "raster/renderers.h"

namespace rvr::raster {

void register_renderers(RendererRegistry& registry) {
  registry.add("raster:full", "rasterization, every sample of the screen per triangle (teaching)",
               [] { return make_serial_renderer(Traversal::Full); });
  registry.add("raster:bbox", "rasterization, edge functions over the bounding box (teaching)",
               [] { return make_serial_renderer(Traversal::BoundingBox); });
  registry.add("raster:scanline", "rasterization, edge walking and spans (teaching)",
               [] { return make_serial_renderer(Traversal::Scanline); });
  registry.add(
      "raster:tiled",
      "rasterization, 64x64 tiles in parallel: spans, or SIMD block tests for large triangles",
      [] { return make_tiled_renderer(); });
}

}  // namespace rvr::raster
