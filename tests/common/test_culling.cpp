#include <gtest/gtest.h>

#include "common/culling.h"

namespace rvr {
namespace {

// The eye at z = 2 looks at a triangle in z = 0:
//   counter-clockwise as seen from the eye: front-facing; clockwise: back-facing.
TEST(Culling, WindingAsSeenFromTheEyeDecides) {
  const glm::vec3 eye(0, 0, 2), a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_FALSE(is_back_facing(a, b, c, eye));
  EXPECT_TRUE(is_back_facing(a, c, b, eye));
  EXPECT_TRUE(is_back_facing(a, b, c, glm::vec3(0, 0, -2)));  // seen from behind
}

TEST(Culling, EdgeOnAndDegenerateTrianglesAreBackFacing) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(is_back_facing(a, b, c, glm::vec3(5, 5, 0)));  // the eye in the triangle's plane
  EXPECT_TRUE(is_back_facing(a, b, b, glm::vec3(0, 0, 2)));  // zero area
}

TEST(Culling, IsAPropertyOfTheTriangleNotOfTheSample) {
  // Which vertex is p0 does not matter: every point of the triangle gives the same sign.
  const glm::vec3 eye(0.3f, -0.2f, 3.0f), a(0, 0, 0), b(2, 0, 0.5f), c(0, 2, -0.5f);
  EXPECT_EQ(is_back_facing(a, b, c, eye), is_back_facing(b, c, a, eye));
  EXPECT_EQ(is_back_facing(a, b, c, eye), is_back_facing(c, a, b, eye));
}

}  // namespace
}  // namespace rvr
