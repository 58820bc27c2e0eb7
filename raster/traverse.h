// SPDX-License-Identifier: Apache-2.0
#pragma once
// The teaching traversals: which samples of the frame a triangle covers. Each calls
// writer.fragment(sample, e0, e1, e2) for every covered sample, with the same exact edge
// values, so their images are bit-identical (tests/raster checks it).
#include "raster/fragment.h"
#include "raster/setup.h"

namespace rvr::raster {

enum class Traversal { Full, BoundingBox, Scanline };

// Every sample of the screen is tested (the lecture's brute force).
void traverse_full(const SetupTriangle& t, const SampleGrid& grid, TeachingWriter& writer);
// Every sample of the bounding box, clipped to the screen ("modern" rasterization).
void traverse_bbox(const SetupTriangle& t, const SampleGrid& grid, TeachingWriter& writer);
// Edge walking: per scanline the exact span between the edges, filled incrementally.
void traverse_scanline(const SetupTriangle& t, const SampleGrid& grid, TeachingWriter& writer);
// The loop raster:full and raster:bbox share: every sample of the pixels [x_lo, x_hi] x
// [y_lo, y_hi] tested against the three edges. The two variants differ only in the rectangle.
inline void test_every_sample(const SetupTriangle& t, const SampleGrid& grid, int x_lo, int y_lo,
                              int x_hi, int y_hi, TeachingWriter& writer) {
  const EdgeEquations e = make_edges(t);
  uint64_t evaluated = 0;
  for (int y = y_lo; y <= y_hi; ++y) {
    for (int x = x_lo; x <= x_hi; ++x) {
      for (int s = 0; s < grid.spp; ++s) {
        // the sample's position in fixed point (pixel corner + pattern offset)
        const int64_t px = sample_x(grid, x, s), py = sample_y(grid, y, s);
        // one edge function per vertex: its weight, times twice the area, exactly
        const int64_t e0 = evaluate(e, 0, px, py);
        const int64_t e1 = evaluate(e, 1, px, py);
        const int64_t e2 = evaluate(e, 2, px, py);
        ++evaluated;
        writer.count_edges(grid_index(grid, x, y, s), 3);
        // a negative weight (after the top-left bias) => the sample is outside the triangle
        if (!covered(e, e0, e1, e2)) continue;
        // inside: interpolate, depth test, shade (raster/fragment.h)
        writer.fragment(grid_index(grid, x, y, s), e0, e1, e2);
      }
    }
  }
  writer.counters().edge_evaluations += 3 * evaluated;
}

inline void traverse(Traversal kind, const SetupTriangle& t, const SampleGrid& grid,
                     TeachingWriter& writer) {
  switch (kind) {
    case Traversal::Full: traverse_full(t, grid, writer); break;
    case Traversal::BoundingBox: traverse_bbox(t, grid, writer); break;
    case Traversal::Scanline: traverse_scanline(t, grid, writer); break;
  }
}

}  // namespace rvr::raster
