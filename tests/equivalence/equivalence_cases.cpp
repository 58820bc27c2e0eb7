// SPDX-License-Identifier: Apache-2.0
#include "tests/equivalence/equivalence_cases.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <glm/glm.hpp>
#include <map>
#include <random>

#include "common/scene/generators.h"
#include "tests/equivalence/pipeline_ties.h"

namespace rvr::equivalence {

std::vector<SceneCase> scene_cases() {
  // Every generator (three with fewer triangles than by default, at which most are smaller
  // than a pixel and nearly every sample lies near an edge), drawn at 256x192: the worst view
  // ties on 0.39% of its covered samples (gen:stack's own camera, its quads' diagonals
  // through a row of samples), the others on at most 0.24% (0.78% and 0.58% at 128x96).
  constexpr int kWidth = 256, kHeight = 192;
  const std::map<std::string, std::string> parameters = {
      {"sphere", "?tris=2000"}, {"terrain", "?tris=2000"}, {"plane", "?tris=2000"}};
  std::vector<SceneCase> cases;
  for (const GeneratorKind& kind : generator_kinds()) {
    const auto it = parameters.find(kind.name);
    cases.push_back(
        {"gen:" + kind.name + (it == parameters.end() ? "" : it->second), kWidth, kHeight});
  }
  // scripts/setup.sh installs the bunny (glmark2-data), the Cornell box is in scenes/: a
  // missing one fails when loaded, never a skip. The bunny's 70000 triangles are about a
  // pixel each at 128x96 (up to 1.21% tie) and still 0.51% at 256x192; at 384x288, 0.35%.
  cases.push_back({"/usr/share/glmark2/models/bunny.obj", 384, 288});
  cases.push_back({RVR_SOURCE_DIR "/scenes/cornell_box.json", kWidth, kHeight});
  return cases;
}

void PrintTo(const SceneCase& scene_case, std::ostream* out) {
  *out << scene_case.source << " at " << scene_case.width << "x" << scene_case.height;
}

namespace {

constexpr std::array<ShadingMode, 7> kModes{
    ShadingMode::Flat,  ShadingMode::Gouraud,    ShadingMode::Phong,      ShadingMode::Normal,
    ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric};

bool near_plane_cuts(const Scene& scene, const CameraParams& params) {
  const Camera camera(params);
  for (size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    const Triangle tri = scene.mesh.triangle(t);
    int in_front = 0;
    for (const glm::vec3& p : tri.p) in_front += camera.depth_of(p) >= params.near;
    if (in_front == 1 || in_front == 2) return true;
  }
  return false;
}

CameraParams looking(glm::vec3 eye, glm::vec3 target, float fov, float near, float far) {
  CameraParams p;
  p.eye = eye;
  p.target = target;
  p.fov_y_degrees = fov;
  p.near = near;
  p.far = far;
  return p;
}

}  // namespace

std::vector<View> views_of(const Scene& scene, int width, int height, int random_views,
                           uint64_t seed) {
  const Bounds b = scene.bounds();
  const glm::vec3 c = b.center();
  const float r = 0.5f * glm::length(b.extent());
  std::vector<View> views;
  auto add = [&](std::string name, CameraParams p) {
    p.width = width;
    p.height = height;
    views.push_back({std::move(name), p});
  };

  // Step 1: the fixed views. Offsets off the axes keep symmetric scenes from lining edges
  // up with the sample grid by construction.
  add("scene camera", scene.camera);
  add("outside", looking(c + 3.0f * r * glm::normalize(glm::vec3(0.6f, 0.4f, 1.0f)), c, 45.0f,
                         0.5f * r, 10.0f * r));
  add("inside", looking(c + r * glm::vec3(0.05f, 0.03f, 0.02f),
                        c + r * glm::vec3(1.0f, 0.2f, -0.3f), 90.0f, 0.01f * r, 10.0f * r));
  // Grazing: the eye a few hundredths of the radius off each principal plane through the
  // centre, so that surfaces lying in it are seen edge-on.
  add("grazing xz", looking(c + r * glm::vec3(2.5f, 0.03f, 0.4f), c, 40.0f, 0.2f * r, 10.0f * r));
  add("grazing xy",
      looking(c + r * glm::vec3(0.4f, 0.5f, 0.03f) * 5.0f, c, 40.0f, 0.2f * r, 10.0f * r));
  add("grazing yz", looking(c + r * glm::vec3(0.03f, 0.4f, 2.5f), c, 40.0f, 0.2f * r, 10.0f * r));
  // The near plane through the scene, in front of its centre.
  add("near plane cuts", looking(c + 3.0f * r * glm::normalize(glm::vec3(-0.5f, 0.3f, 1.0f)), c,
                                 50.0f, 2.8f * r, 10.0f * r));

  // Step 2: random views, seeded: mostly from outside, some from inside; a random up; a
  // third with the near plane somewhere through the scene.
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  auto direction = [&] {
    glm::vec3 d;
    do d = {normal(random), normal(random), normal(random)};
    while (glm::length(d) < 1e-3f);
    return glm::normalize(d);
  };
  for (int i = 0; i < random_views; ++i) {
    const bool inside = unit(random) < 0.2f;
    const float distance =
        inside ? r * (0.05f + 0.6f * unit(random)) : r * (1.3f + 2.7f * unit(random));
    const glm::vec3 eye = c + distance * direction();
    const glm::vec3 target = inside ? eye + direction() : c + 0.3f * r * direction();
    CameraParams p = looking(eye, target, 20.0f + 80.0f * unit(random), 0.01f * r, 0.0f);
    const glm::vec3 forward = glm::normalize(target - eye);
    do p.up = direction();
    while (std::abs(glm::dot(p.up, forward)) > 0.9f);
    const float cut_depth = glm::dot(c - eye, forward) + r * (1.6f * unit(random) - 0.8f);
    if (unit(random) < 0.33f && cut_depth > 0.01f * r) p.near = cut_depth;
    p.far = p.near + distance + 4.0f * r;
    add("random " + std::to_string(i), p);
  }

  // Step 3: modes and sample counts in turn; which views the near plane cuts.
  for (size_t i = 0; i < views.size(); ++i) {
    views[i].mode = kModes[i % kModes.size()];
    views[i].spp = (i / kModes.size()) % 2 ? 4 : 1;
    views[i].near_plane_cuts = near_plane_cuts(scene, views[i].camera);
  }
  return views;
}

std::vector<PairContract> renderer_pairs() {
  std::vector<PairContract> pairs;
  // A rasterizer against an exact intersection: every mismatch an edge or depth tie, on at
  // most 0.5% of the covered samples in every view (rvr compare's default; scene_cases
  // picks sizes where snapping flips fewer); colour within 2/255 and depth within 1% where
  // they see the same triangle (the defaults of rvr compare), the barycentric view
  // included: raster:tiled interpolates on the unsnapped triangle (raster/unsnapped.h).
  Thresholds loop_orders;
  loop_orders.max_mismatch_percent = 0.5;
  pairs.push_back({"raycast:embree", "raster:tiled", loop_orders, false, 0, false, false,
                   "ids differ on at most 0.5% of covered samples, none unexplained; colour "
                   "within 2/255 and depth within 1% where the ids agree"});
  // Two ray casters with different watertight tests: ties on edges only (gen:stack lines its
  // quads' diagonals up with a row of samples: about 1%), at most 2%; both intersect in
  // float, so even the barycentric view agrees within 2/255.
  Thresholds ray_casters;
  ray_casters.max_mismatch_percent = 2.0;
  pairs.push_back({"raycast:embree", "raycast:grid", ray_casters, false, 0, false, false,
                   "ids differ on at most 2% of covered samples, none unexplained; colour "
                   "within 2/255 and depth within 1% where the ids agree"});
#ifdef RVR_WITH_GL
  // A production pipeline: both snap vertices to 1/256 pixel and give samples on an edge by
  // the top-left rule, and GL maps raster:tiled's own clip positions to the window as
  // raster:tiled does (one fused multiply-add), inside a viewport four times the image, so
  // that it clips nothing the image shows (gl/gl_frame.h, guard_band_). So where the near
  // plane cuts nothing (GL clips in clip space) the two agree on the id of every covered
  // sample of every view. Colour within 2/255 and depth within 1%: both interpolate on the
  // unsnapped triangle. On a CPU without FMA llvmpipe rounds its viewport product before the
  // add, and a vertex next to a half fixed unit can snap to the neighbouring position: there
  // the contract is 99.99% of the covered samples (one mismatch in a view of fewer than
  // 10000), every mismatch a pipeline tie within 1/128 pixel of an edge (pipeline_ties.h).
  Thresholds pipelines;
  const bool alike = gl_rounds_vertices_alike();
  pipelines.max_mismatch_percent = alike ? 0.0 : 0.01;
  pairs.push_back({"raster:tiled", "gl:llvmpipe", pipelines, true, alike ? 0u : 1u, true, true,
                   alike ? "ids identical on every covered sample of each view the near plane "
                           "does not cut; colour within 2/255 and depth within 1%"
                         : "ids agree on at least 99.99% of covered samples in each view the "
                           "near plane does not cut (one mismatch below 10000 covered "
                           "samples), every mismatch a pipeline tie within 1/128 pixel of an "
                           "edge; colour within 2/255 and depth within 1% where the ids agree"});
#endif
  return pairs;
}

}  // namespace rvr::equivalence
