// SPDX-License-Identifier: Apache-2.0
// All three ray casters see the same triangle on every sample (docs/design.md, The idea:
// where two images differ, either one loop has a bug or the sample is a tie).
//
// brute and grid run the same watertight test with the same tie-break, so they must agree
// exactly, ids and depths. Embree runs its own robust test: a sample where it disagrees with
// brute force counts as a tie when it lies within 1/128 pixel of an edge of either candidate
// (common/compare/compare.h edge_distance_pixels, double precision) or when both candidates are at
// the same distance along the ray within 1e-5 (re-tested in double precision); any other
// disagreement fails the test, and the ties must stay rare: at most 2% of samples (gen:stack
// puts its quads' shared diagonals straight through a row of sample positions: about 1% ties;
// every other scene has next to none).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <random>

#include "common/scene/generators.h"
#include "common/scene/scene_loader.h"
#include "raycast_test_util.h"

namespace rvr::raycast {
namespace {

using testing::render;
using testing::small_settings;

struct SceneCase {
  std::string source;
  int width, height;
};

// Every built-in generator with its defaults, and the two meshes the project ships with.
std::vector<SceneCase> scene_cases() {
  std::vector<SceneCase> cases = {
      {"gen:sphere", 96, 72}, {"gen:soup", 96, 72},  {"gen:terrain", 96, 72},
      {"gen:stack", 96, 72},  {"gen:plane", 96, 72},
  };
  // scripts/setup.sh installs the bunny (glmark2-data), the Cornell box is in scenes/: a
  // missing one fails (load_scene names it), never a skip
  for (const char* path :
       {"/usr/share/glmark2/models/bunny.obj", RVR_SOURCE_DIR "/scenes/cornell_box.obj"})
    cases.push_back({path, 64, 48});
  const std::filesystem::path scenes = std::filesystem::path(RVR_SOURCE_DIR) / "scenes";
  if (std::filesystem::is_directory(scenes))
    for (const auto& entry : std::filesystem::directory_iterator(scenes))
      if (entry.path().extension() == ".json") cases.push_back({entry.path().string(), 64, 48});
  return cases;
}

// Renders `scene` with all three and checks the agreement as the file comment says.
void expect_agreement(const Scene& scene, const RenderSettings& settings, const std::string& what) {
  const Frame brute = render("raycast:brute", scene, settings);
  const Frame grid = render("raycast:grid", scene, settings);
  const Frame embree = render("raycast:embree", scene, settings);
  const Camera camera = make_camera(scene, settings);

  size_t grid_differs = 0;
  for (size_t i = 0; i < brute.sample_count(); ++i)
    if (brute.triangle[i] != grid.triangle[i] || brute.depth[i] != grid.depth[i]) ++grid_differs;
  EXPECT_EQ(grid_differs, 0u) << what << ": grid and brute force must agree exactly";

  const FrameComparison a = compare_frames(brute, embree, scene, camera);
  const uint64_t edge_ties = a.id_mismatches - a.id_mismatches_off_edge;
  std::cout << "[ ties     ] " << what << ": " << a.id_mismatches << " of " << a.samples
            << " samples differ between brute and embree: " << edge_ties << " on edges, "
            << a.depth_ties << " at equal depth, " << a.unexplained << " real\n";
  EXPECT_EQ(a.unexplained, 0u) << what << ": " << a.first_unexplained;
  EXPECT_LE(edge_ties + a.depth_ties, a.samples / 50 + 2) << what << ": too many ties";
  size_t covered = 0;
  for (uint32_t id : brute.triangle) covered += id != kNoTriangle ? 1 : 0;
  EXPECT_GT(covered, brute.sample_count() / 20) << what << ": the view shows almost nothing";
}

TEST(RaycastAgreement, EveryBuiltInSceneSameTriangleIds) {
  for (const SceneCase& c : scene_cases()) {
    SCOPED_TRACE(c.source);
    const Scene scene = load_scene(c.source);
    expect_agreement(scene, small_settings(c.width, c.height), c.source);
  }
}

// Seeded random cameras around (and, one in four, inside) each generator scene.
TEST(RaycastAgreement, SeededRandomViewsSameTriangleIds) {
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), u01(0.0f, 1.0f);
  for (const char* source :
       {"gen:sphere?tris=5000", "gen:soup?tris=500&seed=3", "gen:terrain?tris=5000&seed=2",
        "gen:stack?layers=6", "gen:plane?tris=5000"}) {
    Scene scene = load_scene(source);
    const Bounds b = scene.bounds();
    const float radius = 0.5f * glm::length(b.extent()) + 1e-3f;
    for (int view = 0; view < 4; ++view) {
      glm::vec3 dir(u(rng), u(rng), u(rng));
      if (glm::length(dir) < 0.1f) dir = glm::vec3(0.3f, 0.4f, 1.0f);
      dir = glm::normalize(dir);
      const float distance = (view == 3 ? 0.3f : 1.2f + 1.0f * u01(rng)) * radius;
      CameraParams& cam = scene.camera;
      cam.eye = b.center() + distance * dir;
      cam.target = b.center() + 0.2f * radius * glm::vec3(u(rng), u(rng), u(rng));
      cam.up = glm::normalize(glm::vec3(u(rng), 1.0f, u(rng)));
      // Wide enough that the scene fills much of the image (less when the camera is inside).
      cam.fov_y_degrees =
          view == 3 ? 40.0f + 50.0f * u01(rng)
                    : glm::degrees(2.0f * std::atan(radius / distance)) * (0.6f + 0.5f * u01(rng));
      cam.near = 0.01f * radius;
      cam.far = 10.0f * radius;
      if (glm::length(cam.target - cam.eye) < 1e-3f) cam.target = cam.eye - dir;
      const std::string what = std::string(source) + " view " + std::to_string(view);
      SCOPED_TRACE(what);
      expect_agreement(scene, small_settings(80, 60), what);
    }
  }
}

// raycast:embree works in 16x16 tiles whose rows go to the frame in whole cache lines where
// they can (common/util/streaming_copy.h): widths that are not a multiple of 16 give tiles cut at
// the right edge and rows that fall back to memcpy, at every sample count.
TEST(RaycastAgreement, PartialTilesAtOddSizesSameTriangleIds) {
  const Scene scene = load_scene("gen:sphere?tris=2000");
  for (const auto& [width, height] : {std::pair{37, 23}, std::pair{17, 5}, std::pair{1, 1}})
    for (const int spp : {1, 4, 16}) {
      RenderSettings settings = small_settings(width, height, spp);
      settings.shadows = true;
      expect_agreement(
          scene, settings,
          std::to_string(width) + "x" + std::to_string(height) + " spp " + std::to_string(spp));
    }
}

TEST(RaycastAgreement, FourSamplesPerPixelSameTriangleIds) {
  const Scene scene = load_scene("gen:sphere?tris=3000");
  expect_agreement(scene, small_settings(64, 48, 4), "gen:sphere spp 4");
}

TEST(RaycastAgreement, BackfaceCullingSameTriangleIds) {
  for (const char* source : {"gen:sphere?tris=3000", "gen:soup?tris=500&seed=5"}) {
    const Scene scene = load_scene(source);
    RenderSettings settings = small_settings(80, 60);
    settings.cull_backfaces = true;
    expect_agreement(scene, settings, std::string(source) + " culled");
  }
}

}  // namespace
}  // namespace rvr::raycast
