// SPDX-License-Identifier: Apache-2.0
// ShadeBatch, the SIMD fast path beside shade(): the same colours to the bit, in every mode,
// for every kind of material and light, whether the batch is full or not, and however its
// hits were added.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "common/scene/scene_loader.h"
#include "common/shading/shade_batch.h"
#include "common/shading/shading.h"
#include "tests/common/every_surface_scene.h"

namespace rvr {
namespace {

bool same_bits(glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A sphere seen from outside and from inside (back faces), with every kind of material
// (tests/common/every_surface_scene.h) and three lights: directional, point, and a point
// inside the sphere that lights the back faces.
Scene test_scene() {
  Scene scene = test::every_surface_scene("gen:sphere?tris=2000");
  Light inside = scene.lights.at(1);
  inside.position = glm::vec3(0.0f);
  scene.lights.push_back(inside);
  return scene;
}

struct Sample {
  Hit hit;
  float visibility[3];
  bool with_visibility;
};

// with_visibility: the share of samples that come with light visibility (else null: all lit);
// 1 shadows every light of those that do. run: each run of that many samples is on one
// triangle (a batch of one triangle's fragments, as a large triangle gives).
std::vector<Sample> random_samples(const Scene& scene, uint32_t seed, size_t count,
                                   float with_visibility = 0.5f, size_t run = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_int_distribution<uint32_t> triangle(0, uint32_t(scene.mesh.triangle_count() - 1));
  std::vector<Sample> samples(count);
  uint32_t run_triangle = 0;
  for (size_t i = 0; i < count; ++i) {
    Sample& s = samples[i];
    float b1 = unit(rng), b2 = unit(rng);
    if (b1 + b2 > 1.0f) b1 = 1.0f - b1, b2 = 1.0f - b2;
    if (i % run == 0) run_triangle = triangle(rng);
    s.hit = Hit{run_triangle, b1, b2, 1.0f + unit(rng)};
    for (float& v : s.visibility) v = with_visibility == 1.0f || unit(rng) < 0.3f ? 0.0f : 1.0f;
    s.with_visibility = unit(rng) < with_visibility;
  }
  return samples;
}

// Where the batch's lanes go in an image, for ShadeBatch::shade(image, at): one run of
// adjacent samples after an untouched one (lane i at 1 + i), or runs with gaps between them
// (lane i at i + i / 5) and, in batches of more than two, the last lane on the sample of the
// last but two (a sample two fragments pass: the later wins).
std::vector<size_t> image_samples(size_t lanes, bool one_run) {
  std::vector<size_t> at;
  for (size_t i = 0; i < lanes; ++i) at.push_back(one_run ? 1 + i : i + i / 5);
  if (!one_run && lanes > 2) at.back() = at[lanes - 3];
  return at;
}

// How a test adds its hits to a batch: by triangle, from the mesh one by one, or from the mesh
// in runs (ShadeBatch::add_run: each stretch of up to kShadeRunLanes hits on one triangle that
// come without light visibility as one block, as raster:tiled adds a row of fragments, where
// the batch has room for it; the others one by one).
enum class AddBy { Triangle, Mesh, MeshRuns };
constexpr AddBy kEveryWay[] = {AddBy::Triangle, AddBy::Mesh, AddBy::MeshRuns};
const char* to_string(AddBy by) {
  return by == AddBy::Triangle ? "by triangle" : by == AddBy::Mesh ? "from the mesh" : "in runs";
}

// Adds samples[begin, end) to the batch in the way `by` names.
void add_samples(ShadeBatch& batch, const Scene& scene, const std::vector<Sample>& samples,
                 size_t begin, size_t end, AddBy by) {
  for (size_t i = begin; i < end;) {
    const Sample& s = samples[i];
    const float* lit = s.with_visibility ? s.visibility : nullptr;
    if (by == AddBy::MeshRuns && !lit && batch.size() <= kShadeLanes - kShadeRunLanes) {
      size_t j = i;
      float b1[kShadeRunLanes] = {}, b2[kShadeRunLanes] = {}, depth[kShadeRunLanes] = {};
      for (; j < end && j < i + kShadeRunLanes && !samples[j].with_visibility &&
             samples[j].hit.triangle == s.hit.triangle;
           ++j) {
        b1[j - i] = samples[j].hit.b1;
        b2[j - i] = samples[j].hit.b2;
        depth[j - i] = samples[j].hit.depth;
      }
      batch.add_run(scene.mesh, s.hit.triangle, b1, b2, depth, int(j - i));
      i = j;
      continue;
    }
    if (by == AddBy::Triangle)
      batch.add(scene.mesh.triangle(s.hit.triangle), s.hit, lit);
    else
      batch.add(scene.mesh, s.hit, lit);
    ++i;
  }
}

// Shades `samples` in batches of `lanes` (added in the way `by` names), every other
// batch into an image (shade(image, at), in one run or several), and compares every colour with
// shade()'s; the image's samples that no lane names keep their colour.
void expect_batch_matches_shade(const Scene& scene, const Camera& camera, ShadingMode mode,
                                int lanes, AddBy by, float with_visibility = 0.5f, size_t run = 1) {
  const ShadingContext context = make_shading_context(scene, camera, mode);
  const std::vector<Sample> samples =
      random_samples(scene, 7u + uint32_t(lanes), 997, with_visibility, run);
  ShadeBatch batch(context);
  glm::vec3 colors[kShadeLanes];
  const glm::vec3 untouched(-1.0f);
  size_t mismatches = 0, first = 0, batches = 0;
  for (size_t begin = 0; begin < samples.size(); begin += size_t(lanes), ++batches) {
    const size_t end = std::min(samples.size(), begin + size_t(lanes));
    add_samples(batch, scene, samples, begin, end, by);
    ASSERT_EQ(batch.size(), int(end - begin));
    const bool into_image = batches % 2 == 1;
    const std::vector<size_t> at = image_samples(end - begin, batches % 4 == 3);
    std::vector<glm::vec3> image(at.empty() ? 0 : *std::max_element(at.begin(), at.end()) + 2,
                                 untouched);
    if (into_image)
      batch.shade(image.data(), at.data());
    else
      batch.shade(colors);
    EXPECT_EQ(batch.size(), 0);
    std::vector<bool> named(image.size(), false);
    for (size_t i = begin; i < end; ++i) {
      const Sample& s = samples[i];
      const glm::vec3 expected = shade(context, scene.mesh.triangle(s.hit.triangle), s.hit,
                                       s.with_visibility ? s.visibility : nullptr);
      const size_t lane = i - begin;
      // in the image, a lane whose sample a later lane names is overwritten: not compared
      const bool overwritten = into_image && std::find(at.begin() + std::ptrdiff_t(lane) + 1,
                                                       at.end(), at[lane]) != at.end();
      if (into_image) named[at[lane]] = true;
      const glm::vec3 got = into_image ? image[at[lane]] : colors[lane];
      if (!overwritten && !same_bits(got, expected) && mismatches++ == 0) first = i;
    }
    for (size_t j = 0; j < image.size(); ++j)
      if (into_image && !named[j] && !same_bits(image[j], untouched) && mismatches++ == 0)
        first = begin;
  }
  EXPECT_EQ(mismatches, 0u) << to_string(mode) << ", " << lanes << " lanes"
                            << ", " << to_string(by) << ", runs of " << run
                            << "; first mismatch: sample " << first;
}

TEST(ShadeBatch, EveryModeGivesShadesBitsFromOutsideAndInside) {
  const Scene scene = test_scene();
  CameraParams inside = scene.camera;
  inside.eye = glm::vec3(0.0f, 0.0f, 0.1f);
  inside.near = 1e-3f;
  for (const CameraParams& params : {scene.camera, inside})
    for (ShadingMode mode :
         {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Normal,
          ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric})
      for (int lanes : {1, 5, kShadeLanes})
        for (AddBy by : kEveryWay)
          for (size_t run : {size_t(1), size_t(lanes)})
            expect_batch_matches_shade(scene, Camera(params), mode, lanes, by, 0.5f, run);
}

// One material on the whole mesh, as most scenes have: the batch's single-material paths.
enum class Surface { Plain, Shiny, Textured, TexturedShiny, TexturedWithoutUvs };
enum class Lights { Headlight, Directional, PointsInAndOut };
enum class Visibility { None, Random, AllShadowed };

Scene single_material_scene(Surface surface, Lights lights) {
  Scene scene = load_scene("gen:sphere?tris=2000");
  Material& m = scene.materials.at(0);
  m.kd = {0.7f, 0.6f, 0.4f};
  if (surface == Surface::Shiny || surface == Surface::TexturedShiny) {
    m.ks = {0.4f, 0.5f, 0.6f};
    m.ns = 17.0f;
  }
  if (surface != Surface::Plain && surface != Surface::Shiny) {
    Texture texture;
    texture.width = 3;
    texture.height = 2;
    texture.texels = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {0.5f, 0.2f, 0.1f}, {0, 0, 0}};
    scene.textures.push_back(texture);
    m.kd_texture = 0;
    scene.mesh.uvs.clear();
    if (surface != Surface::TexturedWithoutUvs)
      for (const glm::vec3& p : scene.mesh.positions)
        scene.mesh.uvs.push_back({0.5f + 2.0f * p.x, 0.25f - 1.5f * p.y});
  }
  if (lights != Lights::Headlight) {
    Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -0.8f, -0.3f));
    sun.color = {1.0f, 0.95f, 0.9f};
    scene.lights.push_back(sun);
  }
  if (lights == Lights::PointsInAndOut) {
    Light lamp;
    lamp.type = Light::Type::Point;
    lamp.position = scene.camera.eye + glm::vec3(-0.7f, 0.8f, 0.2f);
    lamp.intensity = 3.0f;
    scene.lights.push_back(lamp);
    lamp.position = glm::vec3(0.1f, 0.0f, 0.0f);  // inside: lights the back faces
    scene.lights.push_back(lamp);
  }
  return scene;
}

// Every mode x surface x lights x visibility, from outside and inside, by triangle and from
// the mesh, in full and partial batches: shade()'s bits everywhere.
TEST(ShadeBatch, EveryModeSurfaceLightAndVisibilityGivesShadesBits) {
  for (Surface surface : {Surface::Plain, Surface::Shiny, Surface::Textured, Surface::TexturedShiny,
                          Surface::TexturedWithoutUvs})
    for (Lights lights : {Lights::Headlight, Lights::Directional, Lights::PointsInAndOut}) {
      const Scene scene = single_material_scene(surface, lights);
      CameraParams inside = scene.camera;
      inside.eye = glm::vec3(0.0f, 0.05f, 0.1f);
      inside.near = 1e-3f;
      for (Visibility visibility : {Visibility::None, Visibility::Random, Visibility::AllShadowed})
        for (const CameraParams& params : {scene.camera, inside})
          for (ShadingMode mode :
               {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Normal,
                ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric})
            for (int lanes : {3, kShadeLanes})
              for (AddBy by : kEveryWay)
                for (size_t run : {size_t(1), size_t(lanes)}) {  // one triangle per batch
                  SCOPED_TRACE("surface " + std::to_string(int(surface)) + ", lights " +
                               std::to_string(int(lights)) + ", visibility " +
                               std::to_string(int(visibility)) +
                               (params.eye == inside.eye ? ", inside" : ", outside"));
                  expect_batch_matches_shade(scene, Camera(params), mode, lanes, by,
                                             visibility == Visibility::None     ? 0.0f
                                             : visibility == Visibility::Random ? 0.5f
                                                                                : 1.0f,
                                             run);
                }
    }
}

TEST(ShadeBatch, TheHeadlightScenesOfTheBenchmarksMatchToo) {
  // No lights of its own: the headlight; one plain material: every lane on the vector path.
  const Scene scene = load_scene("gen:sphere?tris=5000");
  // 3 and 5 lanes: colours written out lane by lane, and four by a transpose plus one.
  for (int lanes : {3, 5, kShadeLanes})
    for (AddBy by : kEveryWay)
      expect_batch_matches_shade(scene, Camera(scene.camera), ShadingMode::Phong, lanes, by);
}

// A batch added from the mesh reads each vertex and index as 16 bytes, 12 of its own and 4 of
// the next; the last of each array has no next and is read from a copy. Here the last triangle
// and the last vertex stand in every lane position (of the four a transpose takes), in arrays
// exactly as long as they hold: an over-read is an ASan report, a wrong copy a wrong colour.
TEST(ShadeBatch, TheLastVertexAndTriangleOfTheMeshInEveryLane) {
  Scene scene = load_scene("gen:sphere?tris=200");
  TriangleMesh& mesh = scene.mesh;
  const ShadingContext context =
      make_shading_context(scene, Camera(scene.camera), ShadingMode::Phong);
  // A copy of the triangle that faces the headlight most squarely (lit, so that reading any
  // of its values wrong changes its colour), appended with three new vertices: the last
  // triangle, made of the last vertices.
  uint32_t facing = 0;
  float best = 0.0f;
  for (uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const Triangle tri = mesh.triangle(t);
    const float c = std::abs(glm::dot(
        glm::normalize(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0])), context.forward));
    if (c > best) best = c, facing = t;
  }
  const uint32_t first_new = uint32_t(mesh.positions.size());
  for (int v = 0; v < 3; ++v) {
    const uint32_t from = mesh.indices[facing][v];
    mesh.positions.push_back(mesh.positions[from] * 1.01f);
    mesh.normals.push_back(mesh.normals[from]);
  }
  if (!mesh.uvs.empty()) mesh.uvs.resize(mesh.positions.size(), glm::vec2(0.0f));
  mesh.indices.push_back(glm::uvec3(first_new, first_new + 1, first_new + 2));
  mesh.materials.push_back(0);
  mesh.positions.shrink_to_fit();
  mesh.normals.shrink_to_fit();
  mesh.indices.shrink_to_fit();
  mesh.materials.shrink_to_fit();
  const uint32_t last_triangle = uint32_t(mesh.triangle_count() - 1);
  ShadeBatch batch(context);
  for (int position = 0; position < 4; ++position) {
    std::vector<Hit> hits;
    for (int k = 0; k < kShadeLanes; ++k) {
      const float b = 0.05f * float(k % 7);
      // the last triangle at lane position `position` of each group of four, others between
      const uint32_t t = k % 4 == position ? last_triangle : uint32_t(k * 13) % last_triangle;
      hits.push_back(Hit{t, b, 0.5f - b, 2.0f});
      batch.add(mesh, hits.back());
    }
    glm::vec3 colors[kShadeLanes];
    batch.shade(colors);
    for (int k = 0; k < kShadeLanes; ++k)
      EXPECT_TRUE(same_bits(colors[k], shade(context, mesh.triangle(hits[size_t(k)].triangle),
                                             hits[size_t(k)], nullptr)))
          << "lane " << k << ", last triangle at position " << position;
  }
}

TEST(ShadeBatch, ShadowedLanesGetOnlyAmbient) {
  Scene scene = load_scene("gen:sphere?tris=200");
  const ShadingContext context =
      make_shading_context(scene, Camera(scene.camera), ShadingMode::Phong);
  ShadeBatch batch(context);
  const float shadowed = 0.0f;
  // The triangle that faces the headlight most squarely: lit, above the ambient term.
  uint32_t facing = 0;
  float best = 0.0f;
  for (uint32_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    const Triangle tri = scene.mesh.triangle(t);
    const float c = std::abs(glm::dot(
        glm::normalize(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0])), context.forward));
    if (c > best) best = c, facing = t;
  }
  const Hit hit{facing, 0.3f, 0.3f, 1.0f};
  batch.add(scene.mesh, hit, nullptr);
  batch.add(scene.mesh, hit, &shadowed);
  glm::vec3 colors[kShadeLanes];
  batch.shade(colors);
  const glm::vec3 ambient = context.ambient * scene.materials[0].kd;
  EXPECT_TRUE(same_bits(colors[1], ambient));
  EXPECT_NE(colors[0], colors[1]);
}

}  // namespace
}  // namespace rvr
