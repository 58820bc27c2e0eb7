// SPDX-License-Identifier: Apache-2.0
// raycast:embree's packet directions (raycast/embree/camera_rays.h), built from Camera's
// column and row terms, must give exactly Camera::ray_through's rays.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "common/view/samples.h"
#include "raycast/embree/camera_rays.h"

namespace rvr::raycast {
namespace {

// A camera at a random place, looking a random way, with a random fov and image size.
CameraParams random_camera(std::mt19937& rng, int max_size) {
  std::uniform_real_distribution<float> u(-5.0f, 5.0f);
  std::uniform_int_distribution<int> size(1, max_size);
  CameraParams p;
  p.eye = {u(rng), u(rng), u(rng)};
  p.target = p.eye + glm::vec3(u(rng), u(rng), u(rng) - 6.0f);
  p.up = {u(rng), 5.0f, u(rng)};
  p.fov_y_degrees = 10.0f + 16.0f * (u(rng) + 5.0f);
  p.width = size(rng);
  p.height = size(rng);
  return p;
}

// Camera's column and row terms, added and rounded, against ray_through, which is built from
// them: a guard that ray_through stays the sum of the two terms that the tables hold.
TEST(CameraRays, BitIdenticalToRayThrough) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const CameraParams p = random_camera(rng, 2000);
    const Camera camera(p);
    for (int k = 0; k < 50; ++k) {
      const int x = std::uniform_int_distribution<int>(0, p.width - 1)(rng);
      const int y = std::uniform_int_distribution<int>(0, p.height - 1)(rng);
      const glm::ivec2 offset = sample_pattern_sixteenths(16)[size_t(k % 16)];
      const glm::vec2 position = sample_position(x, y, offset);
      const Ray expected = camera.ray_through(position);
      const glm::vec3 d(camera.column_term(position.x) + camera.row_term(position.y));
      ASSERT_EQ(std::memcmp(&d, &expected.direction, sizeof d), 0) << "trial " << trial;
      ASSERT_EQ(camera.eye(), expected.origin);
      ASSERT_EQ(p.near, expected.t_near);
      ASSERT_EQ(p.far, expected.t_far);
    }
  }
}

// The packet directions by table (raycast:embree's), lane by lane against ray_through, for
// packets of 4, 8 and 16 lanes anywhere in random images, lanes past the edge included.
TEST(CameraRays, SampleDirectionsBitIdenticalToRayThrough) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const CameraParams p = random_camera(rng, 700);
    const Camera camera(p);
    const int spp = trial % 2 ? 16 : 1;
    const auto pattern = sample_pattern_sixteenths(spp);
    const SampleDirections table(camera, pattern, p.width, p.height, 16);
    for (int k = 0; k < 40; ++k) {
      const int lanes = 4 << (k % 3);
      const int x0 = std::uniform_int_distribution<int>(0, p.width - 1)(rng);
      const int y0 = std::uniform_int_distribution<int>(0, p.height - 1)(rng);
      const int s = std::uniform_int_distribution<int>(0, spp - 1)(rng);
      float dx[16], dy[16], dz[16];
      table.packet(s, x0, y0, lanes, dx, dy, dz);
      for (int lane = 0; lane < lanes; ++lane) {
        const glm::vec2 position =
            sample_position(x0 + lane % 4, y0 + lane / 4, pattern[size_t(s)]);
        const glm::vec3 expected = camera.ray_through(position).direction;
        const glm::vec3 d(dx[lane], dy[lane], dz[lane]);
        ASSERT_EQ(std::memcmp(&d, &expected, sizeof d), 0)
            << "trial " << trial << " lane " << lane << " at " << x0 << "," << y0;
      }
    }
  }
}

}  // namespace
}  // namespace rvr::raycast
