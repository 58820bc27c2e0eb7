// SPDX-License-Identifier: Apache-2.0
// The pipeline's pieces: the top-left fill rule on exact raster-space cases, degenerate
// triangles, and clipping (near plane, behind the eye, straddling w = 0, beyond the guard
// band) checked against a double-precision ray cast of the same triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "common/compare/compare.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "raster/fragment.h"
#include "raster/setup.h"
#include "raster/tiled/vertex_stage.h"
#include "raster/traverse.h"
#include "raster_test_util.h"

namespace rvr::raster {
namespace {

// ---- the fill rule, in raster space -----------------------------------------------------

int32_t fx(double pixels) { return int32_t(std::lround(pixels * kSubpixelScale)); }

// Draws raster-space triangles (pixel coordinates) with one traversal; returns per-sample
// coverage counts (depth test off).
std::vector<uint32_t> coverage(Traversal traversal, int w, int h,
                               const std::vector<std::array<glm::dvec2, 3>>& triangles) {
  Frame frame = Frame::allocate(w, h, 1, glm::vec3(0.0f), true, nullptr);
  ZBuffer zbuffer(frame.depth.data());
  std::vector<glm::vec2> bary(frame.sample_count());
  ShadingContext shading;
  FrameTargets targets{&frame, &zbuffer, bary.data(), &shading, false, true};
  RasterCounters counters;
  TeachingWriter writer(targets, counters);
  const SampleGrid grid = make_sample_grid(w, h, 1);
  BatchView batch;
  for (size_t i = 0; i < triangles.size(); ++i) {
    int32_t x[3], y[3];
    const float inv_w[3] = {1, 1, 1};
    for (int k = 0; k < 3; ++k) {
      x[k] = fx(triangles[i][k].x);
      y[k] = fx(triangles[i][k].y);
    }
    SetupTriangle t;
    if (!setup_triangle(x, y, inv_w, nullptr, w, h, uint32_t(i), uint32_t(i), t)) continue;
    writer.begin(t, batch, nullptr);
    traverse(traversal, t, grid, writer);
  }
  return {frame.cost.begin(), frame.cost.end()};
}

// The square with corners on pixel centres (1.5, 1.5) and (6.5, 6.5), cut into triangles
// whose edges run exactly through pixel centres (diagonals and a fan about the centre):
//
//    (1.5,1.5) +-------+ (6.5,1.5)
//              |\  |  /|
//              |  \|/  |           every sample on a shared edge goes to exactly one
//              |---*---|           triangle; on the square's boundary, the top and left
//              |  /|\  |           sides are in, the bottom and right sides out
//              |/  |  \|
//    (1.5,6.5) +-------+ (6.5,6.5)
TEST(FillRule, SharedEdgeSamplesGoToExactlyOneTriangle) {
  const glm::dvec2 centre{3.5, 3.5};  // a sample position: eight edges meet on it
  const glm::dvec2 ring[8] = {{1.5, 1.5}, {3.5, 1.5}, {6.5, 1.5}, {6.5, 3.5},
                              {6.5, 6.5}, {3.5, 6.5}, {1.5, 6.5}, {1.5, 3.5}};
  std::vector<std::array<glm::dvec2, 3>> fan;
  for (int k = 0; k < 8; ++k) {
    // alternate windings: the rule must not depend on it
    if (k % 2)
      fan.push_back({centre, ring[k], ring[(k + 1) % 8]});
    else
      fan.push_back({centre, ring[(k + 1) % 8], ring[k]});
  }
  for (Traversal t : {Traversal::Full, Traversal::BoundingBox, Traversal::Scanline}) {
    const auto cost = coverage(t, 9, 9, fan);
    for (int y = 0; y < 9; ++y)
      for (int x = 0; x < 9; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const bool inside = px >= 1.5 && px < 6.5 && py >= 1.5 && py < 6.5;
        EXPECT_EQ(cost[size_t(y) * 9 + x], inside ? 1u : 0u)
            << "traversal " << int(t) << " sample (" << px << ", " << py << ")";
      }
  }
}

TEST(FillRule, TopAndLeftEdgesAreIn) {
  // One triangle with a horizontal top edge and a vertical left edge through sample centres.
  //   (1.5,1.5) +-----+ (5.5,1.5)
  //             |   /
  //             | /
  //   (1.5,5.5) +
  const auto cost =
      coverage(Traversal::BoundingBox, 8, 8, {{{{1.5, 1.5}, {5.5, 1.5}, {1.5, 5.5}}}});
  EXPECT_EQ(cost[1 * 8 + 1], 1u) << "top-left corner";
  EXPECT_EQ(cost[1 * 8 + 4], 1u) << "on the top edge";
  EXPECT_EQ(cost[4 * 8 + 1], 1u) << "on the left edge";
  EXPECT_EQ(cost[1 * 8 + 5], 0u) << "top-right corner: on the hypotenuse, a right edge";
  EXPECT_EQ(cost[3 * 8 + 3], 0u) << "on the hypotenuse (a right edge)";
  EXPECT_EQ(cost[2 * 8 + 2], 1u) << "inside";
}

TEST(Setup, ZeroAreaIsDropped) {
  const int32_t x[3] = {fx(1), fx(2), fx(3)}, y[3] = {fx(1), fx(2), fx(3)};
  const float w[3] = {1, 1, 1};
  SetupTriangle t;
  EXPECT_FALSE(setup_triangle(x, y, w, nullptr, 8, 8, 0, 0, t));
}

// Orienting a triangle (area > 0) exchanges vertices 1 and 2 with all their data; a hit's
// barycentrics still name the source triangle's vertices, whole or clipped.
TEST(Setup, OrientationKeepsTheSourceBarycentrics) {
  const int32_t x[3] = {fx(1), fx(5), fx(1)}, y[3] = {fx(1), fx(1), fx(5)};  // area > 0
  const int32_t x_cw[3] = {x[0], x[2], x[1]}, y_cw[3] = {y[0], y[2], y[1]};  // area < 0
  const float w[3] = {1.0f, 0.5f, 0.25f}, w_cw[3] = {w[0], w[2], w[1]};
  SetupTriangle in_order, swapped;
  ASSERT_TRUE(setup_triangle(x, y, w, nullptr, 8, 8, 0, 0, in_order));
  ASSERT_TRUE(setup_triangle(x_cw, y_cw, w_cw, nullptr, 8, 8, 0, 0, swapped));
  EXPECT_EQ(in_order.source, kSourceInOrder);
  EXPECT_EQ(swapped.source, kSourceSwapped);
  // the same triangle on screen either way ...
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(swapped.x[k], in_order.x[k]);
    EXPECT_EQ(swapped.inv_w[k], in_order.inv_w[k]);
  }
  // ... whose hits name the source's vertices: b1 is the weight of the source's vertex 1,
  // which the swapped setup holds as its vertex 2
  const Fragment f = interpolate_depth(unsnapped_weights(in_order), 100, 300, 500);  // q1 != q2
  const glm::vec2 b = interpolate_barycentrics(in_order, f, nullptr);
  const glm::vec2 b_cw = interpolate_barycentrics(swapped, f, nullptr);
  EXPECT_EQ(b.x, f.q1 * f.inv_sum);
  EXPECT_EQ(b.y, f.q2 * f.inv_sum);
  EXPECT_EQ(b_cw.x, b.y);
  EXPECT_EQ(b_cw.y, b.x);
  // A clipped piece given clockwise: its barycentrics are reordered with its vertices, and
  // the fragment's come from the table its source indexes.
  ClipBarycentrics piece = {{0.1f, 0.2f, 0.3f}, {0.6f, 0.5f, 0.4f}};
  SetupTriangle clipped;
  ASSERT_TRUE(setup_triangle(x_cw, y_cw, w_cw, &piece, 8, 8, 0, 0, clipped));
  EXPECT_EQ(clipped.source, kSourceClipped);
  EXPECT_EQ(piece.b1[1], 0.3f);
  EXPECT_EQ(piece.b1[2], 0.2f);
  EXPECT_EQ(piece.b2[1], 0.4f);
  const ClipBarycentrics table[2] = {{}, piece};
  clipped.source = kSourceClipped + 1;
  const glm::vec2 bc = interpolate_barycentrics(clipped, f, table);
  EXPECT_EQ(bc.x, (f.q0 * 0.1f + f.q1 * 0.3f + f.q2 * 0.2f) * f.inv_sum);
  EXPECT_EQ(bc.y, (f.q0 * 0.6f + f.q1 * 0.4f + f.q2 * 0.5f) * f.inv_sum);
}

// A box beyond the screen stays empty, and within int16, however far the triangle lies.
TEST(Setup, OffScreenBoxesStayEmptyAndSmall) {
  const float w[3] = {1, 1, 1};
  SetupTriangle t;
  const int32_t left[3] = {fx(-20000), fx(-19990), fx(-20000)}, ys[3] = {fx(1), fx(1), fx(6)};
  ASSERT_TRUE(setup_triangle(left, ys, w, nullptr, 16, 8, 0, 0, t));
  EXPECT_GT(t.x_lo, t.x_hi);
  EXPECT_EQ(t.x_hi, -1);
  const int32_t right[3] = {fx(30000), fx(30010), fx(30000)};
  ASSERT_TRUE(setup_triangle(right, ys, w, nullptr, 16, 8, 0, 0, t));
  EXPECT_GT(t.x_lo, t.x_hi);
  EXPECT_EQ(t.x_lo, 16);
}

// ---- the vertex stage ------------------------------------------------------------------

// project_vertices (8 lanes at a time) gives project_vertex's bits for every vertex: in view,
// behind the eye, near w = 0, beyond the guard band and the clamp, on the camera's planes,
// non-finite; and for counts that leave a remainder of scalar vertices.
TEST(VertexStage, SimdLanesGiveTheScalarBits) {
  Scene scene;
  scene.camera.eye = {0.3f, -0.2f, 3.0f};
  scene.camera.target = {0.0f, 0.1f, 0.0f};
  scene.camera.near = 0.1f;
  scene.camera.far = 10.0f;
  RenderSettings settings;
  settings.width = 1920;
  settings.height = 1080;
  const Camera camera = make_camera(scene, settings);
  const FrontEnd front_end = make_front_end(camera, false);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> near_view(-2.0f, 2.0f), wide(-1e6f, 1e6f);
  std::vector<glm::vec3> world;
  for (int i = 0; i < 3000; ++i) world.push_back({near_view(rng), near_view(rng), near_view(rng)});
  for (int i = 0; i < 500; ++i) world.push_back({wide(rng), wide(rng), wide(rng)});
  const glm::vec3 eye = scene.camera.eye;
  const glm::vec3 forward = glm::normalize(scene.camera.target - eye);
  for (float depth : {0.0f, 1e-7f, -1e-7f, 0.1f, 10.0f, -3.0f})  // w = 0, the planes, behind
    for (float side : {0.0f, 0.5f, -40.0f, 1e5f})
      world.push_back(eye + depth * forward + glm::vec3(side, -side, 0.0f));
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (glm::vec3 odd : {glm::vec3(inf, 0, 0), glm::vec3(0, -inf, 1), glm::vec3(nan, 0, 0),
                        glm::vec3(0, 0, nan), glm::vec3(3e38f, 3e38f, 0), eye})
    world.push_back(odd);
  for (size_t count : {world.size(), size_t(7), size_t(8), size_t(9), size_t(0)}) {
    std::vector<tiled::ProjectedVertex> lanes(count);
    tiled::project_vertices(front_end, world.data(), count, lanes.data());
    for (size_t v = 0; v < count; ++v) {
      const tiled::ProjectedVertex scalar = tiled::project_vertex(front_end, world[v]);
      ASSERT_EQ(lanes[v].outcode, scalar.outcode) << "vertex " << v << " of " << count;
      ASSERT_EQ(lanes[v].x, scalar.x) << "vertex " << v << " of " << count;
      ASSERT_EQ(lanes[v].y, scalar.y) << "vertex " << v << " of " << count;
      ASSERT_EQ(lanes[v].residual_x, scalar.residual_x) << "vertex " << v << " of " << count;
      ASSERT_EQ(lanes[v].residual_y, scalar.residual_y) << "vertex " << v << " of " << count;
      ASSERT_EQ(std::memcmp(&lanes[v].inv_w, &scalar.inv_w, sizeof(float)), 0)
          << "vertex " << v << " of " << count << ": " << lanes[v].inv_w << " vs " << scalar.inv_w;
    }
  }
}

// ---- clipping, against a ray cast in double precision -------------------------------------

Scene one_triangle_scene(glm::vec3 a, glm::vec3 b, glm::vec3 c, CameraParams camera) {
  Scene s;
  s.mesh.positions = {a, b, c};
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  s.mesh.normals = {n, n, n};
  s.mesh.indices = {{0, 1, 2}};
  s.mesh.materials = {0};
  s.camera = camera;
  return s;
}

struct RayHit {
  double t, b1, b2;
};

// Moller-Trumbore in double, t within [near, far] (the camera contract's planes).
std::optional<RayHit> cast(const Ray& ray, const Triangle& tri) {
  const glm::dvec3 o(ray.origin), d(ray.direction), p0(tri.p[0]), p1(tri.p[1]), p2(tri.p[2]);
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0, q = glm::cross(d, e2);
  const double det = glm::dot(e1, q);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const glm::dvec3 s = o - p0;
  const double u = glm::dot(s, q) / det;
  const glm::dvec3 r = glm::cross(s, e1);
  const double v = glm::dot(d, r) / det;
  const double t = glm::dot(e2, r) / det;
  if (u < 0 || v < 0 || u + v > 1 || t < ray.t_near || t > ray.t_far) return std::nullopt;
  return RayHit{t, u, v};
}

// Where both hit, depth (relative) and barycentrics (absolute) agree with the ray cast within
// these: the unsnapped triangle, to its residuals' 1/2^16 pixel (raster/unsnapped.h), not the
// snapped one (1/512 pixel moves a grazing triangle's depth by percents).
constexpr double kDepthTolerance = 2e-4, kBarycentricTolerance = 1e-4;

// Every sample: the rasterizer and the ray cast agree on coverage, except within 1/128 pixel
// of an edge; where both hit, depth and barycentrics agree.
void expect_matches_ray_cast(const Scene& scene, std::string_view variant, int expect_clipped) {
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.shading = ShadingMode::Barycentric;
  Stats stats;
  const Frame frame = test::render(variant, scene, settings, &stats);
  const Camera camera = make_camera(scene, settings);
  const Triangle tri = scene.mesh.triangle(0);
  int covered = 0;
  struct Largest {
    double value = 0.0;
    int x = -1, y = -1;
  } depth_error, barycentric_error;  // where both hit
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const glm::vec2 p{x + 0.5f, y + 0.5f};
      const Ray ray = camera.ray_through(p);
      const auto hit = cast(ray, tri);
      const bool raster_hit = frame.triangle[frame.index(x, y)] != kNoTriangle;
      if (raster_hit != hit.has_value()) {
        // a tie: within 1/128 pixel of an edge, or where the far plane cuts the triangle
        Ray unbounded = ray;
        unbounded.t_far = std::numeric_limits<float>::infinity();
        const auto beyond = cast(unbounded, tri);
        const bool at_far = beyond && std::abs(beyond->t - ray.t_far) < 1e-3 * ray.t_far;
        if (!at_far) {
          EXPECT_LT(edge_distance_pixels(camera, tri, glm::dvec2(p)), 1.0 / 128.0)
              << variant << ": coverage differs at pixel " << x << "," << y;
        }
        continue;
      }
      if (!hit) continue;
      ++covered;
      // interpolated on the unsnapped triangle: snapping moves coverage only
      const double depth = frame.depth[frame.index(x, y)];
      if (const double d = std::abs(depth - hit->t) / hit->t; d > depth_error.value)
        depth_error = {d, x, y};
      // perspective-correct barycentrics w.r.t. the ORIGINAL triangle, clipped or not
      const glm::vec3 c = frame.color[frame.index(x, y)];  // (b0, b1, b2) as colour
      if (const double d = std::max(std::abs(c.y - hit->b1), std::abs(c.z - hit->b2));
          d > barycentric_error.value)
        barycentric_error = {d, x, y};
    }
  EXPECT_GT(covered, 0) << variant << ": nothing covered, the case tests nothing";
  EXPECT_LE(depth_error.value, kDepthTolerance)
      << variant << ": relative depth error at pixel " << depth_error.x << "," << depth_error.y;
  EXPECT_LE(barycentric_error.value, kBarycentricTolerance)
      << variant << ": barycentric error at pixel " << barycentric_error.x << ","
      << barycentric_error.y;
  EXPECT_EQ(stats.count(counter::kTrianglesClipped), uint64_t(expect_clipped)) << variant;
}

CameraParams looking_down_minus_z() {
  CameraParams c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.near = 0.5f;
  c.far = 100.0f;
  c.fov_y_degrees = 60.0f;
  return c;
}

// ---- interpolation on the unsnapped triangle ----------------------------------------------

// A floor seen at a grazing angle up to its horizon: 1 / depth falls to 0 there, linearly in
// the image, so the 1/512 pixel that snapping moves a vertex by is a large share of a
// sample's distance from the horizon, and depth interpolated on the snapped triangle drifts
// by percents (the Cornell box's 1.64% at 128x96 was this).
TEST(Interpolation, GrazingFloorKeepsTheUnsnappedDepth) {
  CameraParams camera = looking_down_minus_z();
  camera.eye = {0.013f, 1.0f, 0.0f};
  camera.target = {0.0f, 0.9375f, -1.0f};
  camera.far = 1e5f;
  const Scene s = one_triangle_scene({-300.0f, 0.0f, -2.0f}, {310.0f, 0.0f, -2.5f},
                                     {7.0f, 0.0f, -9000.0f}, camera);
  // (x = +-300 at depth 2 lies beyond the guard band: a clipped piece)
  for (const char* v : test::kVariants) expect_matches_ray_cast(s, v, 1);
}

// Triangles a few pixels across, at odd sub-pixel positions: snapping moves each vertex by
// up to 1/512 pixel, a share of the triangle's size that moves its barycentrics.
TEST(Interpolation, SmallTrianglesKeepTheUnsnappedBarycentrics) {
  const Scene s = one_triangle_scene({-0.0493f, -0.0284f, -3.0f}, {0.2364f, 0.0308f, -3.4f},
                                     {0.0352f, 0.2668f, -2.6f}, looking_down_minus_z());
  for (const char* v : test::kVariants) expect_matches_ray_cast(s, v, 0);
}

TEST(Clip, TriangleCrossingTheNearPlane) {
  // one vertex in front of the near plane (between eye and near), two beyond it
  const Scene s = one_triangle_scene({-1.0f, -0.8f, -0.2f}, {1.5f, -0.5f, -4.0f},
                                     {-0.5f, 1.2f, -6.0f}, looking_down_minus_z());
  for (const char* v : test::kVariants) expect_matches_ray_cast(s, v, 1);
}

TEST(Clip, TriangleCrossingTheFarPlane) {
  CameraParams camera = looking_down_minus_z();
  camera.far = 10.0f;
  // from depth 4 to depth 30: the far plane (depth 10) cuts it across the view
  const Scene s = one_triangle_scene({-2.0f, -1.5f, -4.0f}, {2.0f, -1.5f, -4.0f},
                                     {0.0f, 12.0f, -30.0f}, camera);
  for (const char* v : test::kVariants) expect_matches_ray_cast(s, v, 1);
}

// Renders a scene of which nothing is in view with raster variant v; returns its counters.
Stats render_nothing_in_view(const Scene& s, const char* v) {
  RenderSettings settings;
  settings.width = 32;
  settings.height = 24;
  Stats stats;
  const Frame f = test::render(v, s, settings, &stats);
  for (uint32_t id : f.triangle) EXPECT_EQ(id, kNoTriangle) << v;
  return stats;
}

TEST(Clip, TriangleEntirelyBehindTheEye) {
  const Scene s = one_triangle_scene({-1, -1, 2}, {1, -1, 3}, {0, 1, 4}, looking_down_minus_z());
  for (const char* v : test::kVariants) {
    const Stats stats = render_nothing_in_view(s, v);
    // behind the near plane: rejected by its outcodes, not culled (that is back faces only)
    EXPECT_EQ(stats.count(counter::kTrianglesRejected), 1u) << v;
    EXPECT_EQ(stats.count(counter::kTrianglesCulled), 0u) << v;
    EXPECT_EQ(stats.count(counter::kTrianglesClippedAway), 0u) << v;
  }
}

// Outside no single plane, so not rejected, but nothing of it is in view: vertex a is behind
// the eye far to the right, b and c in front far to the left (beyond the guard band). The
// near plane (depth 0.5) cuts the edges ab and ac at x = -5000 and -2000, still beyond the
// band, so the band's left plane removes the rest.
//
//     b, c  (in front, x = -1e4)  ........ near plane .......  a (behind, x = +1e4)
TEST(Clip, TriangleClippedAwayIsCountedApartFromRejects) {
  const Scene s = one_triangle_scene({1e4f, 0.0f, 1.0f}, {-1e4f, 0.0f, -1.0f}, {-1e4f, 1.0f, -1.5f},
                                     looking_down_minus_z());
  for (const char* v : test::kVariants) {
    const Stats stats = render_nothing_in_view(s, v);
    EXPECT_EQ(stats.count(counter::kTrianglesClippedAway), 1u) << v;
    EXPECT_EQ(stats.count(counter::kTrianglesRejected), 0u) << v;
    EXPECT_EQ(stats.count(counter::kTrianglesCulled), 0u) << v;
    EXPECT_EQ(stats.count(counter::kTrianglesAfterClipping), 0u) << v;
  }
}

TEST(Clip, TriangleStraddlingWZero) {
  // two vertices behind the eye (w < 0), one in front: projecting without clipping would
  // flip them through infinity
  const Scene s = one_triangle_scene({-2.0f, -1.0f, 3.0f}, {2.0f, -1.5f, 2.0f}, {0.3f, 0.4f, -5.0f},
                                     looking_down_minus_z());
  for (const char* v : test::kVariants) expect_matches_ray_cast(s, v, 1);
}

TEST(Clip, HugeTriangleBeyondTheGuardBand) {
  // vertices a million units out, the triangle covers the view: clipped in x and y
  const Scene s = one_triangle_scene({-1e6f, -1e6f, -10.0f}, {1e6f, -1e6f, -10.0f},
                                     {0.0f, 1e6f, -10.0f}, looking_down_minus_z());
  for (const char* v : test::kVariants) expect_matches_ray_cast(s, v, 1);
  // and one that only passes through a corner of the view
  const Scene corner = one_triangle_scene({-3e5f, 2e5f, -50.0f}, {5e5f, -4e5f, -60.0f},
                                          {4e5f, 4e5f, -20.0f}, looking_down_minus_z());
  for (const char* v : test::kVariants) expect_matches_ray_cast(corner, v, 1);
}

TEST(Clip, InsideTheGuardBandIsNotClipped) {
  // a little off screen to the left, but inside the band: no clipping, the box does it
  const Scene s = one_triangle_scene({-4.0f, -0.5f, -3.0f}, {0.5f, -0.5f, -3.0f},
                                     {0.0f, 0.6f, -3.0f}, looking_down_minus_z());
  for (const char* v : test::kVariants) expect_matches_ray_cast(s, v, 0);
}

}  // namespace
}  // namespace rvr::raster
