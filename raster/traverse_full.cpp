// SPDX-License-Identifier: Apache-2.0
// raster:full, the lecture's brute force: for each triangle, every sample of the screen.
// Quadratic in work (triangles x samples), and the reference the other variants must match.
#include "raster/traverse.h"

namespace rvr::raster {

void traverse_full(const SetupTriangle& t, const SampleGrid& grid, TeachingWriter& writer) {
  // every pixel of the screen, whatever the triangle's size
  test_every_sample(t, grid, 0, 0, grid.width - 1, grid.height - 1, writer);
}

}  // namespace rvr::raster
