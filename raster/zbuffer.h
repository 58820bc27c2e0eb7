// SPDX-License-Identifier: Apache-2.0
#pragma once
// The z-buffer and the one depth rule every raster variant uses.
//
// It stores the view depth (the Hit's depth, = clip w) of the nearest fragment per sample,
// +inf where nothing was drawn: exactly what the Frame's depth channel holds, so the z-buffer
// IS that channel (no second buffer, no second clear; the ledger's Framebuffers say so). The tie
// rule: a fragment passes only when it is STRICTLY nearer (depth < stored), so between two
// fragments at exactly the same depth the one drawn first (lower position in submission order)
// keeps the sample. Every variant submits in triangle-id order (the tiled one keeps that order
// inside each tile), so ties go alike.
#include <cstddef>
#include <cstdint>

namespace rvr::raster {

class ZBuffer {
 public:
  explicit ZBuffer(float* depth) : depth_(depth) {}

  // The depth test: nearer wins, ties keep what is there. Writes on a pass.
  bool test_and_set(size_t sample, float depth) {
    if (!(depth < depth_[sample])) return false;
    depth_[sample] = depth;
    return true;
  }
  // The same for the n adjacent samples first, first + 1, ...: passed[i] = -1 where
  // depth[i] passes at first + i, else 0 (a loop the compiler turns into vector compares and
  // blends). Returns how many passed.
  template <int n>
  int test_and_set_run(size_t first, const float (&depth)[n], int32_t (&passed)[n]) {
    float* stored = depth_ + first;
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const bool nearer = depth[i] < stored[i];
      stored[i] = nearer ? depth[i] : stored[i];
      passed[i] = nearer ? -1 : 0;
      count += nearer;
    }
    return count;
  }

 private:
  float* depth_;  // Frame::depth, +inf before the first triangle (RenderTargets clears it)
};

}  // namespace rvr::raster
