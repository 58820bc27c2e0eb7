// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a render produces: per SAMPLE colour, depth and triangle id (spp samples per pixel,
// stored pixel-major: index = (y * width + x) * spp + s), resolved to pixels on output.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "common/image/image_file.h"
#include "common/shading/hit.h"

namespace rvr {

class MemoryLedger;

// std::allocator, except that
//  - resize() leaves elements default-initialised (for these trivial types: untouched), so
//    that a frame's pages are first touched by a parallel fill instead of a serial one; the
//    values are then set explicitly, and nothing reads them before;
//  - storage is aligned to a cache line (kFrameAlignment), so that rows of a frame whose width
//    is a multiple of 16 start on a line, where a renderer can write them with non-temporal
//    stores (common/util/streaming_copy.h).
inline constexpr size_t kFrameAlignment = 64;
template <class T>
struct UninitializedAllocator {  // complete in itself: nothing unaligned to inherit
  using value_type = T;
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kFrameAlignment)));
  }
  void deallocate(T* p, size_t n) noexcept {
    ::operator delete(p, n * sizeof(T), std::align_val_t(kFrameAlignment));
  }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const UninitializedAllocator<U>&) const noexcept {
    return true;  // stateless: any one frees what another allocated
  }
};
template <class T>
using FrameBuffer = std::vector<T, UninitializedAllocator<T>>;

// Largest sample count accepted (and kMaxImageSide a side); checked before any allocation.
inline constexpr uint64_t kMaxSamples = uint64_t(1) << 28;

// Throws InputError unless 1 <= width, height <= kMaxImageSide, spp is a supported count and
// width * height * spp <= kMaxSamples.
void check_frame_size(int width, int height, int spp);

struct Frame {
  int width = 0, height = 0, spp = 1;
  FrameBuffer<glm::vec3> color;    // linear RGB
  FrameBuffer<float> depth;        // view depth; +inf where nothing was hit
  FrameBuffer<uint32_t> triangle;  // triangle id; kNoTriangle where nothing was hit
  FrameBuffer<uint32_t> cost;      // per-sample work (tests, fragments); empty unless asked for

  // Checks the size, allocates, fills with background / +inf / kNoTriangle, and books the
  // bytes under Framebuffers when a ledger is given.
  static Frame allocate(int width, int height, int spp, glm::vec3 background, bool with_cost,
                        MemoryLedger* ledger);
  // The same for this frame, reusing its buffers' memory where it is large enough: a renderer
  // that draws frame after frame into one Frame pays for its pages once, not per frame. The
  // ledger gets the bytes in use (a frame reused at a smaller size keeps its larger pages).
  void reset(int width, int height, int spp, glm::vec3 background, bool with_cost,
             MemoryLedger* ledger);
  // reset() without the fill, for a renderer that writes every sample itself; what the
  // buffers hold until then is unspecified.
  void resize_for_overwrite(int width, int height, int spp, bool with_cost, MemoryLedger* ledger);
  // Samples [first, last) as nothing drawn: background, +inf, kNoTriangle, cost 0.
  void clear(size_t first, size_t last, glm::vec3 background);
  // Every sample so, in parallel (for a new frame, the first touch of its pages, on every core).
  void clear_all(glm::vec3 background);
  // The same in slices of kClearSliceSamples, for a renderer that clears beside other work:
  // slices 0 .. clear_slice_count() - 1, in any order, on any threads.
  static constexpr size_t kClearSliceSamples = size_t(1) << 16;
  size_t clear_slice_count() const {
    return (sample_count() + kClearSliceSamples - 1) / kClearSliceSamples;
  }
  void clear_slice(size_t slice, glm::vec3 background);

  size_t sample_count() const { return color.size(); }
  size_t index(int x, int y, int s = 0) const { return (size_t(y) * width + x) * spp + s; }
  size_t bytes() const;

  void store(size_t sample, const Hit& hit, glm::vec3 rgb) {
    color[sample] = rgb;
    depth[sample] = hit.depth;
    triangle[sample] = hit.triangle;
  }

  // Box filter: the mean of each pixel's samples, width * height values, row 0 at the top.
  std::vector<glm::vec3> resolve() const;
  // The same for row y alone: width values into out.
  void resolve_row(int y, glm::vec3* out) const;
};

}  // namespace rvr
