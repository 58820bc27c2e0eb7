// SPDX-License-Identifier: Apache-2.0
#pragma once
// What every raster variant does around its traversal: settings checked, camera, shading
// context and sample grid built once per frame, batches of triangles read from a mesh or a
// stream, counters published, the deferred shading pass, the wireframe overlay.
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/scene/scene.h"
#include "common/scene/triangle_stream.h"
#include "common/shading/shading.h"
#include "common/view/camera.h"
#include "raster/batch.h"
#include "raster/fragment.h"
#include "raster/setup.h"

namespace rvr::raster {

// settings.options the rasterizers understand, declared in raster_options() (every raster
// renderer's) and tiled_raster_options() (raster:tiled's, which adds spans):
//   depth_test = on | off   off: every fragment is written, last wins (for watertightness
//                           tests: with collect_cost, Frame::cost counts fragments per sample)
//   spans = 0..64           raster:tiled: a triangle whose part of a tile fits within
//                           spans x spans pixels is filled by scan-line spans (rows of one
//                           8-lane vector where it is at most 8 wide), a larger one descends
//                           through 16x16 and 4x4 blocks; 0 always descends, 64 never does
//                           (tiles are 64 pixels)
inline constexpr int kDefaultSpanLimit = 32;
const OptionTable& raster_options();
const OptionTable& tiled_raster_options();
struct RasterOptions {
  bool depth_test = true;
  int span_limit = kDefaultSpanLimit;
};

// Everything constant over a frame. Throws InputError for settings a rasterizer cannot
// honour (shadows, deferred while streaming, options not in renderer.options()).
struct FrameContext {
  FrameContext(const Scene& scene, const RenderSettings& settings, const Renderer& renderer,
               bool streaming);
  FrameContext(const FrameContext&) = delete;
  FrameContext& operator=(const FrameContext&) = delete;

  Camera camera;
  ShadingContext shading;
  SampleGrid grid;
  FrontEnd front_end;  // points at `camera`
  RasterOptions options;
  CostMeasure cost_measure;  // what Frame::cost counts when collected (resolved from settings)
  int threads;
};

// Triangles per batch read from a stream: bounds the memory a stream needs whatever its length.
inline constexpr size_t kStreamBatchTriangles = 1 << 16;
// What for_each_stream_batch books while a stream runs: one batch of triangles and their ids,
// whatever the stream's length.
inline constexpr uint64_t kStreamBatchBytes =
    kStreamBatchTriangles * (sizeof(Triangle) + sizeof(uint32_t));
// Calls fn(BatchView&) for each batch of a stream, booking one batch (the chunk the stream
// fills for us) under Scratch while it runs. The stream's own resident data (an OBJ's
// positions) is the caller's to book: it lives as long as the stream does. The time the
// stream spends producing its triangles between the batches (generating them, or reading an
// OBJ's faces) is the scene's loading, and goes to Phase::Load, so that a streamed render's
// phases hold all of its time.
template <class Fn>
void for_each_stream_batch(TriangleStream& stream, Stats& stats, Fn&& fn) {
  const int64_t scratch = int64_t(kStreamBatchBytes);
  stats.memory.add(MemoryCategory::Scratch, scratch);
  const int64_t start = monotonic_ns();
  int64_t in_batches = 0;
  stream.for_each_chunk(kStreamBatchTriangles,
                        [&](std::span<const Triangle> triangles, std::span<const uint32_t> ids) {
                          const int64_t batch_start = monotonic_ns();
                          BatchView batch;
                          batch.triangles = triangles.data();
                          batch.ids = ids.data();
                          batch.count = triangles.size();
                          fn(batch);
                          in_batches += monotonic_ns() - batch_start;
                        });
  stats.time(Phase::Load) += double(monotonic_ns() - start - in_batches) * 1e-9;
  stats.memory.release(MemoryCategory::Scratch, scratch);
}

// Adds front-end and raster counters (and samples) to stats.
void publish(Stats& stats, const FrameContext& context, const FrontEndCounters& front_end,
             const RasterCounters& raster);

// Deferred mode's second pass: each covered sample shaded once, from the visibility buffer.
void shade_visibility_buffer(Frame& frame, const glm::vec2* barycentrics, const TriangleMesh& mesh,
                             const ShadingContext& shading, int threads, RasterCounters& counters);

}  // namespace rvr::raster
