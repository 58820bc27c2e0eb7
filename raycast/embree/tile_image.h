// SPDX-License-Identifier: Apache-2.0
#pragma once
// raycast:embree's tile image: a tile's samples are shaded into a small Frame of the tile's size
// (TileScratch::image), built in cache and copied out whole: every sample of the frame is written
// once, in full cache lines, with nothing read first (common/util/streaming_copy.h). Between
// tiles the image holds misses: a tile's hits are stored over them, the rows copied out, and the
// hit samples set back to misses; or, after a tile whose every sample was a hit, its hits, which
// the next tile stores over if it too hits everywhere and clears first if not
// (keep_misses_only).
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>

#include "common/frame/frame.h"
#include "common/render/tiles.h"
#include "common/shading/hit.h"
#include "common/util/streaming_copy.h"
#include "raycast/embree/tile_scratch.h"

namespace rvr::raycast {

inline Hit miss_hit() { return {kNoTriangle, 0.0f, 0.0f, std::numeric_limits<float>::infinity()}; }

// Where a tile's sample lies in the tile image.
inline size_t tile_image_index(const Tile& tile, const SlotSample& ss, const Frame& image) {
  return image.index(ss.x - tile.x0, ss.y - tile.y0, ss.s);
}

// The tile's rows of `image` into the frame, whose samples there they replace.
inline void copy_tile_image(const Frame& image, const Tile& tile, Frame& frame) {
  const size_t row_samples = size_t(tile.x1 - tile.x0) * size_t(image.spp);
  for (int y = tile.y0; y < tile.y1; ++y) {
    const size_t from = image.index(0, y - tile.y0), to = frame.index(tile.x0, y);
    streaming_copy(&frame.color[to], &image.color[from], row_samples * sizeof(glm::vec3));
    streaming_copy(&frame.depth[to], &image.depth[from], row_samples * sizeof(float));
    streaming_copy(&frame.triangle[to], &image.triangle[from], row_samples * sizeof(uint32_t));
  }
}

// The tile image as misses everywhere, where the last tile left its hits in it.
inline void keep_misses_only(TileScratch& scratch, glm::vec3 background) {
  if (!scratch.image_holds_hits) return;
  scratch.image.clear(0, scratch.image.sample_count(), background);
  scratch.image_holds_hits = false;
}

}  // namespace rvr::raycast
