// SPDX-License-Identifier: Apache-2.0
#include "raster/render_targets.h"

namespace rvr::raster {

RenderTargets::RenderTargets(const FrameContext& context, const RenderSettings& settings,
                             Stats& stats, Frame&& storage, FrameClear clear)
    : frame_(std::move(storage)), background_(context.shading.background), zbuffer_(nullptr) {
  if (clear == FrameClear::InConstructor)
    frame_.reset(settings.width, settings.height, settings.spp, background_, settings.collect_cost,
                 &stats.memory);
  else
    frame_.resize_for_overwrite(settings.width, settings.height, settings.spp,
                                settings.collect_cost, &stats.memory);
  zbuffer_ = ZBuffer(frame_.depth.data());
  if (settings.deferred) {
    barycentrics_.resize(frame_.sample_count());
    stats.memory.add(MemoryCategory::Framebuffers,
                     int64_t(barycentrics_.size() * sizeof(glm::vec2)));
  }
  if (settings.wireframe != LineAlgorithm::None)
    lines_ = std::make_unique<LineMask>(settings.width, settings.height, stats.memory);
  targets_ = FrameTargets{&frame_,
                          &zbuffer_,
                          barycentrics_.data(),
                          &context.shading,
                          context.options.depth_test,
                          settings.deferred,
                          context.cost_measure};
}

size_t RenderTargets::clear_slices() const { return frame_.clear_slice_count(); }

void RenderTargets::clear_slice(size_t slice) { frame_.clear_slice(slice, background_); }

Frame RenderTargets::finish(const FrameContext& context, const RenderSettings& settings,
                            const TriangleMesh* mesh, int shade_threads,
                            const FrontEndCounters& front_end, RasterCounters& raster,
                            Stats& stats) {
  if (settings.deferred) {
    PhaseTimer timer(stats, Phase::Shade);
    shade_visibility_buffer(frame_, barycentrics_.data(), *mesh, context.shading, shade_threads,
                            raster);
    // Deferred shading shades each covered sample once.
    if (!frame_.cost.empty() && context.cost_measure == CostMeasure::Shaded)
      for (size_t i = 0; i < frame_.sample_count(); ++i)
        frame_.cost[i] = frame_.triangle[i] == kNoTriangle ? 0 : 1;
    stats.memory.release(MemoryCategory::Framebuffers,
                         int64_t(barycentrics_.size() * sizeof(glm::vec2)));
  }
  if (lines_) lines_->paint(frame_, kWireframeColor);
  publish(stats, context, front_end, raster);
  return std::move(frame_);
}

}  // namespace rvr::raster
