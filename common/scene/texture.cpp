// SPDX-License-Identifier: Apache-2.0
#include "common/scene/texture.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <memory>

#include "common/image/image_file.h"
#include "common/util/error.h"

namespace rvr {

Texture load_texture(const std::string& path) {
  const Image image = read_image(path);
  Texture t;
  t.path = path;
  t.width = image.width;
  t.height = image.height;
  t.texels = image.pixels;
  return t;
}

glm::vec3 sample_bilinear(const Texture& tex, glm::vec2 uv) {
  if (tex.width == 0 || tex.height == 0) return glm::vec3(1.0f);
  // Texel centres at half-integers; v flips because OBJ's v = 0 is the image's bottom row.
  const float x = (uv.x - std::floor(uv.x)) * float(tex.width) - 0.5f;
  const float y = (1.0f - (uv.y - std::floor(uv.y))) * float(tex.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float ax = x - fx, ay = y - fy;
  auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
  const int x0 = wrap(int(fx), tex.width), x1 = wrap(int(fx) + 1, tex.width);
  const int y0 = wrap(int(fy), tex.height), y1 = wrap(int(fy) + 1, tex.height);
  auto at = [&](int xx, int yy) { return tex.texels[size_t(yy) * tex.width + xx]; };
  return (1.0f - ay) * ((1.0f - ax) * at(x0, y0) + ax * at(x1, y0)) +
         ay * ((1.0f - ax) * at(x0, y1) + ax * at(x1, y1));
}

}  // namespace rvr
