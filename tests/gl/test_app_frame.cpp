// SPDX-License-Identifier: Apache-2.0
// gl/app_frame.h, the performance peer: the image the witness draws, drawn as an application
// draws for speed. Its colour against the witness's on the same scene and view, and what it
// refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/scene/scene_loader.h"
#include "gl/app_frame.h"
#include "gl/context.h"
#include "gl/gl_renderer.h"
#include "tests/common/expect_error.h"
#include "tests/gl/textured_quad.h"

namespace rvr {
namespace {

RenderSettings phong(int width, int height) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.shading = ShadingMode::Phong;
  s.threads = 2;
  return s;
}

// Every pixel the witness covers within 2/255 in every channel of its colour clamped to
// [0, 1] (the 8-bit colour buffer clamps, and rounds by at most 1/510; GL's interpolation of the
// normal differs from shade()'s in the last bits), except where the two disagree on the nearest
// triangle (24-bit against float depth: rare); background elsewhere.
void expect_the_witness_image(const Scene& scene, const std::string& what) {
  SCOPED_TRACE(what);
  const RenderSettings settings = phong(96, 72);
  Stats witness_stats, app_stats;
  const Frame witness = gl::make_gl_renderer()->render(scene, settings, witness_stats);
  Frame app;
  {
    const gl::ContextLock lock(settings.threads);
    gl::AppFrame frame(lock, scene, settings, app_stats);
    EXPECT_EQ(frame.triangles_drawn(), scene.mesh.triangle_count());
    EXPECT_GT(app_stats.memory.peak(MemoryCategory::SceneGeometry), 0);
    EXPECT_EQ(app_stats.memory.peak(MemoryCategory::Framebuffers), 96 * 72 * 8);
    frame.draw();
    frame.read_colour(app);
  }
  EXPECT_EQ(app_stats.memory.current(MemoryCategory::SceneGeometry), 0) << "released";
  ASSERT_EQ(app.sample_count(), witness.sample_count());
  size_t covered = 0, off = 0;
  float worst_background = 0.0f;
  for (size_t i = 0; i < witness.sample_count(); ++i) {
    // an 8-bit buffer holds [0, 1], as the PNG the witness's colour becomes
    const glm::vec3 d = glm::abs(app.color[i] - glm::clamp(witness.color[i], 0.0f, 1.0f));
    const float largest = std::max({d.x, d.y, d.z});
    if (witness.triangle[i] == kNoTriangle) {
      worst_background = std::max(worst_background, largest);
      continue;
    }
    ++covered;
    off += largest > 2.0f / 255.0f;
  }
  EXPECT_GT(covered, witness.sample_count() / 8) << "the scene fills the view";
  EXPECT_LE(worst_background, 0.5f / 255.0f) << "background where the witness covers nothing";
  EXPECT_LE(double(off), 0.002 * double(covered))
      << off << " of " << covered << " covered pixels differ by more than 2/255";
}

TEST(GlAppFrame, DrawsTheWitnesssImage) {
  expect_the_witness_image(load_scene("gen:sphere?tris=2000"), "sphere");
  expect_the_witness_image(load_scene(RVR_SOURCE_DIR "/scenes/cornell_box.json"),
                           "cornell box: materials by triangle");
  expect_the_witness_image(testing::textured_quad(), "textured quad: texture, point light");
}

TEST(GlAppFrame, RefusesWhatItDoesNotDraw) {
  const Scene scene = load_scene("gen:sphere?tris=200");
  const gl::ContextLock lock(2);
  Stats stats;
  RenderSettings four = phong(32, 32);
  four.spp = 4;
  testing::expect_input_error([&] { gl::AppFrame frame(lock, scene, four, stats); },
                              {"Phong at 1 sample per pixel only"});
  RenderSettings flat = phong(32, 32);
  flat.shading = ShadingMode::Flat;
  testing::expect_input_error([&] { gl::AppFrame frame(lock, scene, flat, stats); },
                              {"Phong at 1 sample per pixel only"});
  RenderSettings shadows = phong(32, 32);
  shadows.shadows = true;
  testing::expect_input_error([&] { gl::AppFrame frame(lock, scene, shadows, stats); },
                              {"no shadows"});
  EXPECT_EQ(stats.memory.current(MemoryCategory::SceneGeometry), 0);
}

}  // namespace
}  // namespace rvr
