// SPDX-License-Identifier: Apache-2.0
#pragma once
// raster:tiled's tile rasterizer: one triangle inside one 64x64 tile. Sources:
//   M. Abrash, "Rasterization on Larrabee", Dr. Dobb's 2009: a tile descended in blocks whose
//     corners are tested against the edges for trivial accept and reject;
//   Mesa llvmpipe (src/gallium/drivers/llvmpipe/lp_rast_tri.c): 64x64 tiles, 16x16 and 4x4
//     blocks, 64-bit edge values.
// Per triangle, by the size of its box in the tile:
//   - at most 8 pixels wide and spans high: each sample row one 8-lane vector of edge values
//     (most triangles of a dense mesh);
//   - within spans x spans pixels (option spans, 32 by default): scan-line spans, row by row
//     (raster:scanline's loop, raster/spans.h, cut to the tile);
//   - larger: the tile, then 16x16 blocks, then 4x4 blocks, each tested at its sample-extent
//     corners: rejected (outside an edge), accepted (inside all three: every sample covered,
//     no more tests; filled in runs of 8 adjacent samples, each run depth-tested and stored
//     at once), or split; a 4x4 block left partial is evaluated for all its samples at
//     once, 8 int64 lanes per vector. Boxes of at most 3x3 leaf blocks (reached with small
//     spans values) go straight to the leaves, without corner tests.
// Which path is faster where is measured in bench/raster/README.md.
#include <algorithm>
#include <cstdint>
#include <cstring>

#include "raster/fixed_point.h"
#include "raster/fragment.h"
#include "raster/setup.h"
#include "raster/spans.h"
#include "raster/tiled/batched_shading.h"
#include "raster/tiled/bins.h"
#include "raster/tiled/simd.h"

namespace rvr::raster::tiled {

inline constexpr int kMidBlockSize = 16;  // second level
inline constexpr int kLeafBlockSize = 4;  // SIMD level: 4x4 pixels, two 8-lane vectors

// Fixed-point offsets of the 8 lanes (pixels (l & 3, l >> 2)) from a leaf block's corner.
constexpr I64x8 kLaneColumn = {0, 256, 512, 768, 0, 256, 512, 768};
constexpr I64x8 kLaneRow = {0, 0, 0, 0, 256, 256, 256, 256};
// The lanes of one row (TileRasterizer::narrow).
inline constexpr int kRowLanes = kLanes;
constexpr I64x8 kLaneIndex = {0, 1, 2, 3, 4, 5, 6, 7};
static_assert(kSubpixelScale == 256, "lane offsets assume 8 sub-pixel bits");

// A pixel rectangle [x0, x1) x [y0, y1).
struct Rect {
  int x0, y0, x1, y1;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};
inline Rect intersect(const Rect& a, const Rect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// Writer: a FragmentWriter (raster/fragment.h); the renderer's is BatchedWriter, the store-only
// benchmark frame's StoreOnlyWriter (raster/tiled/batched_shading.h).
template <class Writer>
class TileRasterizer {
 public:
  TileRasterizer(const SampleGrid& grid, int span_limit, Writer& writer)
      : grid_(grid), span_limit_(span_limit), writer_(writer) {
    min_ox_ = min_oy_ = kSubpixelScale;
    max_ox_ = max_oy_ = 0;
    for (int s = 0; s < grid.spp; ++s) {
      min_ox_ = std::min(min_ox_, grid.offset_x[s]);
      max_ox_ = std::max(max_ox_, grid.offset_x[s]);
      min_oy_ = std::min(min_oy_, grid.offset_y[s]);
      max_oy_ = std::max(max_oy_, grid.offset_y[s]);
    }
  }

  void draw(const SetupTriangle& t, const Rect& tile) {
    const Rect box = intersect(tile, {t.x_lo, t.y_lo, t.x_hi + 1, t.y_hi + 1});
    if (box.empty()) return;
    make_edges(t, e_);
    const int width = box.x1 - box.x0, height = box.y1 - box.y0;
    // Small: row by row, each row's span found exactly (raster:scanline's loop, cut to the
    // tile). For the triangles of a dense mesh that is cheaper than any block test; at most
    // kRowLanes wide, a row in one vector (narrow) is cheaper still.
    const bool one_vector_rows = width <= kRowLanes && height <= span_limit_;
    if (!one_vector_rows && width <= span_limit_ && height <= span_limit_)
      return scan_spans(e_, grid_, box.x0, box.y0, box.x1 - 1, box.y1 - 1, writer_);
    for (int i = 0; i < 3; ++i) bias_[i] = I64x8{} + e_.bias[i];  // the vector paths' own
    broadcast_ = false;     // the weights, at the first covered lane (interpolate_lanes)
    last_x_ = tile.x1 - 1;  // the cost view books lanes beyond the tile inside it
    last_y_ = tile.y1 - 1;
    if (one_vector_rows) return narrow(box);
    for (int i = 0; i < 3; ++i)  // lane l of a 4x4 block: pixel (l & 3, l >> 2) for rows 0-1
      lane_offset_[i] = e_.a[i] * kLaneColumn + e_.b[i] * kLaneRow;
    // Start the descent at the smallest aligned block holding the whole box: most triangles
    // of a dense mesh fit one 4x4 block and skip the upper levels.
    const int bx = box.x0 & ~(kLeafBlockSize - 1), by = box.y0 & ~(kLeafBlockSize - 1);
    if (box.x1 <= bx + kLeafBlockSize && box.y1 <= by + kLeafBlockSize)
      return leaf(bx, by, box);  // one 4x4 block: its 16 lanes test faster than its corners
    if ((box.x1 - 1) / kLeafBlockSize - box.x0 / kLeafBlockSize <= 2 &&
        (box.y1 - 1) / kLeafBlockSize - box.y0 / kLeafBlockSize <= 2) {
      // small (within 3x3 leaf blocks): its leaf blocks directly; for boxes this size the
      // corner tests of the 16x16 level cost more than the lanes they would save
      for (int y = by; y < box.y1; y += kLeafBlockSize)
        for (int x = bx; x < box.x1; x += kLeafBlockSize)
          leaf(x, y, intersect({x, y, x + kLeafBlockSize, y + kLeafBlockSize}, box));
      return;
    }
    const int mx = box.x0 & ~(kMidBlockSize - 1), my = box.y0 & ~(kMidBlockSize - 1);
    if (box.x1 <= mx + kMidBlockSize && box.y1 <= my + kMidBlockSize)
      return block(mx, my, kMidBlockSize, box);
    block(tile.x0, tile.y0, kBinTileSize, box);
  }

 private:
  enum class Coverage { None, Partial, Full };

  // Trivial reject and accept (Abrash): the edge's largest value over the block's sample
  // extent is at the corner its gradient points to, its smallest at the opposite one.
  Coverage classify(const Rect& r) {
    const int64_t x_min = int64_t(r.x0) * kSubpixelScale + min_ox_;
    const int64_t x_max = int64_t(r.x1 - 1) * kSubpixelScale + max_ox_;
    const int64_t y_min = int64_t(r.y0) * kSubpixelScale + min_oy_;
    const int64_t y_max = int64_t(r.y1 - 1) * kSubpixelScale + max_oy_;
    bool all_inside = true;
    for (int i = 0; i < 3; ++i) {
      const int64_t hi = evaluate(e_, i, e_.a[i] > 0 ? x_max : x_min, e_.b[i] > 0 ? y_max : y_min);
      const int64_t lo = evaluate(e_, i, e_.a[i] > 0 ? x_min : x_max, e_.b[i] > 0 ? y_min : y_max);
      if (hi + e_.bias[i] < 0) {  // top-left rule in the bias, as per sample
        count_block_edges(r, uint32_t(2 * (i + 1)));
        return Coverage::None;
      }
      all_inside &= lo + e_.bias[i] >= 0;
    }
    count_block_edges(r, 6);
    return all_inside ? Coverage::Full : Coverage::Partial;
  }

  // The n edge values a block test computed: counted, and in a cost view booked to the
  // samples of the block it tested, spread evenly (value k of n to the sample at (k + 1/2)
  // n-ths of the way through them), so that a pixel carries its share of the test, not a
  // whole block's.
  void count_block_edges(const Rect& r, uint32_t n) {
    writer_.counters().edge_evaluations += n;
    if (!writer_.counts_edges()) return;
    const int w = r.x1 - r.x0, h = r.y1 - r.y0;
    const uint64_t samples = uint64_t(w) * uint64_t(h) * uint64_t(grid_.spp);
    for (uint32_t k = 0; k < n; ++k) {
      const uint64_t j = (2 * k + 1) * samples / (2 * uint64_t(n));
      const int s = int(j / (uint64_t(w) * uint64_t(h)));
      const int in_plane = int(j % (uint64_t(w) * uint64_t(h)));
      writer_.count_edges(grid_index(grid_, r.x0 + in_plane % w, r.y0 + in_plane / w, s), 1);
    }
  }

  void block(int bx, int by, int size, const Rect& box) {
    const Rect r = intersect({bx, by, bx + size, by + size}, box);
    if (r.empty()) return;
    const Coverage c = classify(r);
    if (c == Coverage::None) return;
    if (c == Coverage::Full) return fill(r);
    if (size == kLeafBlockSize) return leaf(bx, by, r);
    // the children that overlap r (aligned blocks of a quarter the size)
    const int child = size / 4;
    for (int y = r.y0 & ~(child - 1); y < r.y1; y += child)
      for (int x = r.x0 & ~(child - 1); x < r.x1; x += child) block(x, y, child, r);
  }

  // Trivially accepted: every sample is covered. Each row in runs of kLanes samples, their
  // edge values and step 1 in lanes; with one sample per pixel a run's samples are adjacent
  // and go to the writer together (FragmentWriter::fragment_run).
  void fill(const Rect& r) {
    I64x8 step[3];
    for (int i = 0; i < 3; ++i) step[i] = kLaneIndex * (e_.a[i] * kSubpixelScale);
    for (int s = 0; s < grid_.spp; ++s)
      for (int y = r.y0; y < r.y1; ++y) {
        const int64_t py = sample_y(grid_, y, s);
        for (int x = r.x0; x < r.x1; x += kLanes) {
          I64x8 e[3];
          for (int i = 0; i < 3; ++i) e[i] = step[i] + evaluate(e_, i, sample_x(grid_, x, s), py);
          const int lanes = std::min(kLanes, r.x1 - x);
          if (lanes == kLanes && grid_.spp == 1) {
            write_run(e, grid_index(grid_, x, y, 0));
          } else {
            write_lanes(e, 0xFFu >> (kLanes - lanes),
                        [&](int l) { return grid_index(grid_, x + l, y, s); });
          }
        }
      }
  }

  // A partial 4x4 block: all 16 pixels of one sample offset in two 8-lane vectors per edge.
  void leaf(int bx, int by, const Rect& r) {
    // lanes outside r (the box or the screen) are masked off: 4 column bits, then per row
    const unsigned columns = (0xFu >> (4 - (r.x1 - bx))) & (0xFu << (r.x0 - bx)) & 0xFu;
    auto row_bits = [&](int row) { return by + row >= r.y0 && by + row < r.y1 ? columns : 0u; };
    const unsigned valid[2] = {row_bits(0) | row_bits(1) << 4, row_bits(2) | row_bits(3) << 4};
    for (int s = 0; s < grid_.spp; ++s) {
      const int64_t px = sample_x(grid_, bx, s), py = sample_y(grid_, by, s);
      for (int half = 0; half < 2; ++half) {
        if (!valid[half]) continue;
        const int64_t row = py + int64_t(2 * half) * kSubpixelScale;
        I64x8 e[3];
        const unsigned mask = test_lanes(lane_offset_, px, row, e) & valid[half];
        if (writer_.counts_edges())  // cost view only: 3 values per lane
          count_lane_edges([&](int l) {
            return folded_index(bx + (l & 3), by + 2 * half + (l >> 2), bx, by, s);
          });
        write_lanes(e, mask, [&](int l) {
          return grid_index(grid_, bx + (l & 3), by + 2 * half + (l >> 2), s);
        });
      }
    }
  }

  // A box at most kRowLanes pixels wide: each sample row in one vector, lane l at column
  // box.x0 + l. Per row, three broadcasts, adds and compares instead of scan_spans' three
  // divisions (the triangles of a dense mesh are a few pixels wide). Pairing two rows of 4
  // lanes for boxes at most 4 wide measured no faster.
  void narrow(const Rect& box) {
    const unsigned valid = 0xFFu >> (kRowLanes - (box.x1 - box.x0));
    I64x8 column[3];
    for (int i = 0; i < 3; ++i) column[i] = (kLaneIndex + box.x0) * (e_.a[i] * kSubpixelScale);
    for (int s = 0; s < grid_.spp; ++s) {
      const int64_t px = sample_x(grid_, 0, s);
      for (int y = box.y0; y < box.y1; ++y) {
        I64x8 e[3];
        const unsigned mask = test_lanes(column, px, sample_y(grid_, y, s), e) & valid;
        if (writer_.counts_edges())  // cost view only: 3 values per lane
          count_lane_edges([&](int l) { return folded_index(box.x0 + l, y, box.x0, y, s); });
        write_lanes(e, mask, [&](int l) { return grid_index(grid_, box.x0 + l, y, s); });
      }
    }
  }

  // The edge values e of 8 samples, at (px, py) plus each lane's offset, and which lanes
  // they cover: bit l for lane l.
  unsigned test_lanes(const I64x8 (&offset)[3], int64_t px, int64_t py, I64x8 (&e)[3]) {
    // the top-left rule, per lane: covered where no e_i + bias_i is negative, so where the
    // sign bit of their OR is clear
    I64x8 any_negative = I64x8{};
    for (int i = 0; i < 3; ++i) {
      e[i] = offset[i] + evaluate(e_, i, px, py);
      any_negative |= e[i] + bias_[i];
    }
    writer_.counters().edge_evaluations += 24;
    return ~negative_lanes(any_negative) & 0xFFu;
  }

  // What test_lanes counted (3 values per lane), booked to each lane's sample. A lane beyond
  // the tile (narrow's lanes past the tile's last column, a leaf's off the screen) is booked
  // to a lane of the same vector inside it, wrapped round from the vector's first pixel
  // (x0, y0), so that the costs sum to the counter, a thread books only samples of the tile
  // it draws (a lane in the next tile raced with the thread drawing that one), and no
  // column at the tile's edge collects the lanes of every vector that crosses it.
  template <class SampleOfLane>
  void count_lane_edges(SampleOfLane sample_of) {
    for (int l = 0; l < kLanes; ++l) writer_.count_edges(sample_of(l), 3);
  }
  size_t folded_index(int x, int y, int x0, int y0, int s) const {
    auto fold = [](int v, int first, int last) {
      return v <= last ? v : first + (v - first) % (last - first + 1);
    };
    return grid_index(grid_, fold(x, x0, last_x_), fold(y, y0, last_y_), s);
  }

  // Step 1 of the interpolation for all 8 lanes: fragment.h's interpolate_depth, the same
  // IEEE operations in the same order, so every lane gets the scalar path's bits.
  void interpolate_lanes(const I64x8 (&e)[3], FragmentRun<kLanes>& run) {
    if (!broadcast_) broadcast_weights();
    const F32x8 f0 = exact_float_lanes(e[0]);
    const F32x8 f1 = exact_float_lanes(e[1]);
    const F32x8 f2 = exact_float_lanes(e[2]);
    F32x8 q[3];
    for (int i = 0; i < 3; ++i) q[i] = (q_[i][0] * f0 + q_[i][1] * f1) + q_[i][2] * f2;
    const F32x8 sum_q = q[0] + q[1] + q[2];
    const F32x8 inv_sum = 1.0f / (sum_q > least_sum_q_ ? sum_q : least_sum_q_);
    const F32x8 depth = area_ * inv_sum;
    const F32x8 &q0 = q[0], &q1 = q[1], &q2 = q[2];
    static_assert(sizeof(F32x8) == sizeof run.q0, "one vector per lane array");
    std::memcpy(run.q0, &q0, sizeof q0);
    std::memcpy(run.q1, &q1, sizeof q1);
    std::memcpy(run.q2, &q2, sizeof q2);
    std::memcpy(run.inv_sum, &inv_sum, sizeof inv_sum);
    std::memcpy(run.depth, &depth, sizeof depth);
  }

  // The fragments of the lanes in mask; sample_of(l) is lane l's sample index.
  template <class SampleOfLane>
  void write_lanes(const I64x8 (&e)[3], unsigned mask, SampleOfLane sample_of) {
    if (!mask) return;
    FragmentRun<kLanes> run;
    interpolate_lanes(e, run);
    while (mask) {
      const int l = __builtin_ctz(mask);
      mask &= mask - 1;
      writer_.fragment(sample_of(l), run[l]);
    }
  }
  // All 8 lanes, covering the adjacent samples first, first + 1, ...
  void write_run(const I64x8 (&e)[3], size_t first) {
    FragmentRun<kLanes> run;
    interpolate_lanes(e, run);
    writer_.fragment_run(first, run);
  }

  // The writer's interpolation weights into every lane, once per triangle and tile that
  // covers a sample.
  void broadcast_weights() {
    const UnsnappedWeights& w = writer_.weights();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) q_[i][j] = F32x8{} + w.q[i][j];
    area_ = F32x8{} + w.area;
    least_sum_q_ = F32x8{} + w.least_sum_q;
    broadcast_ = true;
  }

  const SampleGrid& grid_;
  const int span_limit_;  // RasterOptions::span_limit
  Writer& writer_;
  int32_t min_ox_, max_ox_, min_oy_, max_oy_;
  EdgeEquations e_;
  I64x8 lane_offset_[3];
  I64x8 bias_[3];
  F32x8 q_[3][3];  // the unsnapped weights (raster/unsnapped.h), broadcast
  F32x8 area_;
  F32x8 least_sum_q_;
  bool broadcast_ = false;       // q_, area_ and least_sum_q_ are the current triangle's
  int last_x_ = 0, last_y_ = 0;  // the tile's last column and row
};

}  // namespace rvr::raster::tiled
