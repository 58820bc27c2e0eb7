// SPDX-License-Identifier: Apache-2.0
#include "app/commands/render_repeated.h"

#include <algorithm>

namespace rvr {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

RenderResult render_repeated(const Renderer& renderer, const Scene& scene,
                             const RenderSettings& settings, int repeat, int warmup,
                             double load_seconds, RenderProgressDisplay* progress) {
  return render_repeated(
      repeat, warmup, load_seconds, int64_t(scene.mesh.bytes()),
      [&](Stats& stats, Frame& frame) { renderer.render_into(scene, settings, stats, frame); },
      progress);
}

}  // namespace rvr
