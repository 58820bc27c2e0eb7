// raycast/camera_rays.h must give exactly Camera::ray_through's rays.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "common/samples.h"
#include "raycast/camera_rays.h"

namespace rvr::raycast {
namespace {

TEST(CameraRays, BitIdenticalToRayThrough) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(-5.0f, 5.0f);
  std::uniform_int_distribution<int> size(1, 2000);
  for (int trial = 0; trial < 200; ++trial) {
    CameraParams p;
    p.eye = {u(rng), u(rng), u(rng)};
    p.target = p.eye + glm::vec3(u(rng), u(rng), u(rng) - 6.0f);
    p.up = {u(rng), 5.0f, u(rng)};
    p.fov_y_degrees = 10.0f + 16.0f * (u(rng) + 5.0f);
    p.width = size(rng);
    p.height = size(rng);
    const Camera camera(p);
    const CameraRays rays(camera);
    for (int k = 0; k < 50; ++k) {
      const int x = std::uniform_int_distribution<int>(0, p.width - 1)(rng);
      const int y = std::uniform_int_distribution<int>(0, p.height - 1)(rng);
      const glm::ivec2 offset = sample_pattern_sixteenths(16)[size_t(k % 16)];
      const glm::vec2 position = sample_position(x, y, offset);
      const Ray expected = camera.ray_through(position);
      const glm::vec3 d = rays.direction(position.x, position.y);
      ASSERT_EQ(std::memcmp(&d, &expected.direction, sizeof d), 0) << "trial " << trial;
      ASSERT_EQ(rays.origin(), expected.origin);
      ASSERT_EQ(rays.t_near(), expected.t_near);
      ASSERT_EQ(rays.t_far(), expected.t_far);
    }
  }
}

}  // namespace
}  // namespace rvr::raycast
