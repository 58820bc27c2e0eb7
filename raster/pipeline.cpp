// SPDX-License-Identifier: Apache-2.0
#include "raster/pipeline.h"

#include <atomic>
#include <memory>
#include <string>
#include <utility>

#include "common/render/tiles.h"
#include "common/shading/shade_batch.h"
#include "common/util/error.h"
#include "common/util/parallel.h"
#include "common/view/samples.h"

namespace rvr::raster {

SampleGrid make_sample_grid(int width, int height, int spp) {
  SampleGrid g;
  g.width = width;
  g.height = height;
  g.spp = spp;
  const auto pattern = sample_pattern_sixteenths(spp);
  for (int s = 0; s < spp; ++s) {
    // sixteenths of a pixel -> fixed units: exact, since 16 divides 256
    g.offset_x[s] = pattern[s].x * (kSubpixelScale / 16);
    g.offset_y[s] = pattern[s].y * (kSubpixelScale / 16);
  }
  return g;
}

namespace {

OptionSpec depth_test_option() {
  return choice_option("depth_test", "on", {"on", "off"},
                       "off writes every fragment, the last one winning (watertightness tests)");
}

}  // namespace

const OptionTable& raster_options() {
  static const OptionTable table("option", {depth_test_option()});
  return table;
}

const OptionTable& tiled_raster_options() {
  static const OptionTable table(
      "option", {depth_test_option(),
                 integer_option("spans", kDefaultSpanLimit, 0, 64,
                                "pixels: a triangle's part of a tile within spans x spans is "
                                "filled by spans, a larger one by block tests")});
  return table;
}

namespace {

// The table is the renderer's: only raster:tiled's has spans.
RasterOptions parse_options(const RenderSettings& settings, const Renderer& renderer) {
  const OptionValues values = renderer.options().parse(settings.options, renderer.name());
  RasterOptions options;
  options.depth_test = values.choice("depth_test") == "on";
  if (values.declares("spans")) options.span_limit = int(values.integer("spans"));
  return options;
}

void check_settings(const RenderSettings& settings, std::string_view renderer, bool streaming) {
  if (settings.shadows)
    throw_input_error(std::string(renderer) +
                      ": shadows need ray casting (a shadow ray per sample and light); a "
                      "rasterizer only sees what the camera sees. Use a raycast: renderer, or "
                      "render without shadows");
  if (streaming && settings.deferred)
    throw_input_error(std::string(renderer) +
                      ": deferred shading is impossible while streaming: the visibility buffer "
                      "names triangles that have already streamed by. Render without --deferred, "
                      "or without --stream");
  check_frame_size(settings.width, settings.height, settings.spp);
}

}  // namespace

FrameContext::FrameContext(const Scene& scene, const RenderSettings& settings,
                           const Renderer& renderer, bool streaming)
    : camera((check_settings(settings, renderer.name(), streaming), make_camera(scene, settings))),
      shading(make_shading_context(scene, camera, settings.shading)),
      grid(make_sample_grid(settings.width, settings.height, settings.spp)),
      front_end(make_front_end(camera, settings.cull_backfaces)),
      options(parse_options(settings, renderer)),
      cost_measure(
          resolve_cost_measure(renderer.name(), settings.cost_measure,
                               {CostMeasure::DepthTests, CostMeasure::Shaded, CostMeasure::Edges})),
      threads(resolve_thread_count(settings.threads)) {}

void publish(Stats& stats, const FrameContext& context, const FrontEndCounters& f,
             const RasterCounters& r) {
  stats.add(counter::kSamples, uint64_t(context.grid.width) * uint64_t(context.grid.height) *
                                   uint64_t(context.grid.spp));
  publish_counters(stats, f);
  publish_counters(stats, r);
}

void shade_visibility_buffer(Frame& frame, const glm::vec2* barycentrics, const TriangleMesh& mesh,
                             const ShadingContext& shading, int threads, RasterCounters& counters) {
  auto per_worker = std::vector<RasterCounters>(size_t(threads));
  std::vector<std::unique_ptr<ShadeBatch>> batches;
  for (int t = 0; t < threads; ++t) batches.push_back(std::make_unique<ShadeBatch>(shading));
  for_each_tile(frame.width, frame.height, threads, [&](const Tile& tile, int worker) {
    RasterCounters& c = per_worker[size_t(worker)];
    // The covered samples of the tile, kShadeLanes at a time through the SIMD batch shader.
    ShadeBatch& batch = *batches[size_t(worker)];
    size_t samples[kShadeLanes];
    glm::vec3 colors[kShadeLanes];
    auto flush = [&] {
      const int n = batch.size();
      batch.shade(colors);
      for (int k = 0; k < n; ++k) frame.color[samples[k]] = colors[k];
      c.shaded += uint64_t(n);
    };
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x)
        for (int s = 0; s < frame.spp; ++s) {
          const size_t i = frame.index(x, y, s);
          if (frame.triangle[i] == kNoTriangle) continue;  // background stays
          samples[batch.size()] = i;
          batch.add(mesh,
                    Hit{frame.triangle[i], barycentrics[i].x, barycentrics[i].y, frame.depth[i]});
          if (batch.full()) flush();
        }
    flush();
  });
  for (const RasterCounters& c : per_worker) merge_counters(counters, c);
}

}  // namespace rvr::raster
