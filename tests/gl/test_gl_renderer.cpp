// SPDX-License-Identifier: Apache-2.0
// gl:llvmpipe's own contracts: every shading mode drawn, llvmpipe's 4 sample positions are
// ours, what it cannot do is refused by name, and GL's fill rule is raster's top-left rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"
#include "common/view/camera.h"
#include "common/view/samples.h"
#include "gl/context.h"
#include "gl/gl_renderer.h"
#include "gl/sample_positions.h"
#include "raster/renderers.h"
#include "tests/common/exact_hit.h"
#include "tests/common/expect_error.h"
#include "tests/common/framebuffer_estimate.h"
#include "tests/gl/textured_quad.h"

namespace rvr {
namespace {

RenderSettings small(ShadingMode mode, int spp = 1) {
  RenderSettings s;
  s.width = 64;
  s.height = 48;
  s.spp = spp;
  s.shading = mode;
  s.threads = 2;
  return s;
}

// Every covered sample against shade() of the exact hit at that sample on the triangle GL
// names: the GLSL is common/shading/shading.h's contract, and GL's barycentrics and depth are the
// sample's (at its own position when there are 4).
const std::vector<ShadingMode> kEveryMode = {
    ShadingMode::Flat,  ShadingMode::Gouraud,    ShadingMode::Phong,      ShadingMode::Normal,
    ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric};

void expect_modes_follow_the_contract(const Scene& scene, const std::string& source, int spp,
                                      const std::vector<ShadingMode>& modes = kEveryMode) {
  const auto gl = gl::make_gl_renderer();
  for (ShadingMode mode : modes) {
    SCOPED_TRACE(source + " " + std::string(to_string(mode)) + " spp " + std::to_string(spp));
    Stats stats;
    const RenderSettings settings = small(mode, spp);
    const Frame a = gl->render(scene, settings, stats);
    const Camera camera = make_camera(scene, settings);
    const ShadingContext context = make_shading_context(scene, camera, mode);
    const auto pattern = sample_pattern_sixteenths(spp);
    size_t covered = 0;
    float worst_colour = 0.0f, worst_depth = 0.0f;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x)
        for (int s = 0; s < spp; ++s) {
          const size_t i = a.index(x, y, s);
          if (a.triangle[i] == kNoTriangle) {
            EXPECT_EQ(a.depth[i], std::numeric_limits<float>::infinity());
            EXPECT_EQ(a.color[i], scene.background);
            continue;
          }
          ++covered;
          const glm::vec2 at = sample_position(x, y, pattern[size_t(s)]);
          const Triangle t = scene.mesh.triangle(a.triangle[i]);
          const auto hit = testing::exact_hit(camera, t, a.triangle[i], glm::dvec2(at));
          ASSERT_TRUE(hit.has_value());
          worst_depth = std::max(worst_depth, std::abs(a.depth[i] - hit->depth) / hit->depth);
          const glm::vec3 expected = shade(context, t, *hit);
          for (int k = 0; k < 3; ++k)
            worst_colour = std::max(worst_colour, std::abs(a.color[i][k] - expected[k]));
        }
    EXPECT_GT(covered, a.sample_count() / 8) << "the scene fills the view";
    EXPECT_LE(worst_depth, 1e-4f) << "largest relative depth error";
    EXPECT_LE(worst_colour, 1.0f / 255.0f) << "largest linear channel difference from shade()";
    EXPECT_NE(stats.text["gl_renderer"].find("llvmpipe"), std::string::npos);
    EXPECT_NE(stats.text["gl_version"].find("4.5"), std::string::npos);
    EXPECT_GT(stats.count(counter::kDepthTestsPassed), 0u);
    EXPECT_EQ(stats.count(counter::kSamples), a.sample_count());
    EXPECT_GT(stats.memory.peak(MemoryCategory::SceneGeometry), 0);
    EXPECT_GT(stats.memory.peak(MemoryCategory::Framebuffers), 0);
    EXPECT_EQ(stats.memory.peak(MemoryCategory::Scratch) > 0, spp > 1) << "resolve targets";
    EXPECT_GT(stats.time(Phase::Build), 0.0);
    EXPECT_GT(stats.time(Phase::Render), 0.0);
  }
}

void expect_modes_follow_the_contract(const std::string& source, int spp) {
  expect_modes_follow_the_contract(load_scene(source), source, spp);
}

TEST(GlRenderer, DrawsEveryShadingModeByTheContract) {
  expect_modes_follow_the_contract("gen:sphere?tris=2000", 1);
  expect_modes_follow_the_contract(RVR_SOURCE_DIR "/scenes/cornell_box.json", 1);
}

// map_Kd, specular and a point light, which the built-in scenes do not have
// (tests/gl/textured_quad.h).
TEST(GlRenderer, DrawsTexturesSpecularAndPointLightsByTheContract) {
  const Scene scene = testing::textured_quad();
  // The lit modes only (the others ignore materials and lights): each mode is a program for
  // llvmpipe to compile.
  expect_modes_follow_the_contract(scene, "textured quad", 1,
                                   {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong});
  expect_modes_follow_the_contract(scene, "textured quad", 4, {ShadingMode::Phong});
}

// llvmpipe interpolates at the pixel centre even when it shades per sample: without the
// sample rays of gl/programs.h this fails by several percent of the depth.
TEST(GlSamples, EachSampleIsShadedAtItsOwnPosition) {
  expect_modes_follow_the_contract("gen:sphere?tris=2000", 4);
}

TEST(GlRenderer, CullsTheBackFacesRasterCulls) {
  const Scene scene = load_scene("gen:soup?tris=300&seed=4");
  RenderSettings s = small(ShadingMode::TriangleId);
  s.cull_backfaces = true;
  Stats gl_stats, tiled_stats;
  const Frame a = gl::make_gl_renderer()->render(scene, s, gl_stats);
  const Frame b = raster::make_tiled_renderer()->render(scene, s, tiled_stats);
  EXPECT_EQ(gl_stats.count(counter::kTrianglesCulled),
            tiled_stats.count(counter::kTrianglesCulled));
  EXPECT_GT(gl_stats.count(counter::kTrianglesCulled), 0u);
  size_t differ = 0;
  for (size_t i = 0; i < a.sample_count(); ++i) differ += a.triangle[i] != b.triangle[i];
  EXPECT_LE(differ, a.sample_count() / 1000);
}

TEST(GlSamples, FourSamplePositionsAreOurs) {
  const gl::ContextLock lock(2);
  const std::vector<glm::vec2> positions = gl::query_sample_positions(4);
  ASSERT_EQ(positions.size(), 4u);
  const auto ours = sample_pattern_sixteenths(4);
  std::printf("[ figures  ] llvmpipe's 4x positions (GL window coordinates, row 0 = our top):");
  for (size_t s = 0; s < 4; ++s) {
    std::printf(" (%g, %g)", positions[s].x, positions[s].y);
    EXPECT_EQ(positions[s], glm::vec2(ours[s]) / 16.0f) << "sample " << s;
  }
  std::printf("\n");
  EXPECT_EQ(gl::sample_pattern_mismatch(4), "");
  EXPECT_EQ(gl::sample_pattern_mismatch(1), "");
  EXPECT_NE(gl::sample_pattern_mismatch(16), "") << "llvmpipe has no 16-sample mode";
}

TEST(GlSamples, FourSamplesFallWhereRasterPutsThem) {
  // Per sample, not per pixel: each of a pixel's 4 samples has its own id and depth.
  const Scene scene = load_scene("gen:soup?tris=200&seed=2");
  Stats stats;
  const Frame a = gl::make_gl_renderer()->render(scene, small(ShadingMode::TriangleId, 4), stats);
  const Frame b =
      raster::make_tiled_renderer()->render(scene, small(ShadingMode::TriangleId, 4), stats);
  ASSERT_EQ(a.spp, 4);
  size_t covered = 0, differ = 0, mixed_pixels = 0;
  for (size_t p = 0; p < a.sample_count() / 4; ++p) {
    bool mixed = false;
    for (size_t s = 0; s < 4; ++s) {
      const size_t i = 4 * p + s;
      covered += a.triangle[i] != kNoTriangle || b.triangle[i] != kNoTriangle;
      differ += a.triangle[i] != b.triangle[i];
      mixed |= a.triangle[i] != a.triangle[4 * p];
    }
    mixed_pixels += mixed;
  }
  EXPECT_GT(mixed_pixels, 100u) << "edges cross pixels: their samples must differ";
  EXPECT_LE(double(differ), 1e-3 * double(covered));
}

// The framebuffer estimate holds the attachments and the Frame (booked under Framebuffers) and
// the resolve pass's targets at spp > 1 (under Scratch).
TEST(GlRenderer, FramebufferEstimateIsNotBelowWhatTheRenderBooks) {
  const Scene scene = load_scene("gen:sphere?tris=500");
  const auto gl = gl::make_gl_renderer();
  for (const int spp : {1, 4}) {
    SCOPED_TRACE("spp " + std::to_string(spp));
    testing::expect_framebuffers_estimated(*gl, scene, small(ShadingMode::Phong, spp),
                                           {MemoryCategory::Framebuffers, MemoryCategory::Scratch});
  }
}

TEST(GlRenderer, RefusesWhatItCannotDrawByName) {
  using testing::expect_input_error;
  const Scene scene = load_scene("gen:sphere?tris=200");
  const auto gl = gl::make_gl_renderer();
  Stats stats;
  auto render = [&](RenderSettings s) { return [&, s] { gl->render(scene, s, stats); }; };
  RenderSettings s = small(ShadingMode::Phong, 16);
  expect_input_error(render(s), {"gl:llvmpipe", "16 samples per pixel", "at most 4"});
  s = small(ShadingMode::Phong, 2);
  expect_input_error(render(s), {"samples per pixel"});
  s = small(ShadingMode::Phong);
  s.shadows = true;
  expect_input_error(render(s), {"gl:llvmpipe", "shadows"});
  s = small(ShadingMode::Phong);
  s.deferred = true;
  expect_input_error(render(s), {"gl:llvmpipe", "deferred"});
  s = small(ShadingMode::Phong);
  s.collect_cost = true;
  expect_input_error(render(s), {"gl:llvmpipe", "cost"});
  s = small(ShadingMode::Phong);
  s.wireframe = LineAlgorithm::Bresenham;
  expect_input_error(render(s), {"gl:llvmpipe", "wireframe"});
  s = small(ShadingMode::Phong);
  s.options = {{"quality", "high"}};
  expect_input_error(render(s), {"quality"});
  s = small(ShadingMode::Phong, 4);
  s.width = 8000;
  expect_input_error(render(s), {"gl:llvmpipe", "GL_MAX_TEXTURE_SIZE"});
}

// llvmpipe reads LP_NUM_THREADS once; RenderSettings::threads maps onto it (0 every core:
// llvmpipe's default; 1 the calling thread: LP_NUM_THREADS=0), and stats say what it read.
TEST(GlThreads, SettingsThreadsMapToLpNumThreads) {
  EXPECT_EQ(gl::lp_num_threads_for(1), 0);
  EXPECT_EQ(gl::lp_num_threads_for(3), 3);
  Stats stats;
  gl::make_gl_renderer()->render(load_scene("gen:sphere?tris=200"), small(ShadingMode::Phong),
                                 stats);
  const char* value = std::getenv("LP_NUM_THREADS");
  ASSERT_NE(value, nullptr) << "the first render (threads 2) sets it unless the environment did";
  EXPECT_EQ(stats.text["lp_num_threads"], value);
}

// A world point that projects to raster position `raster` at view depth `depth`.
glm::vec3 at_raster(const Camera& camera, glm::vec2 raster, float depth) {
  const Ray ray = camera.ray_through(raster);
  return ray.origin + depth * ray.direction;  // dot(direction, forward) == 1
}

// Two triangles sharing a horizontal edge on the sample row y = 20.5 and two sharing a
// vertical edge on the sample column x = 40.5:
//
//        0                   x = 40.5
//       / \                    |
//   ---+---+--- y = 20.5    2  |  3     samples ON the shared edges go, by the top-left
//       \ /                    |       rule, to the triangle below the horizontal edge (1)
//        1                     |       and to the one right of the vertical edge (3).
TEST(GlFillRule, SamplesOnSharedEdgesGoWhereRasterPutsThem) {
  Scene scene;
  scene.camera.width = 64;
  scene.camera.height = 48;
  const Camera camera(scene.camera);
  auto add = [&](glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const uint32_t base = uint32_t(scene.mesh.positions.size());
    for (glm::vec2 p : {a, b, c}) {
      scene.mesh.positions.push_back(at_raster(camera, p, 2.0f));
      scene.mesh.normals.push_back({0.0f, 0.0f, 1.0f});
    }
    scene.mesh.indices.push_back({base, base + 1, base + 2});
    scene.mesh.materials.push_back(0);
  };
  add({4.2f, 20.5f}, {30.7f, 20.5f}, {17.3f, 6.1f});   // 0: above the row
  add({4.2f, 20.5f}, {30.7f, 20.5f}, {17.3f, 37.9f});  // 1: below it
  add({40.5f, 3.3f}, {40.5f, 44.6f}, {34.1f, 22.2f});  // 2: left of the column
  add({40.5f, 3.3f}, {40.5f, 44.6f}, {58.9f, 23.4f});  // 3: right of it
  RenderSettings s = small(ShadingMode::TriangleId);
  Stats stats;
  const Frame a = gl::make_gl_renderer()->render(scene, s, stats);
  const Frame b = raster::make_tiled_renderer()->render(scene, s, stats);
  for (int x = 6; x <= 28; ++x) {
    EXPECT_EQ(b.triangle[b.index(x, 20)], 1u) << "raster, x " << x;
    EXPECT_EQ(a.triangle[a.index(x, 20)], 1u) << "gl, x " << x;
  }
  for (int y = 6; y <= 40; ++y) {
    EXPECT_EQ(b.triangle[b.index(40, y)], 3u) << "raster, y " << y;
    EXPECT_EQ(a.triangle[a.index(40, y)], 3u) << "gl, y " << y;
  }
  size_t differ = 0;
  for (size_t i = 0; i < a.sample_count(); ++i) differ += a.triangle[i] != b.triangle[i];
  EXPECT_EQ(differ, 0u);
}

// Two quads over the whole view, parallel to it: the farther drawn first, the nearer 2e-6 of
// its depth in front (17 float steps of the view depth at 2, but a sixth of a step of GL's
// window depth z_w = f / (f - n) * (1 - n / d) with near 0.01). Both depth tests compare the
// view depth, so the nearer quad wins everywhere in both; on z_w, GL would tie and keep the
// first drawn.
TEST(GlDepth, TellsApartDepthsItsWindowDepthWouldTie) {
  Scene scene;
  scene.camera.width = 64;
  scene.camera.height = 48;
  scene.camera.near = 0.01f;
  const Camera camera(scene.camera);
  auto add_quad = [&](float depth) {
    const uint32_t base = uint32_t(scene.mesh.positions.size());
    for (glm::vec2 p : {glm::vec2(-8.0f, -8.0f), glm::vec2(72.0f, -8.0f), glm::vec2(72.0f, 56.0f),
                        glm::vec2(-8.0f, 56.0f)}) {
      scene.mesh.positions.push_back(at_raster(camera, p, depth));
      scene.mesh.normals.push_back({0.0f, 0.0f, 1.0f});
    }
    scene.mesh.indices.push_back({base, base + 1, base + 2});
    scene.mesh.indices.push_back({base, base + 2, base + 3});
    scene.mesh.materials.push_back(0);
    scene.mesh.materials.push_back(0);
  };
  add_quad(2.0f * (1.0f + 2e-6f));  // triangles 0 and 1: farther, drawn first
  add_quad(2.0f);                   // triangles 2 and 3: nearer
  for (int spp : {1, 4}) {
    RenderSettings s = small(ShadingMode::TriangleId, spp);
    Stats stats;
    const Frame a = gl::make_gl_renderer()->render(scene, s, stats);
    const Frame b = raster::make_tiled_renderer()->render(scene, s, stats);
    size_t gl_farther = 0, raster_farther = 0;
    for (size_t i = 0; i < a.sample_count(); ++i) {
      gl_farther += a.triangle[i] < 2;
      raster_farther += b.triangle[i] < 2;
      EXPECT_NE(a.triangle[i], kNoTriangle);
    }
    EXPECT_EQ(gl_farther, 0u) << "spp " << spp << " of " << a.sample_count();
    EXPECT_EQ(raster_farther, 0u) << "spp " << spp << " of " << b.sample_count();
  }
}

}  // namespace
}  // namespace rvr
