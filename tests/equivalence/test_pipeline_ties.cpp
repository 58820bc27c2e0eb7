// SPDX-License-Identifier: Apache-2.0
// pipeline_tie's three rules, each on a scene made for it, with a sample just inside the
// snap's reach of the edge that matters and one just outside it.
#include <gtest/gtest.h>

#include <vector>

#include "common/compare/compare.h"
#include "common/frame/frame.h"
#include "tests/equivalence/equivalence_cases.h"
#include "tests/equivalence/pipeline_ties.h"

namespace rvr::equivalence {
namespace {

// Looking down -z at the plane z = 0 from 5 units: about 23 pixels a unit at 128x96, the
// screen from x = -2.76 to 2.76.
Camera test_camera() {
  CameraParams p;
  p.eye = {0.0f, 0.0f, 5.0f};
  p.target = {0.0f, 0.0f, 0.0f};
  p.fov_y_degrees = 45.0f;
  p.near = 0.1f;
  p.far = 100.0f;
  p.width = 128;
  p.height = 96;
  return Camera(p);
}

Scene scene_of(const std::vector<std::vector<glm::vec3>>& triangles) {
  Scene scene;
  for (const auto& t : triangles) {
    const uint32_t first = uint32_t(scene.mesh.positions.size());
    for (const glm::vec3& p : t) scene.mesh.positions.push_back(p);
    scene.mesh.indices.push_back({first, first + 1, first + 2});
    scene.mesh.materials.push_back(0);
  }
  generate_smooth_normals(scene.mesh);
  return scene;
}

// The raster point at `t` along the exact edge a -> b, `offset` pixels off it to its left
// as seen on the screen (up for an edge running to the right).
glm::dvec2 beside_edge(const Camera& camera, glm::vec3 a, glm::vec3 b, double t, double offset) {
  const glm::dvec2 pa = camera.project_to_raster_exact(glm::dvec3(a));
  const glm::dvec2 pb = camera.project_to_raster_exact(glm::dvec3(b));
  const glm::dvec2 d = glm::normalize(pb - pa);
  return pa + t * (pb - pa) + offset * glm::dvec2(d.y, -d.x);
}

TEST(PipelineTies, AnEdgeLeavingTheViewportIsClippedThere) {
  const Camera camera = test_camera();
  const glm::vec3 outside(-3.0f, 0.1f, 0.0f), b(0.3f, 1.0f, 0.0f), c(0.2f, -1.0f, 0.0f);
  const Scene scene = scene_of({{outside, b, c}});
  ASSERT_LT(camera.project_to_raster_exact(glm::dvec3(outside)).x, 0.0);
  const glm::dvec2 near = beside_edge(camera, outside, b, 0.9, 0.5 * kSnapReachPixels);
  const glm::dvec2 far = beside_edge(camera, outside, b, 0.9, 2.0 * kSnapReachPixels);
  EXPECT_EQ(pipeline_tie(camera, scene, near, 0, kNoTriangle), PipelineTie::ViewportClip);
  EXPECT_EQ(pipeline_tie(camera, scene, near, kNoTriangle, 0), PipelineTie::ViewportClip);
  EXPECT_EQ(pipeline_tie(camera, scene, far, 0, kNoTriangle), PipelineTie::None);
  // the same sample beside the edge c -> b, which stays on the screen
  const glm::dvec2 inside = beside_edge(camera, c, b, 0.5, 0.5 * kSnapReachPixels);
  for (const glm::vec3& v : {b, c}) {
    const glm::vec2 r = float_raster(camera, v);
    ASSERT_FALSE(near_rounding_boundary(r.x) || near_rounding_boundary(r.y));
  }
  EXPECT_EQ(pipeline_tie(camera, scene, inside, 0, kNoTriangle), PipelineTie::None);
}

TEST(PipelineTies, AVertexNextToAHalfFixedUnitMayRoundEitherWay) {
  const Camera camera = test_camera();
  // walk a vertex along x, a float step of the world coordinate at a time, until raster:tiled
  // puts it next to a half fixed unit
  glm::vec3 v(0.5f, 0.3f, 0.0f);
  for (int i = 0; i < 100000 && !near_rounding_boundary(float_raster(camera, v).x); ++i)
    v.x = std::nextafter(v.x, 1.0f);
  ASSERT_TRUE(near_rounding_boundary(float_raster(camera, v).x));
  const glm::vec3 b(1.7f, -0.6f, 0.0f), c(-0.4f, -0.7f, 0.0f);
  for (const glm::vec3& w : {b, c}) {
    const glm::vec2 r = float_raster(camera, w);
    ASSERT_FALSE(near_rounding_boundary(r.x) || near_rounding_boundary(r.y));
  }
  const Scene scene = scene_of({{v, b, c}});
  EXPECT_EQ(pipeline_tie(camera, scene, beside_edge(camera, v, b, 0.2, 0.5 * kSnapReachPixels), 0,
                         kNoTriangle),
            PipelineTie::RoundingBoundary);
  EXPECT_EQ(pipeline_tie(camera, scene, beside_edge(camera, v, b, 0.2, 2.0 * kSnapReachPixels), 0,
                         kNoTriangle),
            PipelineTie::None);
  // the edge that does not end at v
  EXPECT_EQ(pipeline_tie(camera, scene, beside_edge(camera, b, c, 0.5, 0.5 * kSnapReachPixels), 0,
                         kNoTriangle),
            PipelineTie::None);
}

TEST(PipelineTies, TwoTrianglesFoldedAtOneEdgeTieOnDepth) {
  const Camera camera = test_camera();
  // both above the edge p -> q on the screen, meeting along it: a fold
  const glm::vec3 p(-1.0f, 0.05f, 0.0f), q(1.1f, -0.05f, 0.0f);
  const Scene scene = scene_of({{p, q, {0.1f, 1.0f, 0.0f}},
                                {p, q, {-0.1f, 0.6f, 0.02f}},
                                {{-1.0f, 0.1f, -0.1f}, {1.0f, 0.1f, -0.1f}, {0.0f, 1.2f, -0.1f}}});
  for (const glm::vec3& w : {p, q}) {
    const glm::vec2 r = float_raster(camera, w);
    ASSERT_FALSE(near_rounding_boundary(r.x) || near_rounding_boundary(r.y));
  }
  // just off the shared edge, on either side of it: ahead of the fold both planes meet
  for (double side : {-0.5, 0.5}) {
    const glm::dvec2 sample = beside_edge(camera, p, q, 0.5, side * kSnapReachPixels);
    EXPECT_EQ(pipeline_tie(camera, scene, sample, 0, 1), PipelineTie::DepthPrecision) << side;
  }
  // beyond the reach below the edge, neither triangle can cover the sample
  EXPECT_EQ(
      pipeline_tie(camera, scene, beside_edge(camera, p, q, 0.5, -2.0 * kSnapReachPixels), 0, 1),
      PipelineTie::None);
  // inside both the first and the third, 0.1 of 5 units apart: no tie
  const glm::dvec2 inside = camera.project_to_raster_exact(glm::dvec3(0.0, 0.4, 0.0));
  ASSERT_TRUE(depth_along_sample(camera, scene.mesh.triangle(0), inside));
  ASSERT_TRUE(depth_along_sample(camera, scene.mesh.triangle(2), inside));
  EXPECT_EQ(pipeline_tie(camera, scene, inside, 0, 2), PipelineTie::None);
}

}  // namespace
}  // namespace rvr::equivalence
