// SPDX-License-Identifier: Apache-2.0
#pragma once
// One shading function for every renderer and every mode. It consumes a Hit and the hit
// triangle's attributes, nothing else, so two renderers that agree on hits agree on colour.
//
//  flat        face normal, lit at the sample
//  gouraud     lit at the three vertices (vertex normals), colours interpolated
//  phong       interpolated normal, lit at the sample (Blinn-Phong); the default
//  normal      the shading normal as colour, 0.5 * (n + 1)
//  depth       grey: white at the scene's nearest depth, black at its farthest
//  id          a colour hashed from the triangle id
//  barycentric (b0, b1, b2) as (r, g, b)
//
// Lighting is two-sided: normals are turned to face the viewer, since nothing is culled
// unless asked. Colours are linear RGB.
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"
#include "common/shading/hit.h"
#include "common/view/camera.h"

namespace rvr {

// Everything shading needs that is constant over a frame; built once per render.
struct ShadingContext {
  ShadingMode mode = ShadingMode::Phong;
  glm::vec3 eye{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
  std::vector<Light> lights;  // the scene's, or the headlight
  std::span<const Material> materials;
  std::span<const Texture> textures;
  glm::vec3 background{0.0f};
  glm::vec3 ambient{0.08f};
  float depth_lo = 0.0f, depth_hi = 1.0f;  // the depth view's range
};

// depth_lo/hi come from the scene bounds' corners as seen by the camera, clamped to [near, far].
ShadingContext make_shading_context(const Scene& scene, const Camera& camera, ShadingMode mode);

// The colour of a hit. light_visibility, when given, has one entry per context light
// (0 = in shadow, 1 = lit); renderers that trace shadow rays fill it, others pass nothing.
glm::vec3 shade(const ShadingContext& context, const Triangle& triangle, const Hit& hit,
                const float* light_visibility = nullptr);

// Where the hit lies in world space (barycentric interpolation of the positions).
glm::vec3 hit_position(const Triangle& triangle, const Hit& hit);

// The deterministic colour the id view gives a triangle.
glm::vec3 id_color(uint32_t triangle);

}  // namespace rvr
