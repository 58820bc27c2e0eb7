// SPDX-License-Identifier: Apache-2.0
#pragma once
// The check that a renderer's memory estimate leaves out no buffer beside the frame: after a
// render, its framebuffer estimate is at least the frame's bytes() and what the render booked
// in the ledger's categories that estimate covers (Framebuffers; GL's resolve targets go under
// Scratch).
#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/scene/scene.h"

namespace rvr::testing {

inline void expect_framebuffers_estimated(const Renderer& renderer, const Scene& scene,
                                          const RenderSettings& settings,
                                          std::initializer_list<MemoryCategory> booked_under = {
                                              MemoryCategory::Framebuffers}) {
  Stats stats;
  const Frame frame = renderer.render(scene, settings, stats);
  const uint64_t estimate =
      renderer.estimate_memory(loaded_scene(scene), settings).framebuffer_bytes;
  int64_t booked = 0;
  for (const MemoryCategory category : booked_under) booked += stats.memory.peak(category);
  EXPECT_GE(estimate, uint64_t(frame.bytes()));
  EXPECT_GE(estimate, uint64_t(booked));
}

}  // namespace rvr::testing
