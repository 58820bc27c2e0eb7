#pragma once
// shade() for many hits at once: the fast path beside it, with the same colours to the bit.
//
// A renderer adds up to kShadeLanes hits with their triangles' attributes, then shades them
// together. The attributes go into structure-of-arrays form and the common case (Phong or
// flat, untextured, no specular term) runs as loops over all lanes at once, which the
// compiler turns into SIMD: one vector square root and one vector division for sixteen hits
// instead of sixteen dependent chains. Each lane goes through shade()'s own inline steps
// (common/shading_steps.h), so the bits are shade()'s; other modes and materials go through
// shade() itself, lane by lane. tests/common/test_shade_batch.cpp checks both.
#include <cassert>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/hit.h"
#include "common/scene.h"
#include "common/shading.h"

namespace rvr {

inline constexpr int kShadeLanes = 16;

class ShadeBatch {
 public:
  explicit ShadeBatch(const ShadingContext& context);  // kept by reference
  explicit ShadeBatch(ShadingContext&&) = delete;      // so not a temporary

  int size() const { return count_; }
  bool full() const { return count_ == kShadeLanes; }

  // Adds a valid hit (not full()). light_visibility as for shade(): one entry per context
  // light, or null for all lit; it is read now, not kept. (The hit comes by value, in
  // registers: a renderer builds it just before, and a 16-byte load of it from memory would
  // wait for the stores that built it.)
  void add(const Triangle& triangle, Hit hit, const float* light_visibility = nullptr);

  // The same, with the triangle's attributes fetched from the mesh when the batch is shaded
  // (all lanes' fetches together, so that their cache misses overlap). A batch takes its hits
  // all from one mesh or all by triangle.
  void add(const TriangleMesh& mesh, Hit hit, const float* light_visibility = nullptr) {
    assert(count_ < kShadeLanes && !by_triangle_ && (!mesh_ || mesh_ == &mesh));
    const int lane = count_++;
    mesh_ = &mesh;
    hit_[lane] = hit;
    if (light_visibility) add_visibility(lane, light_visibility);
  }

  // colors[i] = shade(context, triangle_i, hit_i, light_visibility_i) for the hits in the
  // order they were added; then the batch is empty again.
  void shade(glm::vec3* colors);

 private:
  void set_vertex(int lane, int v, glm::vec3 position, glm::vec3 normal);
  void set_surface(int lane, uint32_t material, const Hit& hit);
  void add_visibility(int lane, const float* light_visibility);
  void fetch_from_mesh();
  void write_vector_colors(glm::vec3* colors) const;
  template <bool kFlat>
  void shade_vector_lanes();

  const ShadingContext& context_;
  std::vector<uint8_t> vector_material_;  // per material: 1 where its hits take the vector path
  std::vector<glm::vec3> kd_table_;       // per material: its diffuse colour
  bool single_material_;                  // the mesh's material ids are all 0
  // Single material on the vector path: kd_ holds its colour in every lane for good, and no
  // lane ever goes to shade(), so the per-lane material steps are skipped.
  bool uniform_vector_;
  int count_ = 0;

  // Per lane.
  alignas(64) Hit hit_[kShadeLanes];
  bool scalar_[kShadeLanes] = {};  // shaded by shade() from triangle_
  bool has_visibility_[kShadeLanes] = {};
  Triangle triangle_[kShadeLanes];
  const TriangleMesh* mesh_ = nullptr;  // set while the lanes added from it wait to be fetched
  bool by_triangle_ = false;            // lanes were added by triangle

  // Vector lanes, structure of arrays: [vertex][axis][lane] and [axis][lane].
  alignas(64) float p_[3][3][kShadeLanes] = {};
  alignas(64) float n_[3][3][kShadeLanes] = {};
  alignas(64) float kd_[3][kShadeLanes] = {};
  alignas(64) float b1_[kShadeLanes] = {}, b2_[kShadeLanes] = {};
  alignas(64) float position_[3][kShadeLanes] = {};
  alignas(64) float normal_[3][kShadeLanes] = {};
  alignas(64) float color_[3][kShadeLanes] = {};

  // Light visibility, kept only while some lane has it: [light][lane] for the vector lanes
  // (1 where a lane has none), [lane][light] for shade().
  bool any_visibility_ = false;
  std::vector<float> lit_;
  std::vector<float> scalar_lit_;
};

}  // namespace rvr
