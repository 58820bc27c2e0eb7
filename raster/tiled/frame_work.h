// SPDX-License-Identifier: Apache-2.0
#pragma once
// raster:tiled's frame taken apart for the benchmarks (bench/raster), as raycast:embree's is
// by store_embree_frame and trace_embree_frame: the same clear, binning and rasterization,
// with the passing fragments shaded (the renderer), stored white without fetch or shading
// (Store), or depth-tested and dropped (DepthOnly: the z-buffer, which is the frame's depth
// channel, is all they write). So DepthOnly -> Store is what storing costs, Store -> Shade
// what shading costs.
#include <memory>

#include "common/render/renderer.h"

namespace rvr::raster {

enum class TiledWork { Shade, Store, DepthOnly };

// Not registered: make_tiled_renderer() is make_tiled_renderer_doing(TiledWork::Shade).
std::unique_ptr<Renderer> make_tiled_renderer_doing(TiledWork work);

}  // namespace rvr::raster
