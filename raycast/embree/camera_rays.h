// SPDX-License-Identifier: Apache-2.0
#pragma once
// Camera rays for raycast:embree's packets, by table: a direction is a column's term plus a
// row's, with no division per ray. The terms are Camera's own (common/view/camera.h), added as
// Camera::ray_through adds them, so the rays are bit-identical to ray_through's;
// tests/raycast/test_camera_rays.cpp checks that they stay so.
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "common/view/camera.h"
#include "common/view/samples.h"

namespace rvr::raycast {

// The camera's column and row terms for every sample position of a width x height image, one
// table per sample of the pattern: a packet's directions without a division. Columns and rows
// run on past the image by `margin` positions, for packet lanes beyond its edge.
class SampleDirections {
 public:
  SampleDirections(const Camera& camera, std::span<const glm::ivec2> pattern_sixteenths, int width,
                   int height, int margin)
      : columns_(size_t(width + margin)), rows_(size_t(height + margin)) {
    for (const glm::ivec2 offset : pattern_sixteenths) {
      for (size_t x = 0; x < columns_; ++x)
        column_.push_back(camera.column_term(sample_position(int(x), 0, offset).x));
      for (size_t y = 0; y < rows_; ++y)
        row_.push_back(camera.row_term(sample_position(0, int(y), offset).y));
    }
  }

  // Directions for the n lanes of a packet on sample s whose lane k lies at column
  // x0 + k % 4 and row y0 + k / 4 (a 4-wide block), into a packet's x, y, z arrays.
  void packet(int s, int x0, int y0, int n, float* dx, float* dy, float* dz) const {
    const glm::dvec3* column = &column_[size_t(s) * columns_ + size_t(x0)];
    const glm::dvec3* row = &row_[size_t(s) * rows_ + size_t(y0)];
    for (int k = 0; k < n; ++k) {
      const glm::dvec3 c = column[k & 3], r = row[k >> 2];
      dx[k] = float(c.x + r.x);
      dy[k] = float(c.y + r.y);
      dz[k] = float(c.z + r.z);
    }
  }

 private:
  size_t columns_, rows_;
  std::vector<glm::dvec3> column_, row_;  // [sample][column], [sample][row]
};

}  // namespace rvr::raycast
