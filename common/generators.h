#pragma once
// Procedural scenes, named like "gen:sphere?tris=1000000&seed=7". Each generator defines its
// vertices and triangles as functions of their index, so the same definition fills an
// in-memory mesh or streams triangles one chunk at a time (for meshes larger than memory).
//
//   sphere   tris (default 20000)       a UV sphere of radius 1 about the origin
//   soup     tris (1000), seed (1)      random triangles in the unit cube, seeded
//   terrain  tris (20000), seed (1)     a height field over [-1, 1]^2
//   stack    layers (4)                 N screen-filling quads at increasing depth:
//                                       depth complexity N at every sample
//   plane    tris (20000)               a unit square facing the camera, split into a grid
//                                       of triangles (for watertightness tests)
//
// Triangle counts: sphere, terrain and plane round tris up to the nearest count their
// grid can make (at most a few percent more); soup and stack are exact (stack: 2 per layer).
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "common/scene.h"
#include "common/triangle_stream.h"

namespace rvr {

class Generator {
 public:
  virtual ~Generator() = default;
  virtual uint64_t vertex_count() const = 0;
  virtual uint64_t triangle_count() const = 0;
  virtual glm::vec3 position(uint64_t vertex) const = 0;
  virtual glm::vec3 normal(uint64_t vertex) const = 0;  // unit
  virtual glm::vec2 uv(uint64_t vertex) const { (void)vertex; return glm::vec2(0.0f); }
  virtual glm::uvec3 triangle(uint64_t index) const = 0;
  virtual uint32_t material(uint64_t triangle) const { (void)triangle; return 0; }

  // Camera, lights, materials and background, without the mesh.
  virtual Scene environment() const = 0;
};

// Parses "gen:NAME?k=v&k=v"; throws InputError for an unknown name, key or bad value.
std::unique_ptr<Generator> make_generator(const std::string& uri);
std::string generator_names();  // for help texts

// The most triangles a generator will produce (memory guard): 1e8.
inline constexpr uint64_t kMaxGeneratedTriangles = 100'000'000;

Scene generate_scene(const Generator& generator, const std::string& uri);
Bounds generator_bounds(const Generator& generator);  // of every vertex, without a mesh
std::unique_ptr<TriangleStream> stream_generator(std::unique_ptr<Generator> generator);

}  // namespace rvr
