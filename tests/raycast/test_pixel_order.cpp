// SPDX-License-Identifier: Apache-2.0
// raycast:embree's shuffled pixel order: every pixel once, the same order every time, and no
// coherence left between one pixel and the next (what mode=shuffled is measured for).
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "raycast/embree/pixel_order.h"

namespace rvr::raycast {
namespace {

TEST(ShuffledPixelOrder, EveryPixelOnceInTheSameOrderEveryTime) {
  const int width = 83, height = 61;
  const std::vector<uint32_t> order = shuffled_pixel_order(width, height);
  ASSERT_EQ(order.size(), size_t(width * height));
  std::vector<int> seen(order.size(), 0);
  for (const uint32_t p : order) {
    ASSERT_LT(p, order.size());
    ++seen[p];
  }
  for (size_t p = 0; p < seen.size(); ++p) ASSERT_EQ(seen[p], 1) << "pixel " << p;
  EXPECT_EQ(shuffled_pixel_order(width, height), order);
  EXPECT_EQ(shuffled_pixel_order(1, 1), std::vector<uint32_t>{0});
}

TEST(ShuffledPixelOrder, NextPixelIsRarelyANeighbour) {
  const int width = 320, height = 240;
  const std::vector<uint32_t> order = shuffled_pixel_order(width, height);
  size_t near = 0, in_place = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    in_place += order[i] == i;
    if (i == 0) continue;
    const int ax = int(order[i - 1] % width), ay = int(order[i - 1] / width);
    const int bx = int(order[i] % width), by = int(order[i] / width);
    near += std::abs(ax - bx) <= 4 && std::abs(ay - by) <= 4;  // within one 4x4 packet's reach
  }
  // Random pairs fall within 4 pixels both ways about 81 / 76800 of the time: ~0.1%.
  EXPECT_LT(near, order.size() / 100);
  EXPECT_LT(in_place, size_t(20));
}

}  // namespace
}  // namespace rvr::raycast
