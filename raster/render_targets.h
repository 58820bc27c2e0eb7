// SPDX-License-Identifier: Apache-2.0
#pragma once
// The buffers a raster frame draws into, the same for every variant: the frame (whose depth
// channel is the z-buffer), the visibility buffer in deferred mode, the wireframe mask; and
// what every variant does after its last triangle (the deferred shading pass, the overlay,
// the counters).
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "raster/fragment.h"
#include "raster/pipeline.h"
#include "raster/wireframe.h"
#include "raster/zbuffer.h"

namespace rvr::raster {

// When the frame gets its background: in the constructor, or in slices that the renderer
// clears itself beside work that does not touch the frame (raster:tiled's vertex stage and
// binning: the clear is bound by memory bandwidth, the front end by arithmetic).
enum class FrameClear { InConstructor, InSlices };

class RenderTargets {
 public:
  // `storage`: a frame whose buffers are reused (reset to the settings' size, and cleared
  // unless `clear` says InSlices: then every slice must be cleared before the first draw).
  RenderTargets(const FrameContext& context, const RenderSettings& settings, Stats& stats,
                Frame&& storage, FrameClear clear = FrameClear::InConstructor);
  RenderTargets(const RenderTargets&) = delete;  // targets() points into the members
  RenderTargets& operator=(const RenderTargets&) = delete;

  const FrameTargets& targets() const { return targets_; }
  LineMask* lines() { return lines_.get(); }

  // FrameClear::InSlices: slices 0 .. clear_slices() - 1, any order, any threads.
  size_t clear_slices() const;
  void clear_slice(size_t slice);

  // Shades the visibility buffer (deferred; needs the in-memory mesh) on `shade_threads`
  // threads, paints the wireframe, publishes the counters, and hands the frame over.
  Frame finish(const FrameContext& context, const RenderSettings& settings,
               const TriangleMesh* mesh, int shade_threads, const FrontEndCounters& front_end,
               RasterCounters& raster, Stats& stats);

 private:
  Frame frame_;
  glm::vec3 background_;
  ZBuffer zbuffer_;
  std::vector<glm::vec2> barycentrics_;
  std::unique_ptr<LineMask> lines_;
  FrameTargets targets_;
};

}  // namespace rvr::raster
