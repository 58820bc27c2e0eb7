// SPDX-License-Identifier: Apache-2.0
#include "common/frame/frame.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <string>

#include "common/util/error.h"
#include "common/util/memory_ledger.h"
#include "common/util/tsan_handoff.h"
#include "common/view/samples.h"

namespace rvr {

void check_frame_size(int width, int height, int spp) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw_input_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is out of range: each side must be 1 to " + std::to_string(kMaxImageSide));
  if (!is_supported_spp(spp))
    throw_input_error("samples per pixel must be 1, 4 or 16, got " + std::to_string(spp));
  const uint64_t samples = uint64_t(width) * uint64_t(height) * uint64_t(spp);
  if (samples > kMaxSamples)
    throw_input_error("image " + std::to_string(width) + "x" + std::to_string(height) + " at " +
                      std::to_string(spp) + " spp needs " + std::to_string(samples) +
                      " samples, more than the limit of " + std::to_string(kMaxSamples));
}

Frame Frame::allocate(int width, int height, int spp, glm::vec3 background, bool with_cost,
                      MemoryLedger* ledger) {
  Frame f;
  f.reset(width, height, spp, background, with_cost, ledger);
  return f;
}

void Frame::resize_for_overwrite(int width_, int height_, int spp_, bool with_cost,
                                 MemoryLedger* ledger) {
  check_frame_size(width_, height_, spp_);
  width = width_;
  height = height_;
  spp = spp_;
  const size_t n = size_t(width) * height * spp;
  color.resize(n);  // new elements untouched so far (UninitializedAllocator)
  depth.resize(n);
  triangle.resize(n);
  cost.resize(with_cost ? n : 0);
  if (ledger) ledger->add(MemoryCategory::Framebuffers, int64_t(bytes()));
}

void Frame::reset(int width_, int height_, int spp_, glm::vec3 background, bool with_cost,
                  MemoryLedger* ledger) {
  resize_for_overwrite(width_, height_, spp_, with_cost, ledger);
  clear_all(background);
}

void Frame::clear_all(glm::vec3 background) {
  tsan_fork();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, clear_slice_count()),
                    tsan_task([&](const tbb::blocked_range<size_t>& r) {
                      for (size_t slice = r.begin(); slice != r.end(); ++slice)
                        clear_slice(slice, background);
                    }));
  tsan_join();
}

void Frame::clear_slice(size_t slice, glm::vec3 background) {
  const size_t first = slice * kClearSliceSamples;
  clear(first, std::min(sample_count(), first + kClearSliceSamples), background);
}

void Frame::clear(size_t first, size_t last, glm::vec3 background) {
  const auto b = std::ptrdiff_t(first), e = std::ptrdiff_t(last);
  std::fill(color.begin() + b, color.begin() + e, background);
  std::fill(depth.begin() + b, depth.begin() + e, std::numeric_limits<float>::infinity());
  std::fill(triangle.begin() + b, triangle.begin() + e, kNoTriangle);
  if (!cost.empty()) std::fill(cost.begin() + b, cost.begin() + e, 0u);
}

size_t Frame::bytes() const {
  return color.size() * sizeof(glm::vec3) + depth.size() * sizeof(float) +
         triangle.size() * sizeof(uint32_t) + cost.size() * sizeof(uint32_t);
}

void Frame::resolve_row(int y, glm::vec3* out) const {
  const float weight = 1.0f / float(spp);
  const size_t first = size_t(y) * width;
  for (int x = 0; x < width; ++x) {
    const size_t p = first + size_t(x);
    glm::vec3 sum(0.0f);
    for (int s = 0; s < spp; ++s) sum += color[p * spp + s];
    out[x] = sum * weight;
  }
}

std::vector<glm::vec3> Frame::resolve() const {
  std::vector<glm::vec3> pixels(size_t(width) * height);
  for (int y = 0; y < height; ++y) resolve_row(y, pixels.data() + size_t(y) * width);
  return pixels;
}

}  // namespace rvr
