// SPDX-License-Identifier: Apache-2.0
// raycast:embree's tile driver. Structure after Embree's tutorials
// (tutorials/common/tutorial/tutorial_device: renderFrameStandard -> renderTileTask ->
// renderPixelStandard), with each tile traced as a small wavefront: all camera rays, then all
// shadow rays, then shading, so that Embree sees whole packets or streams and shading runs over
// a tight loop. The tiles' results go to the frame through the tile image (tile_image.h); the
// shuffled order runs batches of pixels in place of tiles, through the same passes.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/tiles.h"
#include "common/shading/shade_batch.h"
#include "common/util/clock.h"
#include "common/util/parallel.h"
#include "raycast/cast_frame.h"
#include "raycast/embree/embree_renderer.h"
#include "raycast/embree/tile_image.h"
#include "raycast/embree/tile_scratch.h"
#include "raycast/embree/trace_modes.h"

namespace rvr::raycast {

namespace {

// How much of a tile's work runs: the renderer's is Shade; the other two are the benchmark's
// decomposition of it (render_embree_frame, store_embree_frame, trace_embree_frame).
enum class TileWork {
  Trace,  // pass 1 alone; the hits are counted, nothing is stored
  Store,  // the tile image stored as Shade stores it, each hit white: no fetch, no shading
  Shade,  // everything
};

// Pass 3: the hits stored into `target` at index_of(slot) in hit_slots' order: their depths
// and ids, and their colours shaded kShadeLanes at a time in SIMD lanes
// (common/shading/shade_batch.h), written by the batch straight into the target's colours, or white
// (Store).
template <TileWork Work, class IndexOf>
void shade_hits(const EmbreeFrameJob& job, TileScratch& scratch, Frame& target, IndexOf index_of) {
  const size_t lights = job.shading.lights.size();
  const size_t count = scratch.hit_slots.size();
  for (size_t first = 0; first < count; first += kShadeLanes) {
    const size_t last = std::min(count, first + kShadeLanes);
    size_t at[kShadeLanes];
    for (size_t h = first; h < last; ++h) {
      const uint16_t j = scratch.hit_slots[h];
      const Hit& hit = scratch.hits[j];
      const size_t i = at[h - first] = index_of(j);
      target.depth[i] = hit.depth;
      target.triangle[i] = hit.triangle;
      if constexpr (Work == TileWork::Shade) {
        const float* lit = job.shadows ? &scratch.visibility[size_t(j) * lights] : nullptr;
        scratch.batch->add(job.scene.mesh, hit, lit);
      } else {
        target.color[i] = glm::vec3(1.0f);
      }
    }
    if constexpr (Work == TileWork::Shade) scratch.batch->shade(target.color.data(), at);
  }
}

void count_shaded(const EmbreeFrameJob& job, uint64_t hits, RayCounters& counters) {
  counters.shaded += hits;
  if (job.shadows) counters.shadow_rays += hits * job.shading.lights.size();
}

// Tile: pass 1 camera rays, pass 2 shadow rays, pass 3 shade into the tile's image, which then
// replaces the tile's samples in the frame: the frame is not cleared before a render
// (Frame::resize_for_overwrite), each tile writes all of its samples, misses too.
template <TileWork Work>
uint64_t render_tile(const EmbreeFrameJob& job, const Tile& tile, Frame* frame,
                     TileScratch& scratch) {
  constexpr bool kStores = Work != TileWork::Trace;
  const int spp = int(job.pattern.size());
  const int slots = kSlotsPerTilePerSample * spp;
  RayCounters& counters = scratch.counters;
  counters.rays += uint64_t(tile.x1 - tile.x0) * uint64_t(tile.y1 - tile.y0) * uint64_t(spp);
  scratch.hit_slots.clear();

  Frame& image = scratch.image;
  // A tile off the scene's projected bounds: every ray misses.
  if (tile.x1 <= job.covered.x || tile.x0 >= job.covered.z || tile.y1 <= job.covered.y ||
      tile.y0 >= job.covered.w) {
    if constexpr (kStores) {
      keep_misses_only(scratch, job.shading.background);
      copy_tile_image(image, tile, *frame);
    }
    return 0;
  }

  // Pass 1: every camera ray of the tile.
  trace_camera_rays(job, tile, slots, scratch);
  const uint64_t hits = scratch.hit_slots.size();
  if constexpr (!kStores) return hits;
  // Every sample a hit: each is stored over whatever the image holds.
  const bool all_hit =
      hits == uint64_t(tile.x1 - tile.x0) * uint64_t(tile.y1 - tile.y0) * uint64_t(spp);
  if (!all_hit) keep_misses_only(scratch, job.shading.background);

  // Pass 2: one shadow ray per light from every hit.
  if (Work == TileWork::Shade && job.shadows) trace_shadow_rays(job, scratch);

  // Pass 3: shade the hits into the tile's image over its misses; copy the image out, and put
  // its misses back, unless every sample was a hit (the next tile puts them back if it needs
  // them: most tiles of a surface that fills the view hit everywhere too).
  shade_hits<Work>(job, scratch, image,
                   [&](int j) { return tile_image_index(tile, slot_sample(tile, j), image); });
  copy_tile_image(image, tile, *frame);
  scratch.image_holds_hits = all_hit;
  if (!all_hit)
    for (const uint16_t j : scratch.hit_slots)
      image.store(tile_image_index(tile, slot_sample(tile, j), image), miss_hit(),
                  job.shading.background);
  if constexpr (Work == TileWork::Shade) count_shaded(job, hits, counters);
  return hits;
}

// ---- Shuffled order: single rays over the whole frame, no tiles ----------------------------

// A worker's batch of the shuffled order: as many pixels as a tile has, so that its slots fit
// the same scratch. Its samples lie anywhere in the frame and are stored there one by one.
constexpr int kShuffledBatchPixels = kEmbreeTileSize * kEmbreeTileSize;

struct ShuffledBatch {
  size_t first;  // into job.pixel_order
  int pixels;
};

// Slot j of a batch: sample s = j / pixels of the batch's pixel j % pixels, sample by sample
// as in a tile. A pixel off the scene's projected bounds casts no ray, as a tile there casts
// none: it is a miss.
inline SlotSample shuffled_sample(const EmbreeFrameJob& job, const ShuffledBatch& batch, int slot) {
  const uint32_t pixel = job.pixel_order[batch.first + size_t(slot % batch.pixels)];
  const uint32_t width = uint32_t(job.camera.width());
  const int x = int(pixel % width), y = int(pixel / width);
  const glm::ivec4& c = job.covered;
  return {x, y, slot / batch.pixels, x >= c.x && x < c.z && y >= c.y && y < c.w};
}

// A batch: its camera rays one by one, its shadow rays one by one, its hits shaded as a tile's
// are and stored into the frame, then its misses.
template <TileWork Work>
uint64_t render_shuffled_batch(const EmbreeFrameJob& job, const ShuffledBatch& batch, Frame* frame,
                               TileScratch& scratch) {
  const int slots = batch.pixels * int(job.pattern.size());
  const auto sample_of = [&](int slot) { return shuffled_sample(job, batch, slot); };
  scratch.counters.rays += uint64_t(slots);
  scratch.hit_slots.clear();
  stage_camera_rays(job, slots, sample_of, scratch);
  intersect_one_by_one(job, scratch);
  const uint64_t hits = scratch.hit_slots.size();
  if constexpr (Work == TileWork::Trace) return hits;

  if (Work == TileWork::Shade && job.shadows) trace_shadow_rays(job, scratch);
  Frame& f = *frame;
  shade_hits<Work>(job, scratch, f, [&](int j) {
    const SlotSample ss = sample_of(j);
    return f.index(ss.x, ss.y, ss.s);
  });
  // hit_slots is in slot order: the slots between its entries are the misses.
  const size_t count = scratch.hit_slots.size();
  size_t next_hit = 0;
  for (int j = 0; j < slots; ++j) {
    if (next_hit < count && scratch.hit_slots[next_hit] == j) {
      ++next_hit;
      continue;
    }
    const SlotSample ss = sample_of(j);
    f.store(f.index(ss.x, ss.y, ss.s), miss_hit(), job.shading.background);
  }
  if constexpr (Work == TileWork::Shade) count_shaded(job, hits, scratch.counters);
  return hits;
}

// A batch's time, shared out over its samples (rounded down), into Frame::cost.
void book_batch_time(const EmbreeFrameJob& job, const ShuffledBatch& batch, int64_t nanoseconds,
                     Frame& frame) {
  const int slots = batch.pixels * frame.spp;
  const uint32_t share =
      uint32_t(std::min<uint64_t>(uint64_t(nanoseconds) / uint64_t(slots), UINT32_MAX));
  for (int j = 0; j < slots; ++j) {
    const SlotSample ss = shuffled_sample(job, batch, j);
    frame.cost[frame.index(ss.x, ss.y, ss.s)] = share;
  }
}

// A tile's time, shared out over its samples (rounded down), into Frame::cost.
void book_tile_time(const Tile& tile, int64_t nanoseconds, Frame& frame) {
  const uint64_t samples = uint64_t(tile.x1 - tile.x0) * uint64_t(tile.y1 - tile.y0) * frame.spp;
  const uint32_t share = uint32_t(std::min<uint64_t>(uint64_t(nanoseconds) / samples, UINT32_MAX));
  for (int y = tile.y0; y < tile.y1; ++y)
    std::fill_n(frame.cost.begin() + std::ptrdiff_t(frame.index(tile.x0, y)),
                size_t(tile.x1 - tile.x0) * size_t(frame.spp), share);
}

template <TileWork Work>
uint64_t run_frame(const EmbreeFrameJob& job, Frame* frame, std::vector<TileScratch>& scratch) {
  const int spp = int(job.pattern.size());
  const size_t slots = size_t(kSlotsPerTilePerSample) * size_t(spp);
  scratch.resize(size_t(job.threads));
  for (TileScratch& s : scratch) {
    s.hits.resize(slots);
    s.visibility.assign(slots * job.shading.lights.size(), 1.0f);
    s.stream.reserve(slots);
    s.shadow_stream.reserve(slots);
    s.stream_slot.reserve(slots);
    s.hit_slots.reserve(slots);
    if (Work == TileWork::Shade) s.batch = std::make_unique<ShadeBatch>(job.shading);  // one frame
    if (Work != TileWork::Trace) {
      s.image.reset(kEmbreeTileSize, kEmbreeTileSize, spp, job.shading.background, false, nullptr);
      s.image_holds_hits = false;
    }
  }
  std::vector<uint64_t> hits(size_t(job.threads), 0);
  // One tile or batch on `worker`, timed when the frame collects cost (time per tile).
  const auto run = [&](int worker, auto&& render_unit, auto&& book_time) {
    const bool timed = frame && !frame->cost.empty();
    const int64_t start = timed ? monotonic_ns() : 0;
    hits[size_t(worker)] += render_unit(scratch[size_t(worker)]);
    if (timed) book_time(monotonic_ns() - start);
  };
  if (job.mode == EmbreeMode::Shuffled) {
    // The batches as the tiles of a one-row image, each one pixel wide.
    const size_t pixels = job.pixel_order.size();
    const int batches = int((pixels + kShuffledBatchPixels - 1) / kShuffledBatchPixels);
    for_each_tile(
        batches, 1, job.threads,
        [&](const Tile& t, int worker) {
          const size_t first = size_t(t.x0) * kShuffledBatchPixels;
          const ShuffledBatch batch{first,
                                    int(std::min<size_t>(kShuffledBatchPixels, pixels - first))};
          run(
              worker,
              [&](TileScratch& s) { return render_shuffled_batch<Work>(job, batch, frame, s); },
              [&](int64_t ns) { book_batch_time(job, batch, ns, *frame); });
        },
        1, job.progress);  // a batch counts as a tile
  } else {
    for_each_tile(
        job.camera.width(), job.camera.height(), job.threads,
        [&](const Tile& tile, int worker) {
          run(
              worker, [&](TileScratch& s) { return render_tile<Work>(job, tile, frame, s); },
              [&](int64_t ns) { book_tile_time(tile, ns, *frame); });
        },
        kEmbreeTileSize, job.progress);
  }
  job.accel.throw_if_error(Work == TileWork::Shade ? "rendering" : "tracing");
  uint64_t total = 0;
  for (uint64_t h : hits) total += h;
  return total;
}

}  // namespace

void render_embree_frame(const EmbreeFrameJob& job, Frame& frame, Stats& stats) {
  std::vector<TileScratch> scratch;
  run_frame<TileWork::Shade>(job, &frame, scratch);
  std::vector<RayCounters> counters;
  for (const TileScratch& s : scratch) counters.push_back(s.counters);
  add_counters(stats, counters, frame.sample_count(), false);
}

void store_embree_frame(const EmbreeFrameJob& job, Frame& frame) {
  std::vector<TileScratch> scratch;
  run_frame<TileWork::Store>(job, &frame, scratch);
}

uint64_t trace_embree_frame(const EmbreeFrameJob& job) {
  std::vector<TileScratch> scratch;
  return run_frame<TileWork::Trace>(job, nullptr, scratch);
}

}  // namespace rvr::raycast
