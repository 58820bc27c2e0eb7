// SPDX-License-Identifier: Apache-2.0
#pragma once
// raster:tiled's bins: triangles are cut into chunks of kChunkTriangles, and each chunk, on
// one thread, runs the front end (raster/setup.h, or the projected path of
// raster/tiled/vertex_stage.h) and sorts its setup triangles into 64x64-pixel tiles by
// bounding box. A counting sort, so each tile's bin keeps the triangles in submission order:
// a tile that visits the chunks in order, and each chunk's bin in order, sees its triangles
// as the serial variants do, whatever the schedule.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/frame/frame.h"
#include "raster/batch.h"
#include "raster/fragment.h"
#include "raster/setup.h"
#include "raster/tiled/vertex_stage.h"

namespace rvr::raster::tiled {

inline constexpr int kBinTileSize = 64;          // pixels per tile side (llvmpipe's)
inline constexpr size_t kChunkTriangles = 4096;  // front-end work unit; fixed -> deterministic

// The bins hold one SetupTriangle per triangle, written by the build and read back by every
// tile it overlaps: one cache line each.
static_assert(sizeof(SetupTriangle) == 64, "a setup triangle is one cache line in the bins");

// One chunk's front-end output and bins; cache-line aligned, since neighbouring chunks are
// written by different threads.
struct alignas(64) Chunk {
  // In submission order. Uninitialised when grown (common/frame/frame.h's allocator): the front end
  // writes each setup straight into its slot, with no copy from a scratch triangle.
  std::vector<SetupTriangle, UninitializedAllocator<SetupTriangle>> setups;
  std::vector<uint32_t> tile_start;  // per tile: first entry; tile_count + 1 values
  std::vector<uint32_t> entries;     // indices into setups, grouped by tile, order kept
  // What its clipped pieces' sources index. Grown by the worker that builds the chunk (the
  // setups are reserved on the calling thread, see draw): clipped pieces are few, so a
  // worker heap's trimming costs little here.
  std::vector<ClipBarycentrics> clipped;
  FrontEndCounters counters;
  uint64_t edge_evaluations = 0;  // of the coverage tests that left triangles out (build_chunk)
  size_t bytes() const {
    return setups.capacity() * sizeof(SetupTriangle) +
           (tile_start.capacity() + entries.capacity()) * sizeof(uint32_t) +
           clipped.capacity() * sizeof(ClipBarycentrics);
  }
};

struct TileGrid {
  int columns, rows;
  int count() const { return columns * rows; }
};

// A setup whose box holds at most this many pixels has its samples tested while it is binned
// (one sample per pixel only): where none is covered, no tile could draw a fragment of it, and
// it is left out of the bins. Most triangles of a dense mesh are like that (the 4M-triangle
// sphere at 1920x1080: about two in three), and testing them here, where the setup was just
// written, is cheaper than reading it back from the bins in every tile.
inline constexpr int kBinCoverageTestPixels = 4;

// Front end and binning of one chunk (the Build phase).
// `projected`: the mesh's vertices through project_vertex, or null (streamed batches).
// `coverage_grid`: the frame's sample grid, to leave small setups that cover no sample out
// of the bins; null keeps every setup with a non-empty box (more than one sample per pixel,
// or a cost view that books the rasterizer's own edge tests).
void build_chunk(const FrontEnd& front_end, const TileGrid& tiles, const BatchView& batch,
                 const ProjectedVertex* projected, const SampleGrid* coverage_grid, size_t begin,
                 size_t end, Chunk& chunk, std::vector<uint32_t>& counts);

}  // namespace rvr::raster::tiled
