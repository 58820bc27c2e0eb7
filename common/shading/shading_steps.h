// SPDX-License-Identifier: Apache-2.0
#pragma once
// The arithmetic of shading, step by step, as inline functions of plain values: shade()
// (common/shading/shading.cpp) and ShadeBatch (common/shading/shade_batch.cpp) are both written
// with them, so a hit shaded one at a time and in a batch of SIMD lanes goes through the same IEEE
// operations in the same order (the build has no FMA contraction) and gets the same bits.
//
// Shading runs once per visible sample: every square root and division here shows up in the
// frame time, so only what the lights need is normalised, and only when they need it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "common/shading/specular_power.h"

namespace rvr::shading_steps {

// c ? a : b, component by component: in a loop over SIMD lanes GCC turns this into blends,
// where `?:` between two glm::vec3 leaves a branch that keeps the loop scalar.
inline glm::vec3 select(bool c, glm::vec3 a, glm::vec3 b) {
  return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z};
}

// v / |v| with one square root and one division; (0, 0, 1) for the zero vector.
inline glm::vec3 safe_normalize(glm::vec3 v) {
  const float length2 = glm::dot(v, v);
  return select(length2 > 0.0f, v * (1.0f / std::sqrt(length2)), glm::vec3(0.0f, 0.0f, 1.0f));
}

// Barycentric interpolation with weights (1 - b1 - b2, b1, b2).
inline glm::vec3 interpolate(float b1, float b2, glm::vec3 a0, glm::vec3 a1, glm::vec3 a2) {
  const float b0 = 1.0f - b1 - b2;
  return b0 * a0 + b1 * a1 + b2 * a2;
}

// The texture coordinates at a point, interpolated as interpolate() does.
inline glm::vec2 interpolate_uv(float b1, float b2, glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2) {
  const float b0 = 1.0f - b1 - b2;
  return b0 * uv0 + b1 * uv1 + b2 * uv2;
}

// The (unnormalised) face normal of the triangle's winding.
inline glm::vec3 face_normal(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
  return glm::cross(p1 - p0, p2 - p0);
}

// Two-sided lighting: whether the viewer (at to_eye from the point) sees the back of the
// face. Only the sign matters, so neither vector is normalised for it.
inline bool sees_back(glm::vec3 face, glm::vec3 to_eye) { return glm::dot(face, to_eye) < 0.0f; }

// Where a light is, seen from a point: the unit vector towards it and the intensity
// arriving; `valid` is false for a point light sitting on the point.
struct LightSample {
  glm::vec3 to_light;
  float intensity;
  bool valid;
};

inline LightSample directional_light(const Light& light) {
  return {-light.direction, light.intensity, true};
}

inline LightSample point_light(const Light& light, glm::vec3 position) {
  const glm::vec3 d = light.position - position;
  const float d2 = glm::dot(d, d);
  return {d * (1.0f / std::sqrt(d2)), light.intensity / d2, d2 > 0.0f};
}

inline LightSample light_sample(const Light& light, glm::vec3 position) {
  return light.type == Light::Type::Directional ? directional_light(light)
                                                : point_light(light, position);
}

// The cosine of the normal and the half vector between the light and the view.
inline float half_vector_cosine(glm::vec3 n, glm::vec3 to_light, glm::vec3 view) {
  return glm::dot(n, safe_normalize(to_light + view));
}

// A light's term from its (diffuse, maybe specular) contribution: zero when the light is
// behind the surface.
inline glm::vec3 light_term(const LightSample& light, glm::vec3 light_color, float n_dot_l,
                            glm::vec3 contribution) {
  const bool lights_it = light.valid & (n_dot_l > 0.0f);  // & not &&: no branch
  return select(lights_it, (light.intensity * light_color) * contribution, glm::vec3(0.0f));
}

// One light's Blinn-Phong term at a point with unit normal n (already facing the viewer);
// `view` is the unit vector to the eye, needed only with `specular`. Zero when the light is
// behind the surface. Written as selects, not early returns, so that a loop over SIMD lanes
// stays one straight run of vector instructions; ShadeBatch takes the same steps apart, and
// raises the powers in a vector loop of their own.
inline glm::vec3 blinn_phong(const LightSample& light, glm::vec3 light_color, glm::vec3 kd,
                             glm::vec3 ks, float ns, bool specular, glm::vec3 n, glm::vec3 view) {
  const float n_dot_l = glm::dot(n, light.to_light);
  glm::vec3 contribution = kd * n_dot_l;
  if (specular) {
    const float n_dot_h = half_vector_cosine(n, light.to_light, view);
    if (n_dot_h > 0.0f) contribution += ks * specular_power(n_dot_h, ns);
  }
  return light_term(light, light_color, n_dot_l, contribution);
}

// The debug views' colours.
inline glm::vec3 normal_color(glm::vec3 n) { return 0.5f * (n + 1.0f); }

inline float depth_grey(float depth, float depth_lo, float depth_hi) {
  const float g = 1.0f - (depth - depth_lo) / (depth_hi - depth_lo);
  return std::clamp(g, 0.0f, 1.0f);
}

// A 32-bit integer hash (Wang's / murmur finaliser) spread over three bytes.
inline glm::vec3 id_color(uint32_t triangle) {
  uint32_t h = triangle * 0x9E3779B1u;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return glm::vec3(float(h & 0xFF), float((h >> 8) & 0xFF), float((h >> 16) & 0xFF)) / 255.0f;
}

}  // namespace rvr::shading_steps
