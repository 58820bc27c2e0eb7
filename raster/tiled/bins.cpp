// SPDX-License-Identifier: Apache-2.0
#include "raster/tiled/bins.h"

namespace rvr::raster::tiled {

namespace {

// Whether a setup of at most kBinCoverageTestPixels pixels covers none of their samples
// (grid.spp == 1), by the rasterizer's own test (covered(), raster/setup.h).
bool covers_no_sample(const SetupTriangle& t, const SampleGrid& grid, uint64_t& evaluations) {
  const EdgeEquations e = make_edges(t);
  for (int y = t.y_lo; y <= t.y_hi; ++y)
    for (int x = t.x_lo; x <= t.x_hi; ++x) {
      const int64_t px = sample_x(grid, x, 0), py = sample_y(grid, y, 0);
      evaluations += 3;
      if (covered(e, evaluate(e, 0, px, py), evaluate(e, 1, px, py), evaluate(e, 2, px, py)))
        return false;
    }
  return true;
}

}  // namespace

// Front end and binning of one chunk (the Build phase).
void build_chunk(const FrontEnd& front_end, const TileGrid& tiles, const BatchView& batch,
                 const ProjectedVertex* projected, const SampleGrid* coverage_grid, size_t begin,
                 size_t end, Chunk& chunk, std::vector<uint32_t>& counts) {
  auto& setups = chunk.setups;
  chunk.counters = {};
  chunk.edge_evaluations = 0;
  // One piece per triangle but for clipped fans; room for a whole fan is kept at the end.
  setups.resize(end - begin + kMaxClipTriangles);
  size_t kept = 0;
  auto keeps = [&](const SetupTriangle& t) {  // empty boxes (between samples, off screen) go
    if (t.x_lo > t.x_hi || t.y_lo > t.y_hi) return false;
    // and so do small ones that cover no sample
    return !coverage_grid ||
           (t.x_hi - t.x_lo + 1) * (t.y_hi - t.y_lo + 1) > kBinCoverageTestPixels ||
           !covers_no_sample(t, *coverage_grid, chunk.edge_evaluations);
  };
  chunk.clipped.clear();
  SetupTriangle pieces[kMaxClipTriangles];
  ClipBarycentrics clipped[kMaxClipTriangles];
  for (size_t i = begin; i < end; ++i) {
    if (setups.size() - kept < kMaxClipTriangles)
      setups.resize(setups.size() + setups.size() / 8 + kMaxClipTriangles);
    ProjectedVertex v[3];
    if (projected) {
      const glm::uvec3 index = batch.mesh->indices[batch.first + i];
      v[0] = projected[index.x];
      v[1] = projected[index.y];
      v[2] = projected[index.z];
    }
    if (projected && projected_path_applies(front_end, v)) {
      SetupTriangle& slot = setups[kept];
      if (process_projected_triangle(front_end, v, batch.id(i), uint32_t(i), slot,
                                     chunk.counters) &&
          keeps(slot))
        ++kept;
    } else {  // streamed, or to be culled or clipped: from the world positions
      glm::vec3 p[3];
      batch.positions(i, p);
      const int n =
          process_triangle(front_end, p, batch.id(i), uint32_t(i), pieces, clipped, chunk.counters);
      for (int k = 0; k < n; ++k)
        if (keeps(pieces[k])) keep_setup(pieces[k], clipped, setups[kept++], chunk.clipped);
    }
  }
  setups.resize(kept);
  // Counting sort by tile: count, prefix sum, place. Stable, so each bin keeps the order.
  counts.assign(size_t(tiles.count()) + 1, 0);
  for (const SetupTriangle& t : chunk.setups)
    for (int ty = t.y_lo / kBinTileSize; ty <= t.y_hi / kBinTileSize; ++ty)
      for (int tx = t.x_lo / kBinTileSize; tx <= t.x_hi / kBinTileSize; ++tx)
        ++counts[size_t(ty) * tiles.columns + tx + 1];
  chunk.tile_start.resize(counts.size());
  for (size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
  std::copy(counts.begin(), counts.end(), chunk.tile_start.begin());
  chunk.entries.resize(counts.back());
  for (uint32_t index = 0; index < chunk.setups.size(); ++index) {
    const SetupTriangle& t = chunk.setups[index];
    for (int ty = t.y_lo / kBinTileSize; ty <= t.y_hi / kBinTileSize; ++ty)
      for (int tx = t.x_lo / kBinTileSize; tx <= t.x_hi / kBinTileSize; ++tx)
        chunk.entries[counts[size_t(ty) * tiles.columns + tx]++] = index;
  }
}

}  // namespace rvr::raster::tiled
