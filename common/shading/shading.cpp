// SPDX-License-Identifier: Apache-2.0
#include "common/shading/shading.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/scene/texture.h"
#include "common/shading/shading_steps.h"

namespace rvr {

namespace {
using shading_steps::blinn_phong;
using shading_steps::depth_grey;
using shading_steps::face_normal;
using shading_steps::interpolate;
using shading_steps::interpolate_uv;
using shading_steps::light_sample;
using shading_steps::normal_color;
using shading_steps::safe_normalize;
using shading_steps::sees_back;

// Blinn-Phong from every light at one point with one unit normal (already facing the viewer).
glm::vec3 light_point(const ShadingContext& c, const Material& m, glm::vec3 kd, glm::vec3 position,
                      glm::vec3 to_eye, glm::vec3 n, const float* visibility) {
  glm::vec3 color = c.ambient * kd;
  const bool specular = m.ks != glm::vec3(0.0f);
  const glm::vec3 view = specular ? safe_normalize(to_eye) : glm::vec3(0.0f);
  for (size_t i = 0; i < c.lights.size(); ++i)
    if (!visibility || visibility[i] != 0.0f)
      color += blinn_phong(light_sample(c.lights[i], position), c.lights[i].color, kd, m.ks, m.ns,
                           specular, n, view);
  return color;
}

}  // namespace

ShadingContext make_shading_context(const Scene& scene, const Camera& camera, ShadingMode mode) {
  ShadingContext c;
  c.mode = mode;
  c.eye = camera.eye();
  c.forward = camera.forward();
  c.lights = scene.lights;
  if (c.lights.empty()) {
    Light headlight;
    headlight.type = Light::Type::Directional;
    headlight.direction = camera.forward();
    c.lights.push_back(headlight);
  }
  c.materials = scene.materials;
  c.textures = scene.textures;
  c.background = scene.background;
  // The depth view spans the scene's bounding box as this camera sees it.
  const Bounds b = scene.bounds();
  const float near = camera.params().near, far = camera.params().far;
  if (b.empty()) {
    c.depth_lo = near;
    c.depth_hi = far;
  } else {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p{corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y,
                        corner & 4 ? b.hi.z : b.lo.z};
      const float d = camera.depth_of(p);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    c.depth_lo = std::clamp(lo, near, far);
    c.depth_hi = std::clamp(hi, near, far);
    if (!(c.depth_hi > c.depth_lo)) c.depth_hi = c.depth_lo + 1.0f;
  }
  return c;
}

glm::vec3 hit_position(const Triangle& t, const Hit& hit) {
  return interpolate(hit.b1, hit.b2, t.p[0], t.p[1], t.p[2]);
}

glm::vec3 id_color(uint32_t triangle) { return shading_steps::id_color(triangle); }

glm::vec3 shade(const ShadingContext& c, const Triangle& t, const Hit& hit,
                const float* light_visibility) {
  if (!hit.valid()) return c.background;
  const float b0 = 1.0f - hit.b1 - hit.b2;
  switch (c.mode) {
    case ShadingMode::TriangleId: return id_color(hit.triangle);
    case ShadingMode::Barycentric: return {b0, hit.b1, hit.b2};
    case ShadingMode::Depth: return glm::vec3(depth_grey(hit.depth, c.depth_lo, c.depth_hi));
    default: break;
  }

  const Material& m = c.materials[t.material];
  const glm::vec3 position = interpolate(hit.b1, hit.b2, t.p[0], t.p[1], t.p[2]);
  const glm::vec3 to_eye = c.eye - position;
  const glm::vec3 face = face_normal(t.p[0], t.p[1], t.p[2]);
  // Two-sided: the side the viewer sees decides which way every normal of this triangle faces.
  const bool flip = sees_back(face, to_eye);
  auto oriented = [flip](glm::vec3 n) { return flip ? -n : n; };
  const glm::vec3 interpolated = interpolate(hit.b1, hit.b2, t.n[0], t.n[1], t.n[2]);

  if (c.mode == ShadingMode::Normal) return normal_color(oriented(safe_normalize(interpolated)));

  glm::vec3 kd = m.kd;
  if (m.kd_texture >= 0) {
    const glm::vec2 uv = interpolate_uv(hit.b1, hit.b2, t.uv[0], t.uv[1], t.uv[2]);
    kd *= sample_bilinear(c.textures[m.kd_texture], uv);
  }

  switch (c.mode) {
    case ShadingMode::Flat:
      return light_point(c, m, kd, position, to_eye, oriented(safe_normalize(face)),
                         light_visibility);
    case ShadingMode::Gouraud: {
      // Lit at the three vertices, each with its own view direction, then interpolated.
      glm::vec3 color(0.0f);
      const float w[3] = {b0, hit.b1, hit.b2};
      for (int k = 0; k < 3; ++k) {
        glm::vec3 kd_k = m.kd;
        if (m.kd_texture >= 0) kd_k *= sample_bilinear(c.textures[m.kd_texture], t.uv[k]);
        color += w[k] * light_point(c, m, kd_k, t.p[k], c.eye - t.p[k], oriented(t.n[k]),
                                    light_visibility);
      }
      return color;
    }
    default:
      return light_point(c, m, kd, position, to_eye, oriented(safe_normalize(interpolated)),
                         light_visibility);
  }
}

}  // namespace rvr
