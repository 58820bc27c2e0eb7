// SPDX-License-Identifier: Apache-2.0
#pragma once
// --wireframe: the triangles' edges drawn over the image with a chosen line algorithm.
// Edges are clipped to near and far in clip space (like the triangles), projected with the
// same camera, clipped to the screen, and rasterized between pixel centres into a per-pixel
// mask; the mask is painted over the resolved colour at the end, so streamed triangles can
// add their edges as they pass and the mesh is never needed twice.
#include <cstdint>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "raster/batch.h"
#include "raster/setup.h"

namespace rvr::raster {

class LineMask {
 public:
  LineMask(int width, int height, MemoryLedger& ledger);
  ~LineMask();
  LineMask(const LineMask&) = delete;
  LineMask& operator=(const LineMask&) = delete;

  // Adds the edges of the batch's triangles (culled ones left out, as in the fill).
  void add_edges(const FrontEnd& front_end, LineAlgorithm algorithm, const BatchView& batch);
  // Draws one world-space segment.
  void add_segment(const FrontEnd& front_end, LineAlgorithm algorithm, glm::vec3 a, glm::vec3 b);
  // Paints every sample of the marked pixels with `color` (ids and depths stay).
  void paint(Frame& frame, glm::vec3 color) const;
  uint64_t pixels_marked() const;

 private:
  int width_, height_;
  std::vector<uint8_t> mask_;
  MemoryLedger& ledger_;
};

inline constexpr glm::vec3 kWireframeColor{1.0f, 0.85f, 0.25f};

}  // namespace rvr::raster
