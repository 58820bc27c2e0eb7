// SPDX-License-Identifier: Apache-2.0
// raster:scanline: scan-line rasterization (Wylie, Romney, Evans & Erdahl, "Half-tone
// perspective drawings by computer", 1967; the lecture's edge walking). For each sample row,
// each edge's crossing is found exactly in integers, the span between the left-most and
// right-most crossing is filled, and the edge values step incrementally along the span.
// Incremental steps are integer additions, so they are exact: the values at every sample are
// those raster:bbox evaluates directly, and so are the images. (A float increment of the
// interpolated attributes would drift and break bit-identity with the other variants.)
#include "raster/spans.h"
#include "raster/traverse.h"

namespace rvr::raster {

void traverse_scanline(const SetupTriangle& t, const SampleGrid& grid, TeachingWriter& writer) {
  scan_spans(make_edges(t), grid, t.x_lo, t.y_lo, t.x_hi, t.y_hi, writer);
}

}  // namespace rvr::raster
