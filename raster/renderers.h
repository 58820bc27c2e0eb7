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

// Bytes every raster render holds: the scene geometry (an in-memory mesh, or what a stream
// keeps), the frame (whose depth channel is the z-buffer), the visibility buffer, the
// wireframe's mask, and a stream's batch of triangles. Each variant adds its own set-up
// triangles (raster:tiled: bins and projected vertices).
MemoryEstimate estimate_raster_memory(const EstimatedScene& scene, const RenderSettings& settings);
// The triangles of the largest batch a render of `scene` draws, in batches of `batch`.
uint64_t batch_triangles(const EstimatedScene& scene, size_t batch);

}  // namespace rvr::raster
