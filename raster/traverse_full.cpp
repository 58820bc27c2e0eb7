// raster:full, the lecture's brute force: for each triangle, every sample of the screen.
// Quadratic in work (triangles x samples), and the reference the other variants must match.
#include "raster/traverse.h"

namespace rvr::raster {

void traverse_full(const SetupTriangle& t, const SampleGrid& grid, FragmentWriter& writer) {
  const EdgeEquations e = make_edges(t);
  uint64_t evaluated = 0;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      for (int s = 0; s < grid.spp; ++s) {
        // the sample's position in fixed point (pixel corner + pattern offset)
        const int64_t px = sample_x(grid, x, s), py = sample_y(grid, y, s);
        // its weights: one edge function per vertex, exact integers
        const int64_t e0 = evaluate(e, 0, px, py);
        const int64_t e1 = evaluate(e, 1, px, py);
        const int64_t e2 = evaluate(e, 2, px, py);
        ++evaluated;
        // a negative weight (after the top-left bias) => the sample is outside the triangle
        if (e0 + e.bias[0] < 0 || e1 + e.bias[1] < 0 || e2 + e.bias[2] < 0) continue;
        writer.fragment(grid_index(grid, x, y, s), e0, e1, e2);
      }
    }
  }
  writer.counters().edge_evaluations += 3 * evaluated;
}

}  // namespace rvr::raster
