// SPDX-License-Identifier: Apache-2.0
// OBJ + MTL: the OBJ's statements through our own checked reader (obj_text.h), the MTL's
// through tinyobjloader (https://github.com/tinyobjloader/tinyobjloader) after a check of its
// numbers; in memory (load_obj) and as a stream of triangles that never holds the mesh
// (open_obj_stream).
//
// Both paths triangulate a polygon the same way, by ear clipping (polygon_triangulation.h),
// and number triangles in file order, so a streamed OBJ and a loaded one give the same
// triangle ids.
#include "common/scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "common/scene/file_size_limit.h"
#include "common/scene/model_paths.h"
#include "common/scene/obj_text.h"
#include "common/scene/polygon_triangulation.h"
#include "common/scene/texture.h"
#include "common/scene/triangle_id.h"
#include "common/util/error.h"

namespace rvr {

namespace {

std::filesystem::path folder_of(const std::string& path) {
  return std::filesystem::path(path).parent_path();
}

// A material as tinyobjloader read it, and the MTL file it came from.
struct MtlMaterial {
  tinyobj::material_t material;
  std::string mtl_path;
};

// Every material of every `mtllib`, in order. A library name may hold spaces ("mtllib my
// materials.mtl"); only when no file has the whole name is it read as several names.
std::vector<MtlMaterial> read_material_libraries(const std::string& obj_path,
                                                 const ObjTextFacts& facts,
                                                 LoadWarnings& warnings) {
  std::vector<MtlMaterial> out;
  std::vector<std::string> read;  // each library once
  for (const ObjTextFacts::Statement& library : facts.material_libraries) {
    std::vector<std::filesystem::path> files;
    // A path written on another machine: the file of its name beside the OBJ, said.
    auto here_or_beside = [&](const std::string& name) {
      std::optional<std::filesystem::path> file = find_model_file(folder_of(obj_path), name);
      if (file) return file;
      file = find_foreign_model_file(folder_of(obj_path), name);
      if (file)
        warnings.add(obj_path, library.line,
                     "material library path '" + name + "' is not on this machine; using " +
                         file->string() + ", the file of that name beside the model");
      return file;
    };
    if (auto whole = here_or_beside(library.argument)) {
      files.push_back(*whole);
    } else {
      std::istringstream names(library.argument);
      for (std::string name; names >> name;) {
        auto file = here_or_beside(name);
        if (!file)
          throw_input_error(
              obj_path, library.line,
              "material library '" + name + "' not found in " +
                  (folder_of(obj_path).empty() ? std::string(".") : folder_of(obj_path).string()));
        files.push_back(*file);
      }
    }
    for (const std::filesystem::path& file : files) {
      if (std::find(read.begin(), read.end(), file.string()) != read.end()) continue;
      read.push_back(file.string());
      for (const ObjTextFacts::Statement& w : validate_mtl_text(file.string()))
        warnings.add(file.string(), w.line, w.argument);
      const std::unique_ptr<std::istream> in = open_model_text(file.string());
      std::vector<tinyobj::material_t> materials;
      std::map<std::string, int> index;
      std::string warn, err;
      tinyobj::LoadMtl(&index, &materials, in.get(), &warn, &err);
      if (!err.empty()) throw_input_error(file.string(), 0, err.substr(0, err.find('\n')));
      for (tinyobj::material_t& m : materials) out.push_back({std::move(m), file.string()});
    }
  }
  return out;
}

// Appends the materials to the scene, textures resolved against their MTL's folder (then the
// OBJ's), and returns each name's scene index. A texture that is not there is a warning, and
// the material keeps its Kd.
std::map<std::string, uint32_t> append_materials(const std::vector<MtlMaterial>& materials,
                                                 const std::string& obj_path, Scene& scene,
                                                 LoadWarnings& warnings) {
  std::map<std::string, uint32_t> index_of;
  std::map<std::string, int> texture_index;
  for (size_t i = 0; i < scene.textures.size(); ++i) texture_index[scene.textures[i].path] = int(i);
  for (const auto& [src, mtl_path] : materials) {
    Material m;
    m.name = src.name;
    m.kd = {src.diffuse[0], src.diffuse[1], src.diffuse[2]};
    m.ks = {src.specular[0], src.specular[1], src.specular[2]};
    m.ns = src.shininess > 0.0f ? src.shininess : 1.0f;
    if (!src.diffuse_texname.empty()) {
      auto texture = find_model_file(folder_of(mtl_path), src.diffuse_texname);
      if (!texture) texture = find_model_file(folder_of(obj_path), src.diffuse_texname);
      if (!texture) {
        texture = find_foreign_model_file(folder_of(mtl_path), src.diffuse_texname);
        if (!texture) texture = find_foreign_model_file(folder_of(obj_path), src.diffuse_texname);
        if (texture)
          warnings.add(mtl_path, 0,
                       "material '" + src.name + "': texture path '" + src.diffuse_texname +
                           "' is not on this machine; using " + texture->string() +
                           ", the file of that name beside the model");
      }
      const tinyobj::texture_option_t& option = src.diffuse_texopt;
      if (option.scale[0] != 1 || option.scale[1] != 1 || option.scale[2] != 1 ||
          option.origin_offset[0] != 0 || option.origin_offset[1] != 0 ||
          option.origin_offset[2] != 0)
        warnings.add(mtl_path, 0,
                     "material '" + src.name + "': map_Kd's -s and -o (texture scale and " +
                         "offset) are not applied; the texture is drawn unscaled");
      if (!texture) {
        warnings.add(mtl_path, 0,
                     "material '" + src.name + "': texture '" + src.diffuse_texname +
                         "' not found; its Kd is used");
      } else {
        auto it = texture_index.find(texture->string());
        if (it == texture_index.end()) {
          scene.textures.push_back(load_texture(texture->string()));
          it = texture_index.emplace(texture->string(), int(scene.textures.size()) - 1).first;
        }
        m.kd_texture = it->second;
      }
    }
    index_of.emplace(m.name, uint32_t(scene.materials.size()));
    scene.materials.push_back(m);
  }
  return index_of;
}

// Materials, warnings and checks both paths share: reads the OBJ once (with `visitor`), then
// its libraries; returns each material name's scene index.
std::map<std::string, uint32_t> load_materials(const std::string& path, const ObjTextFacts& facts,
                                               Scene& scene, LoadWarnings& warnings) {
  if (facts.faces == 0)
    throw_input_error(
        path, 0,
        "has no faces (" + std::to_string(facts.positions) + " vertices): nothing to render");
  if (facts.triangles >= kNoTriangle)
    throw_input_error(path, 0, "too many triangles for 32-bit ids");
  for (const ObjTextFacts::Statement& w : facts.warnings) warnings.add(path, w.line, w.argument);
  if (facts.lines_and_points > 0)
    warnings.add(
        path, 0,
        std::to_string(facts.lines_and_points) + " line and point statements (l, p) are not drawn");
  std::map<std::string, uint32_t> index_of =
      append_materials(read_material_libraries(path, facts, warnings), path, scene, warnings);
  // A texture needs texture coordinates to be mapped.
  for (const auto& [name, uvless] : facts.faces_without_uv) {
    const auto it = index_of.find(name);
    if (it == index_of.end() || scene.materials[it->second].kd_texture < 0) continue;
    const bool one = uvless.count == 1;
    warnings.add(path, uvless.first_line,
                 std::to_string(uvless.count) + (one ? " face" : " faces") +
                     " of textured material '" + name + (one ? "' has" : "' have") +
                     " no texture coordinates (vt): its texture cannot be mapped onto " +
                     (one ? "it, and it is" : "them, and they are") +
                     " drawn in the texture's colour at uv (0, 0)");
  }
  // A material the libraries lack would be a silently wrong image; with no library at all,
  // the file was exported without one, and the default material is what it can have.
  for (const ObjTextFacts::Statement& used : facts.materials_used) {
    if (index_of.count(used.argument)) continue;
    if (!facts.material_libraries.empty())
      throw_input_error(path, used.line,
                        "material '" + used.argument + "' not found in the material library");
    warnings.add(path, used.line,
                 "usemtl '" + used.argument + "' with no mtllib: the default material is used");
    break;  // once is enough
  }
  return index_of;
}

// The triangles of one face, as corner numbers, by ear clipping.
void triangulate_face(std::span<const ObjCorner> corners, const std::vector<glm::vec3>& positions,
                      std::vector<glm::vec3>& scratch,
                      std::vector<std::array<uint32_t, 3>>& triangles) {
  triangles.clear();
  if (corners.size() == 3) {
    triangles.push_back({0, 1, 2});
    return;
  }
  scratch.clear();
  for (const ObjCorner& c : corners) scratch.push_back(positions[size_t(c.position)]);
  triangulate_polygon(scratch, triangles);
}

// The material a usemtl selects: the default (0) for a name no library has.
uint32_t material_named(const std::map<std::string, uint32_t>& index_of, const std::string& name) {
  const auto it = index_of.find(name);
  return it == index_of.end() ? 0u : it->second;
}

struct VertexKey {
  int64_t position, normal, uv;
  bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    return (size_t(k.position) * 0x9E3779B97F4A7C15ull) ^
           (size_t(k.normal) * 0xC2B2AE3D27D4EB4Full) ^ size_t(k.uv);
  }
};

// Builds the mesh: one vertex per distinct (position, normal, uv) triple.
class MeshBuilder final : public ObjVisitor {
 public:
  MeshBuilder(TriangleMesh& mesh, const std::map<std::string, uint32_t>& materials)
      : mesh_(mesh), material_of_(materials), vertex_base_(mesh.positions.size()) {
    mesh_.uvs.resize(mesh_.positions.size(), glm::vec2(0.0f));  // uvs are kept for every vertex
  }
  void position(glm::vec3 p) override { positions_.push_back(p); }
  void normal(glm::vec3 n) override { normals_.push_back(n); }
  void uv(glm::vec2 t) override { uvs_.push_back(t); }
  void use_material(const std::string& name) override {
    material_ = material_named(material_of_, name);
  }
  void face(std::span<const ObjCorner> corners) override {
    triangulate_face(corners, positions_, scratch_, triangles_);
    for (const auto& t : triangles_) {
      mesh_.indices.emplace_back(vertex(corners[t[0]]), vertex(corners[t[1]]),
                                 vertex(corners[t[2]]));
      mesh_.materials.push_back(material_);
    }
  }

  // Smooth normals where the file has none, computed over OBJ positions, so vertices split
  // only by their uv still share one normal.
  void finish(size_t first_triangle) {
    if (std::find(needs_normal_.begin(), needs_normal_.end(), 1) == needs_normal_.end()) return;
    std::vector<glm::uvec3> obj_triangles;
    obj_triangles.reserve(mesh_.triangle_count() - first_triangle);
    for (size_t t = first_triangle; t < mesh_.triangle_count(); ++t) {
      const glm::uvec3 i = mesh_.indices[t];
      obj_triangles.emplace_back(position_of_[i[0] - vertex_base_],
                                 position_of_[i[1] - vertex_base_],
                                 position_of_[i[2] - vertex_base_]);
    }
    const std::vector<glm::vec3> normals = smooth_normals(positions_, obj_triangles);
    for (size_t v = 0; v < needs_normal_.size(); ++v)
      if (needs_normal_[v]) mesh_.normals[vertex_base_ + v] = normals[position_of_[v]];
  }

 private:
  uint32_t vertex(const ObjCorner& c) {
    const VertexKey key{c.position, c.normal, c.uv};
    auto [it, inserted] = vertex_of_.try_emplace(key, uint32_t(mesh_.positions.size()));
    if (!inserted) return it->second;
    mesh_.positions.push_back(positions_[size_t(c.position)]);
    if (c.normal >= 0) {
      const glm::vec3 n = normals_[size_t(c.normal)];
      const float length = glm::length(n);
      mesh_.normals.push_back(length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f));
    } else {
      mesh_.normals.emplace_back(0.0f);
    }
    needs_normal_.push_back(char(c.normal < 0));
    position_of_.push_back(uint32_t(c.position));
    mesh_.uvs.push_back(c.uv >= 0 ? uvs_[size_t(c.uv)] : glm::vec2(0.0f));
    return it->second;
  }

  TriangleMesh& mesh_;
  const std::map<std::string, uint32_t>& material_of_;
  const size_t vertex_base_;
  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec2> uvs_;
  uint32_t material_ = 0;
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> vertex_of_;
  std::vector<char> needs_normal_;     // per new vertex: the file gave it no normal
  std::vector<uint32_t> position_of_;  // per new vertex: its OBJ position index
  std::vector<glm::vec3> scratch_;
  std::vector<std::array<uint32_t, 3>> triangles_;
};

}  // namespace

void check_obj_path(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw_input_error(path, 0, "no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw_input_error(path, 0, "is not a file");
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj") throw_input_error(path, 0, "expected an .obj mesh");
}

void load_obj(const std::string& path, Scene& scene, LoadWarnings& warnings) {
  check_obj_path(path);
  check_file_size(path, warnings.options());
  // The materials first (the faces refer to them by name), from a pass that also checks.
  const ObjTextFacts facts = validate_obj_text(path);
  const std::map<std::string, uint32_t> material_of = load_materials(path, facts, scene, warnings);
  const size_t first_triangle = scene.mesh.triangle_count();
  MeshBuilder builder(scene.mesh, material_of);
  read_obj_text(path, builder);
  builder.finish(first_triangle);
  scene.parts.push_back(
      MeshPart{path, first_triangle, scene.mesh.triangle_count() - first_triangle});
}

// ---- Streaming --------------------------------------------------------------------------
// Opening the stream keeps the positions and materials; each for_each_chunk is a pass over
// the faces, emitting triangles with face normals (the file's normals are not kept: that is
// the point of streaming).

namespace {

class PositionCollector final : public ObjVisitor {
 public:
  void position(glm::vec3 p) override { positions.push_back(p); }
  std::vector<glm::vec3> positions;
};

class ObjStream final : public TriangleStream {
 public:
  ObjStream(std::string path, std::vector<glm::vec3> positions,
            std::map<std::string, uint32_t> materials, uint64_t triangles)
      : path_(std::move(path)),
        positions_(std::move(positions)),
        material_of_(std::move(materials)),
        triangles_(triangles) {}

  void for_each_chunk(size_t max_chunk, const ChunkConsumer& consume) override {
    class Pass final : public ObjVisitor {
     public:
      Pass(const ObjStream& stream, const ChunkConsumer& consume, size_t max_chunk)
          : stream_(stream), consume_(consume), triangles_(std::max<size_t>(1, max_chunk)) {
        ids_.resize(triangles_.size());
      }
      void use_material(const std::string& name) override {
        material_ = material_named(stream_.material_of_, name);
      }
      void face(std::span<const ObjCorner> corners) override {
        triangulate_face(corners, stream_.positions_, scratch_, face_triangles_);
        for (const auto& f : face_triangles_) {
          Triangle& t = triangles_[count_];
          for (int c = 0; c < 3; ++c) t.p[c] = stream_.positions_[size_t(corners[f[c]].position)];
          glm::vec3 normal = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
          const float length = glm::length(normal);
          normal = length > 0.0f ? normal / length : glm::vec3(0.0f, 0.0f, 1.0f);
          for (int c = 0; c < 3; ++c) {
            t.n[c] = normal;
            t.uv[c] = glm::vec2(0.0f);
          }
          t.material = material_;
          ids_[count_] = next_id_++;
          if (++count_ == triangles_.size()) flush();
        }
      }
      void flush() {
        if (count_ == 0) return;
        consume_(std::span<const Triangle>(triangles_.data(), count_),
                 std::span<const uint32_t>(ids_.data(), count_));
        count_ = 0;
      }

     private:
      const ObjStream& stream_;
      const ChunkConsumer& consume_;
      std::vector<Triangle> triangles_;
      std::vector<uint32_t> ids_;
      size_t count_ = 0;
      uint32_t next_id_ = 0;
      uint32_t material_ = 0;
      std::vector<glm::vec3> scratch_;
      std::vector<std::array<uint32_t, 3>> face_triangles_;
    } pass(*this, consume, max_chunk);
    read_obj_text(path_, pass);
    pass.flush();
  }
  uint64_t size_hint() const override { return triangles_; }
  uint64_t resident_bytes() const override { return positions_.capacity() * sizeof(glm::vec3); }

 private:
  std::string path_;
  std::vector<glm::vec3> positions_;
  std::map<std::string, uint32_t> material_of_;
  uint64_t triangles_;
};

}  // namespace

std::unique_ptr<TriangleStream> open_obj_stream(const std::string& path, Scene& environment,
                                                LoadWarnings& warnings) {
  check_obj_path(path);
  check_file_size(path, warnings.options());
  PositionCollector collect;
  const ObjTextFacts facts = read_obj_text(path, collect);
  std::map<std::string, uint32_t> material_of = load_materials(path, facts, environment, warnings);
  for (const Material& m : environment.materials)
    if (m.kd_texture >= 0)
      warnings.add(path, 0,
                   "material '" + m.name +
                       "' is textured, but a stream keeps no texture coordinates: streamed, "
                       "its faces are drawn in the texture's colour at uv (0, 0)");
  return std::make_unique<ObjStream>(path, std::move(collect.positions), std::move(material_of),
                                     facts.triangles);
}

}  // namespace rvr
