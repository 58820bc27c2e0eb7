// SPDX-License-Identifier: Apache-2.0
// raster:tiled, the fast rasterizer. Sources:
//   M. Abrash, "Rasterization on Larrabee", Dr. Dobb's 2009: tiles binned, then each tile
//     descended in blocks (raster/tiled/tile_rasterizer.h);
//   Mesa llvmpipe (src/gallium/drivers/llvmpipe/lp_setup_tri.c, lp_rast_tri.c): 64x64 tiles,
//     bins per tile, 64-bit setup;
//   meshoptimizer src/rasterizer.cpp (zeux): fixed point with sub-pixel bits, top-left rule.
//
// One frame, all in one TBB arena of the frame's threads (TiledFrame below):
//   clear:         the frame's background, in slices, as tasks beside the vertex stage and
//                  the first build (they do not touch the frame: one is bound by memory
//                  bandwidth, the others by arithmetic); the first draw waits for it.
//   project_mesh:  (Build) an in-memory mesh's vertices through the vertex stage once each,
//                  in parallel (raster/tiled/vertex_stage.h).
//   build_bins:    (Build) a batch of triangles, chunk by chunk in parallel, through the
//                  front end and into 64x64 tiles' bins (raster/tiled/bins.h).
//   draw_tiles:    (Render) tiles in parallel; each visits the chunks in order and each
//                  chunk's bin in order, so every sample sees its triangles in submission
//                  order whatever the schedule: deterministic, and bit-identical to the
//                  teaching variants (same front end, same edge values, same fragment code).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <vector>

#include "common/frame/frame.h"
#include "common/util/parallel.h"
#include "common/util/tsan_handoff.h"
#include "raster/pipeline.h"
#include "raster/raster_renderer.h"
#include "raster/render_targets.h"
#include "raster/renderers.h"
#include "raster/tiled/batched_shading.h"
#include "raster/tiled/bins.h"
#include "raster/tiled/frame_work.h"
#include "raster/tiled/tile_rasterizer.h"
#include "raster/tiled/vertex_stage.h"
#include "raster/wireframe.h"

namespace rvr::raster {

namespace tiled {
namespace {

// The state of one frame of raster:tiled and its steps, in the order draw() calls them.
// Every step but the constructor runs inside the frame's arena. Writer: what becomes of the
// passing fragments (BatchedWriter; the benchmarks' others, raster/tiled/frame_work.h).
template <class Writer>
class TiledFrame {
 public:
  TiledFrame(const FrameContext& context, const RenderSettings& settings, Stats& stats,
             RenderTargets& buffers)
      : context_(context),
        settings_(settings),
        stats_(stats),
        buffers_(buffers),
        threads_(context.threads),
        tiles_(tile_grid(settings)),
        counts_(size_t(threads_) + 1),
        raster_counters_(size_t(threads_) + 1) {}
  TiledFrame(const TiledFrame&) = delete;
  TiledFrame& operator=(const TiledFrame&) = delete;

  // What reserve_chunks() gives each chunk: its setups with room for clipped pieces, two tile
  // entries per triangle, the per-tile table (estimate_memory counts the bins from these).
  static constexpr size_t kReservedSetups = kChunkTriangles + kChunkTriangles / 8;
  static constexpr size_t kReservedEntries = 2 * kChunkTriangles;
  static TileGrid tile_grid(const RenderSettings& settings) {
    return {(settings.width + kBinTileSize - 1) / kBinTileSize,
            (settings.height + kBinTileSize - 1) / kBinTileSize};
  }
  static uint64_t reserved_chunk_bytes(const TileGrid& tiles) {
    return kReservedSetups * sizeof(SetupTriangle) + kReservedEntries * sizeof(uint32_t) +
           (uint64_t(tiles.count()) + 1) * sizeof(uint32_t);
  }

  // `clearing`: the arena's task group for the clear, which its owner waits for on every
  // way out of the arena (an error from a stream included), so no task outlives the arena.
  void start_clear(tbb::task_group& clearing) {
    clearing_ = &clearing;
    tsan_fork();
    clearing.run(tsan_task([this] {
      tsan_fork();
      tbb::parallel_for(tbb::blocked_range<size_t>(0, buffers_.clear_slices(), 1),
                        tsan_task([this](const tbb::blocked_range<size_t>& range) {
                          for (size_t slice = range.begin(); slice != range.end(); ++slice)
                            buffers_.clear_slice(slice);
                        }),
                        tbb::simple_partitioner());
      tsan_join();
    }));
  }
  // The vertex stage once per vertex (each is shared by about six triangles of a closed
  // mesh); the result is the same as per triangle, so the image is too.
  void project_mesh(const TriangleMesh& mesh) {
    PhaseTimer timer(stats_, Phase::Build);
    projected_.resize(mesh.vertex_count());
    stats_.memory.add(MemoryCategory::Scratch, projected_bytes());
    tsan_fork();
    tbb::parallel_for(tbb::blocked_range<size_t>(0, projected_.size(), 1 << 14),
                      tsan_task([&](const tbb::blocked_range<size_t>& range) {
                        project_vertices(context_.front_end, mesh.positions.data() + range.begin(),
                                         range.size(), projected_.data() + range.begin());
                      }));
    tsan_join();
  }

  // Front end and binning of one batch, one chunk per task.
  void build_bins(const BatchView& batch) {
    chunk_count_ = (batch.count + kChunkTriangles - 1) / kChunkTriangles;
    reserve_chunks(chunk_count_);
    // Small setups that cover no sample stay out of the bins (bins.h), but for a cost view of
    // the edge tests, which books them where the rasterizer makes them, sample by sample.
    const bool books_edges = !buffers_.targets().frame->cost.empty() &&
                             buffers_.targets().cost_measure == CostMeasure::Edges;
    const SampleGrid* coverage_grid =
        context_.grid.spp == 1 && !books_edges ? &context_.grid : nullptr;
    PhaseTimer timer(stats_, Phase::Build);
    tsan_fork();
    tbb::parallel_for(tbb::blocked_range<size_t>(0, chunk_count_, 1),
                      tsan_task([&](const tbb::blocked_range<size_t>& range) {
                        std::vector<uint32_t>& counts = counts_[worker_index()];
                        for (size_t c = range.begin(); c != range.end(); ++c)
                          build_chunk(context_.front_end, tiles_, batch,
                                      projected_.empty() ? nullptr : projected_.data(),
                                      coverage_grid, c * kChunkTriangles,
                                      std::min(batch.count, (c + 1) * kChunkTriangles), chunks_[c],
                                      counts);
                      }),
                      tbb::simple_partitioner());
    tsan_join();
    int64_t bytes = 0;
    for (const Chunk& chunk : chunks_) bytes += int64_t(chunk.bytes());
    stats_.memory.add(MemoryCategory::Bins, bytes - booked_bins_);
    booked_bins_ = bytes;
  }

  // Frame -> tile -> block: a tile is one task, and writes only its own pixels.
  void draw_tiles(const BatchView& batch) {
    PhaseTimer timer(stats_, Phase::Render);
    clearing_->wait();
    tsan_join();  // the clear's
    tsan_fork();
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tiles_.count(), 1),
        tsan_task([&](const tbb::blocked_range<int>& range) {
          Writer writer(buffers_.targets(), raster_counters_[worker_index()]);
          TileRasterizer rasterizer(context_.grid, context_.options.span_limit, writer);
          for (int t = range.begin(); t != range.end(); ++t)
            draw_tile(t, tile_rect(t), chunks_.data(), chunk_count_, batch, writer, rasterizer);
          writer.flush();
        }),
        tbb::simple_partitioner());
    tsan_join();
    for (size_t c = 0; c < chunk_count_; ++c) {
      merge_counters(front_counters_, chunks_[c].counters);
      binned_edge_evaluations_ += chunks_[c].edge_evaluations;
    }
  }

  // After the last batch: the bins and the projected vertices are given back before the
  // deferred pass and the overlay run.
  void release_memory() {
    stats_.memory.release(MemoryCategory::Bins, booked_bins_);
    stats_.memory.release(MemoryCategory::Scratch, projected_bytes());
    booked_bins_ = 0;
    chunks_.clear();
    projected_ = {};
  }

  const FrontEndCounters& front_end_counters() const { return front_counters_; }
  RasterCounters raster_counters() const {
    RasterCounters total;
    for (const RasterCounters& c : raster_counters_) merge_counters(total, c);
    total.edge_evaluations += binned_edge_evaluations_;
    return total;
  }

 private:
  // The pixels of tile t.
  Rect tile_rect(int t) const {
    const int tx = t % tiles_.columns, ty = t / tiles_.columns;
    return {tx * kBinTileSize, ty * kBinTileSize,
            std::min(settings_.width, (tx + 1) * kBinTileSize),
            std::min(settings_.height, (ty + 1) * kBinTileSize)};
  }

  // The triangles of tile t, chunk by chunk and each chunk's bin in order. The chunks come as
  // arguments, not as members: the fragments' writes might alias a member, which the
  // compiler would then load again after every triangle.
  static void draw_tile(int t, const Rect& rect, const Chunk* chunks, size_t chunk_count,
                        const BatchView& batch, Writer& writer,
                        TileRasterizer<Writer>& rasterizer) {
    for (size_t c = 0; c < chunk_count; ++c) {
      const Chunk& chunk = chunks[c];
      const uint32_t end = chunk.tile_start[size_t(t) + 1];
      for (uint32_t e = chunk.tile_start[size_t(t)]; e < end; ++e) {
        // the bin is a list of indices: fetch the next triangle while this one draws
        if (e + 1 < end) __builtin_prefetch(&chunk.setups[chunk.entries[e + 1]]);
        const SetupTriangle& triangle = chunk.setups[chunk.entries[e]];
        writer.begin(triangle, batch, chunk.clipped.data());
        rasterizer.draw(triangle, rect);
      }
    }
  }

  // Allocated here, on the calling thread, not by the workers: glibc gives each thread its
  // own heap and trims a worker's heap as soon as a frame frees it, so bins allocated by
  // workers would page-fault in again every frame.
  void reserve_chunks(size_t count) {
    if (chunks_.size() >= count) return;
    chunks_.resize(count);
    for (Chunk& chunk : chunks_) {
      chunk.setups.reserve(kReservedSetups);
      chunk.entries.reserve(kReservedEntries);
      chunk.tile_start.reserve(size_t(tiles_.count()) + 1);
    }
    for (auto& c : counts_) c.reserve(size_t(tiles_.count()) + 1);
  }

  // One slot per worker, and a last one for a thread outside the arena (never expected).
  size_t worker_index() const {
    const int worker = tbb::this_task_arena::current_thread_index();
    return size_t(worker < 0 || worker >= threads_ ? threads_ : worker);
  }

  int64_t projected_bytes() const { return int64_t(projected_.size() * sizeof(ProjectedVertex)); }

  const FrameContext& context_;
  const RenderSettings& settings_;
  Stats& stats_;
  RenderTargets& buffers_;
  const int threads_;
  const TileGrid tiles_;
  tbb::task_group* clearing_ = nullptr;
  std::vector<ProjectedVertex> projected_;
  std::vector<Chunk> chunks_;
  size_t chunk_count_ = 0;                     // of the batch being drawn
  std::vector<std::vector<uint32_t>> counts_;  // per worker: the counting sort's scratch
  std::vector<RasterCounters> raster_counters_;
  FrontEndCounters front_counters_;
  uint64_t binned_edge_evaluations_ = 0;  // the binning's coverage tests (bins.h)
  int64_t booked_bins_ = 0;
};

template <class Writer>
class TiledRenderer final : public RasterRenderer<TiledRenderer<Writer>> {
 public:
  // Each batch ends in a barrier (all tiles drawn before the next batch is binned), so
  // batches are large, for the threads to stay busy; the bins are reused batch after batch
  // instead of growing with the mesh (bench/raster/README.md has the measurements).
  static constexpr size_t kMeshBatchTriangles = size_t(1) << 20;

  std::string_view name() const override { return "raster:tiled"; }
  const OptionTable& options() const override { return tiled_raster_options(); }

  MemoryEstimate estimate_memory(const EstimatedScene& scene,
                                 const RenderSettings& settings) const override {
    MemoryEstimate m = estimate_raster_memory(scene, settings);
    // Bins: the chunks of one batch (a stream's are smaller) as reserve_chunks() sizes them;
    // the projected vertices of an in-memory mesh.
    const uint64_t batch =
        batch_triangles(scene, scene.streamed ? kStreamBatchTriangles : kMeshBatchTriangles);
    const uint64_t chunks = (batch + kChunkTriangles - 1) / kChunkTriangles;
    m.scratch_bytes +=
        chunks * TiledFrame<Writer>::reserved_chunk_bytes(TiledFrame<Writer>::tile_grid(settings));
    if (!scene.streamed) m.scratch_bytes += scene.size.vertices * sizeof(ProjectedVertex);
    return m;
  }

  template <class ForEachBatch>
  Frame draw(const FrameContext& context, const RenderSettings& settings, Stats& stats,
             const TriangleMesh* mesh, Frame&& storage, ForEachBatch&& for_each_batch) const {
    RenderTargets buffers(context, settings, stats, std::move(storage), FrameClear::InSlices);
    LineMask* lines = buffers.lines();
    TiledFrame<Writer> frame(context, settings, stats, buffers);
    // One arena of exactly `threads` threads for the whole frame: its workers stay awake
    // from step to step instead of joining a new arena per batch.
    run_with_threads(context.threads, [&] {
      tbb::task_group clearing;  // its destructor waits, should a batch throw
      frame.start_clear(clearing);
      if (mesh) frame.project_mesh(*mesh);
      for_each_batch([&](const BatchView& batch) {
        frame.build_bins(batch);
        frame.draw_tiles(batch);
        if (lines) lines->add_edges(context.front_end, settings.wireframe, batch);
      });
      clearing.wait();  // a stream of no triangles draws nothing, and still clears
      tsan_join();
    });
    frame.release_memory();
    RasterCounters raster = frame.raster_counters();
    return buffers.finish(context, settings, mesh, context.threads, frame.front_end_counters(),
                          raster, stats);
  }
};

}  // namespace
}  // namespace tiled

std::unique_ptr<Renderer> make_tiled_renderer() {
  return make_tiled_renderer_doing(TiledWork::Shade);
}

std::unique_ptr<Renderer> make_tiled_renderer_doing(TiledWork work) {
  switch (work) {
    case TiledWork::Store: return std::make_unique<tiled::TiledRenderer<tiled::StoreOnlyWriter>>();
    case TiledWork::DepthOnly:
      return std::make_unique<tiled::TiledRenderer<tiled::DepthOnlyWriter>>();
    default: return std::make_unique<tiled::TiledRenderer<tiled::BatchedWriter>>();
  }
}

}  // namespace rvr::raster
