// SPDX-License-Identifier: Apache-2.0
// Lines: Bresenham's properties over seeded random segments in all eight octants, and what
// the naive and DDA versions give.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>

#include "raster/lines.h"

namespace rvr::raster {
namespace {

using Pixels = std::vector<glm::ivec2>;

std::set<std::pair<int, int>> as_set(const Pixels& p) {
  std::set<std::pair<int, int>> s;
  for (auto v : p) s.insert({v.x, v.y});
  return s;
}

// Distance along the minor axis from the pixel centre to the ideal line through a and b.
double minor_axis_error(glm::ivec2 a, glm::ivec2 b, glm::ivec2 p) {
  const int dx = b.x - a.x, dy = b.y - a.y;
  if (std::abs(dx) >= std::abs(dy)) {
    if (dx == 0) return 0.0;
    const double y = a.y + double(dy) * (p.x - a.x) / dx;
    return std::abs(y - p.y);
  }
  const double x = a.x + double(dx) * (p.y - a.y) / dy;
  return std::abs(x - p.x);
}

void expect_bresenham_properties(glm::ivec2 a, glm::ivec2 b) {
  SCOPED_TRACE(::testing::Message()
               << "(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")");
  const Pixels forward = line_pixels(LineAlgorithm::Bresenham, a, b);
  const Pixels backward = line_pixels(LineAlgorithm::Bresenham, b, a);
  // one pixel per major-axis step, endpoints included
  const int major = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
  ASSERT_EQ(forward.size(), size_t(major + 1));
  const auto set = as_set(forward);
  EXPECT_EQ(set.size(), forward.size()) << "a pixel was drawn twice";
  EXPECT_TRUE(set.count({a.x, a.y})) << "first endpoint missing";
  EXPECT_TRUE(set.count({b.x, b.y})) << "last endpoint missing";
  // consecutive pixels are 8-connected and advance the major axis by exactly one
  for (size_t i = 1; i < forward.size(); ++i) {
    const glm::ivec2 d = forward[i] - forward[i - 1];
    EXPECT_LE(std::abs(d.x), 1);
    EXPECT_LE(std::abs(d.y), 1);
    if (std::abs(b.x - a.x) >= std::abs(b.y - a.y))
      EXPECT_EQ(std::abs(d.x), 1);
    else
      EXPECT_EQ(std::abs(d.y), 1);
  }
  // within half a pixel of the ideal line
  for (auto p : forward) EXPECT_LE(minor_axis_error(a, b, p), 0.5 + 1e-12);
  // the same set whichever end it starts from
  EXPECT_EQ(as_set(backward), set);
}

TEST(Bresenham, EightOctantsAndAxes) {
  const glm::ivec2 o{0, 0};
  // One segment per octant, the axes and the diagonals (ties at exactly half a pixel).
  for (glm::ivec2 b : {glm::ivec2{7, 3}, {3, 7},   {-3, 7}, {-7, 3}, {-7, -3}, {-3, -7}, {3, -7},
                       {7, -3},          {5, 0},   {0, 5},  {-5, 0}, {0, -5},  {4, 4},   {-4, 4},
                       {4, -4},          {-4, -4}, {6, 3},  {3, 6},  {-6, -3}, {0, 0}})
    expect_bresenham_properties(o, b);
}

TEST(Bresenham, SeededRandomSegments) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> coord(-200, 200);
  for (int i = 0; i < 2000; ++i)
    expect_bresenham_properties({coord(rng), coord(rng)}, {coord(rng), coord(rng)});
}

TEST(Dda, OnePixelPerMajorStepWithBothEndpoints) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> coord(-100, 100);
  for (int i = 0; i < 500; ++i) {
    const glm::ivec2 a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    const Pixels p = line_pixels(LineAlgorithm::Dda, a, b);
    ASSERT_EQ(p.size(), size_t(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) + 1));
    EXPECT_EQ(p.front(), a);
    EXPECT_EQ(p.back(), b);
    for (auto q : p) EXPECT_LE(minor_axis_error(a, b, q), 0.5 + 1e-9);
  }
}

// The ideal line's minor coordinate at major coordinate m lies exactly half-way between two
// pixels: there DDA's rounding (halves away from zero, after adding the slope m times) and
// Bresenham's error test (a tie keeps the row) may choose either neighbour.
bool exactly_halfway(glm::ivec2 a, glm::ivec2 b, int m) {
  const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
  const int64_t major = x_major ? b.x - a.x : b.y - a.y, minor = x_major ? b.y - a.y : b.x - a.x;
  const int64_t along = m - (x_major ? a.x : a.y);
  // minor * along / major has fraction 1/2: 2 * minor * along / major is an odd integer
  const int64_t twice = 2 * minor * along;
  return twice % major == 0 && (twice / major) % 2 != 0;
}

TEST(Dda, DrawsBresenhamsPixelsExceptWhereTheLineIsExactlyHalfway) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-60, 60);
  int halfway = 0;  // pixels where the line is exactly half-way: where the two may differ
  for (int i = 0; i < 2000; ++i) {
    const glm::ivec2 a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    std::map<int, int> dda, bresenham;  // major coordinate -> minor
    for (auto p : line_pixels(LineAlgorithm::Dda, a, b))
      dda[x_major ? p.x : p.y] = x_major ? p.y : p.x;
    for (auto p : line_pixels(LineAlgorithm::Bresenham, a, b))
      bresenham[x_major ? p.x : p.y] = x_major ? p.y : p.x;
    ASSERT_EQ(dda.size(), bresenham.size());
    for (const auto& [m, minor] : dda) {
      ASSERT_TRUE(bresenham.count(m));
      halfway += exactly_halfway(a, b, m);
      if (bresenham[m] == minor) continue;
      EXPECT_TRUE(exactly_halfway(a, b, m))
          << "(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ") at " << m;
      EXPECT_EQ(std::abs(bresenham[m] - minor), 1);
    }
  }
  EXPECT_GT(halfway, 100) << "the segments include lines that pass exactly half-way";
  // a segment that never passes half-way: the same pixels
  EXPECT_EQ(as_set(line_pixels(LineAlgorithm::Dda, {0, 0}, {7, 3})),
            as_set(line_pixels(LineAlgorithm::Bresenham, {0, 0}, {7, 3})));
}

// The lecture's point: one pixel per column leaves gaps on steep lines.
TEST(NaiveLine, LeavesGapsOnSteepLines) {
  const Pixels shallow = line_pixels(LineAlgorithm::Naive, {0, 0}, {10, 3});
  EXPECT_EQ(shallow.size(), 11u);
  const Pixels steep = line_pixels(LineAlgorithm::Naive, {0, 0}, {3, 10});
  EXPECT_EQ(steep.size(), 4u) << "one pixel per column: 7 rows stay empty";
  EXPECT_EQ(line_pixels(LineAlgorithm::Naive, {2, 5}, {2, 1}).size(), 5u) << "vertical";
}

}  // namespace
}  // namespace rvr::raster
