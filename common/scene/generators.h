// SPDX-License-Identifier: Apache-2.0
#pragma once
// Procedural scenes, named like "gen:sphere?tris=1000000&seed=7". Each generator defines its
// vertices and triangles as functions of their index, so the same definition fills an
// in-memory mesh or streams triangles one chunk at a time (for meshes larger than memory).
//
// Their parameters, as key [range] (default). Each is declared once, in generator_kinds();
// a test checks this list and docs/scene-format.md against those tables.
//
//   sphere   a UV sphere of radius 1 about the origin
//              tris    [8, 100000000] (20000)
//   soup     random triangles centred in [-1, 1]^3, seeded
//              tris    [1, 100000000] (1000)
//              seed    [0, 18446744073709551615] (1)
//              size    [1e-06, 10] (0.2)      each vertex within size/2 of its centre per axis
//   terrain  a height field over [-1, 1]^2
//              tris    [2, 100000000] (20000)
//              seed    [0, 18446744073709551615] (1)
//   stack    N screen-filling quads at increasing depth: depth complexity N at every sample
//              layers  [1, 1024] (4)
//              tris    [2, 100000000] (2)     spread over the layers, each an n x n grid of cells
//   plane    a 3 x 3 square facing the camera, split into a grid of triangles whose interior
//            vertices are jittered (for watertightness tests)
//              tris    [2, 100000000] (20000)
//              seed    [0, 18446744073709551615] (1)
//              jitter  [0, 0.9] (0.25)        interior vertices move up to jitter/2 cells per axis
//
// Triangle counts: sphere, terrain and plane round tris up to the nearest count their
// grid can make (at most a few percent more); soup is exact; stack rounds each layer up to
// 2 n^2 (by default 2 triangles per layer).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"
#include "common/scene/triangle_stream.h"
#include "common/util/options.h"

namespace rvr {

class Generator {
 public:
  virtual ~Generator() = default;
  virtual uint64_t vertex_count() const = 0;
  virtual uint64_t triangle_count() const = 0;
  virtual glm::vec3 position(uint64_t vertex) const = 0;
  virtual glm::vec3 normal(uint64_t vertex) const = 0;  // unit
  virtual glm::vec2 uv(uint64_t vertex) const {
    (void)vertex;
    return glm::vec2(0.0f);
  }
  virtual glm::uvec3 triangle(uint64_t index) const = 0;
  virtual uint32_t material(uint64_t triangle) const {
    (void)triangle;
    return 0;
  }

  // Camera, lights, materials and background, without the mesh.
  virtual Scene environment() const = 0;
};

// Parses "gen:NAME?k=v&k=v"; throws InputError for an unknown name, an unknown or repeated
// key, or a bad value (common/util/options.h).
std::unique_ptr<Generator> make_generator(const std::string& uri);

// A generator as the URI names it, with the one table of its parameters.
struct GeneratorKind {
  std::string name;
  std::string description;
  OptionTable parameters;
  std::unique_ptr<Generator> (*make)(const OptionValues& parameters);
};
const std::vector<GeneratorKind>& generator_kinds();  // in the order of the list above

std::string generator_names();                        // "sphere, soup, ...", for messages
std::string generator_help(std::string_view indent);  // each with its parameters, for --help

// The most triangles a generator will produce (memory guard): 1e8.
inline constexpr uint64_t kMaxGeneratedTriangles = 100'000'000;

Scene generate_scene(const Generator& generator, const std::string& uri);
Bounds generator_bounds(const Generator& generator);  // of every vertex, without a mesh
std::unique_ptr<TriangleStream> stream_generator(std::unique_ptr<Generator> generator);

}  // namespace rvr
