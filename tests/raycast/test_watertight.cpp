// SPDX-License-Identifier: Apache-2.0
// The watertight ray/triangle test on its own (raycast/watertight.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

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
                                    glm::vec3(0, 0, -2), 0.0f, 100.0f,
                                    h));  // a line through the ray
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
    const bool opposite =
        glm::dot(glm::cross(d, p2 - p0), p1 - p0) * glm::dot(glm::cross(d, p2 - p0), p3 - p0) <
        0.0f;
    if (opposite && !a && !b) ++holes;
  }
  EXPECT_EQ(holes, 0);
}

// The paper's formulation with run-time axis indexing, as a reference for the row form
// raycast/watertight.h uses (which claims to be bit-for-bit the same).
bool paper_watertight(glm::vec3 o, glm::vec3 d, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2,
                      TriangleHit& out) {
  const float dir[3] = {d.x, d.y, d.z};
  const float ad[3] = {std::abs(d.x), std::abs(d.y), std::abs(d.z)};
  const int kz = (ad[0] > ad[1]) ? (ad[0] > ad[2] ? 0 : 2) : (ad[1] > ad[2] ? 1 : 2);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (dir[kz] < 0.0f) std::swap(kx, ky);
  const float sx = dir[kx] / dir[kz], sy = dir[ky] / dir[kz], sz = 1.0f / dir[kz];
  const float a[3] = {p0.x - o.x, p0.y - o.y, p0.z - o.z};
  const float b[3] = {p1.x - o.x, p1.y - o.y, p1.z - o.z};
  const float c[3] = {p2.x - o.x, p2.y - o.y, p2.z - o.z};
  const float ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
  const float bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
  const float cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
  float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
  if (u == 0.0f || v == 0.0f || w == 0.0f) {
    u = float(double(cx) * double(by) - double(cy) * double(bx));
    v = float(double(ax) * double(cy) - double(ay) * double(cx));
    w = float(double(bx) * double(ay) - double(by) * double(ax));
  }
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
  const float det = u + v + w;
  if (det == 0.0f) return false;
  const float t_scaled = u * (sz * a[kz]) + v * (sz * b[kz]) + w * (sz * c[kz]);
  const float inv_det = 1.0f / det;
  out = {t_scaled * inv_det, v * inv_det, w * inv_det};
  return true;
}

TEST(Watertight, RowFormIsBitIdenticalToThePapersIndexing) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coord(-4.0f, 4.0f);
  int hits = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const glm::vec3 o(coord(rng), coord(rng), coord(rng));
    const glm::vec3 d(coord(rng), coord(rng), coord(rng));
    const glm::vec3 p0(coord(rng), coord(rng), coord(rng)), p1(coord(rng), coord(rng), coord(rng)),
        p2(coord(rng), coord(rng), coord(rng));
    TriangleHit expected, got;
    const bool e = paper_watertight(o, d, p0, p1, p2, expected);
    const bool g =
        intersect_watertight(prepare_watertight_ray(o, d), p0, p1, p2, -1e30f, 1e30f, got);
    ASSERT_EQ(e, g) << "trial " << trial;
    if (!e) continue;
    ++hits;
    ASSERT_EQ(expected.t, got.t);
    ASSERT_EQ(expected.b1, got.b1);
    ASSERT_EQ(expected.b2, got.b2);
  }
  EXPECT_GT(hits, 1000);
}

TEST(Watertight, CloserPrefersNearerThenLowerId) {
  EXPECT_TRUE(closer(1.0f, 5, 2.0f, 1));
  EXPECT_FALSE(closer(2.0f, 1, 1.0f, 5));
  EXPECT_TRUE(closer(1.0f, 1, 1.0f, 5));
  EXPECT_FALSE(closer(1.0f, 5, 1.0f, 1));
}

}  // namespace
}  // namespace rvr::raycast
