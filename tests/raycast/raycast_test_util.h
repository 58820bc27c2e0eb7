// SPDX-License-Identifier: Apache-2.0
#pragma once
// Helpers shared by the raycast tests: rendering by name and inline scenes. Comparing two
// frames (ties on edges and at equal depths told apart from real disagreements) is
// common/compare/compare.h's compare_frames.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/compare/compare.h"
#include "common/frame/frame.h"
#include "common/render/registry.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/scene/scene.h"
#include "common/view/samples.h"
#include "raycast/register.h"

namespace rvr::raycast::testing {

inline const RendererRegistry& registry() {
  static const RendererRegistry r = [] {
    RendererRegistry reg;
    register_renderers(reg);
    return reg;
  }();
  return r;
}

inline Frame render(std::string_view renderer, const Scene& scene, const RenderSettings& settings,
                    Stats* stats_out = nullptr) {
  Stats stats;
  Frame frame = registry().create(renderer)->render(scene, settings, stats);
  if (stats_out) {
    stats_out->seconds = stats.seconds;
    stats_out->counters = stats.counters;
    stats_out->memory.merge_peaks_from(stats.memory);
  }
  return frame;
}

inline RenderSettings small_settings(int width, int height, int spp = 1) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  s.threads = 2;
  s.shading = ShadingMode::Phong;
  return s;
}

// A scene from explicit triangles (one vertex triple each), smooth normals generated.
inline Scene triangle_scene(const std::vector<glm::vec3>& corners, CameraParams camera) {
  Scene scene;
  scene.source = "inline";
  for (size_t i = 0; i + 2 < corners.size(); i += 3) {
    const uint32_t base = uint32_t(scene.mesh.positions.size());
    for (int k = 0; k < 3; ++k) scene.mesh.positions.push_back(corners[i + k]);
    scene.mesh.indices.push_back({base, base + 1, base + 2});
    scene.mesh.materials.push_back(0);
  }
  scene.mesh.normals.assign(scene.mesh.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
  generate_smooth_normals(scene.mesh);
  scene.camera = camera;
  return scene;
}

}  // namespace rvr::raycast::testing
