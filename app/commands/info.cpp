// SPDX-License-Identifier: Apache-2.0
// rvr info: what a scene holds, and what each renderer expects to need for it; with --json,
// the view contract another renderer needs to draw the same samples (docs/equivalence.md).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/cli/json_document.h"
#include "app/cli/renderers.h"
#include "app/commands/info_command.h"
#include "app/commands/log_lines.h"
#include "app/commands/number_text.h"
#include "common/render/memory_budget.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"
#include "common/view/samples.h"

namespace rvr {

namespace {

nlohmann::json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }

// Four rows of four: rows[r][c] = m[c][r] (glm stores columns), so clip = rows * (x, y, z, 1)
// with the point as a column vector.
nlohmann::json rows(const glm::mat4& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) out.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return out;
}

nlohmann::json sample_patterns() {
  nlohmann::json patterns = nlohmann::json::object();
  for (int spp : {1, 4, 16}) {
    nlohmann::json offsets = nlohmann::json::array();
    for (glm::ivec2 o : sample_pattern_sixteenths(spp))
      offsets.push_back({double(o.x) / 16.0, double(o.y) / 16.0});
    patterns[std::to_string(spp)] = offsets;
  }
  return patterns;
}

nlohmann::json light_json(const Light& light) {
  nlohmann::json j = {{"color", vec(light.color)}, {"intensity", light.intensity}};
  if (light.type == Light::Type::Directional) {
    j["type"] = "directional";
    j["direction"] = vec(light.direction);
  } else {
    j["type"] = "point";
    j["position"] = vec(light.position);
  }
  return j;
}

nlohmann::json shading_json(const Scene& scene, const ShadingContext& shading) {
  nlohmann::json lights = nlohmann::json::array(), materials = nlohmann::json::array();
  for (const Light& light : shading.lights) lights.push_back(light_json(light));
  for (const Material& m : scene.materials)
    materials.push_back(
        {{"name", m.name},
         {"kd", vec(m.kd)},
         {"ks", vec(m.ks)},
         {"ns", m.ns},
         {"kd_texture", m.kd_texture >= 0 ? nlohmann::json(scene.textures[m.kd_texture].path)
                                          : nlohmann::json(nullptr)}});
  return {
      {"contract", "common/shading/shading.h"},
      {"mode", std::string(to_string(shading.mode))},
      {"modes", shading_mode_names()},
      {"colour_space", "linear RGB; PNG files hold 8-bit sRGB, EXR files linear float"},
      {"ambient", vec(shading.ambient)},
      {"background", vec(shading.background)},
      {"headlight", scene.lights.empty()},
      {"lights", lights},
      {"materials", materials},
      {"light_model",
       "ambient * kd + sum over lights of intensity * color * (kd * dot(n, l) + ks * "
       "dot(n, h)^ns), a light counting only where dot(n, l) > 0 and the specular term only "
       "where dot(n, h) > 0; n faces the viewer (two-sided); h = normalize(l + v); point "
       "lights fall off as intensity / distance^2; kd is multiplied by map_Kd sampled "
       "bilinearly"},
      {"depth_view", {{"white_at", shading.depth_lo}, {"black_at", shading.depth_hi}}},
      {"normal_view", "0.5 * (n + 1), n the interpolated normal facing the viewer"},
      {"id_view", "common/shading/shading.cpp id_color: a hash of the triangle id"},
  };
}

}  // namespace

nlohmann::json view_contract_json(const Scene& scene, const RenderSettings& settings) {
  const Camera camera = make_camera(scene, settings);
  const CameraParams& p = camera.params();
  const float w = float(p.width), h = float(p.height);
  return {
      {"size", {{"width", p.width}, {"height", p.height}}},
      {"spp", settings.spp},
      {"camera",
       {{"eye", vec(p.eye)},
        {"target", vec(p.target)},
        {"up", vec(p.up)},
        {"fov_y_degrees", p.fov_y_degrees},
        {"near", p.near},
        {"far", p.far},
        {"forward", vec(camera.forward())},
        {"right", vec(camera.right())},
        {"true_up", vec(camera.up())}}},
      {"matrices",
       {{"order",
         "row-major: each matrix is 4 rows of 4 numbers, applied to a column vector, "
         "clip = clip_from_world * (x, y, z, 1); OpenGL's glUniformMatrix4fv wants "
         "transpose = GL_TRUE for these"},
        {"view_from_world", rows(camera.view_from_world())},
        {"clip_from_view", rows(camera.clip_from_view())},
        {"clip_from_world", rows(camera.clip_from_world())}}},
      {"viewport",
       {{"raster_x", "ndc_x * (0.5 * width) + 0.5 * width, rounded once (a fused multiply-add)"},
        {"raster_y", "ndc_y * (-0.5 * height) + 0.5 * height, rounded once (a fused multiply-add)"},
        {"raster_from_ndc", {{0.5f * w, 0.0f, 0.5f * w}, {0.0f, -0.5f * h, 0.5f * h}, {0, 0, 1}}},
        {"convention",
         "raster x right, y down, row 0 at the top; pixel (x, y) covers [x, x+1) x [y, y+1); "
         "NDC z in [-1, 1] (OpenGL); w_clip is the view depth"}}},
      {"samples",
       {{"positions",
         "sample s of pixel (x, y) lies at (x + offsets[s][0], y + offsets[s][1]) in raster "
         "space; one pattern per sample count (common/view/samples.h)"},
        {"offsets", sample_patterns()},
        {"resolve", "a pixel's colour is the mean of its samples' linear colours"}}},
      {"visibility",
       {{"fill_rule", "top-left: a sample exactly on an edge two triangles share belongs to one"},
        {"near_far",
         "planes at depth near and far: a triangle crossing the near plane is cut there"},
        {"depth", "view depth: dot(p - eye, forward), = w_clip; not NDC z, not the ray length"},
        {"culling", "none unless asked (--cull)"}}},
      {"shading", shading_json(scene, make_shading_context(scene, camera, settings.shading))},
      {"images",
       {{"color", "PNG (8-bit sRGB) or EXR (linear float RGB), width x height"},
        {"id",
         "EXR, one 32-bit unsigned channel per sample in the pattern's order (\"id\" at 1 "
         "spp, \"id0\" .. at more): the triangle's index in the scene's mesh, 4294967295 "
         "where nothing is hit"},
        {"depth",
         "EXR, one float channel per sample (\"Z\" at 1 spp, \"Z0\" .. at more): the view "
         "depth, +inf where nothing is hit"},
        {"no_triangle", kNoTriangle}}},
  };
}

int run_info(const InfoCommand& c, std::ostream& log) {
  check_render_settings(c.settings);
  const Scene scene = load_scene(c.scene, within_reading_limit(c.load, c.settings));
  print_load_warnings(scene, std::cerr);
  if (c.json) {
    RenderSettings settings = c.settings;
    settings.shading = scene.shading;
    nlohmann::json j = view_contract_json(scene, settings);
    j["scene"] = c.scene;
    j["triangles"] = scene.mesh.triangle_count();
    add_document_header(j, kInfoSchemaVersion);
    log << j.dump(2) << "\n";
    return kExitSuccess;
  }
  const Bounds b = scene.bounds();
  log << "scene      " << c.scene << "\n";
  log << "triangles  " << scene.mesh.triangle_count() << "\n";
  log << "vertices   " << scene.mesh.vertex_count() << "\n";
  log << std::setprecision(6);
  if (!b.empty())
    log << "bounds     (" << b.lo.x << ", " << b.lo.y << ", " << b.lo.z << ") to (" << b.hi.x
        << ", " << b.hi.y << ", " << b.hi.z << ")\n";
  log << "materials  " << scene.materials.size() << ":";
  for (const Material& m : scene.materials) log << " " << m.name;
  log << "\ntextures   " << scene.textures.size() << "\n";
  log << "lights     "
      << (scene.lights.empty() ? std::string("headlight") : std::to_string(scene.lights.size()))
      << "\n";
  const CameraParams& cam = scene.camera;
  log << "camera     eye (" << cam.eye.x << ", " << cam.eye.y << ", " << cam.eye.z << ") target ("
      << cam.target.x << ", " << cam.target.y << ", " << cam.target.z << ") fov "
      << cam.fov_y_degrees << " near " << cam.near << " far " << cam.far << "\n";
  log << "shading    " << to_string(scene.shading) << "\n\n";
  log << "expected memory at " << c.settings.width << "x" << c.settings.height << ", "
      << c.settings.spp << " spp:\n";
  const RendererRegistry registry = all_renderers();
  log << "  " << std::left << std::setw(18) << "renderer" << std::setw(12) << "scene"
      << std::setw(14) << "acceleration" << std::setw(14) << "framebuffers" << std::setw(12)
      << "scratch"
      << "total\n";
  for (const std::string& name : registry.names()) {
    const MemoryEstimate e =
        registry.create(name)->estimate_memory(loaded_scene(scene), c.settings);
    log << "  " << std::setw(18) << name << std::setw(12) << megabytes(int64_t(e.scene_bytes))
        << std::setw(14) << megabytes(int64_t(e.acceleration_bytes)) << std::setw(14)
        << megabytes(int64_t(e.framebuffer_bytes)) << std::setw(12)
        << megabytes(int64_t(e.scratch_bytes)) << megabytes(int64_t(e.total())) << "\n";
  }
  return kExitSuccess;
}

}  // namespace rvr
