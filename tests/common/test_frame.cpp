// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "common/frame/frame.h"
#include "common/render/stats.h"
#include "tests/common/expect_error.h"

namespace rvr {
namespace {

using testing::expect_input_error;

TEST(Frame, AllocatesPerSampleBuffersAndBooksThem) {
  MemoryLedger ledger;
  const Frame f = Frame::allocate(8, 4, 4, glm::vec3(0.5f), true, &ledger);
  EXPECT_EQ(f.sample_count(), 8u * 4 * 4);
  EXPECT_EQ(f.index(1, 2, 3), (2u * 8 + 1) * 4 + 3);
  EXPECT_EQ(f.color[5], glm::vec3(0.5f));
  EXPECT_EQ(f.triangle[5], kNoTriangle);
  EXPECT_TRUE(std::isinf(f.depth[5]));
  EXPECT_EQ(f.cost.size(), f.sample_count());
  EXPECT_EQ(ledger.current(MemoryCategory::Framebuffers),
            int64_t(f.sample_count() * (12 + 4 + 4 + 4)));
}

TEST(Frame, ResolveIsTheMeanOfEachPixelsSamples) {
  Frame f = Frame::allocate(2, 1, 4, glm::vec3(0.0f), false, nullptr);
  for (int s = 0; s < 4; ++s) f.color[f.index(1, 0, s)] = glm::vec3(float(s));
  const auto pixels = f.resolve();
  EXPECT_EQ(pixels[0], glm::vec3(0.0f));
  EXPECT_EQ(pixels[1], glm::vec3(1.5f));
}

TEST(Frame, AbsurdSizesAreRefusedBeforeAnyAllocation) {
  MemoryLedger ledger;
  expect_input_error([&] { Frame::allocate(100000, 100000, 1, glm::vec3(0), false, &ledger); },
                     {"100000x100000"});
  EXPECT_EQ(ledger.peak_total(), 0);  // nothing was booked, so nothing was allocated
  expect_input_error([] { check_frame_size(0, 10, 1); }, {"0x10"});
  expect_input_error([] { check_frame_size(10, -1, 1); }, {"10x-1"});
  expect_input_error([] { check_frame_size(10, 10, 3); }, {"samples per pixel", "3"});
  // Each side fits, but the sample count does not.
  expect_input_error([] { check_frame_size(16384, 16384, 16); }, {"samples"});
  EXPECT_NO_THROW(check_frame_size(1920, 1080, 16));
}

}  // namespace
}  // namespace rvr
