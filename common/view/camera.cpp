// SPDX-License-Identifier: Apache-2.0
#include "common/view/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "common/util/error.h"

namespace rvr {

namespace {
std::string str(glm::vec3 v) {
  return "(" + number_text(v.x) + ", " + number_text(v.y) + ", " + number_text(v.z) + ")";
}
bool finite(glm::vec3 v) {
  auto ok = [](float c) { return std::isfinite(c) && std::abs(c) <= kMaxCoordinate; };
  return ok(v.x) && ok(v.y) && ok(v.z);
}
}  // namespace

Camera::Camera(const CameraParams& p) : params_(p) {
  if (!finite(p.eye) || !finite(p.target) || !finite(p.up))
    throw_input_error("camera: eye, target and up must be finite and within +-1e9, got eye " +
                      str(p.eye) + ", target " + str(p.target) + ", up " + str(p.up));
  if (!(glm::length(p.target - p.eye) > 0.0f))
    throw_input_error("camera: eye and target coincide at " + str(p.eye));
  if (!(p.fov_y_degrees > 0.0f && p.fov_y_degrees < 180.0f))
    throw_input_error("camera: fov must lie in (0, 180) degrees, got " +
                      number_text(p.fov_y_degrees));
  if (!(p.near > 0.0f && p.far > p.near && std::isfinite(p.far)))
    throw_input_error("camera: need 0 < near < far, got near " + number_text(p.near) + ", far " +
                      number_text(p.far));
  // In float, as near is held: the float nearest 1e-6 lies just below it, and a near of
  // 1e-6 (the automatic camera's floor for the smallest scenes) must pass.
  if (p.near < float(kMinNear) || double(p.far) / double(p.near) > kMaxDepthRatio)
    throw_input_error("camera: near " + float_text(p.near) + " and far " + float_text(p.far) +
                      " span too much depth: need near >= " + number_text(kMinNear) +
                      " and far / near <= " + number_text(kMaxDepthRatio));
  if (p.width < 1 || p.height < 1)
    throw_input_error("camera: image size must be at least 1x1, got " + std::to_string(p.width) +
                      "x" + std::to_string(p.height));

  if (!(glm::length(p.up) > 0.0f))
    throw_input_error(
        "camera: up is (0, 0, 0); it must be a direction, the one that points up "
        "in the image");
  forward_d_ = glm::normalize(glm::dvec3(p.target) - glm::dvec3(p.eye));
  const glm::dvec3 side = glm::cross(forward_d_, glm::dvec3(p.up));
  if (!(glm::length(side) > 1e-6 * glm::length(glm::dvec3(p.up))))
    throw_input_error("camera: up " + str(p.up) + " is parallel to the view direction");
  right_d_ = glm::normalize(side);
  up_d_ = glm::cross(right_d_, forward_d_);
  forward_ = glm::vec3(forward_d_);
  right_ = glm::vec3(right_d_);
  up_ = glm::vec3(up_d_);

  tan_half_fov_y_ = std::tan(glm::radians(double(p.fov_y_degrees)) * 0.5);
  aspect_ = double(p.width) / double(p.height);
  const glm::dvec3 eye(p.eye);
  const glm::dmat4 view_from_world = glm::lookAtRH(eye, eye + forward_d_, up_d_);
  const glm::dmat4 clip_from_view = glm::perspectiveRH_NO(glm::radians(double(p.fov_y_degrees)),
                                                          aspect_, double(p.near), double(p.far));
  clip_from_world_d_ = clip_from_view * view_from_world;
  view_from_world_ = glm::mat4(view_from_world);
  clip_from_view_ = glm::mat4(clip_from_view);
  clip_from_world_ = glm::mat4(clip_from_world_d_);
}

glm::vec2 Camera::project_to_raster(glm::vec3 world) const {
  return glm::vec2(project_to_raster_exact(glm::dvec3(world)));
}

glm::dvec2 Camera::project_to_raster_exact(glm::dvec3 world) const {
  const glm::dvec4 clip = clip_from_world_d_ * glm::dvec4(world, 1.0);
  const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * double(params_.width),
          (1.0 - ndc.y) * 0.5 * double(params_.height)};
}

}  // namespace rvr
