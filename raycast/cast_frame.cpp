// SPDX-License-Identifier: Apache-2.0
#include "raycast/cast_frame.h"

namespace rvr::raycast {

void add_counters(Stats& stats, std::span<const RayCounters> workers, uint64_t samples,
                  bool with_cells) {
  RayCounters sum;
  for (const RayCounters& c : workers) {
    sum.rays += c.rays;
    sum.shadow_rays += c.shadow_rays;
    sum.tests += c.tests;
    sum.cells += c.cells;
    sum.shaded += c.shaded;
  }
  stats.add(counter::kSamples, samples);
  stats.add(counter::kRays, sum.rays);
  stats.add(counter::kShadowRays, sum.shadow_rays);
  stats.add(counter::kRayTriangleTests, sum.tests);
  stats.add(counter::kShadedSamples, sum.shaded);
  if (with_cells) stats.add(counter::kGridCellsVisited, sum.cells);
}

}  // namespace rvr::raycast
