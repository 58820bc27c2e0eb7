#pragma once
// Helpers shared by the raycast tests: rendering by name, inline scenes, and the comparison that
// separates real disagreements from ties (samples on an edge, or two surfaces at one depth,
// within rounding).
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/compare.h"
#include "common/frame.h"
#include "common/registry.h"
#include "common/renderer.h"
#include "common/samples.h"
#include "common/scene.h"
#include "common/stats.h"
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

// Double-precision ray/triangle distance (Moeller-Trumbore), for deciding depth ties.
inline std::optional<double> ray_distance_double(glm::dvec3 o, glm::dvec3 d, const Triangle& t) {
  const glm::dvec3 p0(t.p[0]), p1(t.p[1]), p2(t.p[2]);
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0) return std::nullopt;
  const glm::dvec3 s = o - p0;
  const double u = glm::dot(s, p) / det;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) / det;
  const double slack = 1e-9;
  if (u < -slack || v < -slack || u + v > 1.0 + slack) return std::nullopt;
  return glm::dot(e2, q) / det;
}

struct Agreement {
  uint64_t samples = 0;
  uint64_t mismatches = 0;
  uint64_t edge_ties = 0;   // within kTiePixels of an edge of either candidate
  uint64_t depth_ties = 0;  // both candidates at the same depth within rounding
  uint64_t real = 0;        // disagreements that are neither: bugs
  std::string first_real;   // a description of the first one
};

// A sample this close to an edge (in pixels) may go either way: float rounding of a raster
// position of magnitude ~1000 alone is ~1e-4 pixel.
inline constexpr double kTiePixels = 1.0 / 128.0;

// Compares the triangle ids of two frames of one scene and camera, sample by sample.
inline Agreement compare_ids(const Frame& a, const Frame& b, const Scene& scene,
                             const Camera& camera) {
  Agreement out;
  out.samples = a.sample_count();
  const auto pattern = sample_pattern_sixteenths(a.spp);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int s = 0; s < a.spp; ++s) {
        const size_t i = a.index(x, y, s);
        const uint32_t ia = a.triangle[i], ib = b.triangle[i];
        if (ia == ib) continue;
        ++out.mismatches;
        const glm::vec2 pos = sample_position(x, y, pattern[s]);
        double edge = std::numeric_limits<double>::infinity();
        for (uint32_t id : {ia, ib})
          if (id != kNoTriangle)
            edge = std::min(edge, edge_distance_pixels(camera, scene.mesh.triangle(id), glm::dvec2(pos)));
        if (edge <= kTiePixels) {
          ++out.edge_ties;
          continue;
        }
        // Both hit, at the same distance within rounding (surfaces that cross), or one lies on
        // the near or far plane within rounding: a depth tie.
        const Ray ray = camera.ray_through(pos);
        auto dist = [&](uint32_t id) -> std::optional<double> {
          if (id == kNoTriangle) return std::nullopt;
          return ray_distance_double(glm::dvec3(ray.origin), glm::dvec3(ray.direction),
                                     scene.mesh.triangle(id));
        };
        const auto da = dist(ia), db = dist(ib);
        auto near_plane_tie = [&](std::optional<double> t) {
          return t && (std::abs(*t - ray.t_near) <= 1e-5 * ray.t_near ||
                       std::abs(*t - ray.t_far) <= 1e-5 * ray.t_far);
        };
        if ((da && db && std::abs(*da - *db) <= 1e-5 * std::max(*da, *db)) ||
            near_plane_tie(da) || near_plane_tie(db)) {
          ++out.depth_ties;
          continue;
        }
        if (out.real++ == 0)
          out.first_real = "sample (" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                           std::to_string(s) + "): ids " + std::to_string(ia) + " vs " +
                           std::to_string(ib) + ", edge distance " + std::to_string(edge) + " px";
      }
  return out;
}

}  // namespace rvr::raycast::testing
