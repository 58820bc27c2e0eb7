// SPDX-License-Identifier: Apache-2.0
#pragma once
// The raster renderers behind the common Renderer interface (registered in register.cpp).
#include <memory>

#include "common/render/renderer.h"
#include "raster/traverse.h"

namespace rvr::raster {

// raster:full, raster:bbox, raster:scanline: one thread, one triangle at a time.
std::unique_ptr<Renderer> make_serial_renderer(Traversal traversal);
// raster:tiled: binning, spans for small triangles and hierarchical tile tests with SIMD blocks
// for large ones, tiles in parallel.
std::unique_ptr<Renderer> make_tiled_renderer();

// Bytes a teaching render holds: the mesh it reads (in memory; a stream holds none of it),
// the frame (whose depth channel is the z-buffer), the visibility buffer, the wireframe's mask,
// and one batch of setup triangles. raster:tiled adds its bins and projected vertices.
MemoryEstimate estimate_raster_memory(size_t triangles, size_t vertices,
                                      const RenderSettings& settings);

}  // namespace rvr::raster
