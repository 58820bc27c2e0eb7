// The watertight ray/triangle test on its own (raycast/watertight.h).
#include <random>

#include <gtest/gtest.h>

#include "raycast/watertight.h"

namespace rvr::raycast {
namespace {

TEST(Watertight, HitsInsideWithBarycentricsOfVertices1And2) {
  // A triangle in the plane z = -2, seen from the origin down -z.
  const glm::vec3 p0(-1, -1, -2), p1(1, -1, -2), p2(0, 1, -2);
  const WatertightRay ray = prepare_watertight_ray(glm::vec3(0), glm::vec3(0, 0, -1));
  TriangleHit h;
  ASSERT_TRUE(intersect_watertight(ray, p0, p1, p2, 0.1f, 100.0f, h));
  EXPECT_FLOAT_EQ(h.t, 2.0f);
  // The hit point is (1 - b1 - b2) p0 + b1 p1 + b2 p2 (Embree's u, v convention).
  const glm::vec3 q = (1 - h.b1 - h.b2) * p0 + h.b1 * p1 + h.b2 * p2;
  EXPECT_NEAR(q.x, 0.0f, 1e-6f);
  EXPECT_NEAR(q.y, 0.0f, 1e-6f);
  EXPECT_NEAR(h.b2, 0.5f, 1e-6f);
}

TEST(Watertight, MissesOutsideAndOutsideTheRange) {
  const glm::vec3 p0(-1, -1, -2), p1(1, -1, -2), p2(0, 1, -2);
  TriangleHit h;
  EXPECT_FALSE(intersect_watertight(prepare_watertight_ray(glm::vec3(0), glm::vec3(2, 0, -1)), p0,
                                    p1, p2, 0.1f, 100.0f, h));
  const WatertightRay ray = prepare_watertight_ray(glm::vec3(0), glm::vec3(0, 0, -1));
  EXPECT_FALSE(intersect_watertight(ray, p0, p1, p2, 2.5f, 100.0f, h));  // before t_near
  EXPECT_FALSE(intersect_watertight(ray, p0, p1, p2, 0.1f, 1.5f, h));    // beyond t_far
  EXPECT_TRUE(intersect_watertight(ray, p0, p1, p2, 2.0f, 2.0f, h));     // range is closed
}

TEST(Watertight, BothWindingsHit) {
  const glm::vec3 p0(-1, -1, -2), p1(1, -1, -2), p2(0, 1, -2);
  const WatertightRay ray = prepare_watertight_ray(glm::vec3(0), glm::vec3(0.1f, 0.1f, -1));
  TriangleHit a, b;
  ASSERT_TRUE(intersect_watertight(ray, p0, p1, p2, 0.1f, 100.0f, a));
  ASSERT_TRUE(intersect_watertight(ray, p0, p2, p1, 0.1f, 100.0f, b));
  EXPECT_EQ(a.t, b.t);
}

TEST(Watertight, DegenerateTriangleNeverHits) {
  const WatertightRay ray = prepare_watertight_ray(glm::vec3(0), glm::vec3(0, 0, -1));
  TriangleHit h;
  EXPECT_FALSE(intersect_watertight(ray, glm::vec3(-1, 0, -2), glm::vec3(1, 0, -2),
                                    glm::vec3(0, 0, -2), 0.0f, 100.0f, h));  // a line through the ray
  EXPECT_FALSE(intersect_watertight(ray, glm::vec3(0, 0, -2), glm::vec3(0, 0, -2),
                                    glm::vec3(0, 0, -2), 0.0f, 100.0f, h));  // a point on it
}

// Two triangles sharing the diagonal of a quad:
//
//   p3 ---- p2
//    | \  B |
//    |  \   |        rays aimed exactly at points of the shared edge p0-p2 must hit
//    | A \  |        A or B (or both): never fall through the crack.
//   p0 ---- p1
TEST(Watertight, SharedEdgeHasNoCracks) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u01(0.05f, 0.95f), coord(-10.0f, 10.0f);
  int holes = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const glm::vec3 p0(coord(rng), coord(rng), -20.0f + coord(rng));
    const glm::vec3 p2(coord(rng), coord(rng), -20.0f + coord(rng));
    const glm::vec3 p1 = p0 + glm::vec3(coord(rng), coord(rng), coord(rng));
    const glm::vec3 p3 = p2 + glm::vec3(coord(rng), coord(rng), coord(rng));
    const glm::vec3 origin(coord(rng), coord(rng), 20.0f);
    const glm::vec3 target = glm::mix(p0, p2, u01(rng));
    const WatertightRay ray = prepare_watertight_ray(origin, target - origin);
    TriangleHit h;
    const bool a = intersect_watertight(ray, p0, p1, p2, 0.0f, 1e30f, h);
    const bool b = intersect_watertight(ray, p0, p2, p3, 0.0f, 1e30f, h);
    // Only meaningful when p1 and p3 lie on opposite sides of the edge as seen from the ray
    // (then the two triangles together cover the edge's neighbourhood).
    const glm::vec3 d = target - origin;
    const bool opposite = glm::dot(glm::cross(d, p2 - p0), p1 - p0) *
                              glm::dot(glm::cross(d, p2 - p0), p3 - p0) < 0.0f;
    if (opposite && !a && !b) ++holes;
  }
  EXPECT_EQ(holes, 0);
}

TEST(Watertight, CloserPrefersNearerThenLowerId) {
  EXPECT_TRUE(closer(1.0f, 5, 2.0f, 1));
  EXPECT_FALSE(closer(2.0f, 1, 1.0f, 5));
  EXPECT_TRUE(closer(1.0f, 1, 1.0f, 5));
  EXPECT_FALSE(closer(1.0f, 5, 1.0f, 1));
}

}  // namespace
}  // namespace rvr::raycast
