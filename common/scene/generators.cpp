// SPDX-License-Identifier: Apache-2.0
#include "common/scene/generators.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string_view>

#include "common/scene/triangle_id.h"
#include "common/util/error.h"
#include "common/util/options.h"
#include "common/util/tsan_handoff.h"

namespace rvr {

namespace {

// ---- Counter-based randomness: any value can be recomputed from its index ---------------

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
float uniform01(uint64_t seed, uint64_t index, uint64_t stream) {
  const uint64_t h = splitmix64(splitmix64(seed * 0x100000001B3ull + stream) ^ index);
  return float(h >> 40) * (1.0f / float(1ull << 24));  // 24 bits: exact in float, in [0, 1)
}

Scene basic_environment(glm::vec3 eye, glm::vec3 target, float near, float far) {
  Scene s;
  s.camera.eye = eye;
  s.camera.target = target;
  s.camera.near = near;
  s.camera.far = far;
  return s;
}

constexpr float kPi = std::numbers::pi_v<float>;

// ---- sphere: a UV sphere of radius 1 ----------------------------------------------------
// Vertex 0 is the north pole, then rings of `segments` vertices from north to south, then
// the south pole. Triangles: the north cap, the bands, the south cap; counter-clockwise seen
// from outside (outward normals).
class SphereGenerator final : public Generator {
 public:
  explicit SphereGenerator(uint64_t tris) {
    rings_ = std::max<uint64_t>(2, uint64_t(std::llround(std::sqrt(double(tris) / 4.0))));
    segments_ = std::max<uint64_t>(3, (tris + 2 * (rings_ - 1) - 1) / (2 * (rings_ - 1)));
  }
  uint64_t vertex_count() const override { return 2 + (rings_ - 1) * segments_; }
  uint64_t triangle_count() const override { return 2 * segments_ * (rings_ - 1); }
  glm::vec3 position(uint64_t v) const override {
    if (v == 0) return {0.0f, 1.0f, 0.0f};
    if (v == vertex_count() - 1) return {0.0f, -1.0f, 0.0f};
    const uint64_t ring = (v - 1) / segments_, segment = (v - 1) % segments_;
    const float theta = kPi * float(ring + 1) / float(rings_);
    const float phi = 2.0f * kPi * float(segment) / float(segments_);
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
  }
  glm::vec3 normal(uint64_t v) const override { return position(v); }
  glm::uvec3 triangle(uint64_t t) const override {
    const uint64_t s = segments_;
    auto ring_vertex = [&](uint64_t ring, uint64_t segment) {
      return uint32_t(1 + ring * s + segment % s);
    };
    if (t < s) return {0u, ring_vertex(0, t + 1), ring_vertex(0, t)};
    t -= s;
    const uint64_t bands = rings_ - 2;
    if (t < 2 * s * bands) {
      const uint64_t ring = t / (2 * s), j = (t % (2 * s)) / 2;
      if (t % 2 == 0)
        return {ring_vertex(ring, j), ring_vertex(ring, j + 1), ring_vertex(ring + 1, j)};
      return {ring_vertex(ring, j + 1), ring_vertex(ring + 1, j + 1), ring_vertex(ring + 1, j)};
    }
    t -= 2 * s * bands;
    const uint32_t south = uint32_t(vertex_count() - 1);
    return {ring_vertex(rings_ - 2, t), ring_vertex(rings_ - 2, t + 1), south};
  }
  Scene environment() const override {
    return basic_environment({0.0f, 0.0f, 3.0f}, glm::vec3(0.0f), 0.1f, 100.0f);
  }

 private:
  uint64_t rings_, segments_;
};

// ---- soup: random triangles in [-1, 1]^3 ------------------------------------------------
class SoupGenerator final : public Generator {
 public:
  SoupGenerator(uint64_t tris, uint64_t seed, float size) : tris_(tris), seed_(seed), size_(size) {}
  uint64_t vertex_count() const override { return 3 * tris_; }
  uint64_t triangle_count() const override { return tris_; }
  glm::vec3 position(uint64_t v) const override {
    const uint64_t t = v / 3;
    const glm::vec3 center{2.0f * uniform01(seed_, t, 0) - 1.0f,
                           2.0f * uniform01(seed_, t, 1) - 1.0f,
                           2.0f * uniform01(seed_, t, 2) - 1.0f};
    const glm::vec3 offset{uniform01(seed_, v, 3) - 0.5f, uniform01(seed_, v, 4) - 0.5f,
                           uniform01(seed_, v, 5) - 0.5f};
    return center + size_ * offset;
  }
  glm::vec3 normal(uint64_t v) const override {
    const uint64_t first = v - v % 3;
    const glm::vec3 n =
        glm::cross(position(first + 1) - position(first), position(first + 2) - position(first));
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  glm::uvec3 triangle(uint64_t t) const override {
    return {uint32_t(3 * t), uint32_t(3 * t + 1), uint32_t(3 * t + 2)};
  }
  Scene environment() const override {
    return basic_environment({0.0f, 0.0f, 4.0f}, glm::vec3(0.0f), 0.1f, 100.0f);
  }

 private:
  uint64_t tris_, seed_;
  float size_;
};

// ---- terrain: a height field over [-1, 1]^2 (x, z), y up --------------------------------
class TerrainGenerator final : public Generator {
 public:
  TerrainGenerator(uint64_t tris, uint64_t seed) : seed_(seed) {
    n_ = std::max<uint64_t>(1, uint64_t(std::ceil(std::sqrt(double(tris) / 2.0))));
    for (int k = 0; k < kWaves; ++k) {
      const float angle = 2.0f * kPi * uniform01(seed_, k, 10);
      frequency_[k] =
          (2.0f + 6.0f * uniform01(seed_, k, 11)) * glm::vec2(std::cos(angle), std::sin(angle));
      phase_[k] = 2.0f * kPi * uniform01(seed_, k, 12);
      amplitude_[k] = 0.12f / float(k + 1);
    }
  }
  uint64_t vertex_count() const override { return (n_ + 1) * (n_ + 1); }
  uint64_t triangle_count() const override { return 2 * n_ * n_; }
  glm::vec3 position(uint64_t v) const override {
    const glm::vec2 xz = grid_point(v);
    return {xz.x, height(xz), xz.y};
  }
  glm::vec3 normal(uint64_t v) const override {
    // The height field's analytic gradient: n = normalize(-dh/dx, 1, -dh/dz).
    const glm::vec2 xz = grid_point(v);
    glm::vec2 gradient(0.0f);
    for (int k = 0; k < kWaves; ++k)
      gradient += amplitude_[k] * std::cos(glm::dot(frequency_[k], xz) + phase_[k]) * frequency_[k];
    return glm::normalize(glm::vec3(-gradient.x, 1.0f, -gradient.y));
  }
  glm::vec2 uv(uint64_t v) const override { return 0.5f * (grid_point(v) + 1.0f); }
  glm::uvec3 triangle(uint64_t t) const override {
    const uint64_t cell = t / 2, i = cell % n_, j = cell / n_;
    const uint32_t a = uint32_t(j * (n_ + 1) + i), b = a + 1, c = uint32_t(a + n_ + 1), d = c + 1;
    // Counter-clockwise seen from above (+y).
    return t % 2 == 0 ? glm::uvec3(a, c, b) : glm::uvec3(b, c, d);
  }
  Scene environment() const override {
    Scene s = basic_environment({0.0f, 1.4f, 2.0f}, {0.0f, -0.1f, 0.0f}, 0.1f, 100.0f);
    Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));
    s.lights.push_back(sun);
    s.materials[0].kd = {0.45f, 0.6f, 0.35f};
    return s;
  }

 private:
  static constexpr int kWaves = 4;
  glm::vec2 grid_point(uint64_t v) const {
    const uint64_t i = v % (n_ + 1), j = v / (n_ + 1);
    return {2.0f * float(i) / float(n_) - 1.0f, 2.0f * float(j) / float(n_) - 1.0f};
  }
  float height(glm::vec2 xz) const {
    float h = 0.0f;
    for (int k = 0; k < kWaves; ++k)
      h += amplitude_[k] * std::sin(glm::dot(frequency_[k], xz) + phase_[k]);
    return h;
  }
  uint64_t seed_, n_;
  glm::vec2 frequency_[kWaves];
  float phase_[kWaves], amplitude_[kWaves];
};

// ---- stack: N screen-filling quads, farthest first --------------------------------------
// The camera looks down -z from the origin; layer k lies at depth 2 + k * 0.5 counted from
// the front, and is emitted back to front so that every layer passes the depth test:
// depth complexity and overdraw are exactly N at every sample. Each layer is a grid of
// n x n cells, two triangles each, so that the triangle count can stay fixed while the depth
// complexity grows (the performance report's depth sweep).
class StackGenerator final : public Generator {
 public:
  StackGenerator(uint64_t layers, uint64_t tris) : layers_(layers) {
    const double per_layer = std::ceil(double(tris) / double(layers));
    n_ = std::max<uint64_t>(1, uint64_t(std::ceil(std::sqrt(per_layer / 2.0))));
  }
  uint64_t vertex_count() const override { return layer_vertices() * layers_; }
  uint64_t triangle_count() const override { return 2 * n_ * n_ * layers_; }
  glm::vec3 position(uint64_t v) const override {
    const uint64_t emitted = v / layer_vertices(), k = v % layer_vertices();
    const uint64_t i = k % (n_ + 1), j = k / (n_ + 1);
    const float depth = layer_depth(emitted);
    // Wide enough to cover a 45 degree view at any aspect up to 8:1.
    const float half = depth * 4.0f;
    return {half * (2.0f * float(i) / float(n_) - 1.0f),
            half * (2.0f * float(j) / float(n_) - 1.0f), -depth};
  }
  glm::vec3 normal(uint64_t) const override { return {0.0f, 0.0f, 1.0f}; }
  glm::uvec3 triangle(uint64_t t) const override {
    const uint64_t layer = t / (2 * n_ * n_), cell = (t / 2) % (n_ * n_);
    const uint64_t i = cell % n_, j = cell / n_;
    const uint32_t a = uint32_t(layer * layer_vertices() + j * (n_ + 1) + i), b = a + 1,
                   c = uint32_t(a + n_ + 1), d = c + 1;
    return t % 2 == 0 ? glm::uvec3(a, b, d) : glm::uvec3(a, d, c);
  }
  uint32_t material(uint64_t t) const override { return uint32_t((t / (2 * n_ * n_)) % kColors); }
  Scene environment() const override {
    Scene s = basic_environment(glm::vec3(0.0f), {0.0f, 0.0f, -1.0f}, 0.5f, layer_depth(0) + 10.0f);
    s.materials.clear();
    for (int k = 0; k < kColors; ++k) {
      Material m;
      m.name = "layer" + std::to_string(k);
      const float hue = float(k) / float(kColors);
      m.kd = 0.25f + 0.6f * glm::vec3(0.5f + 0.5f * std::cos(2.0f * kPi * hue),
                                      0.5f + 0.5f * std::cos(2.0f * kPi * (hue - 0.33f)),
                                      0.5f + 0.5f * std::cos(2.0f * kPi * (hue - 0.67f)));
      s.materials.push_back(m);
    }
    return s;
  }

 private:
  static constexpr int kColors = 8;
  // Emitted layer 0 is the farthest.
  float layer_depth(uint64_t emitted) const { return 2.0f + 0.5f * float(layers_ - 1 - emitted); }
  uint64_t layer_vertices() const { return (n_ + 1) * (n_ + 1); }
  uint64_t layers_, n_;
};

// ---- plane: a square in z = 0 facing +z, split into a jittered grid ---------------------
// Half-size 1.5 seen from distance 1.5 with a 45 degree view: it covers the whole image for
// any aspect up to 2.4:1, so every sample is covered exactly once by a watertight renderer.
class PlaneGenerator final : public Generator {
 public:
  PlaneGenerator(uint64_t tris, uint64_t seed, float jitter) : seed_(seed), jitter_(jitter) {
    n_ = std::max<uint64_t>(1, uint64_t(std::ceil(std::sqrt(double(tris) / 2.0))));
  }
  uint64_t vertex_count() const override { return (n_ + 1) * (n_ + 1); }
  uint64_t triangle_count() const override { return 2 * n_ * n_; }
  glm::vec3 position(uint64_t v) const override {
    const uint64_t i = v % (n_ + 1), j = v / (n_ + 1);
    glm::vec2 p{float(i), float(j)};
    // Interior vertices move by up to `jitter` cells so that edges take every slope.
    if (i > 0 && j > 0 && i < n_ && j < n_)
      p += jitter_ * glm::vec2(uniform01(seed_, v, 20) - 0.5f, uniform01(seed_, v, 21) - 0.5f);
    return {3.0f * p.x / float(n_) - 1.5f, 3.0f * p.y / float(n_) - 1.5f, 0.0f};
  }
  glm::vec3 normal(uint64_t) const override { return {0.0f, 0.0f, 1.0f}; }
  glm::vec2 uv(uint64_t v) const override {
    const uint64_t column = v % (n_ + 1), row = v / (n_ + 1);
    return {float(column) / float(n_), float(row) / float(n_)};
  }
  glm::uvec3 triangle(uint64_t t) const override {
    const uint64_t cell = t / 2, i = cell % n_, j = cell / n_;
    const uint32_t a = uint32_t(j * (n_ + 1) + i), b = a + 1, c = uint32_t(a + n_ + 1), d = c + 1;
    // Counter-clockwise seen from +z; the diagonal alternates so both slopes occur.
    if ((i + j) % 2 == 0) return t % 2 == 0 ? glm::uvec3(a, b, d) : glm::uvec3(a, d, c);
    return t % 2 == 0 ? glm::uvec3(a, b, c) : glm::uvec3(b, d, c);
  }
  Scene environment() const override {
    return basic_environment({0.0f, 0.0f, 1.5f}, glm::vec3(0.0f), 0.1f, 10.0f);
  }

 private:
  uint64_t seed_, n_;
  float jitter_;
};

class GeneratorStream final : public TriangleStream {
 public:
  explicit GeneratorStream(std::unique_ptr<Generator> g) : generator_(std::move(g)) {}
  void for_each_chunk(size_t max_chunk, const ChunkConsumer& consume) override {
    std::vector<Triangle> triangles(std::max<size_t>(1, max_chunk));
    std::vector<uint32_t> ids(triangles.size());
    const uint64_t total = generator_->triangle_count();
    for (uint64_t first = 0; first < total; first += triangles.size()) {
      const size_t n = size_t(std::min<uint64_t>(triangles.size(), total - first));
      // Each triangle is a function of its index alone, so the threads fill the chunk in any
      // order with the same result; one thread alone took as long as rendering it.
      tsan_fork();
      tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1 << 12),
                        tsan_task([&](const tbb::blocked_range<size_t>& range) {
                          for (size_t k = range.begin(); k != range.end(); ++k) {
                            const uint64_t id = first + k;
                            const glm::uvec3 index = generator_->triangle(id);
                            Triangle& t = triangles[k];
                            for (int c = 0; c < 3; ++c) {
                              t.p[c] = generator_->position(index[c]);
                              t.n[c] = generator_->normal(index[c]);
                              t.uv[c] = generator_->uv(index[c]);
                            }
                            t.material = generator_->material(id);
                            ids[k] = uint32_t(id);
                          }
                        }));
      tsan_join();
      consume(std::span<const Triangle>(triangles.data(), n),
              std::span<const uint32_t>(ids.data(), n));
    }
  }
  uint64_t size_hint() const override { return generator_->triangle_count(); }

 private:
  std::unique_ptr<Generator> generator_;
};

// ---- The catalogue: each generator's parameters, declared once -----------------------------
// The URI parser, `rvr --help` and docs/scene-format.md (checked by a test) read these tables.

std::unique_ptr<Generator> make_sphere(const OptionValues& p) {
  return std::make_unique<SphereGenerator>(p.integer("tris"));
}
std::unique_ptr<Generator> make_soup(const OptionValues& p) {
  return std::make_unique<SoupGenerator>(p.integer("tris"), p.integer("seed"), p.real("size"));
}
std::unique_ptr<Generator> make_terrain(const OptionValues& p) {
  return std::make_unique<TerrainGenerator>(p.integer("tris"), p.integer("seed"));
}
std::unique_ptr<Generator> make_stack(const OptionValues& p) {
  return std::make_unique<StackGenerator>(p.integer("layers"), p.integer("tris"));
}
std::unique_ptr<Generator> make_plane(const OptionValues& p) {
  return std::make_unique<PlaneGenerator>(p.integer("tris"), p.integer("seed"), p.real("jitter"));
}

OptionSpec seed_parameter(std::string help) {
  return integer_option("seed", 1, 0, UINT64_MAX, std::move(help));
}

}  // namespace

const std::vector<GeneratorKind>& generator_kinds() {
  constexpr uint64_t kMaxTris = kMaxGeneratedTriangles;
  static const std::vector<GeneratorKind> kinds = {
      {"sphere", "a UV sphere of radius 1 about the origin",
       OptionTable("parameter",
                   {integer_option("tris", 20000, 8, kMaxTris,
                                   "triangles, rounded up to what the rings and segments make")}),
       make_sphere},
      {"soup", "random triangles centred in [-1, 1]^3, seeded",
       OptionTable("parameter",
                   {integer_option("tris", 1000, 1, kMaxTris, "triangles, exactly"),
                    seed_parameter("where the triangles lie and how they turn"),
                    real_option("size", 0.2f, 1e-6f, 10.0f,
                                "each vertex lies within size/2 of its triangle's centre on "
                                "every axis")}),
       make_soup},
      {"terrain", "a height field over [-1, 1]^2",
       OptionTable("parameter", {integer_option("tris", 20000, 2, kMaxTris,
                                                "triangles, rounded up to 2 n^2 (n x n cells)"),
                                 seed_parameter("the height field's waves")}),
       make_terrain},
      {"stack", "N screen-filling quads at increasing depth: depth complexity N at every sample",
       OptionTable("parameter",
                   {integer_option("layers", 4, 1, 1024, "quads, drawn back to front"),
                    integer_option("tris", 2, 2, kMaxTris,
                                   "triangles in all, spread evenly over the layers: each is "
                                   "a grid of n x n cells, rounded up")}),
       make_stack},
      {"plane", "a 3 x 3 square facing the camera, a jittered grid of triangles (watertightness)",
       OptionTable("parameter",
                   {integer_option("tris", 20000, 2, kMaxTris,
                                   "triangles, rounded up to 2 n^2 (n x n cells)"),
                    seed_parameter("the jitter"),
                    real_option("jitter", 0.25f, 0.0f, 0.9f,
                                "interior vertices move by up to jitter/2 cells on each axis, so "
                                "that edges take every slope")}),
       make_plane},
  };
  return kinds;
}

std::string generator_names() {
  std::string names;
  for (const GeneratorKind& kind : generator_kinds())
    names += (names.empty() ? "" : ", ") + kind.name;
  return names;
}

std::string generator_help(std::string_view indent) {
  std::string out;
  for (const GeneratorKind& kind : generator_kinds())
    out += std::string(indent) + "gen:" + kind.name + "  " + kind.description + "\n" +
           kind.parameters.help(std::string(indent) + "    ");
  return out;
}

std::unique_ptr<Generator> make_generator(const std::string& uri) {
  std::string_view rest(uri);
  if (!rest.starts_with("gen:")) throw_input_error(uri, 0, "a generator URI starts with 'gen:'");
  rest.remove_prefix(4);
  const size_t q = rest.find('?');
  const std::string name(rest.substr(0, q));
  // Split first, so that a repeated key is refused even where the name is unknown.
  const OptionText given = q == std::string_view::npos
                               ? OptionText{}
                               : split_options(rest.substr(q + 1), '&', uri, "parameter");
  for (const GeneratorKind& kind : generator_kinds())
    if (kind.name == name) return kind.make(kind.parameters.parse(given, uri));
  throw_input_error(uri, 0,
                    "unknown generator '" + name + "'; known generators: " + generator_names());
}

Scene generate_scene(const Generator& g, const std::string& uri) {
  Scene scene = g.environment();
  scene.source = uri;
  TriangleMesh& mesh = scene.mesh;
  const uint64_t vertices = g.vertex_count(), triangles = g.triangle_count();
  if (vertices >= kNoTriangle || triangles >= kNoTriangle)
    throw_input_error(uri, 0, "too many triangles for 32-bit ids");
  mesh.positions.resize(vertices);
  mesh.normals.resize(vertices);
  mesh.uvs.resize(vertices);
  mesh.indices.resize(triangles);
  mesh.materials.resize(triangles);
  // Each element depends only on its index, so filling in parallel is deterministic.
  tsan_fork();
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, vertices, 4096), tsan_task([&](const auto& r) {
                      for (uint64_t v = r.begin(); v < r.end(); ++v) {
                        mesh.positions[v] = g.position(v);
                        mesh.normals[v] = g.normal(v);
                        mesh.uvs[v] = g.uv(v);
                      }
                    }));
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, triangles, 4096), tsan_task([&](const auto& r) {
                      for (uint64_t t = r.begin(); t < r.end(); ++t) {
                        mesh.indices[t] = g.triangle(t);
                        mesh.materials[t] = g.material(t);
                      }
                    }));
  tsan_join();
  scene.parts.push_back({uri, 0, size_t(triangles)});
  return scene;
}

Bounds generator_bounds(const Generator& g) {
  // One box per block of vertices, filled in parallel, then grown into one in block order:
  // min and max are exact, so the bounds are the same in any order, and each block's box is
  // written by the one task that owns it.
  constexpr uint64_t kBlock = 1 << 14;
  const uint64_t vertices = g.vertex_count();
  std::vector<Bounds> blocks(size_t((vertices + kBlock - 1) / kBlock));
  tsan_fork();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, blocks.size()),
                    tsan_task([&](const tbb::blocked_range<size_t>& r) {
                      for (size_t b = r.begin(); b != r.end(); ++b) {
                        const uint64_t end = std::min(vertices, (b + 1) * kBlock);
                        for (uint64_t v = b * kBlock; v < end; ++v) blocks[b].grow(g.position(v));
                      }
                    }));
  tsan_join();
  Bounds bounds;
  for (const Bounds& b : blocks) {
    if (b.empty()) continue;
    bounds.grow(b.lo);
    bounds.grow(b.hi);
  }
  return bounds;
}

std::unique_ptr<TriangleStream> stream_generator(std::unique_ptr<Generator> generator) {
  return std::make_unique<GeneratorStream>(std::move(generator));
}

}  // namespace rvr
