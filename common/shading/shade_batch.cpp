// SPDX-License-Identifier: Apache-2.0
#include "common/shading/shade_batch.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "common/scene/texture.h"
#include "common/shading/shading_steps.h"

namespace rvr {

using namespace shading_steps;

namespace {

// rows[a][k] = items[at[k]][a] for all the lanes, for arrays of 3-component, 12-byte items
// (glm::vec3, glm::uvec3): the step from the mesh's structure of arrays... of structures, to
// the batch's structure of arrays. With SSE each item is one unaligned 16-byte load (the
// item and the first 4 bytes of the next, unused), and four lanes are transposed in registers
// (_MM_TRANSPOSE4_PS): 4 loads and 8 shuffles where one value at a time takes 12 loads and
// 12 stores. The last item of an array has no next one to over-read; it is read from a copy,
// and only where some lane names it (names_last, one vector compare of all lanes, decides)
// do the loads test for it one by one. The values are moved, never computed on, so the bits
// are the items'.
bool names_item(const uint32_t (&at)[kShadeLanes], uint32_t item) {
  uint32_t names = 0;  // (an OR: one vector loop, where || of compares is not)
  for (const uint32_t a : at) names |= uint32_t(a == item);
  return names != 0;
}

#if defined(__SSE2__)
template <class Out, class LoadItem>
void transpose_rows(LoadItem load, Out (&rows)[3][kShadeLanes]) {
  for (int k = 0; k < kShadeLanes; k += 4) {
    __m128 r0 = load(k), r1 = load(k + 1), r2 = load(k + 2), r3 = load(k + 3);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    _mm_storeu_ps(reinterpret_cast<float*>(&rows[0][k]), r0);
    _mm_storeu_ps(reinterpret_cast<float*>(&rows[1][k]), r1);
    _mm_storeu_ps(reinterpret_cast<float*>(&rows[2][k]), r2);
  }
}
#endif

template <class Item, class Out>
void gather_rows(const std::vector<Item>& items, const uint32_t* at, bool names_last,
                 Out (&rows)[3][kShadeLanes]) {
  static_assert(sizeof(Item) == 12 && sizeof(Out) == 4, "three 4-byte components");
#if defined(__SSE2__)
  const float* data = reinterpret_cast<const float*>(items.data());
  if (!names_last)
    return transpose_rows([&](int k) { return _mm_loadu_ps(data + 3 * size_t(at[k])); }, rows);
  const uint32_t last = uint32_t(items.size() - 1);  // meshes index items with uint32_t
  alignas(16) float last_item[4] = {};
  std::memcpy(last_item, &items[last], sizeof(Item));
  transpose_rows(
      [&](int k) { return _mm_loadu_ps(at[k] == last ? last_item : data + 3 * size_t(at[k])); },
      rows);
#else
  (void)names_last;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < kShadeLanes; ++k) rows[a][k] = items[at[k]][a];
#endif
}

inline glm::vec3 lane_vec(const float (&v)[3][kShadeLanes], int k) {
  return {v[0][k], v[1][k], v[2][k]};
}
inline void set_lane(float (&v)[3][kShadeLanes], int k, glm::vec3 x) {
  v[0][k] = x.x;
  v[1][k] = x.y;
  v[2][k] = x.z;
}

}  // namespace

ShadeBatch::ShadeBatch(const ShadingContext& context)
    : context_(context), visible_(context.lights.size() * kShadeLanes, 1.0f) {
  const ShadingMode mode = context.mode;
  lit_ = mode == ShadingMode::Flat || mode == ShadingMode::Gouraud || mode == ShadingMode::Phong;
  geometry_ = lit_ || mode == ShadingMode::Normal;
  textured_ = specular_ = false;
  for (const Material& m : context.materials) {
    const bool shiny = m.ks != glm::vec3(0.0f);
    kd_table_.push_back(m.kd);
    ks_table_.push_back(m.ks);
    ns_table_.push_back(m.ns);
    texture_table_.push_back(m.kd_texture);
    shiny_table_.push_back(shiny);
    textured_ |= lit_ && m.kd_texture >= 0;
    specular_ |= lit_ && shiny;
  }
  keep_point_ = specular_;
  for (const Light& light : context.lights) keep_point_ |= lit_ && light.type == Light::Type::Point;
  single_material_ = context.materials.size() == 1;
  fixed_material_ = lit_ && single_material_ && !textured_;
  if (fixed_material_)
    for (int k = 0; k < kShadeLanes; ++k) {
      set_lane(kd_, k, kd_table_[0]);
      set_lane(ks_, k, ks_table_[0]);
      ns_[k] = ns_table_[0];
      shiny_[k] = shiny_table_[0];
    }
}

void ShadeBatch::add_visibility(int lane, const float* light_visibility) {
  any_visibility_ = true;
  for (size_t i = 0; i < context_.lights.size(); ++i)
    visible_[i * kShadeLanes + size_t(lane)] = light_visibility[i];
}

void ShadeBatch::add(const Triangle& t, Hit hit, const float* light_visibility) {
  assert(count_ < kShadeLanes && !mesh_);  // room, and one way of adding per batch
  by_triangle_ = true;
  const int lane = count_++;
  set_hit(lane, hit);
  if (light_visibility) add_visibility(lane, light_visibility);
  material_[lane] = t.material;
  if (geometry_)
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) {
        p_[v][a][lane] = t.p[v][a];
        n_[v][a][lane] = t.n[v][a];
      }
  if (textured_)
    for (int v = 0; v < 3; ++v) uv_[lane][v] = t.uv[v];
}

// The attributes of every lane, fetched from the mesh one attribute at a time for all the
// lanes: independent loads whose cache misses overlap, not a chain of dependent loads
// per hit. Unused lanes repeat lane 0's hit. Only what the mode reads.
void ShadeBatch::fetch_from_mesh() {
  const TriangleMesh& mesh = *mesh_;
  mesh_ = nullptr;
  for (int k = count_; k < kShadeLanes; ++k) {
    triangle_[k] = triangle_[0];
    b1_[k] = b1_[0];
    b2_[k] = b2_[0];
    depth_[k] = depth_[0];
  }
  if (!geometry_) return;
  uint32_t index[3][kShadeLanes];
  // A large triangle's fragments (raster:tiled) or a block of samples on a coarse mesh: often
  // one triangle in every lane. Then its vertices are read once and copied to every lane.
  uint32_t differ = 0;  // (an OR of differences: one vector loop, where &= of compares is not)
  for (int k = 1; k < kShadeLanes; ++k) differ |= triangle_[k] ^ triangle_[0];
  const bool one_triangle = differ == 0;
  uniform_ = one_triangle;
  if (one_triangle) {
    // The lane loops read the vertices as loop invariants (orient_lanes<.., true>), so the
    // face normal is computed once; gouraud reads them per vertex pass from the lanes.
    const glm::uvec3 corners = mesh.indices[triangle_[0]];
    for (int v = 0; v < 3; ++v) {
      if (textured_) std::fill_n(index[v], kShadeLanes, corners[v]);  // for the uvs
      uniform_p_[v] = mesh.positions[corners[v]];
      uniform_n_[v] = mesh.normals[corners[v]];
      if (context_.mode == ShadingMode::Gouraud)
        for (int a = 0; a < 3; ++a) {
          std::fill_n(p_[v][a], kShadeLanes, uniform_p_[v][a]);
          std::fill_n(n_[v][a], kShadeLanes, uniform_n_[v][a]);
        }
    }
  } else {
    const uint32_t last_triangle = uint32_t(mesh.indices.size() - 1);
    gather_rows(mesh.indices, triangle_, names_item(triangle_, last_triangle), index);
    // positions and normals have one size (a mesh's invariant): one test for both
    assert(mesh.normals.size() == mesh.positions.size());
    const uint32_t last_vertex = uint32_t(mesh.positions.size() - 1);
    const bool names_last = names_item(index[0], last_vertex) | names_item(index[1], last_vertex) |
                            names_item(index[2], last_vertex);
    for (int v = 0; v < 3; ++v) {
      gather_rows(mesh.positions, index[v], names_last, p_[v]);
      gather_rows(mesh.normals, index[v], names_last, n_[v]);
    }
  }
  if (!lit_ || fixed_material_) return;
  for (int k = 0; k < kShadeLanes; ++k)
    material_[k] = single_material_ ? 0 : mesh.materials[triangle_[k]];
  if (textured_)
    for (int k = 0; k < count_; ++k)
      if (texture_table_[material_[k]] >= 0)
        for (int v = 0; v < 3; ++v)
          uv_[k][v] = mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[index[v][k]];
}

// The lanes' materials: kd (textured where the material is), ks, ns.
void ShadeBatch::set_materials() {
  for (int k = 0; k < kShadeLanes; ++k) set_lane(kd_, k, kd_table_[material_[k]]);
  if (specular_)
    for (int k = 0; k < kShadeLanes; ++k) {
      set_lane(ks_, k, ks_table_[material_[k]]);
      ns_[k] = ns_table_[material_[k]];
      shiny_[k] = shiny_table_[material_[k]];
    }
  if (!textured_) return;
  // As shade(): kd times the texture at the point, or (gouraud) at each vertex.
  const bool gouraud = context_.mode == ShadingMode::Gouraud;
  if (gouraud)
    for (auto& kd_of_vertex : kd_vertex_) std::memcpy(kd_of_vertex, kd_, sizeof kd_);
  for (int k = 0; k < count_; ++k) {
    const int texture = texture_table_[material_[k]];
    if (texture < 0) continue;
    const Texture& image = context_.textures[size_t(texture)];
    const glm::vec3 kd = kd_table_[material_[k]];
    if (gouraud) {
      for (int v = 0; v < 3; ++v)
        set_lane(kd_vertex_[v], k, kd * sample_bilinear(image, uv_[k][v]));
    } else {
      const glm::vec2 uv = interpolate_uv(b1_[k], b2_[k], uv_[k][0], uv_[k][1], uv_[k][2]);
      set_lane(kd_, k, kd * sample_bilinear(image, uv));
    }
  }
}

// As shade(), for every lane: the point, the vector to the eye, the side seen and the normal
// facing the viewer (the face's for flat, the interpolated one for phong and normal; gouraud
// orients its vertex normals itself). The point and the vector to the eye are kept only
// where a light reads them (keep_point_).
// kUniform: every lane holds one triangle, whose vertices are loop invariants (the face
// normal, the same operations on the same values, is then computed once, not per lane).
template <bool kFlat, bool kUniform>
void ShadeBatch::orient_lanes() {
  const glm::vec3 eye = context_.eye;
  const glm::vec3 up0 = uniform_p_[0], up1 = uniform_p_[1], up2 = uniform_p_[2];
  const glm::vec3 un0 = uniform_n_[0], un1 = uniform_n_[1], un2 = uniform_n_[2];
  for (int k = 0; k < kShadeLanes; ++k) {
    const glm::vec3 p0 = kUniform ? up0 : lane_vec(p_[0], k);
    const glm::vec3 p1 = kUniform ? up1 : lane_vec(p_[1], k);
    const glm::vec3 p2 = kUniform ? up2 : lane_vec(p_[2], k);
    const glm::vec3 position = interpolate(b1_[k], b2_[k], p0, p1, p2);
    const glm::vec3 face = face_normal(p0, p1, p2);
    const glm::vec3 to_eye = eye - position;
    const bool flip = sees_back(face, to_eye);
    const glm::vec3 n0 = kUniform ? un0 : lane_vec(n_[0], k);
    const glm::vec3 n1 = kUniform ? un1 : lane_vec(n_[1], k);
    const glm::vec3 n2 = kUniform ? un2 : lane_vec(n_[2], k);
    const glm::vec3 n =
        kFlat ? safe_normalize(face) : safe_normalize(interpolate(b1_[k], b2_[k], n0, n1, n2));
    if (keep_point_) {  // only for what reads them (the same way in every lane: predicted)
      set_lane(position_, k, position);
      set_lane(to_eye_, k, to_eye);
    }
    set_lane(normal_, k, select(flip, -n, n));
    flip_[k] = flip ? -1 : 0;
  }
}

namespace {

// color += one light's term in every lane where the light is visible: blinn_phong() of
// shade(), with the specular power raised before (kSpecular, where has_power). A free function
// of its arrays: as a member, GCC keeps the loop scalar.
template <bool kSpecular, class SampleAt>
void add_light_terms(const SampleAt& sample_at, glm::vec3 light_color, const float* visible,
                     const float (&normal)[3][kShadeLanes], const float (&kd)[3][kShadeLanes],
                     const float (&ks)[3][kShadeLanes], const float (&power)[kShadeLanes],
                     const int32_t (&has_power)[kShadeLanes], float (&color)[3][kShadeLanes]) {
  for (int k = 0; k < kShadeLanes; ++k) {
    const LightSample sample = sample_at(k);
    const glm::vec3 n = lane_vec(normal, k);
    const float n_dot_l = glm::dot(n, sample.to_light);
    glm::vec3 contribution = lane_vec(kd, k) * n_dot_l;
    if constexpr (kSpecular)
      contribution =
          select(has_power[k] != 0, contribution + lane_vec(ks, k) * power[k], contribution);
    const glm::vec3 term = light_term(sample, light_color, n_dot_l, contribution);
    const glm::vec3 c = lane_vec(color, k);
    set_lane(color, k, select(visible[k] != 0.0f, c + term, c));
  }
}

}  // namespace

// color = light_point() of shade() for every lane, at `position` with unit normal `normal`
// (facing the viewer) and diffuse colour `kd`; to_eye_ holds the vector to the eye. One light
// at a time over all lanes, each loop one straight run of vector instructions (a loop per
// light type). kSpecular: some lane's material has ks != 0; the powers are raised in a vector
// loop between the two.
template <bool kSpecular>
void ShadeBatch::light_lanes(const Vec3Lanes& position, const Vec3Lanes& normal,
                             const Vec3Lanes& kd, Vec3Lanes& color) {
  const glm::vec3 ambient = context_.ambient;
  for (int k = 0; k < kShadeLanes; ++k) set_lane(color, k, ambient * lane_vec(kd, k));
  alignas(64) Vec3Lanes view;
  if constexpr (kSpecular)
    for (int k = 0; k < kShadeLanes; ++k) set_lane(view, k, safe_normalize(lane_vec(to_eye_, k)));
  for (size_t i = 0; i < context_.lights.size(); ++i) {
    const Light& light = context_.lights[i];
    const float* visible = &visible_[i * kShadeLanes];
    auto add_terms = [&](auto sample_at) {
      if constexpr (kSpecular) {
        for (int k = 0; k < kShadeLanes; ++k) {
          const float n_dot_h =
              half_vector_cosine(lane_vec(normal, k), sample_at(k).to_light, lane_vec(view, k));
          has_power_[k] = shiny_[k] != 0 && n_dot_h > 0.0f ? -1 : 0;
          power_[k] = n_dot_h;
        }
        // every lane (the ones without a power get 1^n, which the select drops)
        for (int k = 0; k < kShadeLanes; ++k)
          power_[k] = specular_power(has_power_[k] ? power_[k] : 1.0f, ns_[k]);
      }
      add_light_terms<kSpecular>(sample_at, light.color, visible, normal, kd, ks_, power_,
                                 has_power_, color);
    };
    if (light.type == Light::Type::Directional) {
      const LightSample sun = directional_light(light);
      add_terms([sun](int) { return sun; });  // copies: in registers, not behind the closure
    } else {
      add_terms(
          [lamp = light, &position](int k) { return point_light(lamp, lane_vec(position, k)); });
    }
  }
}

void ShadeBatch::shade_lanes() {
  const ShadingMode mode = context_.mode;
  if (mode == ShadingMode::TriangleId) {
    for (int k = 0; k < kShadeLanes; ++k)
      set_lane(color_, k, shading_steps::id_color(triangle_[k]));
    return;
  }
  if (mode == ShadingMode::Barycentric) {
    for (int k = 0; k < kShadeLanes; ++k)
      set_lane(color_, k, glm::vec3(1.0f - b1_[k] - b2_[k], b1_[k], b2_[k]));
    return;
  }
  if (mode == ShadingMode::Depth) {
    const float lo = context_.depth_lo, hi = context_.depth_hi;
    for (int k = 0; k < kShadeLanes; ++k)
      set_lane(color_, k, glm::vec3(depth_grey(depth_[k], lo, hi)));
    return;
  }
  if (lit_ && !fixed_material_) set_materials();
  if (mode == ShadingMode::Flat)
    uniform_ ? orient_lanes<true, true>() : orient_lanes<true, false>();
  else
    uniform_ ? orient_lanes<false, true>() : orient_lanes<false, false>();
  if (mode == ShadingMode::Normal) {
    for (int k = 0; k < kShadeLanes; ++k) set_lane(color_, k, normal_color(lane_vec(normal_, k)));
    return;
  }
  auto light = [&](const Vec3Lanes& position, const Vec3Lanes& kd, Vec3Lanes& color) {
    specular_ ? light_lanes<true>(position, normal_, kd, color)
              : light_lanes<false>(position, normal_, kd, color);
  };
  if (mode != ShadingMode::Gouraud) return light(position_, kd_, color_);
  // Lit at the three vertices, each with its own view direction, then summed with the
  // weights (1 - b1 - b2, b1, b2) onto zero, in shade()'s order.
  const glm::vec3 eye = context_.eye;
  for (int v = 0; v < 3; ++v) {
    for (int k = 0; k < kShadeLanes; ++k) {
      const glm::vec3 n = lane_vec(n_[v], k), p = lane_vec(p_[v], k);
      set_lane(normal_, k, select(flip_[k] != 0, -n, n));
      set_lane(to_eye_, k, eye - p);
    }
    light(p_[v], textured_ ? kd_vertex_[v] : kd_, lit_color_);
    const Lanes& weight = v == 1 ? b1_ : b2_;
    for (int k = 0; k < kShadeLanes; ++k) {
      const float w = v == 0 ? 1.0f - b1_[k] - b2_[k] : weight[k];
      set_lane(color_, k,
               (v == 0 ? glm::vec3(0.0f) : lane_vec(color_, k)) + w * lane_vec(lit_color_, k));
    }
  }
}

// colors[k] = lane k of color_, for the batch's lanes: per four lanes one 4x4 transpose (the
// fourth row unused) and a 16-byte store per lane, whose fourth float the next lane's store
// overwrites; the group's last lane stores only its 12 bytes.
void ShadeBatch::write_colors(glm::vec3* colors) const {
  int k = 0;
#if defined(__SSE2__)
  static_assert(sizeof(glm::vec3) == 12, "three packed floats");
  for (; k + 4 <= count_; k += 4) {
    __m128 r0 = _mm_load_ps(&color_[0][k]), r1 = _mm_load_ps(&color_[1][k]),
           r2 = _mm_load_ps(&color_[2][k]), r3 = _mm_setzero_ps();
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    float* out = reinterpret_cast<float*>(&colors[k]);
    _mm_storeu_ps(out, r0);
    _mm_storeu_ps(out + 3, r1);
    _mm_storeu_ps(out + 6, r2);
    _mm_storel_pi(reinterpret_cast<__m64*>(out + 9), r3);
    _mm_store_ss(out + 11, _mm_movehl_ps(r3, r3));
  }
#endif
  for (; k < count_; ++k) colors[k] = lane_vec(color_, k);
}

// image[at[k]] = lane k of color_: per four lanes one 4x4 transpose, then per lane 8 bytes and
// 4. (A 16-byte store where the next lane's sample follows, whose fourth float that lane then
// overwrites, saves a store but needs a test and a branch per lane, which cost more.)
void ShadeBatch::write_colors(glm::vec3* image, const size_t* at) const {
  int k = 0;
#if defined(__SSE2__)
  for (; k + 4 <= count_; k += 4) {
    __m128 r[4] = {_mm_load_ps(&color_[0][k]), _mm_load_ps(&color_[1][k]),
                   _mm_load_ps(&color_[2][k]), _mm_setzero_ps()};
    _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]);
    for (int j = 0; j < 4; ++j) {
      float* out = reinterpret_cast<float*>(&image[at[k + j]]);
      _mm_storel_pi(reinterpret_cast<__m64*>(out), r[j]);
      _mm_store_ss(out + 2, _mm_movehl_ps(r[j], r[j]));
    }
  }
#endif
  for (; k < count_; ++k) image[at[k]] = lane_vec(color_, k);
}

void ShadeBatch::shade(glm::vec3* colors) {
  if (count_ == 0) return;
  shade_lanes_of_hits();
  write_colors(colors);
  finish();
}

void ShadeBatch::shade(glm::vec3* image, const size_t* at) {
  if (count_ == 0) return;
  shade_lanes_of_hits();
  write_colors(image, at);
  finish();
}

void ShadeBatch::shade_lanes_of_hits() {
  uniform_ = false;
  if (mesh_) fetch_from_mesh();
  shade_lanes();
}

void ShadeBatch::finish() {
  if (any_visibility_) {  // back to all lit for the next batch
    std::fill(visible_.begin(), visible_.end(), 1.0f);
    any_visibility_ = false;
  }
  count_ = 0;
  by_triangle_ = false;
}

}  // namespace rvr
