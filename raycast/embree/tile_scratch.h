// SPDX-License-Identifier: Apache-2.0
#pragma once
// raycast:embree's tiles as the trace modes and the tile driver see them: the order of a tile's
// sample slots, and the scratch a worker reuses from tile to tile (no allocation per pixel).
#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/tiles.h"
#include "common/shading/hit.h"
#include "common/shading/shade_batch.h"
#include "raycast/cast_frame.h"

namespace rvr::raycast {

// Tiles are 16 pixels square: sixteen 4x4-pixel blocks of 16 samples each. 16 pixels make a
// tile row of whole cache lines in each of the frame's buffers (16 colours are 192 bytes), so
// a finished tile goes out with non-temporal stores (tile_driver.cpp's copy_tile_image).
inline constexpr int kEmbreeTileSize = 16;
inline constexpr int kBlocksPerTileRow = kEmbreeTileSize / 4;
inline constexpr int kSlotsPerTilePerSample = kEmbreeTileSize * kEmbreeTileSize;

// Slot j of a tile: sample s = j / 256; within it sixteen 4x4 blocks (left-right, top-bottom);
// within a block 16 lanes, row by row. A packet of 16 is one block, of 8 half a block (4x2),
// of 4 one block row, so each packet covers a compact patch of the image.
struct SlotSample {
  int x, y, s;
  bool inside;  // false for slots past the image's right or bottom edge
};

inline SlotSample slot_sample(const Tile& tile, int slot) {
  const int s = slot / kSlotsPerTilePerSample;
  const int r = slot % kSlotsPerTilePerSample;
  const int block = r / 16, lane = r % 16;
  const int x = tile.x0 + (block % kBlocksPerTileRow) * 4 + lane % 4;
  const int y = tile.y0 + (block / kBlocksPerTileRow) * 4 + lane / 4;
  return {x, y, s, x < tile.x1 && y < tile.y1};
}

// One worker's scratch, reused from tile to tile.
struct alignas(64) TileScratch {
  std::vector<Hit> hits;          // per slot
  std::vector<float> visibility;  // per slot x light: 1 lit, 0 in shadow
  std::vector<RTCRayHit> stream;  // stream and single modes: the camera rays
  std::vector<RTCRay> shadow_stream;
  std::vector<int> stream_slot;     // which slot each stream entry belongs to
  std::vector<uint16_t> hit_slots;  // the slots whose camera ray hit, in slot order
  std::unique_ptr<ShadeBatch> batch;
  Frame image;  // kEmbreeTileSize square: the tile being shaded
  // The image still holds the last tile's hits: every one of its samples was a hit, so they
  // were left in place, for a next tile that hits everywhere too to store over.
  bool image_holds_hits = false;
  RayCounters counters;
};

}  // namespace rvr::raycast
