// SPDX-License-Identifier: Apache-2.0
// The figures the views draw that can be counted by hand: the lecture's frame sizes, the
// near-plane clipper's pieces, one ray's march through the grid.
#include <gtest/gtest.h>

#include "app/cli/renderers.h"
#include "app/viz/views.h"
#include "common/scene/scene_loader.h"

namespace rvr::viz {
namespace {

TEST(MemoryFigures, TheLecturesFrameAndOurs) {
  // 1920 x 1080 x (8 + 4) bytes: the lecture's "about 24 MB", and about 100 MB at 4x
  EXPECT_EQ(lecture_frame_bytes(1920, 1080, 1), 24883200u);
  EXPECT_EQ(lecture_frame_bytes(1920, 1080, 4), 99532800u);
  // rvr's Frame: float RGB (12), float depth (4), uint32 id (4)
  EXPECT_EQ(rvr_frame_bytes(1920, 1080, 1), 1920u * 1080u * 20u);
  EXPECT_EQ(rvr_frame_bytes(10, 10, 16), 100u * 16u * 20u);
}

// Four triangles before a camera at the origin looking down -z, near plane at depth 1
// (seen from above, depth up):
//
//   depth 3   D D D             D: wholly beyond near: kept whole
//   depth 2   A A   B           A: one vertex in front of near: a quad, 2 pieces
//   near 1  ------------        B: two vertices in front: a triangle, 1 piece
//   depth .5  A   B B   C C C   C: wholly in front: nothing left
Scene four_triangles() {
  Scene scene;
  const float depths[4][3] = {{0.5f, 2, 2}, {0.5f, 0.5f, 2}, {0.5f, 0.5f, 0.5f}, {3, 3, 3}};
  for (int t = 0; t < 4; ++t) {
    for (int k = 0; k < 3; ++k) {
      const float d = depths[t][k];
      // small and central: every vertex within the view at its depth
      scene.mesh.positions.push_back(
          {0.1f * d * (k == 1 ? 1.0f : -1.0f), 0.1f * d * (k == 2 ? 1.0f : -0.5f), -d});
      scene.mesh.normals.push_back({0, 0, 1});
    }
    scene.mesh.indices.push_back(glm::uvec3(3 * t, 3 * t + 1, 3 * t + 2));
    scene.mesh.materials.push_back(0);
  }
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, -1};
  scene.camera.near = 1.0f;
  scene.camera.far = 100.0f;
  return scene;
}

TEST(ClipFigures, PiecesOfTrianglesCutByTheNearPlane) {
  const Scene scene = four_triangles();
  RenderSettings settings;
  settings.width = 64;
  settings.height = 64;
  const ClipCounts c = count_near_clipping(scene, make_camera(scene, settings));
  EXPECT_EQ(c.triangles, 4u);
  EXPECT_EQ(c.crossing, 2u);  // A and B
  EXPECT_EQ(c.pieces, 3u);    // A's quad: 2, B's triangle: 1
  EXPECT_EQ(c.in_front, 1u);  // C
  EXPECT_EQ(c.outside_view, 0u);
}

// The operations are counted as the algorithms run (app/viz/counted_number.h): a line twice
// as long shows what each step costs, and the setup cancels out.
OperationCounts per_step(LineAlgorithm algorithm, glm::ivec2 direction) {
  const OperationCounts one = count_line_operations(algorithm, {0, 0}, direction);
  const OperationCounts two = count_line_operations(algorithm, {0, 0}, 2 * direction);
  const int steps = std::max(std::abs(direction.x), std::abs(direction.y));
  EXPECT_EQ((two.total() - one.total()) % uint64_t(steps), 0u);
  return {(two.multiplies - one.multiplies) / uint64_t(steps),
          (two.additions - one.additions) / uint64_t(steps),
          (two.comparisons - one.comparisons) / uint64_t(steps),
          (two.roundings - one.roundings) / uint64_t(steps)};
}

TEST(LineFigures, DdaAddsTheSlopeOnceAStepWithNoMultiply) {
  for (const glm::ivec2 d : {glm::ivec2(10, 3), glm::ivec2(-4, 9), glm::ivec2(7, -7)}) {
    const OperationCounts dda = per_step(LineAlgorithm::Dda, d);
    EXPECT_EQ(dda.multiplies, 0u) << "y += m: no multiply in the loop";
    EXPECT_EQ(dda.additions, 1u);
    EXPECT_EQ(dda.roundings, 1u);
    EXPECT_EQ(count_line_operations(LineAlgorithm::Dda, {0, 0}, d).multiplies, 1u)
        << "one division, the slope, per line";
  }
  const OperationCounts naive = per_step(LineAlgorithm::Naive, {10, 3});
  EXPECT_EQ(naive.multiplies, 1u) << "y0 + m (x - x0): a multiply per column";
  EXPECT_EQ(naive.additions, 2u);
}

TEST(LineFigures, BresenhamUsesNoMultiplyNorRounding) {
  const OperationCounts shallow = per_step(LineAlgorithm::Bresenham, {10, 0});
  EXPECT_EQ(shallow.multiplies, 0u);
  EXPECT_EQ(shallow.roundings, 0u);
  EXPECT_EQ(shallow.comparisons, 1u);
  EXPECT_EQ(shallow.additions, 1u) << "a horizontal line never steps the minor axis";
  const OperationCounts diagonal = per_step(LineAlgorithm::Bresenham, {6, 6});
  EXPECT_EQ(diagonal.additions, 3u) << "each step also steps y: two more additions";
  const OperationCounts whole = count_line_operations(LineAlgorithm::Bresenham, {0, 0}, {9, 4});
  EXPECT_EQ(whole.multiplies + whole.roundings, 0u);
}

TEST(LineFigures, DdaCostsLessThanNaiveOnTheSameLine) {
  for (const glm::ivec2 d : {glm::ivec2(12, 2), glm::ivec2(12, 11), glm::ivec2(-9, 5)}) {
    const OperationCounts naive = count_line_operations(LineAlgorithm::Naive, {0, 0}, d);
    const OperationCounts dda = count_line_operations(LineAlgorithm::Dda, {0, 0}, d);
    EXPECT_LT(dda.total(), naive.total()) << d.x << "," << d.y;
    EXPECT_LT(dda.multiplies, naive.multiplies);
    EXPECT_LT(dda.additions, naive.additions);
  }
}

// The order view's overwrites are the overdraw since the first triangle: every depth test
// passed at a sample already written, whichever triangles wrote it.
TEST(OrderFigures, OverwritesAreTheDepthTestsPassedBeyondEachSamplesFirst) {
  for (const char* source : {"gen:sphere?tris=4000", "gen:stack?layers=4"}) {
    const Scene scene = load_scene(source);
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    settings.collect_cost = true;
    settings.cost_measure = CostMeasure::Shaded;
    for (const char* rasterizer : {"raster:bbox", "raster:tiled"}) {
      Stats stats;
      const Frame frame = all_renderers().create(rasterizer)->render(scene, settings, stats);
      uint64_t written = 0, overwrites = 0;
      for (const uint32_t t : frame.triangle) written += t != kNoTriangle;
      for (const uint32_t o : overwrites_per_sample(frame)) overwrites += o;
      EXPECT_EQ(overwrites, stats.count(counter::kDepthTestsPassed) - written)
          << source << " " << rasterizer;
      EXPECT_GT(overwrites, 0u) << source << ": something is drawn over";
    }
  }
}

TEST(GridFigures, TheMarchStepsToANeighbourEachTimeAndMatchesTheHeatMap) {
  const Scene scene = load_scene("gen:sphere?tris=3000");
  RenderSettings settings;
  settings.width = 48;
  settings.height = 36;
  settings.collect_cost = true;
  settings.cost_measure = CostMeasure::GridCells;
  Stats stats;
  const Frame frame = all_renderers().create("raycast:grid")->render(scene, settings, stats);
  const Camera camera = make_camera(scene, settings);
  const auto grid = grid_of(scene);
  for (const glm::ivec2 p : {glm::ivec2(24, 18), glm::ivec2(2, 2), glm::ivec2(30, 10)}) {
    const GridMarch m = march_through_pixel(*grid, camera, p.x, p.y);
    EXPECT_EQ(m.cells.size(), frame.cost[frame.index(p.x, p.y)]) << p.x << "," << p.y;
    for (size_t k = 1; k < m.cells.size(); ++k) {
      const glm::ivec3 step = glm::abs(m.cells[k] - m.cells[k - 1]);
      EXPECT_EQ(step.x + step.y + step.z, 1) << "3D-DDA steps one face at a time, step " << k;
    }
    for (const glm::ivec3 cell : m.cells)
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(cell, glm::ivec3(0))) &&
                  glm::all(glm::lessThan(cell, m.resolution)));
  }
  EXPECT_TRUE(march_through_pixel(*grid, camera, 24, 18).hit) << "the centre sees the sphere";
}

}  // namespace
}  // namespace rvr::viz
