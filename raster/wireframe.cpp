// SPDX-License-Identifier: Apache-2.0
#include "raster/wireframe.h"

#include <algorithm>
#include <cmath>

#include "raster/lines.h"

namespace rvr::raster {

LineMask::LineMask(int width, int height, MemoryLedger& ledger)
    : width_(width), height_(height), mask_(size_t(width) * size_t(height), 0), ledger_(ledger) {
  ledger_.add(MemoryCategory::Framebuffers, int64_t(mask_.size()));
}
LineMask::~LineMask() { ledger_.release(MemoryCategory::Framebuffers, int64_t(mask_.size())); }

void LineMask::add_edges(const FrontEnd& front_end, LineAlgorithm algorithm,
                         const BatchView& batch) {
  for (size_t i = 0; i < batch.count; ++i) {
    glm::vec3 p[3];
    batch.positions(i, p);
    if (front_end.cull_backfaces && is_back_facing(p, front_end.eye)) continue;
    for (int k = 0; k < 3; ++k) add_segment(front_end, algorithm, p[k], p[(k + 1) % 3]);
  }
}

void LineMask::add_segment(const FrontEnd& f, LineAlgorithm algorithm, glm::vec3 world_a,
                           glm::vec3 world_b) {
  // Step 1: clip space, then the part of the segment between near and far (w in [near, far]).
  glm::vec4 a = f.clip_from_world * glm::vec4(world_a, 1.0f);
  glm::vec4 b = f.clip_from_world * glm::vec4(world_b, 1.0f);
  float t0 = 0.0f, t1 = 1.0f;
  auto clip = [&](float da, float db) {  // signed distances, >= 0 inside
    if (da < 0.0f && db < 0.0f) return false;
    if (da < 0.0f) t0 = std::max(t0, da / (da - db));
    if (db < 0.0f) t1 = std::min(t1, da / (da - db));
    return t0 <= t1;
  };
  if (!clip(a.w - f.planes.near, b.w - f.planes.near)) return;
  if (!clip(f.planes.far - a.w, f.planes.far - b.w)) return;
  const glm::vec4 ca = a + t0 * (b - a), cb = a + t1 * (b - a);
  // Step 2: project (w >= near > 0 now).
  glm::vec2 ra = f.camera->raster_from_ndc(glm::vec2(ca) / ca.w);
  glm::vec2 rb = f.camera->raster_from_ndc(glm::vec2(cb) / cb.w);
  // Step 3: Liang-Barsky against the screen, so the integer line stays short and on screen.
  const glm::vec2 d = rb - ra;
  float s0 = 0.0f, s1 = 1.0f;
  const float p[4] = {-d.x, d.x, -d.y, d.y};
  const float q[4] = {ra.x, float(width_) - ra.x, ra.y, float(height_) - ra.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0f) {
      if (q[i] < 0.0f) return;  // parallel to this side and outside it
      continue;
    }
    const float r = q[i] / p[i];
    if (p[i] < 0.0f)
      s0 = std::max(s0, r);
    else
      s1 = std::min(s1, r);
  }
  if (s0 > s1) return;
  const glm::vec2 ea = ra + s0 * d, eb = ra + s1 * d;
  // Step 4: the pixels holding the end points (pixel centres at +0.5), then the line.
  auto pixel = [&](glm::vec2 r) {
    return glm::ivec2(std::clamp(int(std::floor(r.x)), 0, width_ - 1),
                      std::clamp(int(std::floor(r.y)), 0, height_ - 1));
  };
  draw_line(algorithm, pixel(ea), pixel(eb), [&](int x, int y) {
    if (x >= 0 && y >= 0 && x < width_ && y < height_) mask_[size_t(y) * width_ + x] = 1;
  });
}

void LineMask::paint(Frame& frame, glm::vec3 color) const {
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      if (mask_[size_t(y) * width_ + x])
        for (int s = 0; s < frame.spp; ++s) frame.color[frame.index(x, y, s)] = color;
}

uint64_t LineMask::pixels_marked() const {
  return uint64_t(std::count(mask_.begin(), mask_.end(), uint8_t(1)));
}

}  // namespace rvr::raster
