// SPDX-License-Identifier: Apache-2.0
// The camera contract (common/view/camera.h): ray generation and the matrices agree.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/scene/scene.h"
#include "common/util/error.h"
#include "common/view/camera.h"

namespace rvr {
namespace {

CameraParams random_camera(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  std::uniform_real_distribution<float> fov(10.0f, 120.0f);
  std::uniform_int_distribution<int> size(16, 2000);
  CameraParams p;
  p.eye = {u(rng), u(rng), u(rng)};
  do p.target = {u(rng), u(rng), u(rng)};
  while (glm::length(p.target - p.eye) < 1.0f);
  p.up = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
  p.fov_y_degrees = fov(rng);
  p.near = 0.05f;
  p.far = 500.0f;
  p.width = size(rng);
  p.height = size(rng);
  return p;
}

TEST(Camera, RayAndMatricesLandOnTheSameRasterPosition) {
  // A world point on the ray through raster position r projects back to r. The point is
  // formed in double so that only the two paths' own rounding is measured.
  std::mt19937 rng(1234);
  double worst = 0.0;
  for (int c = 0; c < 200; ++c) {
    CameraParams p = random_camera(rng);
    if (std::abs(glm::dot(glm::normalize(p.target - p.eye), p.up)) > 0.99f) continue;
    const Camera camera(p);
    std::uniform_real_distribution<float> x(0.0f, float(p.width)), y(0.0f, float(p.height));
    std::uniform_real_distribution<float> t(0.5f, 50.0f);
    for (int i = 0; i < 50; ++i) {
      const glm::vec2 raster(x(rng), y(rng));
      const Ray ray = camera.ray_through(raster);
      const float depth = t(rng);
      const glm::dvec3 world = glm::dvec3(ray.origin) + double(depth) * glm::dvec3(ray.direction);
      const glm::dvec2 back = camera.project_to_raster_exact(world);
      worst = std::max(worst, glm::length(back - glm::dvec2(raster)));
      EXPECT_NEAR(camera.depth_of(glm::vec3(world)), depth, 1e-4f * (depth + glm::length(world)));
    }
  }
  EXPECT_LT(worst, 1e-3) << "worst round trip error in pixels";
}

TEST(Camera, SeededRandomWorldPointsProjectOntoTheirRays) {
  // The other direction: project a world point, shoot the ray through that raster position,
  // and the point lies on it (its distance to the ray, seen in pixels, is below 1e-3).
  std::mt19937 rng(99);
  for (int c = 0; c < 100; ++c) {
    CameraParams p = random_camera(rng);
    if (std::abs(glm::dot(glm::normalize(p.target - p.eye), p.up)) > 0.99f) continue;
    const Camera camera(p);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 50; ++i) {
      const glm::vec3 world = p.target + 3.0f * glm::vec3(u(rng), u(rng), u(rng));
      const float depth = camera.depth_of(world);
      if (depth < p.near) continue;
      const glm::vec2 raster = camera.project_to_raster(world);
      const Ray ray = camera.ray_through(raster);
      const glm::vec3 on_ray = ray.origin + depth * ray.direction;
      const glm::vec2 error = camera.project_to_raster(on_ray) - raster;
      EXPECT_LT(glm::length(error), 1e-3f);
      // and the world points agree to float precision relative to the depth
      EXPECT_LT(glm::length(on_ray - world), 1e-4f * (depth + glm::length(world)));
    }
  }
}

TEST(Camera, RayParameterIsViewDepth) {
  const Camera camera(CameraParams{{1, 2, 3}, {0, 0, 0}, {0, 1, 0}, 60.0f, 0.5f, 20.0f, 640, 480});
  for (glm::vec2 r : {glm::vec2(0.5f, 0.5f), glm::vec2(320, 240), glm::vec2(639.5f, 479.5f)}) {
    const Ray ray = camera.ray_through(r);
    EXPECT_NEAR(glm::dot(ray.direction, camera.forward()), 1.0f, 1e-6f);
    EXPECT_EQ(ray.t_near, 0.5f);  // the near plane, not a distance along a unit ray
    EXPECT_EQ(ray.t_far, 20.0f);
  }
}

TEST(Camera, RowZeroIsTheTopAndPixelCentresAreAtHalf) {
  const Camera camera(CameraParams{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.1f, 100.0f, 101, 51});
  // The target is at the image centre, which is the centre of pixel (50, 25).
  const glm::vec2 centre = camera.project_to_raster({0, 0, 0});
  EXPECT_NEAR(centre.x, 50.5f, 1e-4f);
  EXPECT_NEAR(centre.y, 25.5f, 1e-4f);
  // A point above the target appears in a row nearer 0, one to the right in a larger column.
  EXPECT_LT(camera.project_to_raster({0, 1, 0}).y, centre.y);
  EXPECT_GT(camera.project_to_raster({1, 0, 0}).x, centre.x);
}

// GL's viewport transform, ndc * size / 2 + size / 2 (y's scale negated), rounded once: the
// one fused multiply-add llvmpipe computes on a CPU with FMA, so that gl:llvmpipe snaps each
// vertex where the rasterizers do (tests/equivalence). Neither (ndc + 1) / 2 * size nor the
// product rounded before the sum gives those bits on every ndc: both differ below.
TEST(Camera, TheViewportIsOneFusedMultiplyAdd) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> ndc(-1.2f, 1.2f);
  int halves_first = 0, product_first = 0;
  for (int i = 0; i < 100000; ++i) {
    const float nx = ndc(rng), ny = ndc(rng);
    const float w = float(193 + i % 1000), h = float(97 + i % 500);  // pixels
    const float x = Camera::raster_x_from_ndc(nx, w), y = Camera::raster_y_from_ndc(ny, h);
    ASSERT_EQ(x, std::fma(nx, 0.5f * w, 0.5f * w)) << nx;
    ASSERT_EQ(y, std::fma(-ny, 0.5f * h, 0.5f * h)) << ny;
    // (all three agree where the size is a power of two: every product is exact then)
    halves_first += y != (1.0f - ny) * 0.5f * h;
    const volatile float product = nx * (0.5f * w);  // rounded, whatever the compiler fuses
    product_first += x != product + 0.5f * w;
  }
  EXPECT_GT(halves_first, 0);
  EXPECT_GT(product_first, 0);
}

TEST(Camera, NearAndFarAreInTheProjectionToo) {
  const Camera camera(CameraParams{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 10.0f, 64, 64});
  auto ndc_z = [&](float depth) {
    const glm::vec4 clip = camera.clip_from_world() * glm::vec4(0.1f, 0.1f, -depth, 1.0f);
    EXPECT_NEAR(clip.w, depth, 1e-5f);  // w_clip is the view depth
    return clip.z / clip.w;
  };
  EXPECT_NEAR(ndc_z(0.5f), -1.0f, 1e-5f);
  EXPECT_NEAR(ndc_z(10.0f), 1.0f, 1e-5f);
}

// The depth-range rule holds as written for the floats a camera holds: a near of 1e-6 (whose
// float lies just below 1e-6) passes, and a scene small enough that the automatic camera's
// near reaches that floor can be framed.
TEST(Camera, ANearOfExactlyTheMinimumIsAccepted) {
  CameraParams p;
  p.near = 1e-6f;
  p.far = 1.0f;
  EXPECT_NO_THROW((void)Camera(p));
  Bounds tiny;
  tiny.grow(glm::vec3(0.0f));
  tiny.grow(glm::vec3(1e-7f, 1e-7f, 1e-7f));
  EXPECT_NO_THROW((void)Camera(frame_bounds(tiny)));
  p.near = 9.99e-7f;
  try {
    (void)Camera(p);
    ADD_FAILURE() << "near 9.99e-7 passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("near 9.99e-07 and far 1 span too much depth: need "
                                         "near >= 1e-06"),
              std::string::npos)
        << e.what();
  }
}

TEST(Camera, DegenerateCamerasAreInputErrors) {
  CameraParams p;
  p.target = p.eye;
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.up = glm::normalize(p.target - p.eye);
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.near = 0.0f;
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.far = p.near;
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.fov_y_degrees = 180.0f;
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.eye.x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.eye.x = 1e12f;  // beyond kMaxCoordinate
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.near = 1e-30f;  // 1 / w would overflow in the rasterizer
  EXPECT_THROW(Camera{p}, InputError);
  p = CameraParams{};
  p.near = 1e-3f;
  p.far = 1e6f;  // a depth ratio of 1e9
  EXPECT_THROW(Camera{p}, InputError);
}

}  // namespace
}  // namespace rvr
