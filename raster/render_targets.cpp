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

void RenderTargets::clear_pixels(int x0, int y0, int x1, int y1) {
  frame_.clear_pixels(x0, y0, x1, y1, background_);
}

void RenderTargets::clear_all() { frame_.clear_all(background_); }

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
