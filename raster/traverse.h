#pragma once
// The teaching traversals: which samples of the frame a triangle covers. Each calls
// writer.fragment(sample, e0, e1, e2) for every covered sample, in the same per-triangle
// order-independent way, so their images are bit-identical (tests/raster checks it).
#include "raster/fragment.h"
#include "raster/setup.h"

namespace rvr::raster {

enum class Traversal { Full, BoundingBox, Scanline };

// Every sample of the screen is tested (the lecture's brute force).
void traverse_full(const SetupTriangle& t, const SampleGrid& grid, FragmentWriter& writer);
// Every sample of the bounding box, clipped to the screen ("modern" rasterization).
void traverse_bbox(const SetupTriangle& t, const SampleGrid& grid, FragmentWriter& writer);
// Edge walking: per scanline the exact span between the edges, filled incrementally.
void traverse_scanline(const SetupTriangle& t, const SampleGrid& grid, FragmentWriter& writer);

inline void traverse(Traversal kind, const SetupTriangle& t, const SampleGrid& grid,
                     FragmentWriter& writer) {
  switch (kind) {
    case Traversal::Full: traverse_full(t, grid, writer); break;
    case Traversal::BoundingBox: traverse_bbox(t, grid, writer); break;
    case Traversal::Scanline: traverse_scanline(t, grid, writer); break;
  }
}

}  // namespace rvr::raster
