// raster:bbox: the edge-function rasterizer of Pineda ("A parallel algorithm for polygon
// rasterization", SIGGRAPH 1988) over the triangle's bounding box, clipped to the screen.
#include "raster/traverse.h"

namespace rvr::raster {

void traverse_bbox(const SetupTriangle& t, const SampleGrid& grid, FragmentWriter& writer) {
  const EdgeEquations e = make_edges(t);
  uint64_t evaluated = 0;
  // only the pixels of the bounding box (already clipped to the screen) can hold covered
  // samples: the box is what this variant saves over raster:full
  for (int y = t.y_lo; y <= t.y_hi; ++y) {
    for (int x = t.x_lo; x <= t.x_hi; ++x) {
      for (int s = 0; s < grid.spp; ++s) {
        // the sample's position in fixed point (pixel corner + pattern offset)
        const int64_t px = sample_x(grid, x, s), py = sample_y(grid, y, s);
        // one edge function per vertex: its weight, times twice the area, exactly
        const int64_t e0 = evaluate(e, 0, px, py);
        const int64_t e1 = evaluate(e, 1, px, py);
        const int64_t e2 = evaluate(e, 2, px, py);
        ++evaluated;
        // a negative weight (after the top-left bias) => the sample is outside the triangle
        if (e0 + e.bias[0] < 0 || e1 + e.bias[1] < 0 || e2 + e.bias[2] < 0) continue;
        // inside: interpolate, depth test, shade (raster/fragment.h)
        writer.fragment(grid_index(grid, x, y, s), e0, e1, e2);
      }
    }
  }
  writer.counters().edge_evaluations += 3 * evaluated;
}

}  // namespace rvr::raster
