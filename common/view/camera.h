// SPDX-License-Identifier: Apache-2.0
#pragma once
// The camera contract both renderers keep. Every convention lives here, once.
//
//  Raster space: x to the right, y DOWN; image row 0 is the top. Pixel (x, y) covers
//    [x, x+1) x [y, y+1); its centre is (x + 0.5, y + 0.5). Sample offsets: common/view/samples.h.
//  View space: right-handed, the camera at the origin looking down -z, +y up (OpenGL's).
//  Clip space: OpenGL's perspective; w_clip = -z_view, the view depth. NDC z in [-1, 1].
//  Depth: the view-space distance along the camera's forward axis. Both renderers report this
//    number in a Hit; it is neither the ray parameter of a normalised ray nor NDC z.
//  Rays: generated with direction = forward + x*right + y*up, i.e. dot(direction, forward) = 1,
//    so the ray parameter t equals depth and the near and far PLANES are t = near and t = far.
//    A triangle crossing the near plane is cut where the rasterizer's clipper cuts it.
//  Transforms are named destination_from_source; products read right to left.
#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>

namespace rvr {

// The largest coordinate magnitude a scene or camera may use. Float spacing there is about
// 1e-7 of the value, and the renderers' products of coordinates (cross products, squared
// lengths, the watertight test's scaled distance, which grows with the cube) must stay far
// from float's 3.4e38: 1e9 keeps them below 1e28.
inline constexpr double kMaxCoordinate = 1e9;

// The depth range a camera may span: near >= kMinNear and far / near <= kMaxDepthRatio, so
// that 1 / w stays finite in the rasterizer's interpolation and depth keeps its precision.
inline constexpr double kMinNear = 1e-6;
inline constexpr double kMaxDepthRatio = 1e8;

// What a scene file says about the camera, plus the image size the render asks for.
struct CameraParams {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_degrees = 45.0f;  // vertical field of view
  float near = 0.1f;            // near plane distance along forward, > 0
  float far = 1000.0f;          // far plane distance along forward, > near
  int width = 800;              // image size in pixels
  int height = 600;
};

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // not normalised: dot(direction, forward) == 1
  float t_near;         // == near plane distance
  float t_far;          // == far plane distance
};

// A pinhole camera: derived once from CameraParams, then read-only. Ray generation and the
// matrices come from the same numbers, so a world point projects to the raster position whose
// ray passes through it (tests/common/test_camera.cpp checks this to 1e-3 pixel). The basis
// and matrices are derived in double precision and rounded once, so neither path inherits
// the other's float error.
class Camera {
 public:
  explicit Camera(const CameraParams& params);  // throws InputError on a degenerate camera

  const CameraParams& params() const { return params_; }
  int width() const { return params_.width; }
  int height() const { return params_.height; }

  // The ray through raster position (x, y), valid for t in [near, far].
  Ray ray_through(glm::vec2 raster) const {
    return Ray{params_.eye, glm::vec3(column_term(raster.x) + row_term(raster.y)), params_.near,
               params_.far};
  }

  // A ray's direction is forward + sx * right + sy * up, summed left to right in double and
  // rounded once to float: the first two terms depend on the raster x alone, the last on y
  // alone. ray_through adds the two; a table of them per column and per row (raycast:embree's
  // packets) gives every direction with three additions and the same bits, since the build
  // forbids FMA contraction.
  glm::dvec3 column_term(float raster_x) const {
    // Invert raster_from_ndc, then scale the NDC square to the image plane at depth 1.
    const double ndc_x = 2.0 * double(raster_x) / double(params_.width) - 1.0;
    const double sx = ndc_x * tan_half_fov_y_ * aspect_;
    return forward_d_ + sx * right_d_;
  }
  glm::dvec3 row_term(float raster_y) const {
    const double ndc_y = 1.0 - 2.0 * double(raster_y) / double(params_.height);
    const double sy = ndc_y * tan_half_fov_y_;
    return sy * up_d_;
  }

  // World -> raster (x, y) and depth, through the matrices. Only for points with depth > 0.
  glm::vec2 project_to_raster(glm::vec3 world) const;
  glm::dvec2 project_to_raster_exact(glm::dvec3 world) const;  // in double throughout, for checks
  float depth_of(glm::vec3 world) const {
    return float(glm::dot(glm::dvec3(world) - glm::dvec3(params_.eye), forward_d_));
  }

  glm::vec3 eye() const { return params_.eye; }
  glm::vec3 forward() const { return forward_; }  // unit, eye towards target
  glm::vec3 right() const { return right_; }      // unit
  glm::vec3 up() const { return up_; }            // unit, orthogonal to forward and right

  const glm::mat4& view_from_world() const { return view_from_world_; }
  const glm::mat4& clip_from_view() const { return clip_from_view_; }
  const glm::mat4& clip_from_world() const { return clip_from_world_; }

  // NDC (x, y) in [-1, 1] -> raster; y flips because row 0 is the top.
  glm::vec2 raster_from_ndc(glm::vec2 ndc) const {
    return {raster_x_from_ndc(ndc.x, float(params_.width)),
            raster_y_from_ndc(ndc.y, float(params_.height))};
  }
  // The viewport's two formulas, for F a float or a vector of floats in SIMD lanes (the
  // rasterizer's vertex stage), so that every lane gets raster_from_ndc's bits. They are
  // GL's viewport transform, ndc * scale + translate with scale = translate = size / 2 (y's
  // scale negated), rounded as llvmpipe rounds it where the CPU has FMA: one fused
  // multiply-add (its llvm.fmuladd), so that gl:llvmpipe, given raster:tiled's clip
  // positions, snaps every vertex where raster:tiled does (tests/equivalence).
  template <class F>
  static F raster_x_from_ndc(F ndc_x, float width) {
    return fused_multiply_add(ndc_x, 0.5f * width, 0.5f * width);
  }
  template <class F>
  static F raster_y_from_ndc(F ndc_y, float height) {
    return fused_multiply_add(ndc_y, -0.5f * height, 0.5f * height);
  }
  // a * b + c rounded once, lane by lane for a vector (std::fma: exact wherever it runs, one
  // instruction with -march=native on a CPU with FMA).
  template <class F>
  static F fused_multiply_add(F a, float b, float c) {
    if constexpr (sizeof(F) == sizeof(float)) {
      return std::fma(a, b, c);
    } else {
      F r;
      for (size_t l = 0; l < sizeof(F) / sizeof(float); ++l) r[l] = std::fma(a[l], b, c);
      return r;
    }
  }

 private:
  CameraParams params_;
  glm::dvec3 forward_d_, right_d_, up_d_;
  double tan_half_fov_y_, aspect_;
  glm::dmat4 clip_from_world_d_;
  glm::vec3 forward_, right_, up_;
  glm::mat4 view_from_world_, clip_from_view_, clip_from_world_;
};

}  // namespace rvr
