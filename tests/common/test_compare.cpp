// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/compare/compare.h"
#include "common/frame/frame_files.h"
#include "common/view/samples.h"

namespace rvr {
namespace {

// One triangle filling the lower-left half of a 4x4 image seen head-on:
//  camera at z = 1, fov 90, so z = 0 maps [-1, 1]^2 onto the image.
struct Fixture {
  Scene scene;
  Fixture() {
    scene.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}};
    scene.mesh.normals.assign(3, {0, 0, 1});
    scene.mesh.uvs.assign(3, {0, 0});
    scene.mesh.indices = {{0, 1, 2}};
    scene.mesh.materials = {0};
    scene.camera = CameraParams{{0, 0, 1}, {0, 0, 0}, {0, 1, 0}, 90.0f, 0.1f, 10.0f, 4, 4};
  }
};

TEST(EdgeDistance, IsMeasuredInPixelsToTheProjectedEdges) {
  Fixture f;
  const Camera camera(f.scene.camera);
  const Triangle t = f.scene.mesh.triangle(0);
  // The hypotenuse runs from raster (4, 4) to (0, 0): the diagonal.
  EXPECT_NEAR(edge_distance_pixels(camera, t, {2.0, 2.0}), 0.0, 1e-9);
  EXPECT_NEAR(edge_distance_pixels(camera, t, {1.0, 2.0}), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(edge_distance_pixels(camera, t, {0.5, 3.5}), 0.5, 1e-6);  // the left edge x = 0
}

TEST(EdgeDistance, TrianglesBehindTheEyeAreInfinitelyFar) {
  Fixture f;
  for (glm::vec3& p : f.scene.mesh.positions) p.z = 5.0f;
  const Camera camera(f.scene.camera);
  EXPECT_TRUE(std::isinf(edge_distance_pixels(camera, f.scene.mesh.triangle(0), {2.0, 2.0})));
}

TEST(CompareFrames, IdenticalFramesAgreeEverywhere) {
  Fixture f;
  const Camera camera(f.scene.camera);
  Frame a = Frame::allocate(4, 4, 1, glm::vec3(0.0f), false, nullptr);
  a.triangle[a.index(0, 3)] = 0;
  a.color[a.index(0, 3)] = glm::vec3(1.0f);
  const FrameComparison c = compare_frames(a, a, f.scene, camera);
  EXPECT_EQ(c.samples, 16u);
  EXPECT_EQ(c.covered, 1u);
  EXPECT_EQ(c.id_mismatches, 0u);
  EXPECT_EQ(c.pixels_differing, 0u);
  EXPECT_TRUE(std::isinf(c.psnr_db));
  // JSON has no infinity: the report writes null and says why.
  const nlohmann::json j = c.to_json();
  EXPECT_TRUE(j["psnr_db"].is_null());
  EXPECT_EQ(j["psnr_db_is"], "inf");
  // The covered sample has no finite depth in either frame (the frame's +inf stays).
  EXPECT_TRUE(j["max_depth_difference_relative"].is_null());
  EXPECT_EQ(j["max_depth_difference_relative_is"], "inf");
  EXPECT_EQ(j["rmse_linear"], 0.0);
  EXPECT_FALSE(j.contains("rmse_linear_is"));
}

TEST(CompareFrames, DepthIsComparedWhereBothSeeTheSameTriangle) {
  Fixture f;
  const Camera camera(f.scene.camera);
  Frame a = Frame::allocate(4, 4, 1, glm::vec3(0.0f), false, nullptr);
  a.triangle[a.index(0, 3)] = a.triangle[a.index(1, 3)] = 0;
  a.depth[a.index(0, 3)] = a.depth[a.index(1, 3)] = 1.0f;
  Frame b = a;
  b.depth[b.index(1, 3)] = 1.02f;  // 2% of the larger: 0.02 / 1.02
  b.depth[b.index(2, 2)] = 5.0f;   // no triangle in either: not compared
  const FrameComparison c = compare_frames(a, b, f.scene, camera);
  EXPECT_EQ(c.depth_compared, 2u);
  EXPECT_NEAR(c.max_depth_difference, 0.02 / 1.02, 1e-7);
  EXPECT_NE(c.worst_depth.find("pixel (1, 3) sample 0"), std::string::npos) << c.worst_depth;
  b.depth[b.index(0, 3)] = std::numeric_limits<float>::infinity();  // a hit without a depth
  EXPECT_TRUE(std::isinf(compare_frames(a, b, f.scene, camera).max_depth_difference));
}

TEST(CompareFrames, EdgeTiesAreToldApartFromRealDisagreements) {
  Fixture f;
  const Camera camera(f.scene.camera);
  Frame a = Frame::allocate(4, 4, 1, glm::vec3(0.0f), false, nullptr);
  Frame b = a;
  // Pixel (1, 1) is centred on the hypotenuse: a tie. Pixel (0, 3) is deep inside: a bug.
  a.triangle[a.index(1, 1)] = 0;
  a.triangle[a.index(0, 3)] = 0;
  a.color[a.index(0, 3)] = glm::vec3(1.0f);
  const FrameComparison c = compare_frames(a, b, f.scene, camera);
  EXPECT_EQ(c.id_mismatches, 2u);
  EXPECT_EQ(c.id_mismatches_off_edge, 1u);
  EXPECT_EQ(c.depth_ties, 0u);
  EXPECT_EQ(c.unexplained, 1u);
  EXPECT_NE(c.first_unexplained.find("pixel (0, 3)"), std::string::npos) << c.first_unexplained;
  EXPECT_EQ(c.pixels_differing, 1u);
  EXPECT_EQ(c.max_channel_difference, 255);
  EXPECT_EQ(c.pixel_agreement[1 * 4 + 1], PixelAgreement::EdgeTie);
  EXPECT_EQ(c.pixel_agreement[3 * 4 + 0], PixelAgreement::Unexplained);
  EXPECT_EQ(c.pixel_agreement[0], PixelAgreement::Agree);
  EXPECT_EQ(c.pixel_difference[3 * 4 + 0], 255);
  EXPECT_EQ(c.pixel_difference[0], 0);

  // The picture: the reference dimmed to grey, each disagreement in its kind's colour.
  const Image image = mismatch_image(a, c);
  ASSERT_EQ(image.pixels.size(), 16u);
  EXPECT_EQ(image.pixels[1 * 4 + 1], mismatch_colour(PixelAgreement::EdgeTie));
  EXPECT_EQ(image.pixels[3 * 4 + 0], mismatch_colour(PixelAgreement::Unexplained));
  EXPECT_EQ(image.pixels[0], glm::vec3(0.0f));  // black stays black
  EXPECT_NE(mismatch_colour(PixelAgreement::EdgeTie), mismatch_colour(PixelAgreement::DepthTie));
}

TEST(CompareFrames, APixelShowsItsWorstSample) {
  // 16 samples per pixel; sample 12 lies at x + 0, on the triangle's left edge (raster x = 0)
  // in column 0, and sample 0 at (x + 9/16, y + 9/16), off every edge in pixel (0, 3). Frame a
  // sees the triangle there, frame b nothing.
  Fixture f;
  const Camera camera(f.scene.camera);
  Frame a = Frame::allocate(4, 4, 16, glm::vec3(0.0f), false, nullptr);
  Frame b = a;
  a.triangle[a.index(0, 2, 12)] = 0;  // an edge tie alone
  a.triangle[a.index(0, 3, 12)] = 0;  // an edge tie beside ...
  a.triangle[a.index(0, 3, 0)] = 0;   // ... an unexplained mismatch
  const FrameComparison c = compare_frames(a, b, f.scene, camera);
  EXPECT_EQ(c.id_mismatches, 3u);
  EXPECT_EQ(c.unexplained, 1u);
  EXPECT_EQ(c.pixel_agreement[2 * 4 + 0], PixelAgreement::EdgeTie);
  EXPECT_EQ(c.pixel_agreement[3 * 4 + 0], PixelAgreement::Unexplained);
  EXPECT_EQ(c.pixel_agreement[3 * 4 + 1], PixelAgreement::Agree);
}

TEST(SurfacesCrossNear, FindsTheLineWhereTwoPlanesChangeOrder) {
  // The fixture's triangle lies in z = 0; the second is tilted about the raster line x = 2
  // (world x = 0): nearer than the first left of it, farther right of it.
  //        x = 2
  //   near | far      seen head-on, 4x4 pixels
  Fixture f;
  const Camera camera(f.scene.camera);
  const Triangle flat = f.scene.mesh.triangle(0);
  Triangle tilted = flat;
  tilted.p[0] = {0, -2, 0};
  tilted.p[1] = {0, 2, 0};
  tilted.p[2] = {-1, 0, 0.2f};
  const double tie = 1.0 / 128.0;
  EXPECT_TRUE(surfaces_cross_near(camera, flat, tilted, {2.0 - 0.5 * tie, 1.5}, tie));
  EXPECT_TRUE(surfaces_cross_near(camera, flat, tilted, {2.0 + 0.9 * tie, 1.5}, tie));
  EXPECT_FALSE(surfaces_cross_near(camera, flat, tilted, {2.0 - 2.0 * tie, 1.5}, tie));
  EXPECT_FALSE(surfaces_cross_near(camera, flat, tilted, {0.5, 2.5}, tie));
}

TEST(CompareFrames, SurfacesCrossingNearASampleAreADepthTie) {
  // A second triangle through the fixture's plane z = 0 along world x = 0.251, raster
  // x = 2.502: pixel (2, 3)'s centre lies 0.002 pixel from the crossing, far from every
  // edge, and the two depths there differ by about 1.6e-4, more than 1e-5. Pixel (1, 2) lies
  // a pixel from it, with depths 8% apart.
  Fixture f;
  f.scene.mesh.positions.insert(
      f.scene.mesh.positions.end(),
      {{1.5f, -3.0f, -0.19984f}, {1.5f, 3.0f, -0.19984f}, {-1.0f, 0.0f, 0.20016f}});
  f.scene.mesh.normals.assign(6, {0, 0, 1});
  f.scene.mesh.uvs.assign(6, {0, 0});
  f.scene.mesh.indices.push_back({3, 4, 5});
  f.scene.mesh.materials.push_back(0);
  const Camera camera(f.scene.camera);
  Frame a = Frame::allocate(4, 4, 1, glm::vec3(0.0f), false, nullptr);
  Frame b = a;
  for (const glm::ivec2 pixel : {glm::ivec2(2, 3), glm::ivec2(1, 2)}) {
    a.triangle[a.index(pixel.x, pixel.y)] = 0;
    b.triangle[b.index(pixel.x, pixel.y)] = 1;
  }
  const FrameComparison c = compare_frames(a, b, f.scene, camera);
  EXPECT_EQ(c.id_mismatches_off_edge, 2u);
  EXPECT_EQ(c.depth_ties, 1u);
  EXPECT_EQ(c.pixel_agreement[3 * 4 + 2], PixelAgreement::DepthTie);
  EXPECT_EQ(c.pixel_agreement[2 * 4 + 1], PixelAgreement::Unexplained);
}

TEST(CompareFrames, CrossingSurfacesAreDepthTies) {
  // A second triangle in the same plane: wherever both cover a sample, they lie at one
  // depth and either may win.
  Fixture f;
  f.scene.mesh.positions.insert(f.scene.mesh.positions.end(), {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}});
  f.scene.mesh.normals.assign(6, {0, 0, 1});
  f.scene.mesh.uvs.assign(6, {0, 0});
  f.scene.mesh.indices.push_back({3, 4, 5});
  f.scene.mesh.materials.push_back(0);
  const Camera camera(f.scene.camera);
  Frame a = Frame::allocate(4, 4, 1, glm::vec3(0.0f), false, nullptr);
  Frame b = a;
  a.triangle[a.index(1, 3)] = 0;  // deep inside both triangles
  b.triangle[b.index(1, 3)] = 1;
  const FrameComparison c = compare_frames(a, b, f.scene, camera);
  EXPECT_EQ(c.id_mismatches_off_edge, 1u);
  EXPECT_EQ(c.depth_ties, 1u);
  EXPECT_EQ(c.unexplained, 0u);
  EXPECT_EQ(c.pixel_agreement[3 * 4 + 1], PixelAgreement::DepthTie);
  EXPECT_EQ(mismatch_image(a, c).pixels[3 * 4 + 1], mismatch_colour(PixelAgreement::DepthTie));
  const auto depth = depth_along_sample(camera, f.scene.mesh.triangle(1), {1.5, 3.5});
  ASSERT_TRUE(depth);
  EXPECT_NEAR(*depth, 1.0, 1e-12);
}

}  // namespace
}  // namespace rvr
