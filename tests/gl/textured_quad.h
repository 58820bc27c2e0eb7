// SPDX-License-Identifier: Apache-2.0
#pragma once
// A scene with map_Kd, specular and two lights, one a point light, which the built-in scenes
// do not have: a tilted quad with a 5x3 texture wrapped twice over it.
#include "common/scene/scene.h"

namespace rvr::testing {

inline Scene textured_quad() {
  Scene scene;
  const glm::vec3 corners[4] = {
      {-1.2f, -0.9f, 0.3f}, {1.1f, -1.0f, -0.4f}, {1.0f, 1.0f, -0.2f}, {-1.0f, 1.1f, 0.5f}};
  const glm::vec2 uvs[4] = {{-0.3f, 0.1f}, {1.7f, 0.0f}, {1.8f, 2.1f}, {0.2f, 1.9f}};
  for (int k = 0; k < 4; ++k) {
    scene.mesh.positions.push_back(corners[k]);
    scene.mesh.normals.push_back(glm::normalize(glm::vec3(0.1f * float(k), 0.2f, 1.0f)));
    scene.mesh.uvs.push_back(uvs[k]);
  }
  scene.mesh.indices = {{0, 1, 2}, {0, 2, 3}};
  Material m;
  m.kd = {0.9f, 0.7f, 0.5f};
  m.ks = {0.4f, 0.4f, 0.4f};
  m.ns = 20.0f;
  m.kd_texture = 0;
  scene.materials.push_back(m);
  scene.mesh.materials = {1, 1};
  Texture t;
  t.width = 5;
  t.height = 3;
  for (int i = 0; i < 15; ++i)
    t.texels.push_back({0.1f + 0.06f * float(i), 1.0f - 0.05f * float(i), float(i % 3) / 2.0f});
  scene.textures.push_back(t);
  Light point;
  point.type = Light::Type::Point;
  point.position = {0.5f, 0.8f, 2.0f};
  point.intensity = 4.0f;
  point.color = {1.0f, 0.9f, 0.8f};
  Light sun;
  sun.direction = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
  sun.intensity = 0.5f;
  scene.lights = {point, sun};
  return scene;
}

}  // namespace rvr::testing
