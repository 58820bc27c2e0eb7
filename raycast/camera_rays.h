#pragma once
// Camera rays for whole packets at once: Camera::ray_through's arithmetic, inline, so the
// compiler can vectorise it over a packet's lanes. The operations are the same as in
// common/camera.cpp, in the same order (and the build forbids FMA contraction), so the rays are
// bit-identical to ray_through's; tests/raycast/test_camera_rays.cpp checks that they stay so.
// (Moving ray_through itself inline into common/camera.h would make this file unnecessary.)
#include <cmath>

#include <glm/glm.hpp>

#include "common/camera.h"

namespace rvr::raycast {

class CameraRays {
 public:
  explicit CameraRays(const Camera& camera) {
    const CameraParams& p = camera.params();
    // The basis and scale as Camera's constructor derives them, in double precision.
    forward_ = glm::normalize(glm::dvec3(p.target) - glm::dvec3(p.eye));
    right_ = glm::normalize(glm::cross(forward_, glm::dvec3(p.up)));
    up_ = glm::cross(right_, forward_);
    tan_half_ = std::tan(glm::radians(double(p.fov_y_degrees)) * 0.5);
    aspect_ = double(p.width) / double(p.height);
    width_ = double(p.width);
    height_ = double(p.height);
    origin_ = p.eye;
    t_near_ = p.near;
    t_far_ = p.far;
  }

  // The direction of the ray through raster position (x, y); dot(direction, forward) == 1.
  glm::vec3 direction(float x, float y) const {
    const double ndc_x = 2.0 * x / width_ - 1.0;
    const double ndc_y = 1.0 - 2.0 * y / height_;
    const double sx = ndc_x * tan_half_ * aspect_;
    const double sy = ndc_y * tan_half_;
    return glm::vec3(forward_ + sx * right_ + sy * up_);
  }

  // Directions for n <= 16 raster positions, into separate x, y, z arrays (a packet's layout).
  // The same arithmetic as direction(), written on scalars so that the compiler vectorises it.
  void directions(const float* x, const float* y, int n, float* dx, float* dy, float* dz) const {
    const double fx = forward_.x, fy = forward_.y, fz = forward_.z;
    const double rx = right_.x, ry = right_.y, rz = right_.z;
    const double ux = up_.x, uy = up_.y, uz = up_.z;
    for (int k = 0; k < n; ++k) {
      const double ndc_x = 2.0 * double(x[k]) / width_ - 1.0;
      const double ndc_y = 1.0 - 2.0 * double(y[k]) / height_;
      const double sx = ndc_x * tan_half_ * aspect_;
      const double sy = ndc_y * tan_half_;
      dx[k] = float(fx + sx * rx + sy * ux);
      dy[k] = float(fy + sx * ry + sy * uy);
      dz[k] = float(fz + sx * rz + sy * uz);
    }
  }

  glm::vec3 origin() const { return origin_; }
  float t_near() const { return t_near_; }
  float t_far() const { return t_far_; }

 private:
  glm::dvec3 forward_, right_, up_;
  double tan_half_, aspect_, width_, height_;
  glm::vec3 origin_;
  float t_near_, t_far_;
};

}  // namespace rvr::raycast
