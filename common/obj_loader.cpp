// OBJ + MTL through tinyobjloader (https://github.com/tinyobjloader/tinyobjloader), in memory
// (load_obj) and as a stream of triangles that never holds the mesh (open_obj_stream).
//
// Both paths triangulate a polygon the same way, as a fan from its first vertex (OBJ
// exporters write convex polygons), and number triangles in file order, so a streamed OBJ
// and a loaded one give the same triangle ids.
#include "common/obj_loader.h"

#include <tiny_obj_loader.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <unordered_map>

#include "common/error.h"
#include "common/hit.h"
#include "common/obj_text.h"
#include "common/texture.h"

namespace rvr {

namespace {

std::string folder_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// Appends the MTL materials to the scene (textures resolved against `folder`) and returns
// the scene index of the first one.
uint32_t append_materials(const tinyobj::material_t* materials, size_t count,
                          const std::string& folder, const std::string& obj_path, Scene& scene) {
  const uint32_t first = uint32_t(scene.materials.size());
  std::map<std::string, int> texture_index;
  for (size_t i = 0; i < scene.textures.size(); ++i) texture_index[scene.textures[i].path] = int(i);
  for (size_t i = 0; i < count; ++i) {
    const tinyobj::material_t& src = materials[i];
    Material m;
    m.name = src.name;
    m.kd = {src.diffuse[0], src.diffuse[1], src.diffuse[2]};
    m.ks = {src.specular[0], src.specular[1], src.specular[2]};
    m.ns = src.shininess > 0.0f ? src.shininess : 1.0f;
    if (!src.diffuse_texname.empty()) {
      std::filesystem::path texture(src.diffuse_texname);
      if (texture.is_relative()) texture = std::filesystem::path(folder) / texture;
      const std::string key = texture.lexically_normal().string();
      if (!std::filesystem::exists(key))
        throw_input_error(obj_path, 0,
                          "material '" + src.name + "': texture '" + src.diffuse_texname +
                              "' not found (looked for " + key + ")");
      auto it = texture_index.find(key);
      if (it == texture_index.end()) {
        scene.textures.push_back(load_texture(key));
        it = texture_index.emplace(key, int(scene.textures.size()) - 1).first;
      }
      m.kd_texture = it->second;
    }
    scene.materials.push_back(m);
  }
  return first;
}

// tinyobjloader reports a missing MTL file only as a warning; we make it an error, since
// rendering without the materials would be a silently wrong image.
void check_warnings(const std::string& path, const std::string& warn) {
  for (const char* fatal : {"not found", "Failed to load"}) {
    const size_t at = warn.find(fatal);
    if (at == std::string::npos) continue;
    // quote the warning's own line, not just the first one
    const size_t begin = warn.rfind('\n', at), end = warn.find('\n', at);
    const size_t from = begin == std::string::npos ? 0 : begin + 1;
    throw_input_error(
        path, 0, "materials: " + warn.substr(from, end == std::string::npos ? end : end - from));
  }
}

struct VertexKey {
  int position, normal, uv;
  bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    return (size_t(uint32_t(k.position)) * 0x9E3779B97F4A7C15ull) ^
           (size_t(uint32_t(k.normal)) * 0xC2B2AE3D27D4EB4Full) ^ size_t(uint32_t(k.uv));
  }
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

void load_obj(const std::string& path, Scene& scene) {
  check_obj_path(path);
  validate_obj_text(path);
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // we fan-triangulate, like the stream does
  config.mtl_search_path = folder_of(path);
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config))
    throw_input_error(path, 0, "cannot parse OBJ: " + reader.Error());
  check_warnings(path, reader.Warning());

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const uint32_t material_base = append_materials(
      reader.GetMaterials().data(), reader.GetMaterials().size(), folder_of(path), path, scene);
  TriangleMesh& mesh = scene.mesh;
  const size_t vertex_base = mesh.positions.size();
  const size_t first_triangle = mesh.triangle_count();
  mesh.uvs.resize(mesh.positions.size(), glm::vec2(0.0f));  // uvs are kept for every vertex
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> vertex_of;
  std::vector<char> needs_normal;     // per new vertex: the file gave it no normal
  std::vector<uint32_t> position_of;  // per new vertex: its OBJ position index

  // validate_obj_text checked every index, but tinyobjloader may read a line otherwise (it
  // reads on past a '#' inside a face line: "f 1 2 3# 4" has a fourth vertex for it), so an
  // index is checked again where it is used, never read out of bounds.
  // (-1: none given, allowed for a normal or a texture coordinate)
  auto check_index = [&](int index, bool optional, size_t defined, const char* what) {
    if ((index == -1 && optional) || (index >= 0 && size_t(index) < defined)) return;
    throw_input_error(path, 0,
                      std::string("a face refers to ") + what + " " + std::to_string(index + 1) +
                          ", but the file defines " + std::to_string(defined));
  };
  auto vertex = [&](const tinyobj::index_t& idx) -> uint32_t {
    check_index(idx.vertex_index, false, attrib.vertices.size() / 3, "vertex");
    check_index(idx.normal_index, true, attrib.normals.size() / 3, "normal");
    check_index(idx.texcoord_index, true, attrib.texcoords.size() / 2, "texture coordinate");
    const VertexKey key{idx.vertex_index, idx.normal_index, idx.texcoord_index};
    auto [it, inserted] = vertex_of.try_emplace(key, uint32_t(mesh.positions.size()));
    if (!inserted) return it->second;
    const float* p = &attrib.vertices[3 * size_t(idx.vertex_index)];
    mesh.positions.emplace_back(p[0], p[1], p[2]);
    if (idx.normal_index >= 0) {
      const float* n = &attrib.normals[3 * size_t(idx.normal_index)];
      const glm::vec3 normal(n[0], n[1], n[2]);
      const float length = glm::length(normal);
      mesh.normals.push_back(length > 0.0f ? normal / length : glm::vec3(0.0f, 0.0f, 1.0f));
    } else {
      mesh.normals.emplace_back(0.0f);
    }
    needs_normal.push_back(idx.normal_index < 0);
    position_of.push_back(uint32_t(idx.vertex_index));
    if (idx.texcoord_index >= 0) {
      mesh.uvs.emplace_back(attrib.texcoords[2 * size_t(idx.texcoord_index)],
                            attrib.texcoords[2 * size_t(idx.texcoord_index) + 1]);
    } else {
      mesh.uvs.emplace_back(0.0f);
    }
    return it->second;
  };

  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    MeshPart part{shape.name, mesh.triangle_count(), 0};
    size_t offset = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const int n = shape.mesh.num_face_vertices[f];
      const int material = shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[f];
      const uint32_t first = vertex(shape.mesh.indices[offset]);
      for (int k = 1; k + 1 < n; ++k) {
        mesh.indices.emplace_back(first, vertex(shape.mesh.indices[offset + k]),
                                  vertex(shape.mesh.indices[offset + k + 1]));
        mesh.materials.push_back(material < 0 ? 0u : material_base + uint32_t(material));
      }
      offset += size_t(n);
    }
    part.triangle_count = mesh.triangle_count() - part.first_triangle;
    scene.parts.push_back(part);
  }

  // Smooth normals where the file has none, computed over OBJ positions, so vertices split
  // only by their uv still share one normal.
  if (std::find(needs_normal.begin(), needs_normal.end(), 1) != needs_normal.end()) {
    std::vector<glm::vec3> obj_positions(attrib.vertices.size() / 3);
    for (size_t v = 0; v < obj_positions.size(); ++v)
      obj_positions[v] = {attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                          attrib.vertices[3 * v + 2]};
    std::vector<glm::uvec3> obj_triangles;
    obj_triangles.reserve(mesh.triangle_count());
    for (size_t t = first_triangle; t < mesh.triangle_count(); ++t) {
      const glm::uvec3 i = mesh.indices[t];
      obj_triangles.emplace_back(position_of[i[0] - vertex_base], position_of[i[1] - vertex_base],
                                 position_of[i[2] - vertex_base]);
    }
    const std::vector<glm::vec3> normals = smooth_normals(obj_positions, obj_triangles);
    for (size_t v = 0; v < needs_normal.size(); ++v)
      if (needs_normal[v]) mesh.normals[vertex_base + v] = normals[position_of[v]];
  }
}

// ---- Streaming --------------------------------------------------------------------------
// Pass 1 (when the stream opens) keeps the positions and materials; each for_each_chunk is a
// pass over the faces through the callback API, emitting triangles with face normals (the
// file's normals are not kept: that is the point of streaming).

namespace {

class ObjStream final : public TriangleStream {
 public:
  ObjStream(std::string path, std::vector<glm::vec3> positions,
            std::map<std::string, uint32_t> materials, uint64_t triangles)
      : path_(std::move(path)),
        positions_(std::move(positions)),
        material_of_(std::move(materials)),
        triangles_(triangles) {}

  void for_each_chunk(size_t max_chunk, const ChunkConsumer& consume) override {
    struct Pass {
      ObjStream* self;
      const ChunkConsumer* consume;
      std::vector<Triangle> triangles;
      std::vector<uint32_t> ids;
      size_t count = 0;
      uint32_t next_id = 0;
      int64_t vertices_seen = 0;
      uint32_t material = 0;
      void flush() {
        if (count == 0) return;
        (*consume)(std::span<const Triangle>(triangles.data(), count),
                   std::span<const uint32_t>(ids.data(), count));
        count = 0;
      }
    } pass{this, &consume, std::vector<Triangle>(std::max<size_t>(1, max_chunk)), {}, 0, 0, 0, 0};
    pass.ids.resize(pass.triangles.size());

    tinyobj::callback_t cb;
    cb.vertex_cb = [](void* user, tinyobj::real_t, tinyobj::real_t, tinyobj::real_t,
                      tinyobj::real_t) { ++static_cast<Pass*>(user)->vertices_seen; };
    cb.usemtl_cb = [](void* user, const char* name, int) {
      Pass& p = *static_cast<Pass*>(user);
      auto it = p.self->material_of_.find(name);
      p.material = it == p.self->material_of_.end() ? 0u : it->second;
    };
    cb.index_cb = [](void* user, tinyobj::index_t* indices, int n) {
      Pass& p = *static_cast<Pass*>(user);
      auto position = [&](int raw) {
        const int64_t i = raw > 0 ? raw - 1 : p.vertices_seen + raw;  // OBJ: 1-based or relative
        // checked again here, as load_obj does (tinyobjloader may read a line otherwise
        // than validate_obj_text)
        if (i < 0 || size_t(i) >= p.self->positions_.size())
          throw_input_error(p.self->path_, 0,
                            "a face refers to vertex " + std::to_string(i + 1) +
                                ", but the file defines " +
                                std::to_string(p.self->positions_.size()));
        return p.self->positions_[size_t(i)];
      };
      for (int k = 1; k + 1 < n; ++k) {
        Triangle& t = p.triangles[p.count];
        t.p[0] = position(indices[0].vertex_index);
        t.p[1] = position(indices[k].vertex_index);
        t.p[2] = position(indices[k + 1].vertex_index);
        glm::vec3 normal = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
        const float length = glm::length(normal);
        normal = length > 0.0f ? normal / length : glm::vec3(0.0f, 0.0f, 1.0f);
        for (int c = 0; c < 3; ++c) {
          t.n[c] = normal;
          t.uv[c] = glm::vec2(0.0f);
        }
        t.material = p.material;
        p.ids[p.count] = p.next_id++;
        if (++p.count == p.triangles.size()) p.flush();
      }
    };
    std::ifstream in(path_);
    if (!in) throw_input_error(path_, 0, "cannot open file");
    std::string warn, err;
    // No material reader: the materials were read when the stream opened.
    if (!tinyobj::LoadObjWithCallback(in, cb, &pass, nullptr, &warn, &err))
      throw_input_error(path_, 0, "cannot parse OBJ: " + err);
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

std::unique_ptr<TriangleStream> open_obj_stream(const std::string& path, Scene& environment) {
  check_obj_path(path);
  validate_obj_text(path);
  struct Collect {
    std::vector<glm::vec3> positions;
    std::vector<tinyobj::material_t> materials;
    std::vector<std::string> used_materials;  // every usemtl name, in order
    uint64_t triangles = 0;
  } collect;
  tinyobj::callback_t cb;
  cb.vertex_cb = [](void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
                    tinyobj::real_t) {
    static_cast<Collect*>(user)->positions.emplace_back(x, y, z);
  };
  cb.index_cb = [](void* user, tinyobj::index_t*, int n) {
    static_cast<Collect*>(user)->triangles += uint64_t(std::max(0, n - 2));
  };
  cb.usemtl_cb = [](void* user, const char* name, int) {
    static_cast<Collect*>(user)->used_materials.emplace_back(name);
  };
  cb.mtllib_cb = [](void* user, const tinyobj::material_t* materials, int n) {
    auto& all = static_cast<Collect*>(user)->materials;
    all.insert(all.end(), materials, materials + n);
  };
  std::ifstream in(path);
  if (!in) throw_input_error(path, 0, "cannot open file");
  tinyobj::MaterialFileReader material_reader(folder_of(path) + "/");
  std::string warn, err;
  if (!tinyobj::LoadObjWithCallback(in, cb, &collect, &material_reader, &warn, &err))
    throw_input_error(path, 0, "cannot parse OBJ: " + err);
  check_warnings(path, warn);
  if (collect.triangles >= kNoTriangle)
    throw_input_error(path, 0, "too many triangles for 32-bit ids");

  const uint32_t base = append_materials(collect.materials.data(), collect.materials.size(),
                                         folder_of(path), path, environment);
  std::map<std::string, uint32_t> material_of;
  for (size_t i = 0; i < collect.materials.size(); ++i)
    material_of.emplace(collect.materials[i].name, base + uint32_t(i));
  // As load_obj does: a material the MTL lacks would be a silently wrong image.
  for (const std::string& name : collect.used_materials)
    if (!material_of.count(name))
      throw_input_error(path, 0,
                        "materials: material '" + name + "' not found in the material library");
  return std::make_unique<ObjStream>(path, std::move(collect.positions), std::move(material_of),
                                     collect.triangles);
}

}  // namespace rvr
