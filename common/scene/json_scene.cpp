// SPDX-License-Identifier: Apache-2.0
// JSON scene files (docs/scene-format.md): meshes with transforms, camera, lights, shading.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/scene/generators.h"
#include "common/scene/obj_loader.h"
#include "common/scene/scene_loader.h"
#include "common/scene/shading_mode.h"
#include "common/util/error.h"
#include "common/util/json_text.h"
#include "common/view/camera.h"

namespace rvr {

namespace {

using nlohmann::json;

// Reads one JSON object, refusing keys it does not know (a typo must not pass silently).
class Fields {
 public:
  Fields(const std::string& file, std::string where, const json& object)
      : file_(file), where_(std::move(where)), object_(object) {
    if (!object_.is_object()) fail("expected an object");
  }
  ~Fields() noexcept(false) {  // NOLINT(bugprone-exception-escape): throws on an unknown key
    if (std::uncaught_exceptions()) return;
    for (const auto& [key, value] : object_.items())
      if (std::find(known_.begin(), known_.end(), key) == known_.end())
        fail("unknown field '" + key + "'; known fields: " + known_list());
  }
  const json* get(const std::string& key) {
    known_.push_back(key);
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const std::string& message, const std::string& key = "") const {
    const std::string where = key.empty() ? where_ : path(key);
    throw_input_error(file_, 0, where.empty() ? message : where + ": " + message);
  }
  std::string path(const std::string& key) const {
    return where_.empty() ? key : where_ + "." + key;
  }

  // Numbers must be finite and lie in [lo, hi] (by default: what a float holds).
  float number(const std::string& key, float fallback, double lo = -kFloatMax,
               double hi = kFloatMax) {
    const json* v = get(key);
    if (!v) return fallback;
    return to_float(*v, key, lo, hi);
  }
  glm::vec3 vec3(const std::string& key, glm::vec3 fallback, double lo = -kFloatMax,
                 double hi = kFloatMax) {
    const json* v = get(key);
    if (!v) return fallback;
    return to_vec3(*v, key, lo, hi);
  }
  glm::vec3 to_vec3(const json& v, const std::string& key, double lo = -kFloatMax,
                    double hi = kFloatMax) const {
    if (!v.is_array() || v.size() != 3) fail("expected an array of 3 numbers", key);
    glm::vec3 out;
    for (int k = 0; k < 3; ++k) out[k] = to_float(v[k], key, lo, hi);
    return out;
  }
  float to_float(const json& v, const std::string& key, double lo, double hi) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail("expected finite numbers", key);
    const double d = v.get<double>();
    if (d < lo || d > hi)
      fail(number_text(d) + " is out of range [" + number_text(lo) + ", " + number_text(hi) + "]",
           key);
    return float(d);
  }
  static constexpr double kFloatMax = 3.4e38;
  std::string string(const std::string& key, const std::string& fallback) {
    const json* v = get(key);
    if (!v) return fallback;
    if (!v->is_string()) fail("expected a string", key);
    return v->get<std::string>();
  }

 private:
  std::string known_list() const {
    std::string out;
    for (const std::string& k : known_) out += (out.empty() ? "" : ", ") + k;
    return out;
  }
  const std::string& file_;
  std::string where_;
  const json& object_;
  std::vector<std::string> known_;
};

// Positions by the matrix, normals by its inverse transpose. A mirroring transform (negative
// determinant) turns each triangle's winding around, so it is turned back: the front face
// stays the one the normals point out of, for shading and for --cull alike.
void apply_transform(TriangleMesh& mesh, const glm::mat4& world_from_object) {
  const glm::mat3 linear(world_from_object);
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    mesh.positions[v] = glm::vec3(world_from_object * glm::vec4(mesh.positions[v], 1.0f));
    const glm::vec3 n = normal_matrix * mesh.normals[v];
    const float length = glm::length(n);
    mesh.normals[v] = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  if (glm::determinant(linear) < 0.0f)
    for (glm::uvec3& t : mesh.indices) std::swap(t[1], t[2]);
}

void append_scene(Scene& into, Scene&& part, const std::string& name) {
  const uint32_t material_base = uint32_t(into.materials.size());
  const uint32_t texture_base = uint32_t(into.textures.size());
  const uint32_t vertex_base = uint32_t(into.mesh.positions.size());
  for (Material m : part.materials) {
    if (m.kd_texture >= 0) m.kd_texture += int(texture_base);
    into.materials.push_back(m);
  }
  for (Texture& t : part.textures) into.textures.push_back(std::move(t));
  TriangleMesh& dst = into.mesh;
  const TriangleMesh& src = part.mesh;
  MeshPart range{name, dst.triangle_count(), src.triangle_count()};
  dst.positions.insert(dst.positions.end(), src.positions.begin(), src.positions.end());
  dst.normals.insert(dst.normals.end(), src.normals.begin(), src.normals.end());
  dst.uvs.resize(vertex_base, glm::vec2(0.0f));
  if (src.uvs.empty())
    dst.uvs.resize(dst.positions.size(), glm::vec2(0.0f));
  else
    dst.uvs.insert(dst.uvs.end(), src.uvs.begin(), src.uvs.end());
  for (const glm::uvec3& t : src.indices) dst.indices.push_back(t + glm::uvec3(vertex_base));
  for (uint32_t m : src.materials) dst.materials.push_back(m + material_base);
  into.parts.push_back(range);
}

}  // namespace

Scene load_json_scene(const std::string& path, LoadWarnings& warnings) {
  const json root = parse_json_file(path, "a JSON scene file");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  Scene scene;
  scene.source = path;
  scene.materials.clear();
  bool have_camera = false;
  bool allow_empty = false;
  {
    Fields top(path, "", root);
    // An empty scene is an error unless the file says it means one.
    const json* allow = top.get("allow_empty");
    if (allow && !allow->is_boolean()) top.fail("expected true or false", "allow_empty");
    allow_empty = allow && allow->get<bool>();
    const json* meshes = top.get("meshes");
    if (!meshes || !meshes->is_array() || (meshes->empty() && !allow_empty))
      top.fail(allow_empty ? "expected an array" : "expected a non-empty array", "meshes");
    for (size_t i = 0; i < meshes->size(); ++i) {
      Fields m(path, "meshes[" + std::to_string(i) + "]", (*meshes)[i]);
      std::string source = m.string("source", "");
      if (source.empty()) m.fail("needs a \"source\": an .obj path or a gen: URI");
      if (!source.starts_with("gen:") && std::filesystem::path(source).is_relative())
        source = (folder / source).string();
      Scene part;
      part.materials.clear();
      if (source.starts_with("gen:")) {
        part = generate_scene(*make_generator(source), source);
      } else {
        part.materials.push_back(Material{});
        load_obj(source, part, warnings);
      }
      // Transform: world_from_object = translate * rotate * scale, as the file lists them.
      glm::mat4 world_from_object(1.0f);
      world_from_object = glm::translate(world_from_object, m.vec3("translate", glm::vec3(0.0f)));
      if (const json* r = m.get("rotate")) {
        Fields rotate(path, m.path("rotate"), *r);
        const glm::vec3 axis = rotate.vec3("axis", glm::vec3(0.0f, 1.0f, 0.0f));
        const float degrees = rotate.number("degrees", 0.0f, -1e6, 1e6);
        if (!(glm::length(axis) > 0.0f)) rotate.fail("must not be zero", "axis");
        world_from_object =
            glm::rotate(world_from_object, glm::radians(degrees), glm::normalize(axis));
      }
      if (const json* s = m.get("scale")) {
        glm::vec3 scale;
        if (s->is_number())
          scale = glm::vec3(m.to_float(*s, "scale", -1e9, 1e9));
        else
          scale = m.to_vec3(*s, "scale", -1e9, 1e9);
        if (!(std::isfinite(scale.x) && std::isfinite(scale.y) && std::isfinite(scale.z)) ||
            scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f)
          m.fail("must be non-zero and finite", "scale");
        world_from_object = glm::scale(world_from_object, scale);
      }
      apply_transform(part.mesh, world_from_object);
      if (const json* mat = m.get("material")) {
        // One material for the whole mesh, replacing the file's.
        Fields f(path, m.path("material"), *mat);
        Material override_material;
        override_material.name = f.string("name", "meshes[" + std::to_string(i) + "]");
        override_material.kd = f.vec3("kd", override_material.kd, 0.0, 1e6);
        if (glm::any(glm::greaterThan(override_material.kd, glm::vec3(1.0f))))
          warnings.add(path, 0,
                       f.path("kd") + ": a diffuse reflectance above 1 reflects more light " +
                           "than reaches it; drawn as given, brighter than any real surface");
        override_material.ks = f.vec3("ks", override_material.ks, 0.0, 1e6);
        override_material.ns = f.number("ns", override_material.ns, 1e-3, 1e6);
        part.materials.assign(1, override_material);
        part.textures.clear();
        std::fill(part.mesh.materials.begin(), part.mesh.materials.end(), 0u);
      }
      append_scene(scene, std::move(part), source);
    }
    if (scene.materials.empty()) scene.materials.push_back(Material{});

    if (const json* c = top.get("camera")) {
      have_camera = true;
      Fields cam(path, "camera", *c);
      CameraParams& p = scene.camera;
      p.eye = cam.vec3("eye", p.eye);
      p.target = cam.vec3("target", p.target);
      p.up = cam.vec3("up", p.up);
      p.fov_y_degrees = cam.number("fov", p.fov_y_degrees);
      p.near = cam.number("near", p.near);
      p.far = cam.number("far", p.far);
      try {
        (void)Camera(p);  // checked now, so that the message names this file
      } catch (const InputError& e) {
        throw_input_error(path, 0, e.what());
      }
    }
    if (const json* lights = top.get("lights")) {
      if (!lights->is_array()) top.fail("expected an array", "lights");
      for (size_t i = 0; i < lights->size(); ++i) {
        Fields l(path, "lights[" + std::to_string(i) + "]", (*lights)[i]);
        Light light;
        const std::string type = l.string("type", "");
        if (type == "point") {
          light.type = Light::Type::Point;
          light.position = l.vec3("position", light.position);
        } else if (type == "directional") {
          light.type = Light::Type::Directional;
          const glm::vec3 d = l.vec3("direction", light.direction);
          if (!(glm::length(d) > 0.0f)) l.fail("must not be zero", "direction");
          light.direction = glm::normalize(d);
        } else if (type.empty()) {
          l.fail("a light needs a type: \"point\" or \"directional\"", "type");
        } else {
          l.fail("expected \"point\" or \"directional\", got \"" + type + "\"", "type");
        }
        light.color = l.vec3("color", light.color, 0.0, 1e6);
        light.intensity = l.number("intensity", light.intensity, 0.0, 1e30);
        scene.lights.push_back(light);
      }
    }
    scene.background = top.vec3("background", scene.background, 0.0, 1e6);
    const std::string shading = top.string("shading", "phong");
    const auto mode = parse_shading_mode(shading);
    if (!mode)
      top.fail("unknown mode '" + shading + "'; known modes: " + shading_mode_names(), "shading");
    scene.shading = *mode;
  }
  if (scene.mesh.triangle_count() == 0 && !allow_empty)
    throw_input_error(path, 0,
                      "the scene has no triangles (say \"allow_empty\": true if it should)");
  validate_mesh(scene.mesh, scene.materials.size(), path);
  if (!have_camera && scene.mesh.triangle_count() > 0)
    scene.camera = frame_scene(scene.bounds(), path);
  return scene;
}

}  // namespace rvr
