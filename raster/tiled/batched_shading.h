#pragma once
// raster:tiled's shading policy for FragmentWriter (raster/fragment.h): passing fragments
// wait, up to kShadeLanes of them, of one triangle or several, and are shaded together by
// common/shade_batch.h, built from the same steps as shade() and tested to give its bits.
// Waiting fragments are stored in the order they passed, so where a later one covers the
// same sample it is stored last, as it would be one at a time; and nothing reads colours
// before the flush (the depth test reads the z-buffer, which is written at once).
#include <cstddef>

#include "common/shade_batch.h"
#include "raster/batch.h"
#include "raster/fragment.h"

namespace rvr::raster::tiled {

class ShadeInBatches {
 public:
  explicit ShadeInBatches(const FrameTargets& targets)
      : targets_(targets), batch_shader_(*targets.shading) {}

  void begin(const SetupTriangle& t, const BatchView& batch) { triangle_.begin(t, batch); }

  void shade(size_t sample, const Hit& hit) {
    waiting_[batch_shader_.size()] = {sample, hit};
    if (const TriangleMesh* mesh = triangle_.batch().mesh) {
      // in memory: the batch fetches the attributes of all its lanes at once when it shades
      batch_shader_.add(*mesh, hit);
    } else {
      batch_shader_.add(triangle_.get(), hit);
    }
    if (batch_shader_.full()) flush();
  }

  // Shades and stores the fragments that wait.
  void flush() {
    if (batch_shader_.size() == 0) return;
    const int n = batch_shader_.size();
    glm::vec3 colors[kShadeLanes];
    batch_shader_.shade(colors);
    for (int k = 0; k < n; ++k)
      targets_.frame->store(waiting_[k].sample, waiting_[k].hit, colors[k]);
  }

 private:
  const FrameTargets& targets_;
  TriangleAttributes triangle_;
  ShadeBatch batch_shader_;
  struct Waiting {
    size_t sample;
    Hit hit;
  };
  Waiting waiting_[kShadeLanes];
};

using BatchedWriter = FragmentWriter<ShadeInBatches>;

// The benchmarks' decomposition of the frame (raster/tiled/frame_work.h): every passing
// fragment stored as ShadeInBatches stores it, but white, with no fetch and no shading...
class StoreWhite {
 public:
  explicit StoreWhite(const FrameTargets& targets) : targets_(targets) {}
  void begin(const SetupTriangle&, const BatchView&) {}
  void shade(size_t sample, const Hit& hit) { targets_.frame->store(sample, hit, glm::vec3(1.0f)); }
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
  void flush() {}
};
using StoreOnlyWriter = FragmentWriter<StoreWhite>;
using DepthOnlyWriter = FragmentWriter<DropFragments>;

}  // namespace rvr::raster::tiled
