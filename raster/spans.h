// SPDX-License-Identifier: Apache-2.0
#pragma once
// Scan-line rasterization, the loop of raster:scanline (Wylie, Romney, Evans & Erdahl, "Half-tone
// perspective drawings by computer", 1967; the lecture's edge walking). For each sample row,
// each edge's crossing is found exactly in integers, the span between the left-most and
// right-most crossing is filled, and the edge values step incrementally along the span.
// Incremental steps are integer additions, so they are exact: the values at every sample are
// those raster:bbox evaluates directly, and so are the images. (A float increment of the
// interpolated attributes would drift and break bit-identity with the other variants.)
#include <algorithm>
#include <cstdint>

#include "raster/fixed_point.h"
#include "raster/fragment.h"
#include "raster/setup.h"

namespace rvr::raster {

namespace detail {

// The pixel columns x of one sample row where edge i covers: a*256*x + k >= 0, with k the
// edge value at column 0 plus the bias. Narrows [lo, hi].
inline void narrow_span(int64_t step, int64_t k, int64_t& lo, int64_t& hi) {
  if (step > 0) {
    lo = std::max(lo, ceil_div(-k, step));  // inside to the right of the crossing
  } else if (step < 0) {
    hi = std::min(hi, floor_div(k, -step));  // inside to the left of the crossing
  } else if (k < 0) {
    hi = lo - 1;  // parallel to the row and outside: empty
  }
}

}  // namespace detail

// The rows [y_lo, y_hi] of a triangle with edges e, with spans cut to the columns
// [x_lo, x_hi]: raster:scanline gives the triangle's whole box, raster:tiled a small
// triangle's part of one tile. Writer: a FragmentWriter of either shading policy.
template <class Writer>
void scan_spans(const EdgeEquations& e, const SampleGrid& grid, int x_lo, int y_lo, int x_hi,
                int y_hi, Writer& writer) {
  uint64_t evaluated = 0;
  // one lattice per sample offset: each is an ordinary pixel grid shifted by the offset
  for (int s = 0; s < grid.spp; ++s) {
    for (int y = y_lo; y <= y_hi; ++y) {
      const int64_t py = sample_y(grid, y, s);
      const int64_t px0 = sample_x(grid, 0, s);  // the row's sample at column 0
      // edge walking: intersect the three half-planes with this row
      int64_t lo = x_lo, hi = x_hi;
      int64_t row[3], step[3];
      for (int i = 0; i < 3; ++i) {
        row[i] = evaluate(e, i, px0, py);   // edge value at column 0 (no bias)
        step[i] = e.a[i] * kSubpixelScale;  // its change per pixel to the right
        detail::narrow_span(step[i], row[i] + e.bias[i], lo, hi);
      }
      evaluated += 1;
      writer.count_edges(grid_index(grid, x_lo, y, s), 3);  // the row's setup, at its left end
      if (lo > hi) continue;                                // the row misses the triangle
      // the span: start at its left end, then one addition per edge per sample
      int64_t e0 = row[0] + step[0] * lo, e1 = row[1] + step[1] * lo, e2 = row[2] + step[2] * lo;
      if (writer.counts_edges())  // cost view only, kept out of the span's loop
        for (int64_t x = lo; x <= hi; ++x) writer.count_edges(grid_index(grid, int(x), y, s), 3);
      for (int64_t x = lo; x <= hi; ++x) {
        writer.fragment(grid_index(grid, int(x), y, s), e0, e1, e2);
        e0 += step[0];
        e1 += step[1];
        e2 += step[2];
        ++evaluated;
      }
    }
  }
  writer.counters().edge_evaluations += 3 * evaluated;
}

}  // namespace rvr::raster
