#pragma once
// The z-buffer and the one depth rule every raster variant uses.
//
// It stores the view depth (the Hit's depth, = clip w) of the nearest fragment per sample,
// +inf where nothing was drawn. The tie rule: a fragment passes only when it is STRICTLY
// nearer (depth < stored), so between two fragments at exactly the same depth the one drawn
// first (lower position in submission order) keeps the sample. Every variant submits in
// triangle-id order (the tiled one keeps that order inside each tile), so ties go alike.
#include <cstddef>
#include <limits>
#include <vector>

#include "common/stats.h"

namespace rvr::raster {

class ZBuffer {
 public:
  ZBuffer(size_t samples, MemoryLedger& ledger)
      : depth_(samples, std::numeric_limits<float>::infinity()), ledger_(ledger) {
    ledger_.add(MemoryCategory::Framebuffers, int64_t(bytes()));
  }
  ~ZBuffer() { ledger_.release(MemoryCategory::Framebuffers, int64_t(bytes())); }
  ZBuffer(const ZBuffer&) = delete;
  ZBuffer& operator=(const ZBuffer&) = delete;

  // The depth test: nearer wins, ties keep what is there. Writes on a pass.
  bool test_and_set(size_t sample, float depth) {
    if (!(depth < depth_[sample])) return false;
    depth_[sample] = depth;
    return true;
  }
  float* data() { return depth_.data(); }
  size_t bytes() const { return depth_.size() * sizeof(float); }

 private:
  std::vector<float> depth_;
  MemoryLedger& ledger_;
};

}  // namespace rvr::raster
