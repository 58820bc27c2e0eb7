// SPDX-License-Identifier: Apache-2.0
#pragma once
// The scene model both renderers read: one world-space triangle mesh (all meshes of a scene
// concatenated, so triangle ids form one global space), materials, textures, lights, camera.
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <string>
#include <vector>

#include "common/scene/shading_mode.h"
#include "common/view/camera.h"

namespace rvr {

struct Material {
  std::string name = "default";
  glm::vec3 kd{0.8f};   // diffuse reflectance, linear RGB
  glm::vec3 ks{0.0f};   // specular reflectance
  float ns = 32.0f;     // Blinn-Phong exponent
  int kd_texture = -1;  // index into Scene::textures, -1 for none
};

// A texture in linear RGB, row 0 at the top of the file (v = 1 in OBJ's convention).
struct Texture {
  std::string path;
  int width = 0, height = 0;
  std::vector<glm::vec3> texels;  // width * height
};

struct Light {
  enum class Type { Point, Directional };
  Type type = Type::Directional;
  glm::vec3 position{0.0f};                // Point: world position
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // Directional: the way the light travels, unit
  glm::vec3 color{1.0f};
  float intensity = 1.0f;  // Point lights fall off as intensity / distance^2
};

// All attributes of one triangle, in world space: what shading consumes with a Hit, and what
// a TriangleStream yields one at a time.
struct Triangle {
  glm::vec3 p[3];
  glm::vec3 n[3];   // unit vertex normals
  glm::vec2 uv[3];  // (0, 0) where the mesh has no texture coordinates
  uint32_t material = 0;
};

// Indexed triangles; position, normal and uv share one index per vertex.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // one per position, unit
  std::vector<glm::vec2> uvs;       // one per position, or empty when there are none
  std::vector<glm::uvec3> indices;  // one per triangle
  std::vector<uint32_t> materials;  // one per triangle, index into Scene::materials

  size_t triangle_count() const { return indices.size(); }
  size_t vertex_count() const { return positions.size(); }
  Triangle triangle(size_t id) const {
    const glm::uvec3 i = indices[id];
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      t.p[k] = positions[i[k]];
      t.n[k] = normals[i[k]];
      t.uv[k] = uvs.empty() ? glm::vec2(0.0f) : uvs[i[k]];
    }
    t.material = materials[id];
    return t;
  }
  size_t bytes() const;  // memory held by the arrays
};

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};
  void grow(glm::vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return !(lo.x <= hi.x); }
  glm::vec3 center() const { return 0.5f * (lo + hi); }
  glm::vec3 extent() const { return empty() ? glm::vec3(0.0f) : hi - lo; }
};

// A named part of the mesh (an OBJ shape or a JSON scene entry): triangles [first, first+count).
struct MeshPart {
  std::string name;
  size_t first_triangle = 0;
  size_t triangle_count = 0;
};

struct Scene {
  std::string source;  // what it was loaded from: a path or a gen: URI
  TriangleMesh mesh;
  std::vector<MeshPart> parts;
  std::vector<Material> materials{Material{}};  // never empty; material 0 is the default
  std::vector<Texture> textures;
  std::vector<Light> lights;  // empty means: a headlight (a directional light along forward)
  CameraParams camera;        // width and height are replaced by the render's size
  glm::vec3 background{0.05f, 0.05f, 0.08f};  // linear RGB of samples that hit nothing
  ShadingMode shading = ShadingMode::Phong;   // the scene file's choice; the command line wins
  Bounds streamed_bounds;             // the bounds of a mesh that streams past instead (mesh empty)
  std::vector<std::string> warnings;  // what loading dropped or worked around (load_warnings.h)

  Bounds bounds() const;  // of the mesh, or streamed_bounds when the mesh is not held
};

// Smooth vertex normals for meshes that come without them: each face's normal weighted by
// its angle at the vertex (Thuermer and Wuethrich 1998), so how a polygon was split into
// triangles does not tilt the result. One normal per entry of `positions`.
std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::uvec3>& triangles);
void generate_smooth_normals(TriangleMesh& mesh);

// The axis a scene's automatic camera looks along (0 x, 1 y, 2 z): z, unless the bounds are
// less than half as deep along another axis, then the thinnest one.
int view_axis(glm::vec3 extent);
// A camera that frames `bounds` from the positive side of view_axis, looking at its centre
// (y up, or -z up when looking down y), with near and far planes that enclose it.
CameraParams frame_bounds(const Bounds& bounds);

// Throws InputError naming the first non-finite position, out-of-range index or material.
void validate_mesh(const TriangleMesh& mesh, size_t material_count, const std::string& source);

}  // namespace rvr
