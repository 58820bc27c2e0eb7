// SPDX-License-Identifier: Apache-2.0
// rvr compare's default limits on a scene that lines its edges up with samples: a cube as
// exporters write it (each quad split on a diagonal), whose diagonals run through rows of
// sample positions, and the same cube with every face twice (coplanar duplicates). Every
// mismatch there is a tie that the rules explain, and the defaults pass them; a triangle
// moved in one frame still fails.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "app/cli/renderers.h"
#include "common/compare/compare.h"
#include "common/compare/verdict.h"
#include "common/scene/scene_loader.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

// Blender's default cube, exported triangulated.
const std::string kCubeVertices =
    "v 1 1 -1\nv 1 -1 -1\nv 1 1 1\nv 1 -1 1\nv -1 1 -1\nv -1 -1 -1\nv -1 1 1\nv -1 -1 1\n";
const std::string kCubeFaces =
    "f 5 3 1\nf 3 8 4\nf 7 6 8\nf 2 8 6\nf 1 4 2\nf 5 2 6\n"
    "f 5 7 3\nf 3 7 8\nf 7 5 6\nf 2 4 8\nf 1 3 4\nf 5 1 2\n";

struct Sizes {
  int width, height;
};
constexpr Sizes kSizes[] = {{160, 120}, {320, 240}};
const std::pair<const char*, const char*> kPairs[] = {{"raycast:embree", "raster:tiled"},
                                                      {"raycast:embree", "raycast:brute"}};

RenderSettings settings_at(Sizes size) {
  RenderSettings s;
  s.width = size.width;
  s.height = size.height;
  s.threads = 2;
  return s;
}

FrameComparison compare_pair(const Scene& scene, const char* reference, const char* other,
                             const RenderSettings& settings) {
  const RendererRegistry registry = all_renderers();
  Stats stats;
  const Frame a = registry.create(reference)->render(scene, settings, stats);
  const Frame b = registry.create(other)->render(scene, settings, stats);
  return compare_frames(a, b, scene, make_camera(scene, settings));
}

// The ties on the diagonals are more than a flat 0.5% of the covered samples (what the
// default limit was), never more than the samples within the tie distance of an edge.
TEST(DefaultLimits, CubeSplitOnItsDiagonalsPasses) {
  const testing::TempFolder dir;
  const Scene cube = load_scene(dir.write("cube.obj", kCubeVertices + kCubeFaces));
  ASSERT_EQ(cube.mesh.triangle_count(), 12u);
  bool over_flat_limit = false;
  for (const Sizes size : kSizes)
    for (const auto& [reference, other] : kPairs) {
      SCOPED_TRACE(std::string(reference) + " vs " + other + " at " + std::to_string(size.width) +
                   "x" + std::to_string(size.height));
      const FrameComparison c = compare_pair(cube, reference, other, settings_at(size));
      EXPECT_GT(c.id_mismatches, 0u) << "no tie: the case tests nothing";
      EXPECT_EQ(c.id_mismatches_off_edge, 0u);
      EXPECT_LE(c.id_mismatches, c.near_edge);
      const Verdict verdict = judge(c, Thresholds{});
      EXPECT_NE(verdict.level, VerdictLevel::Fail) << verdict.line();
      EXPECT_NE(verdict.reason.find("within reach of an edge"), std::string::npos)
          << verdict.reason;
      over_flat_limit = over_flat_limit || 200 * c.id_mismatches > c.covered;
    }
  EXPECT_TRUE(over_flat_limit) << "every view within a flat 0.5%: the case tests nothing";
}

// Each face twice: which of two triangles in one plane is in front is rounding's choice, and
// each loop makes its own. Every mismatch off an edge is a coplanar tie, set aside.
TEST(DefaultLimits, CoplanarDuplicatesPass) {
  const testing::TempFolder dir;
  const Scene twice = load_scene(dir.write("twice.obj", kCubeVertices + kCubeFaces + kCubeFaces));
  for (const Sizes size : kSizes) {
    SCOPED_TRACE(std::to_string(size.width) + "x" + std::to_string(size.height));
    const FrameComparison c =
        compare_pair(twice, "raycast:embree", "raster:tiled", settings_at(size));
    EXPECT_GT(c.coplanar_ties, c.near_edge) << "the duplicates tie on too few samples to test";
    EXPECT_EQ(c.coplanar_ties, c.depth_ties);
    EXPECT_EQ(c.unexplained, 0u);
    const Verdict verdict = judge(c, Thresholds{});
    EXPECT_NE(verdict.level, VerdictLevel::Fail) << verdict.line();
    EXPECT_NE(verdict.reason.find("coplanar ties aside"), std::string::npos) << verdict.reason;
    EXPECT_EQ(c.crossing_ties, 0u);
  }
}

// The cube's first triangle moved a tenth of the cube in one frame: its samples see another
// triangle (or none) far from any edge and at another depth, which nothing explains.
TEST(DefaultLimits, AMovedTriangleStillFails) {
  const testing::TempFolder dir;
  const Scene cube = load_scene(dir.write("cube.obj", kCubeVertices + kCubeFaces));
  Scene moved = cube;
  const uint32_t first = uint32_t(moved.mesh.vertex_count());
  for (int k = 0; k < 3; ++k) {
    moved.mesh.positions.push_back(cube.mesh.positions[cube.mesh.indices[0][k]] +
                                   glm::vec3(0.2f, 0.1f, 0.0f));
    moved.mesh.normals.push_back(cube.mesh.normals[cube.mesh.indices[0][k]]);
    if (!moved.mesh.uvs.empty()) moved.mesh.uvs.push_back(cube.mesh.uvs[cube.mesh.indices[0][k]]);
  }
  moved.mesh.indices[0] = glm::uvec3(first, first + 1, first + 2);
  const RendererRegistry registry = all_renderers();
  for (const Sizes size : kSizes) {
    SCOPED_TRACE(std::to_string(size.width) + "x" + std::to_string(size.height));
    const RenderSettings settings = settings_at(size);
    Stats stats;
    const Frame a = registry.create("raycast:embree")->render(cube, settings, stats);
    const Frame b = registry.create("raster:tiled")->render(moved, settings, stats);
    const FrameComparison c = compare_frames(a, b, cube, make_camera(cube, settings));
    EXPECT_GT(c.unexplained, 0u);
    EXPECT_EQ(judge(c, Thresholds{}).level, VerdictLevel::Fail);
  }
}

}  // namespace
}  // namespace rvr
