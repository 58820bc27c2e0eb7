// SPDX-License-Identifier: Apache-2.0
#pragma once
// shade() for many hits at once: the fast path beside it, with the same colours to the bit.
//
// A renderer adds up to kShadeLanes hits with their triangles' attributes, then shades them
// together. The attributes go into structure-of-arrays form and every mode runs as loops over
// all lanes at once, which the compiler turns into SIMD: one vector square root and one vector
// division for many hits instead of as many dependent chains. Each lane goes through
// shade()'s own inline steps (common/shading/shading_steps.h) in shade()'s order, so the bits are
// shade()'s. What has no vector form stays a loop over the lanes that need it, between the
// vector loops: texture lookups and the specular power. A mode fetches only what it reads:
// the id, depth and barycentric views no vertex at all. tests/common/test_shade_batch.cpp
// checks every mode against shade().
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "common/scene/scene.h"
#include "common/shading/hit.h"
#include "common/shading/shading.h"

namespace rvr {

// 32: what a batch costs beyond its lanes' arithmetic (the mode's dispatch, the fetch's tests,
// each loop's set-up) is then shared by twice as many hits as at 16. At 64 the bunny's frame
// cost more than at 32 (bench/raster/README.md).
inline constexpr int kShadeLanes = 32;
inline constexpr int kShadeRunLanes = 8;  // the most hits ShadeBatch::add_run takes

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
    set_hit(lane, hit);
    if (light_visibility) add_visibility(lane, light_visibility);
  }
  // n <= kShadeRunLanes hits on one triangle of the mesh at once, all lit: hit i is
  // {triangle, b1[i], b2[i], depth[i]}, the arrays' lanes from n on unused. A large
  // triangle's row of fragments (raster:tiled), copied into the lanes as blocks of a fixed
  // size instead of hit by hit; the batch must have room for kShadeRunLanes.
  void add_run(const TriangleMesh& mesh, uint32_t triangle, const float (&b1)[kShadeRunLanes],
               const float (&b2)[kShadeRunLanes], const float (&depth)[kShadeRunLanes], int n) {
    assert(n >= 0 && n <= kShadeRunLanes && count_ <= kShadeLanes - kShadeRunLanes);
    assert(!by_triangle_ && (!mesh_ || mesh_ == &mesh));
    mesh_ = &mesh;
    std::fill_n(triangle_ + count_, kShadeRunLanes, triangle);
    std::copy_n(b1, kShadeRunLanes, b1_ + count_);
    std::copy_n(b2, kShadeRunLanes, b2_ + count_);
    std::copy_n(depth, kShadeRunLanes, depth_ + count_);
    count_ += n;
  }

  // colors[i] = shade(context, triangle_i, hit_i, light_visibility_i) for the hits in the
  // order they were added; then the batch is empty again.
  void shade(glm::vec3* colors);
  // The same into a frame's colours: image[at[i]] = that colour, written in the order the
  // hits were added (where two share a sample, the later one stays), with no copy between.
  // Hits on adjacent samples, at[i] = at[0] + i, go faster as shade(image + at[0]); a caller
  // that adds them knows it (raster:tiled's rows of a large triangle).
  void shade(glm::vec3* image, const size_t* at);

 private:
  using Lanes = float[kShadeLanes];
  using Vec3Lanes = float[3][kShadeLanes];  // [axis][lane]

  void set_hit(int lane, Hit hit) {
    triangle_[lane] = hit.triangle;
    b1_[lane] = hit.b1;
    b2_[lane] = hit.b2;
    depth_[lane] = hit.depth;
  }
  void add_visibility(int lane, const float* light_visibility);
  void fetch_from_mesh();
  void set_materials();
  void shade_lanes();
  void shade_lanes_of_hits();
  template <bool kFlat, bool kUniform>
  void orient_lanes();
  template <bool kSpecular>
  void light_lanes(const Vec3Lanes& position, const Vec3Lanes& normal, const Vec3Lanes& kd,
                   Vec3Lanes& color);
  void write_colors(glm::vec3* colors) const;
  void write_colors(glm::vec3* image, const size_t* at) const;
  void finish();

  const ShadingContext& context_;
  // What the mode reads, fixed for the batch's life.
  bool geometry_;         // positions and normals (flat, gouraud, phong, normal)
  bool lit_;              // materials and lights (flat, gouraud, phong)
  bool textured_;         // lit, and some material has a texture
  bool specular_;         // lit, and some material has a specular term
  bool keep_point_;       // lit, and a light reads position_ or to_eye_ (point, specular)
  bool single_material_;  // the mesh's material ids are all 0
  // Single untextured material: kd_, ks_, ns_, shiny_ hold it in every lane for good.
  bool fixed_material_;
  // Per material.
  std::vector<glm::vec3> kd_table_, ks_table_;
  std::vector<float> ns_table_;
  std::vector<int> texture_table_;
  std::vector<uint8_t> shiny_table_;  // 1 where ks != 0

  int count_ = 0;
  const TriangleMesh* mesh_ = nullptr;  // set while the lanes added from it wait to be fetched
  bool by_triangle_ = false;            // lanes were added by triangle
  // Every lane's hit is on one triangle (from the mesh): its vertices, not the lane arrays
  // (p_, n_ hold them only for gouraud).
  bool uniform_ = false;
  glm::vec3 uniform_p_[3] = {}, uniform_n_[3] = {};

  // Per lane: the hits, split as they are added, and their attributes: structure of arrays
  // ([vertex][axis][lane] and [axis][lane]).
  alignas(64) uint32_t triangle_[kShadeLanes] = {};
  alignas(64) uint32_t material_[kShadeLanes] = {};
  alignas(64) Lanes b1_ = {}, b2_ = {}, depth_ = {};
  alignas(64) float p_[3][3][kShadeLanes] = {};
  alignas(64) float n_[3][3][kShadeLanes] = {};
  glm::vec2 uv_[kShadeLanes][3] = {};  // textured_ only
  alignas(64) Vec3Lanes kd_ = {}, ks_ = {};
  alignas(64) Lanes ns_ = {};
  alignas(64) int32_t shiny_[kShadeLanes] = {};          // the lane's material has ks != 0
  alignas(64) float kd_vertex_[3][3][kShadeLanes] = {};  // gouraud, textured: kd per vertex
  // Intermediate values.
  alignas(64) Vec3Lanes position_ = {}, to_eye_ = {}, normal_ = {}, lit_color_ = {};
  alignas(64) int32_t flip_[kShadeLanes] = {};
  alignas(64) Lanes power_ = {};  // the specular power of one light, where it applies
  alignas(64) int32_t has_power_[kShadeLanes] = {};
  alignas(64) Vec3Lanes color_ = {};

  // Light visibility, [light][lane] (1 where a lane has none), kept only while some lane has
  // it.
  bool any_visibility_ = false;
  std::vector<float> visible_;
};

}  // namespace rvr
