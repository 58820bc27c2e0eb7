// SPDX-License-Identifier: Apache-2.0
#pragma once
// A scene with every kind of surface shade() knows and lights of both types, for the tests
// that hold a renderer's shading to shade()'s bits: five materials over the triangles in turn
// (plain, another colour, specular, textured, textured and specular), texture coordinates
// from the positions, a directional light and a point light.
#include <glm/glm.hpp>
#include <string>

#include "common/scene/scene.h"
#include "common/scene/scene_loader.h"

namespace rvr::test {

inline Scene every_surface_scene(const std::string& source = "gen:sphere?tris=3000") {
  Scene scene = load_scene(source);
  Texture texture;
  texture.width = 3;
  texture.height = 2;
  texture.texels = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {0.5f, 0.2f, 0.1f}, {0, 0, 0}};
  scene.textures.push_back(texture);
  scene.materials.push_back(Material{"red", {0.9f, 0.1f, 0.1f}, {0.0f, 0.0f, 0.0f}, 32.0f, -1});
  scene.materials.push_back(Material{"shiny", {0.3f, 0.5f, 0.7f}, {0.5f, 0.5f, 0.5f}, 20.0f, -1});
  scene.materials.push_back(Material{"textured", {1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, 32.0f, 0});
  scene.materials.push_back(
      Material{"textured shiny", {0.8f, 0.9f, 1.0f}, {0.3f, 0.2f, 0.1f}, 9.0f, 0});
  scene.mesh.uvs.clear();
  for (const glm::vec3& p : scene.mesh.positions)
    scene.mesh.uvs.push_back({0.5f + 2.0f * p.x, 0.25f - 1.5f * p.y + p.z});
  const uint32_t materials = uint32_t(scene.materials.size());
  for (size_t t = 0; t < scene.mesh.materials.size(); ++t)
    scene.mesh.materials[t] = uint32_t(t % materials);
  Light sun;
  sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, -0.2f));
  Light lamp;
  lamp.type = Light::Type::Point;
  lamp.position = scene.camera.eye + glm::vec3(0.5f, 1.0f, 0.0f);
  lamp.intensity = 4.0f;
  lamp.color = {1.0f, 0.9f, 0.8f};
  scene.lights = {sun, lamp};
  return scene;
}

}  // namespace rvr::test
