// SPDX-License-Identifier: Apache-2.0
#include "app/viz/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rvr::viz {

namespace {

// Entries 0, 32, 64, ..., 224 and 255 of the published table, in sRGB [0, 1].
struct ControlPoint {
  float t;
  glm::vec3 rgb;
};
constexpr std::array<ControlPoint, 9> kViridis = {{
    {0.0f / 255, {0.267004f, 0.004874f, 0.329415f}},
    {32.0f / 255, {0.278826f, 0.175490f, 0.483397f}},
    {64.0f / 255, {0.229739f, 0.322361f, 0.545706f}},
    {96.0f / 255, {0.172719f, 0.448791f, 0.557885f}},
    {128.0f / 255, {0.127568f, 0.566949f, 0.550556f}},
    {160.0f / 255, {0.157851f, 0.683765f, 0.501686f}},
    {192.0f / 255, {0.369214f, 0.788888f, 0.382914f}},
    {224.0f / 255, {0.678489f, 0.863742f, 0.189503f}},
    {255.0f / 255, {0.993248f, 0.906157f, 0.143936f}},
}};

}  // namespace

Rgb viridis(float t) {
  t = std::isnan(t) ? 0.0f : std::clamp(t, 0.0f, 1.0f);
  size_t i = 1;
  while (i + 1 < kViridis.size() && kViridis[i].t < t) ++i;
  const ControlPoint &a = kViridis[i - 1], &b = kViridis[i];
  const glm::vec3 c = glm::mix(a.rgb, b.rgb, (t - a.t) / (b.t - a.t));
  auto byte = [](float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {byte(c.x), byte(c.y), byte(c.z)};
}

}  // namespace rvr::viz
