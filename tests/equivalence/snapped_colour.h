#pragma once
// Colour on the samples where two renderers see the same triangle, judged per sample with the
// one excuse a rasterizer has against a pipeline that interpolates on the exact triangle:
// raster:tiled interpolates on its snapped triangle (raster/fragment.h), so a sliver's
// barycentrics move with its snapped vertices. A sample more than `limit` 8-bit sRGB steps
// apart is the reference's snapping when the other renderer is within `limit` of shade() of
// the exact hit there (tests/common/exact_hit.h) and the reference is farther from it: most
// such samples have the reference over `limit`, a few have both within it on opposite sides
// (the bunny's barycentric view at 128x96: 2/255 and 1/255, so 3/255 apart).
#include <cstdint>

#include "common/camera.h"
#include "common/frame.h"
#include "common/scene.h"
#include "common/shading.h"

namespace rvr::equivalence {

struct SnappedColour {
  uint64_t id_equal = 0;           // samples that see the same triangle in both frames
  int largest = 0;                 // the largest channel difference among them, 8-bit steps
  uint64_t reference_snapped = 0;  // over `limit`, the reference the one off the exact hit
  int largest_besides = 0;         // the largest difference on the other id-equal samples
};

SnappedColour snapped_colour(const Frame& reference, const Frame& other, const Scene& scene,
                             const Camera& camera, ShadingMode mode, int limit = 2);

}  // namespace rvr::equivalence
