// SPDX-License-Identifier: Apache-2.0
#pragma once
// Tiles of the image processed in parallel with TBB, with an exact thread count.
// Frame -> tile -> pixel (Embree's tutorials): renderers give the tile function; each tile
// writes only its own pixels, so the result does not depend on the schedule.
#include <cstdint>
#include <functional>

namespace rvr {

class RenderProgress;

inline constexpr int kTileSize = 8;  // pixels per tile side

struct Tile {
  int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
  int index;           // row-major tile number
};

// Calls tile_fn(tile, worker) for every tile of a width x height image, on `threads`
// threads (1: the calling thread, in order). worker is in [0, threads) and lets callers keep
// per-thread counters without sharing. tile_size defaults to kTileSize. tile_fn may write with
// non-temporal stores (common/util/streaming_copy.h): each worker fences them before it reports its
// tiles done, so they are all visible when for_each_tile returns. `progress` (when not null)
// counts the tiles as they finish (common/render/render_progress.h), one add per tile.
void for_each_tile(int width, int height, int threads,
                   const std::function<void(const Tile&, int worker)>& tile_fn,
                   int tile_size = kTileSize, RenderProgress* progress = nullptr);

}  // namespace rvr
