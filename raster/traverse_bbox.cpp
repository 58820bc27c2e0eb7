// SPDX-License-Identifier: Apache-2.0
// raster:bbox: the edge-function rasterizer of Pineda ("A parallel algorithm for polygon
// rasterization", SIGGRAPH 1988) over the triangle's bounding box, clipped to the screen.
#include "raster/traverse.h"

namespace rvr::raster {

void traverse_bbox(const SetupTriangle& t, const SampleGrid& grid, TeachingWriter& writer) {
  // only the pixels of the bounding box (already clipped to the screen) can hold covered
  // samples: the box is all that this variant saves over raster:full
  test_every_sample(t, grid, t.x_lo, t.y_lo, t.x_hi, t.y_hi, writer);
}

}  // namespace rvr::raster
