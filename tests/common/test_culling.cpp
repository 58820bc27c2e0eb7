// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "common/render/culling.h"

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

// Three triangles in z = 0 seen from z = 2: 0 and 2 wound counter-clockwise (front), 1
// clockwise (back):
//
//    2   5   8
//    |\  |\  |\        0: (0, 1, 2)  front
//    | \ | \ | \       1: (3, 5, 4)  back
//    0--1 3--4 6--7     2: (6, 7, 8)  front
TEST(Culling, KeptTrianglesAreTheFrontFacesAndTheBackFacesAreCounted) {
  TriangleMesh mesh;
  for (float x0 : {0.0f, 2.0f, 4.0f})
    for (glm::vec2 p : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1)})
      mesh.positions.push_back(glm::vec3(x0 + p.x, p.y, 0.0f));
  mesh.indices = {{0, 1, 2}, {3, 5, 4}, {6, 7, 8}};
  const glm::vec3 eye(3, 0.5f, 2);

  Stats culled;
  EXPECT_EQ(kept_triangles(mesh, eye, true, culled), (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(culled.count(counter::kTrianglesIn), 3u);
  EXPECT_EQ(culled.count(counter::kTrianglesCulled), 1u);

  Stats all;
  EXPECT_EQ(kept_triangles(mesh, eye, false, all), (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(all.count(counter::kTrianglesIn), 3u);
  EXPECT_EQ(all.count(counter::kTrianglesCulled), 0u);
}

}  // namespace
}  // namespace rvr
