// SPDX-License-Identifier: Apache-2.0
// Every shading mode on a real render (raycast:brute, the foundation's end-to-end path) of a
// sphere seen head-on: each mode's defining property holds on the image.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "app/cli/renderers.h"
#include "common/frame/frame_files.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

constexpr int kW = 64, kH = 48;

Frame render_sphere(ShadingMode mode) {
  static const Scene scene = load_scene("gen:sphere?tris=400");
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  s.shading = mode;
  s.threads = 1;
  Stats stats;
  return all_renderers().create("raycast:brute")->render(scene, s, stats);
}

glm::vec3 pixel(const Frame& f, int x, int y) { return f.color[f.index(x, y)]; }

TEST(ShadingOnImages, PhongIsBrightestFacingTheHeadlightAndDarkensToTheRim) {
  const Frame f = render_sphere(ShadingMode::Phong);
  const glm::vec3 centre = pixel(f, kW / 2, kH / 2), rim = pixel(f, kW / 2, 6),
                  corner = pixel(f, 0, 0);
  EXPECT_GT(centre.x, 0.8f);
  EXPECT_LT(rim.x, centre.x * 0.8f);
  EXPECT_EQ(f.triangle[f.index(0, 0)], kNoTriangle);
  EXPECT_EQ(corner, load_scene("gen:sphere?tris=400").background);
}

TEST(ShadingOnImages, FlatGivesOneColourPerTriangle) {
  const Frame f = render_sphere(ShadingMode::Flat);
  std::map<uint32_t, glm::vec3> colour_of;
  for (size_t i = 0; i < f.sample_count(); ++i) {
    if (f.triangle[i] == kNoTriangle) continue;
    auto [it, inserted] = colour_of.emplace(f.triangle[i], f.color[i]);
    if (!inserted) {
      EXPECT_EQ(it->second, f.color[i]) << "triangle " << f.triangle[i];
    }
  }
  EXPECT_GT(colour_of.size(), 50u);
}

TEST(ShadingOnImages, GouraudAndPhongAgreeOnAverageButNotPerPixel) {
  const Frame g = render_sphere(ShadingMode::Gouraud), p = render_sphere(ShadingMode::Phong);
  double sum_g = 0, sum_p = 0;
  int differ = 0;
  for (size_t i = 0; i < g.sample_count(); ++i) {
    sum_g += g.color[i].x;
    sum_p += p.color[i].x;
    differ += std::abs(g.color[i].x - p.color[i].x) > 1e-4f;
  }
  EXPECT_NEAR(sum_g / sum_p, 1.0, 0.05);
  EXPECT_GT(differ, 100);
}

TEST(ShadingOnImages, NormalViewFacesTheCameraAtTheCentre) {
  const Frame f = render_sphere(ShadingMode::Normal);
  const glm::vec3 c = pixel(f, kW / 2, kH / 2);
  EXPECT_NEAR(c.x, 0.5f, 0.08f);
  EXPECT_NEAR(c.y, 0.5f, 0.08f);
  EXPECT_GT(c.z, 0.97f);
  EXPECT_GT(pixel(f, kW / 2, 6).y, 0.8f);  // near the top the normal points up
}

TEST(ShadingOnImages, DepthViewIsWhitestAtTheNearestPoint) {
  const Frame f = render_sphere(ShadingMode::Depth);
  EXPECT_GT(pixel(f, kW / 2, kH / 2).x, pixel(f, kW / 2, 8).x);
  EXPECT_NEAR(f.depth[f.index(kW / 2, kH / 2)], 2.0f, 0.02f);  // the eye is 3 from the centre
}

TEST(ShadingOnImages, IdViewIsTheHashOfEachSamplesTriangle) {
  const Frame f = render_sphere(ShadingMode::TriangleId);
  std::set<uint32_t> ids;
  for (size_t i = 0; i < f.sample_count(); ++i)
    if (f.triangle[i] != kNoTriangle) {
      EXPECT_EQ(f.color[i], id_color(f.triangle[i]));
      ids.insert(f.triangle[i]);
    }
  EXPECT_GT(ids.size(), 50u);
}

TEST(ShadingOnImages, BarycentricWeightsSumToOne) {
  const Frame f = render_sphere(ShadingMode::Barycentric);
  for (size_t i = 0; i < f.sample_count(); ++i)
    if (f.triangle[i] != kNoTriangle) {
      const glm::vec3 b = f.color[i];
      EXPECT_NEAR(b.x + b.y + b.z, 1.0f, 1e-5f);
      EXPECT_GE(std::min({b.x, b.y, b.z}), -1e-5f);
    }
}

TEST(ShadingOnImages, EveryModeSurvivesAPngRoundTrip) {
  testing::TempFolder dir;
  for (const char* name : {"flat", "gouraud", "phong", "normal", "depth", "id", "barycentric"}) {
    const Frame f = render_sphere(*parse_shading_mode(name));
    const Image image = resolve_color(f);
    write_image(dir.path(std::string(name) + ".png"), image);
    const Image back = read_image(dir.path(std::string(name) + ".png"));
    ASSERT_EQ(back.pixels.size(), image.pixels.size());
    int off = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i)
      for (int c = 0; c < 3; ++c)
        off += linear_to_srgb8(back.pixels[i][c]) != linear_to_srgb8(image.pixels[i][c]);
    EXPECT_EQ(off, 0) << name;
  }
}

}  // namespace
}  // namespace rvr
