// SPDX-License-Identifier: Apache-2.0
#pragma once
// raster:tiled's shading policy for FragmentWriter (raster/fragment.h): passing fragments
// wait, up to kShadeLanes of them, of one triangle or several, and are shaded together by
// common/shading/shade_batch.h, built from the same steps as shade() and tested to give its bits.
// Waiting fragments are stored in the order they passed, so where a later one covers the
// same sample it is stored last, as it would be one at a time; and nothing reads colours
// before the flush (the depth test reads the z-buffer, which is written at once).
#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>

#include "common/shading/shade_batch.h"
#include "raster/batch.h"
#include "raster/fragment.h"

namespace rvr::raster::tiled {

// What a passing fragment stores at once, before its colour: its triangle id, and its depth
// where the depth test has not already written it (the z-buffer is the frame's depth). Its
// colour follows, white or shaded; every channel of a sample is written in the order the
// fragments passed, so the last one to pass is what each holds.
inline void store_visibility(const FrameTargets& targets, size_t sample, const Hit& hit) {
  targets.frame->triangle[sample] = hit.triangle;
  if (!targets.depth_test) targets.frame->depth[sample] = hit.depth;
}

// A shading policy's shade_run (FragmentWriter::fragment_run) one fragment at a time: shade()
// for each lane of the run that passed.
template <class Policy, int n>
void shade_each_passed(Policy& policy, size_t first, uint32_t id, const int32_t (&passed)[n],
                       const float (&b1)[n], const float (&b2)[n], const float (&depth)[n]) {
  for (int i = 0; i < n; ++i)
    if (passed[i]) policy.shade(first + size_t(i), {id, b1[i], b2[i], depth[i]});
}

class ShadeInBatches {
 public:
  explicit ShadeInBatches(const FrameTargets& targets)
      : targets_(targets), batch_shader_(*targets.shading) {}

  void begin(const SetupTriangle& t, const BatchView& batch) { triangle_.begin(t, batch); }

  void shade(size_t sample, const Hit& hit) {
    store_visibility(targets_, sample, hit);
    wait_for(sample, 1);
    if (const TriangleMesh* mesh = triangle_.batch().mesh) {
      // in memory: the batch fetches the attributes of all its lanes at once when it shades
      batch_shader_.add(*mesh, hit);
    } else {
      batch_shader_.add(triangle_.get(), hit);
    }
    if (batch_shader_.full()) flush();
  }

  // shade() for a run of n adjacent samples first, first + 1, ... of one triangle
  // (FragmentWriter::fragment_run), lane i where passed[i]. Where all passed and the mesh is
  // in memory, the ids are stored and the lanes join the batch as blocks.
  template <int n>
  void shade_run(size_t first, uint32_t id, const int32_t (&passed)[n], int count,
                 const float (&b1)[n], const float (&b2)[n], const float (&depth)[n]) {
    const TriangleMesh* mesh = triangle_.batch().mesh;
    if (count < n || !mesh) return shade_each_passed(*this, first, id, passed, b1, b2, depth);
    assert(targets_.depth_test);  // (fragment_run's condition: the z-buffer holds the depths)
    std::fill_n(&targets_.frame->triangle[first], n, id);  // store_visibility
    static_assert(n == kShadeRunLanes, "a run fills the lanes add_run copies");
    if (batch_shader_.size() > kShadeLanes - n) flush();  // a batch left partial by a leaf
    wait_for(first, n);
    batch_shader_.add_run(*mesh, id, b1, b2, depth, n);
    if (batch_shader_.full()) flush();
  }

  // Shades the fragments that wait, into their samples' colours.
  void flush() {
    if (batch_shader_.size() == 0) return;
    glm::vec3* image = targets_.frame->color.data();
    if (adjacent_)  // one run of samples: the colours are one array
      batch_shader_.shade(image + waiting_[0]);
    else
      batch_shader_.shade(image, waiting_);
  }

 private:
  // The next n lanes' samples: first, first + 1, ...
  void wait_for(size_t first, int n) {
    const int lane = batch_shader_.size();
    adjacent_ = lane == 0 || (adjacent_ && waiting_[lane - 1] + 1 == first);
    for (int i = 0; i < n; ++i) waiting_[lane + i] = first + size_t(i);
  }

  const FrameTargets& targets_;
  TriangleAttributes triangle_;
  ShadeBatch batch_shader_;
  size_t waiting_[kShadeLanes];  // the waiting fragments' samples
  bool adjacent_ = false;        // ... are adjacent, in the order they wait
};

using BatchedWriter = FragmentWriter<ShadeInBatches>;

// The benchmarks' decomposition of the frame (raster/tiled/frame_work.h): every passing
// fragment stored as ShadeInBatches stores it, but white, with no fetch and no shading...
class StoreWhite {
 public:
  explicit StoreWhite(const FrameTargets& targets) : targets_(targets) {}
  void begin(const SetupTriangle&, const BatchView&) {}
  void shade(size_t sample, const Hit& hit) {
    store_visibility(targets_, sample, hit);
    targets_.frame->color[sample] = glm::vec3(1.0f);
  }
  template <int n>
  void shade_run(size_t first, uint32_t id, const int32_t (&passed)[n], int count,
                 const float (&b1)[n], const float (&b2)[n], const float (&depth)[n]) {
    if (count < n) return shade_each_passed(*this, first, id, passed, b1, b2, depth);
    assert(targets_.depth_test);
    std::fill_n(&targets_.frame->triangle[first], n, id);  // as ShadeInBatches stores them
    std::fill_n(&targets_.frame->color[first], n, glm::vec3(1.0f));
  }
  void flush() {}

 private:
  const FrameTargets& targets_;
};
// ... or depth-tested and dropped: only the z-buffer (the frame's depth) is written.
class DropFragments {
 public:
  explicit DropFragments(const FrameTargets&) {}
  void begin(const SetupTriangle&, const BatchView&) {}
  void shade(size_t, const Hit&) {}
  template <int n>
  void shade_run(size_t, uint32_t, const int32_t (&)[n], int, const float (&)[n],
                 const float (&)[n], const float (&)[n]) {}
  void flush() {}
};
using StoreOnlyWriter = FragmentWriter<StoreWhite>;
using DepthOnlyWriter = FragmentWriter<DropFragments>;

}  // namespace rvr::raster::tiled
