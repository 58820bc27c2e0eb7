// SPDX-License-Identifier: Apache-2.0
#include "common/scene/scene_loader.h"

#include <algorithm>
#include <filesystem>

#include "common/scene/file_size_limit.h"
#include "common/scene/generators.h"
#include "common/scene/obj_loader.h"
#include "common/util/error.h"
#include "common/view/camera.h"

namespace rvr {

namespace {
std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

void check_exists(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw_input_error(path, 0, "no such file");
  if (std::filesystem::is_directory(path, ec))
    throw_input_error(path, 0, "is a folder, not a scene file");
}

[[noreturn]] void unknown_kind(const std::string& source) {
  throw_input_error(
      source, 0,
      "unknown scene kind: expected a .obj or .json file, or gen:NAME (" + generator_names() + ")");
}
}  // namespace

CameraParams frame_scene(const Bounds& bounds, const std::string& source) {
  if (!bounds.empty() && bounds.lo == bounds.hi) {
    const glm::vec3 p = bounds.lo;
    throw_input_error(source, 0,
                      "every vertex lies at one point (" + number_text(p.x) + ", " +
                          number_text(p.y) + ", " + number_text(p.z) +
                          ") as 32-bit floats: the scene has no extent to frame (vertices "
                          "that differ by less than a float's precision, about 1 part in 1e7 "
                          "of their distance from the origin, become one point; move the model "
                          "nearer the origin)");
  }
  const CameraParams camera = frame_bounds(bounds);
  try {
    (void)Camera(camera);
  } catch (const InputError& e) {
    const glm::vec3 lo = bounds.lo, hi = bounds.hi;
    throw_input_error(source, 0,
                      "the automatic camera cannot frame the scene's bounds (" + number_text(lo.x) +
                          ", " + number_text(lo.y) + ", " + number_text(lo.z) + ") to (" +
                          number_text(hi.x) + ", " + number_text(hi.y) + ", " + number_text(hi.z) +
                          "): " + e.what() +
                          "; give a camera in a JSON scene, or move the scene nearer the origin");
  }
  return camera;
}

Scene load_scene(const std::string& source, const LoadOptions& options) {
  if (source.starts_with("gen:")) return generate_scene(*make_generator(source), source);
  check_exists(source);
  const std::string ext = extension_of(source);
  LoadWarnings warnings(options);
  Scene scene;
  if (ext == ".json") {
    check_file_size(source, options);  // and each OBJ it names, as load_obj reads it
    scene = load_json_scene(source, warnings);
  } else {
    if (ext != ".obj") unknown_kind(source);
    scene.source = source;
    load_obj(source, scene, warnings);
    validate_mesh(scene.mesh, scene.materials.size(), source);
    scene.camera = frame_scene(scene.bounds(), source);  // and, with no lights, the headlight
  }
  scene.warnings = warnings.messages();
  return scene;
}

StreamedScene open_scene_stream(const std::string& source, const LoadOptions& options) {
  StreamedScene out;
  if (source.starts_with("gen:")) {
    auto generator = make_generator(source);
    out.environment = generator->environment();
    out.environment.source = source;
    out.environment.streamed_bounds = generator_bounds(*generator);
    out.triangles = stream_generator(std::move(generator));
    return out;
  }
  check_exists(source);
  if (extension_of(source) != ".obj")
    throw_input_error(source, 0, "only .obj files and gen: scenes can be streamed");
  out.environment.source = source;
  LoadWarnings warnings(options);
  out.triangles = open_obj_stream(source, out.environment, warnings);
  out.environment.warnings = warnings.messages();
  // Frame the bounds the way load_scene does, so both paths see the same camera.
  Bounds bounds;
  out.triangles->for_each_chunk(
      1 << 16, [&](std::span<const Triangle> triangles, std::span<const uint32_t>) {
        for (const Triangle& t : triangles)
          for (const glm::vec3& p : t.p) bounds.grow(p);
      });
  out.environment.camera = frame_scene(bounds, source);
  out.environment.streamed_bounds = bounds;
  return out;
}

}  // namespace rvr
