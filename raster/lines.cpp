// SPDX-License-Identifier: Apache-2.0
#include "raster/lines.h"

namespace rvr::raster {

std::vector<glm::ivec2> line_pixels(LineAlgorithm algorithm, glm::ivec2 a, glm::ivec2 b) {
  std::vector<glm::ivec2> pixels;
  draw_line(algorithm, a, b, [&](int x, int y) { pixels.emplace_back(x, y); });
  return pixels;
}

}  // namespace rvr::raster
