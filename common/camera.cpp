#include "common/camera.h"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "common/error.h"

namespace rvr {

namespace {
std::string str(glm::vec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

Camera::Camera(const CameraParams& p) : params_(p) {
  if (!finite(p.eye) || !finite(p.target) || !finite(p.up))
    throw_input_error("camera: eye, target and up must be finite, got eye " + str(p.eye) +
                      ", target " + str(p.target) + ", up " + str(p.up));
  if (!(glm::length(p.target - p.eye) > 0.0f))
    throw_input_error("camera: eye and target coincide at " + str(p.eye));
  if (!(p.fov_y_degrees > 0.0f && p.fov_y_degrees < 180.0f))
    throw_input_error("camera: fov must lie in (0, 180) degrees, got " +
                      std::to_string(p.fov_y_degrees));
  if (!(p.near > 0.0f && p.far > p.near && std::isfinite(p.far)))
    throw_input_error("camera: need 0 < near < far, got near " + std::to_string(p.near) +
                      ", far " + std::to_string(p.far));
  if (p.width < 1 || p.height < 1)
    throw_input_error("camera: image size must be at least 1x1, got " + std::to_string(p.width) +
                      "x" + std::to_string(p.height));

  forward_ = glm::normalize(p.target - p.eye);
  glm::vec3 side = glm::cross(forward_, p.up);
  if (!(glm::length(side) > 1e-6f * glm::length(p.up)))
    throw_input_error("camera: up " + str(p.up) + " is parallel to the view direction");
  right_ = glm::normalize(side);
  up_ = glm::cross(right_, forward_);

  tan_half_fov_y_ = std::tan(glm::radians(p.fov_y_degrees) * 0.5f);
  aspect_ = float(p.width) / float(p.height);
  view_from_world_ = glm::lookAtRH(p.eye, p.target, up_);
  clip_from_view_ = glm::perspectiveRH_NO(glm::radians(p.fov_y_degrees), aspect_, p.near, p.far);
  clip_from_world_ = clip_from_view_ * view_from_world_;
}

Ray Camera::ray_through(glm::vec2 raster) const {
  // Invert raster_from_ndc, then scale the NDC square to the image plane at depth 1.
  const float ndc_x = 2.0f * raster.x / float(params_.width) - 1.0f;
  const float ndc_y = 1.0f - 2.0f * raster.y / float(params_.height);
  const float x = ndc_x * tan_half_fov_y_ * aspect_;
  const float y = ndc_y * tan_half_fov_y_;
  return Ray{params_.eye, forward_ + x * right_ + y * up_, params_.near, params_.far};
}

glm::vec2 Camera::project_to_raster(glm::vec3 world) const {
  const glm::vec4 clip = clip_from_world_ * glm::vec4(world, 1.0f);
  return raster_from_ndc(glm::vec2(clip) / clip.w);
}

}  // namespace rvr
