// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <set>

#include "common/view/samples.h"

namespace rvr {
namespace {

TEST(SamplePattern, OneSampleIsThePixelCentre) {
  const auto p = sample_pattern_sixteenths(1);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(sample_position(3, 7, p[0]), glm::vec2(3.5f, 7.5f));
}

TEST(SamplePattern, EachCountHasThatManyDistinctSamplesInsideThePixel) {
  for (int spp : {1, 4, 16}) {
    ASSERT_TRUE(is_supported_spp(spp));
    const auto p = sample_pattern_sixteenths(spp);
    ASSERT_EQ(int(p.size()), spp);
    std::set<std::pair<int, int>> seen, columns, rows;
    glm::vec2 mean(0.0f);
    for (glm::ivec2 o : p) {
      EXPECT_GE(o.x, 0);
      EXPECT_LT(o.x, 16);
      EXPECT_GE(o.y, 0);
      EXPECT_LT(o.y, 16);
      seen.insert({o.x, o.y});
      mean += glm::vec2(o) / float(spp);
    }
    EXPECT_EQ(int(seen.size()), spp);
    // Well spread: the centroid lies within 1/16 pixel of the pixel centre.
    EXPECT_NEAR(mean.x, 8.0f, 1.0f) << spp;
    EXPECT_NEAR(mean.y, 8.0f, 1.0f) << spp;
  }
}

TEST(SamplePattern, FourAndSixteenAreRooksPatterns) {
  // No two samples share a row or a column: each sees a distinct horizontal/vertical edge.
  for (int spp : {4, 16}) {
    std::set<int> xs, ys;
    for (glm::ivec2 o : sample_pattern_sixteenths(spp)) {
      xs.insert(o.x);
      ys.insert(o.y);
    }
    EXPECT_EQ(int(xs.size()), spp);
    EXPECT_EQ(int(ys.size()), spp);
  }
}

TEST(SamplePattern, OtherCountsAreNotSupported) {
  for (int spp : {0, 2, 3, 8, 32, -1}) EXPECT_FALSE(is_supported_spp(spp));
}

}  // namespace
}  // namespace rvr
