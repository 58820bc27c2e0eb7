// SPDX-License-Identifier: Apache-2.0
// Edge cases and contracts of the three ray casters: near plane, camera inside a mesh, empty
// scene, test counts, shadows, determinism, options.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "common/render/culling.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "raycast/embree/embree_renderer.h"
#include "raycast/embree/embree_scene.h"
#include "raycast_test_util.h"
#include "tests/common/every_surface_scene.h"
#include "tests/common/framebuffer_estimate.h"

namespace rvr::raycast {
namespace {

using testing::render;
using testing::small_settings;
using testing::triangle_scene;

const char* const kRenderers[] = {"raycast:brute", "raycast:grid", "raycast:embree"};

CameraParams looking_down_minus_z(float near, float far) {
  CameraParams c;
  c.eye = glm::vec3(0.0f);
  c.target = glm::vec3(0.0f, 0.0f, -1.0f);
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  c.fov_y_degrees = 60.0f;
  c.near = near;
  c.far = far;
  return c;
}

// A triangle that pierces the near plane (z from -0.5 to -4 with near = 1), in front of a
// background wall at z = -10:
//
//    eye  near=1                      wall (id 1)
//     o----|----------------------------|
//          |   \___ triangle (id 0)     |
//          |       \___                 |
//     (part at depth < 1 is cut away: the wall shows through there)
TEST(RaycastNearPlane, TriangleCutWhereItCrossesTheNearPlane) {
  const Scene scene = triangle_scene(
      {// id 0: slanted, from depth 0.5 at the bottom to depth 4 at the top
       {-3.0f, -0.6f, -0.5f},
       {3.0f, -0.6f, -0.5f},
       {0.0f, 3.0f, -4.0f},
       // id 1, 2: the wall
       {-20.0f, -20.0f, -10.0f},
       {20.0f, -20.0f, -10.0f},
       {20.0f, 20.0f, -10.0f},
       {-20.0f, -20.0f, -10.0f},
       {20.0f, 20.0f, -10.0f},
       {-20.0f, 20.0f, -10.0f}},
      looking_down_minus_z(1.0f, 100.0f));
  const RenderSettings settings = small_settings(96, 72);
  const Camera camera = make_camera(scene, settings);
  const Triangle tri = scene.mesh.triangle(0);
  for (const char* name : kRenderers) {
    SCOPED_TRACE(name);
    const Frame f = render(name, scene, settings);
    int cut = 0, kept = 0, wrong = 0;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        const auto t = depth_along_sample(camera, tri, {x + 0.5, y + 0.5});
        if (!t || std::abs(*t - 1.0) < 1e-3) continue;  // off the triangle, or on the cut
        const uint32_t id = f.triangle[f.index(x, y)];
        if (*t < 1.0) {
          ++cut;
          if (id == 0) ++wrong;        // in front of the near plane: must not be seen
          EXPECT_NE(id, kNoTriangle);  // the wall shows through
        } else {
          ++kept;
          if (id != 0)
            ++wrong;
          else
            EXPECT_NEAR(f.depth[f.index(x, y)], *t, 1e-4 * *t);
        }
      }
    EXPECT_GT(cut, 50);
    EXPECT_GT(kept, 50);
    EXPECT_EQ(wrong, 0);
  }
}

TEST(RaycastInsideMesh, CameraInsideSphereSeesItEverywhere) {
  Scene scene = load_scene("gen:sphere?tris=4000");
  scene.camera = looking_down_minus_z(0.01f, 10.0f);
  scene.camera.target = glm::vec3(0.3f, 0.2f, -1.0f);
  scene.camera.fov_y_degrees = 90.0f;
  const RenderSettings settings = small_settings(64, 48);
  const Camera camera = make_camera(scene, settings);
  Frame reference;
  for (const char* name : kRenderers) {
    SCOPED_TRACE(name);
    const Frame f = render(name, scene, settings);
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        const size_t i = f.index(x, y);
        ASSERT_NE(f.triangle[i], kNoTriangle) << "pixel " << x << "," << y << " escaped";
        // The unit sphere (tessellated: the chord is a little inside) at |t * dir| ~ 1.
        const float distance =
            f.depth[i] * glm::length(camera.ray_through({x + 0.5f, y + 0.5f}).direction);
        EXPECT_NEAR(distance, 1.0f, 0.02f);
      }
    if (reference.sample_count() == 0)
      reference = f;
    else
      EXPECT_EQ(compare_frames(reference, f, scene, camera).unexplained, 0u);
  }
}

TEST(RaycastEmptyScene, EveryPixelIsBackground) {
  Scene scene;
  scene.source = "empty";
  scene.camera = looking_down_minus_z(0.1f, 10.0f);
  scene.background = glm::vec3(0.25f, 0.5f, 0.75f);
  RenderSettings settings = small_settings(32, 24);
  settings.shadows = true;
  for (const char* name : kRenderers) {
    SCOPED_TRACE(name);
    Stats stats;
    const Frame f = render(name, scene, settings, &stats);
    for (size_t i = 0; i < f.sample_count(); ++i) {
      ASSERT_EQ(f.triangle[i], kNoTriangle);
      ASSERT_EQ(f.color[i], scene.background);
      ASSERT_TRUE(std::isinf(f.depth[i]));
    }
    EXPECT_EQ(stats.count(counter::kRays), f.sample_count());
  }
}

TEST(RaycastBrute, TestCountIsSamplesTimesTriangles) {
  const Scene scene = load_scene("gen:soup?tris=200&seed=9");
  for (int spp : {1, 4}) {
    const RenderSettings settings = small_settings(40, 30, spp);
    Stats stats;
    const Frame f = render("raycast:brute", scene, settings, &stats);
    EXPECT_EQ(stats.count(counter::kRays), f.sample_count());
    EXPECT_EQ(stats.count(counter::kRayTriangleTests),
              f.sample_count() * scene.mesh.triangle_count());
  }
}

TEST(RaycastGrid, VisitsCellsAndTestsFewerTrianglesThanBruteForce) {
  const Scene scene = load_scene("gen:sphere?tris=20000");
  Stats stats;
  const Frame f = render("raycast:grid", scene, small_settings(64, 48), &stats);
  EXPECT_GT(stats.count(counter::kGridCellsVisited), 0u);
  EXPECT_LT(stats.count(counter::kRayTriangleTests),
            f.sample_count() * scene.mesh.triangle_count() / 50);
  EXPECT_GT(stats.memory.peak(MemoryCategory::AccelerationStructure), 0);
}

TEST(RaycastGrid, DensityOptionKeepsTheImage) {
  const Scene scene = load_scene("gen:terrain?tris=4000");
  const RenderSettings settings = small_settings(64, 48);
  const Frame reference = render("raycast:brute", scene, settings);
  for (const char* density : {"0.25", "1", "8"}) {
    RenderSettings s = settings;
    s.options["density"] = density;
    const Frame f = render("raycast:grid", scene, s);
    EXPECT_EQ(f.triangle, reference.triangle) << "density " << density;
  }
}

// 12000 triangles, each box about 7% of the scene's, over 64 * 12000 cells: about 6e8
// references, over the grid's 2^28. The build refuses the scene, naming the limit, from the
// total it sums before any cell is counted or anything is booked.
TEST(RaycastGrid, RefusesAGridOverItsReferenceLimitBeforeCounting) {
  const Scene scene = load_scene("gen:soup?tris=12000&size=10");
  RenderSettings settings = small_settings(16, 16);
  settings.options["density"] = "64";
  Stats stats;
  try {
    render("raycast:grid", scene, settings, &stats);
    FAIL() << "raycast:grid rendered a grid over its limit";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("raycast:grid"), std::string::npos) << message;
    EXPECT_NE(message.find("over its limit of 2^28 = 268435456"), std::string::npos) << message;
  }
  EXPECT_EQ(stats.memory.peak(MemoryCategory::AccelerationStructure), 0);
  // With density 0.01 (120 cells, about 1e5 references) the same scene builds.
  settings.options["density"] = "0.01";
  EXPECT_NO_THROW(render("raycast:grid", scene, settings));
}

// A point light above a small square occluder over a large floor:
//
//        * light (0, 3, 0)
//       [ ] occluder: y = 1, |x|,|z| <= 0.5
//   ___________ floor: y = 0   -> shadow: |x|,|z| <= 0.75 (the occluder scaled by 3 / 2)
Scene occluder_scene() {
  Scene scene = triangle_scene({{-5, 0, -5},
                                {5, 0, 5},
                                {5, 0, -5},
                                {-5, 0, -5},
                                {-5, 0, 5},
                                {5, 0, 5},
                                {-0.5f, 1, -0.5f},
                                {0.5f, 1, 0.5f},
                                {0.5f, 1, -0.5f},
                                {-0.5f, 1, -0.5f},
                                {-0.5f, 1, 0.5f},
                                {0.5f, 1, 0.5f}},
                               {});
  scene.camera.eye = glm::vec3(0.0f, 6.0f, 4.0f);
  scene.camera.target = glm::vec3(0.0f);
  scene.camera.near = 0.1f;
  scene.camera.far = 50.0f;
  scene.camera.fov_y_degrees = 50.0f;
  Light light;
  light.type = Light::Type::Point;
  light.position = glm::vec3(0.0f, 3.0f, 0.0f);
  light.intensity = 9.0f;
  scene.lights = {light};
  return scene;
}

TEST(RaycastShadows, FloorUnderOccluderIsDarkerElsewhereUnchanged) {
  const Scene scene = occluder_scene();
  RenderSettings lit = small_settings(96, 72);
  RenderSettings shadowed = lit;
  shadowed.shadows = true;
  const Camera camera = make_camera(scene, lit);
  for (const char* name : kRenderers) {
    SCOPED_TRACE(name);
    const Frame plain = render(name, scene, lit);
    Stats stats;
    const Frame f = render(name, scene, shadowed, &stats);
    int in_shadow = 0, in_light = 0, wrong = 0;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        const size_t i = f.index(x, y);
        ASSERT_EQ(f.triangle[i], plain.triangle[i]);
        if (f.triangle[i] == kNoTriangle || f.triangle[i] >= 2) continue;  // floor only
        const Ray ray = camera.ray_through({x + 0.5f, y + 0.5f});
        const glm::vec3 p = ray.origin + f.depth[i] * ray.direction;
        const float m = std::max(std::abs(p.x), std::abs(p.z));
        if (std::abs(m - 0.75f) < 0.02f) continue;  // the shadow's outline: either way
        const bool dark = f.color[i].x < plain.color[i].x - 1e-4f;
        if (m < 0.75f) {
          ++in_shadow;
          wrong += dark ? 0 : 1;
        } else {
          ++in_light;
          wrong += (f.color[i] == plain.color[i]) ? 0 : 1;
        }
      }
    EXPECT_GT(in_shadow, 30);
    EXPECT_GT(in_light, 300);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(stats.count(counter::kShadowRays), 0u);
  }
}

void expect_bit_identical(const Frame& a, const Frame& b) {
  ASSERT_EQ(a.sample_count(), b.sample_count());
  EXPECT_EQ(std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec3)), 0);
  EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)), 0);
  EXPECT_EQ(a.triangle, b.triangle);
}

TEST(RaycastDeterminism, OneAndTwoThreadsBitIdentical) {
  const Scene scene = load_scene("gen:terrain?tris=6000");
  for (const char* name : kRenderers) {
    SCOPED_TRACE(name);
    RenderSettings s = small_settings(std::string(name) == "raycast:brute" ? 48 : 160,
                                      std::string(name) == "raycast:brute" ? 36 : 120, 4);
    s.shadows = true;
    s.threads = 1;
    const Frame one = render(name, scene, s);
    s.threads = 2;
    const Frame two = render(name, scene, s);
    const Frame again = render(name, scene, s);
    expect_bit_identical(one, two);
    expect_bit_identical(two, again);
  }
}

TEST(RaycastEmbree, EveryModeAndQualitySameTriangleIds) {
  const Scene scene = load_scene("gen:sphere?tris=20000");
  const RenderSettings settings = small_settings(160, 120);
  const Camera camera = make_camera(scene, settings);
  const Frame reference = render("raycast:embree", scene, settings);
  for (const char* mode :
       {"packet", "packet4", "packet8", "packet16", "stream", "single", "shuffled"})
    for (const char* quality : {"low", "medium", "high"}) {
      RenderSettings s = settings;
      s.options["mode"] = mode;
      s.options["quality"] = quality;
      s.shadows = true;
      const Frame f = render("raycast:embree", scene, s);
      const FrameComparison a = compare_frames(reference, f, scene, camera);
      EXPECT_EQ(a.unexplained, 0u) << mode << " " << quality << ": " << a.first_unexplained;
    }
}

// The three ray orders the coherence measurements compare (bench/coherence/): packets over
// tiles, single rays over tiles, single rays in a shuffled pixel order over the frame. Each
// ray finds the same hit whatever ray came before it, so the frames are the same to the bit:
// colours, depths and ids, with shadows, 4 samples, partial tiles and a partial last batch
// (83 x 61 = 19 batches of 256 pixels and one of 199), in a used frame of another size
// (each sample must be written: the shuffled order stores straight into the frame), and where
// the scene's projected bounds leave pixels without rays.
TEST(RaycastEmbree, PacketSingleAndShuffledOrdersGiveBitIdenticalFrames) {
  const auto renderer = testing::registry().create("raycast:embree");
  for (const char* uri : {"gen:sphere?tris=20000", "gen:terrain?tris=6000", "gen:soup?tris=3000"}) {
    SCOPED_TRACE(uri);
    const Scene scene = load_scene(uri);
    RenderSettings s = small_settings(83, 61, 4);
    s.shadows = true;
    const Frame packets = render("raycast:embree", scene, s);
    size_t hits = 0;
    for (const uint32_t id : packets.triangle) hits += id != kNoTriangle;
    EXPECT_GT(hits, packets.sample_count() / 10);
    EXPECT_LT(hits, packets.sample_count());
    for (const char* mode : {"single", "shuffled"}) {
      SCOPED_TRACE(mode);
      RenderSettings m = s;
      m.options["mode"] = mode;
      Stats stats;
      Frame used;
      RenderSettings other = small_settings(97, 70, 16);
      other.options["mode"] = mode;
      renderer->render_into(load_scene("gen:sphere?tris=500"), other, stats, used);
      renderer->render_into(scene, m, stats, used);
      expect_bit_identical(packets, used);
    }
    Stats by_packets, shuffled;
    render("raycast:embree", scene, s, &by_packets);
    RenderSettings m = s;
    m.options["mode"] = "shuffled";
    render("raycast:embree", scene, m, &shuffled);
    for (const std::string_view counter :
         {counter::kRays, counter::kShadowRays, counter::kShadedSamples})
      EXPECT_EQ(shuffled.count(counter), by_packets.count(counter)) << counter;
  }
}

// The shuffled order's pixel order (4 bytes a pixel) is part of what it expects to hold.
TEST(RaycastEmbree, ShuffledOrderExpectsItsPixelOrder) {
  const auto renderer = testing::registry().create("raycast:embree");
  RenderSettings s = small_settings(640, 480);
  const uint64_t tiles =
      renderer->estimate_memory(in_memory_scene({1000, 600}), s).framebuffer_bytes;
  s.options["mode"] = "shuffled";
  EXPECT_EQ(renderer->estimate_memory(in_memory_scene({1000, 600}), s).framebuffer_bytes,
            tiles + 640 * 480 * 4);
  s.options["mode"] = "single";
  EXPECT_EQ(renderer->estimate_memory(in_memory_scene({1000, 600}), s).framebuffer_bytes, tiles);
}

// Every buffer beside the frame counts, in each ray caster's estimate, with the cost collected
// and without.
TEST(RaycastMemoryEstimate, FramebuffersAreNotBelowWhatTheRenderBooks) {
  const Scene scene = load_scene("gen:sphere?tris=500");
  for (const char* name : kRenderers) {
    for (const bool collect_cost : {false, true}) {
      for (const char* mode : {"packet", "shuffled"}) {
        if (std::string_view(mode) == "shuffled" && std::string_view(name) != "raycast:embree")
          continue;
        SCOPED_TRACE(std::string(name) + (collect_cost ? " with cost, " : ", ") + mode);
        RenderSettings s = small_settings(48, 40, 4);
        s.collect_cost = collect_cost;
        if (std::string_view(name) == "raycast:embree") s.options["mode"] = mode;
        rvr::testing::expect_framebuffers_estimated(*testing::registry().create(name), scene, s);
      }
    }
  }
}

TEST(RaycastEmbree, MemoryAndBuildTimeAreBooked) {
  const Scene scene = load_scene("gen:sphere?tris=20000");
  Stats stats;
  render("raycast:embree", scene, small_settings(64, 48), &stats);
  EXPECT_GT(stats.memory.peak(MemoryCategory::AccelerationStructure),
            int64_t(scene.mesh.triangle_count() * 16));
  EXPECT_GT(stats.time(Phase::Build), 0.0);
  EXPECT_GT(stats.time(Phase::Render), 0.0);
}

// The benchmark's middle step (store_embree_frame) writes what the renderer writes, except the
// colour: the same depths and ids, white where a ray hit, the background where none did; and
// the bare loop counts exactly the samples that hit. In tiles and in the shuffled order.
TEST(RaycastEmbree, StoreStepWritesTheFramesDepthsAndIdsInWhite) {
  const Scene scene = load_scene("gen:sphere?tris=20000");
  const RenderSettings settings = small_settings(83, 61);  // partial tiles at the right and bottom
  const std::vector<uint32_t> all = kept_triangles(scene.mesh, scene.camera.eye, false);
  const EmbreeScene accel(scene.mesh, all, RTC_BUILD_QUALITY_MEDIUM, 2, nullptr);
  for (const EmbreeMode mode : {EmbreeMode::Packet16, EmbreeMode::Shuffled}) {
    SCOPED_TRACE(to_string(mode));
    const EmbreeFrameJob job(accel, scene, settings, mode);
    Frame shaded =
        Frame::allocate(settings.width, settings.height, 1, glm::vec3(0.3f), false, nullptr);
    Frame stored =
        Frame::allocate(settings.width, settings.height, 1, glm::vec3(0.7f), false, nullptr);
    Stats stats;
    render_embree_frame(job, shaded, stats);
    store_embree_frame(job, stored);
    size_t hits = 0;
    for (size_t i = 0; i < shaded.sample_count(); ++i) {
      ASSERT_EQ(stored.triangle[i], shaded.triangle[i]) << "sample " << i;
      ASSERT_EQ(std::memcmp(&stored.depth[i], &shaded.depth[i], sizeof(float)), 0)
          << "sample " << i;
      const bool hit = shaded.triangle[i] != kNoTriangle;
      hits += hit;
      ASSERT_EQ(stored.color[i], hit ? glm::vec3(1.0f) : job.shading.background) << "sample " << i;
    }
    EXPECT_GT(hits, 0u);
    EXPECT_LT(hits, shaded.sample_count());
    EXPECT_EQ(trace_embree_frame(job), hits);
  }
}

// The hits of a raycast:embree frame: its triangle ids and depths, with the barycentrics of
// its barycentric view, whose colour (1 - b1 - b2, b1, b2) gives back b1 and b2 to the bit.
std::vector<Hit> embree_hits(const Scene& scene, RenderSettings settings) {
  settings.shading = ShadingMode::Barycentric;
  const Frame weights = render("raycast:embree", scene, settings);
  std::vector<Hit> hits;
  for (size_t i = 0; i < weights.sample_count(); ++i)
    hits.push_back(
        Hit{weights.triangle[i], weights.color[i].y, weights.color[i].z, weights.depth[i]});
  return hits;
}

// In every mode raycast:embree's colours are shade()'s of its own hits, with the frame's ids
// and depths; with shadows, shade()'s with one of the visibilities its lights can have (the
// renderer's shadow rays are not repeated here). Returns the samples that a shadowed light
// darkens in the Phong view.
size_t expect_embree_colours_are_shades(const Scene& scene, const RenderSettings& settings) {
  const Camera camera = make_camera(scene, settings);
  const std::vector<Hit> hits = embree_hits(scene, settings);
  size_t darkened = 0, hit_count = 0;
  for (ShadingMode mode :
       {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Normal,
        ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric}) {
    RenderSettings s = settings;
    s.shading = mode;
    const Frame frame = render("raycast:embree", scene, s);
    const ShadingContext context = make_shading_context(scene, camera, mode);
    const size_t lights = context.lights.size();
    size_t mismatches = 0;
    hit_count = 0;
    for (size_t i = 0; i < frame.sample_count(); ++i) {
      if (frame.triangle[i] != hits[i].triangle) ++mismatches;
      if (frame.triangle[i] == kNoTriangle) continue;
      ++hit_count;
      if (std::memcmp(&frame.depth[i], &hits[i].depth, sizeof(float)) != 0) ++mismatches;
      const Triangle triangle = scene.mesh.triangle(hits[i].triangle);
      bool matches = false;
      // visibility bit l of v: light l lit (all lit first)
      for (uint32_t v = (1u << lights) - 1; !matches && v != ~0u; --v) {
        std::vector<float> visibility(lights);
        for (size_t l = 0; l < lights; ++l) visibility[l] = float((v >> l) & 1u);
        const glm::vec3 expected = shade(context, triangle, hits[i], visibility.data());
        matches = std::memcmp(&expected, &frame.color[i], sizeof expected) == 0;
        if (matches && mode == ShadingMode::Phong && v != (1u << lights) - 1 &&
            frame.color[i] != shade(context, triangle, hits[i]))
          ++darkened;
        if (!settings.shadows) break;
      }
      mismatches += !matches;
    }
    EXPECT_EQ(mismatches, 0u) << to_string(mode);
  }
  EXPECT_GT(hit_count, size_t(settings.width * settings.height) / 5);  // the scene fills the view
  return darkened;
}

// raycast:embree shades in batches (common/shading/shade_batch.h): every mode on a sphere of every
// kind of surface, and on the benchmarks' full-screen plane (bench/common/frame_benches.h), whose
// two triangles put one triangle in every lane of most batches.
TEST(RaycastEmbree, EveryShadingModeOnEverySurfaceGivesShadesBits) {
  expect_embree_colours_are_shades(rvr::test::every_surface_scene(), small_settings(83, 61));
  Scene plane = load_scene("gen:plane?tris=2&jitter=0");
  for (glm::vec3& p : plane.mesh.positions) p *= 4.0f;
  plane.camera.eye = {0, 0, 2};
  plane.camera.target = {0, 0, 0};
  plane.camera.up = {0, 1, 0};
  plane.camera.fov_y_degrees = 90.0f;
  plane.camera.near = 0.1f;
  plane.camera.far = 10.0f;
  expect_embree_colours_are_shades(plane, small_settings(83, 61));
}

// With shadows (light visibility from the shadow rays): the floor under the occluder, lit by
// a point light and the sun above, in every mode, its colours shade()'s with some visibility,
// and some of them darkened by a shadow.
TEST(RaycastEmbree, EveryShadingModeWithShadowsGivesShadesBits) {
  Scene scene = occluder_scene();
  Light sun;
  sun.direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.05f));
  scene.lights.push_back(sun);
  scene.materials.at(0).ks = glm::vec3(0.3f);
  RenderSettings settings = small_settings(83, 61);
  settings.shadows = true;
  EXPECT_GT(expect_embree_colours_are_shades(scene, settings), size_t(83 * 61) / 50);
}

// The device's error callback turns an Embree error into an exception with Embree's words.
TEST(RaycastEmbree, DeviceErrorsBecomeExceptions) {
  const Scene scene = load_scene("gen:soup?tris=10");
  const std::vector<uint32_t> all = kept_triangles(scene.mesh, scene.camera.eye, false);
  EmbreeScene accel(scene.mesh, all, RTC_BUILD_QUALITY_MEDIUM, 1, nullptr);
  EXPECT_NO_THROW(accel.throw_if_error("checking a fresh scene"));
  rtcSetSceneBuildQuality(accel.handle(), RTCBuildQuality(99));  // Embree refuses the value
  try {
    accel.throw_if_error("setting quality 99");
    ADD_FAILURE() << "no exception";
  } catch (const EmbreeError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("invalid"), std::string::npos) << message;
    EXPECT_NE(message.find("setting quality 99"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(accel.throw_if_error("after the error was reported"));  // reported once
}

TEST(RaycastSupersampling, SixteenSamplesPerPixelAgreeAndResolve) {
  const Scene scene = load_scene("gen:terrain?tris=3000");
  const RenderSettings settings = small_settings(32, 24, 16);
  const Camera camera = make_camera(scene, settings);
  const Frame brute = render("raycast:brute", scene, settings);
  const Frame embree = render("raycast:embree", scene, settings);
  ASSERT_EQ(embree.sample_count(), size_t(32 * 24 * 16));
  EXPECT_EQ(compare_frames(brute, embree, scene, camera).unexplained, 0u);
  EXPECT_EQ(embree.resolve().size(), size_t(32 * 24));
}

TEST(RaycastOptions, UnknownKeysAndValuesAreRefusedByName) {
  const Scene scene = load_scene("gen:soup?tris=10");
  for (const char* name : kRenderers) {
    RenderSettings s = small_settings(8, 8);
    s.options["bogus"] = "1";
    try {
      render(name, scene, s);
      ADD_FAILURE() << name << " accepted an unknown option";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos) << e.what();
    }
  }
  RenderSettings s = small_settings(8, 8);
  s.options["quality"] = "ultra";
  EXPECT_THROW(render("raycast:embree", scene, s), InputError);
  s.options = {{"mode", "packet32"}};
  EXPECT_THROW(render("raycast:embree", scene, s), InputError);
  s.options = {{"density", "-1"}};
  EXPECT_THROW(render("raycast:grid", scene, s), InputError);
  s.options = {};
  s.wireframe = LineAlgorithm::Bresenham;
  EXPECT_THROW(render("raycast:brute", scene, s), InputError);
}

// triangles_culled counts the back faces and nothing else (common/render/stats.h), in every ray
// caster alike.
TEST(RaycastCulling, NoBackFacingTriangleIsSeen) {
  const Scene scene = load_scene("gen:soup?tris=400&seed=11");
  RenderSettings s = small_settings(80, 60);
  s.cull_backfaces = true;
  const Camera camera = make_camera(scene, s);
  uint64_t back_faces = 0;
  for (size_t id = 0; id < scene.mesh.triangle_count(); ++id) {
    const Triangle t = scene.mesh.triangle(id);
    back_faces += is_back_facing(t.p[0], t.p[1], t.p[2], camera.eye());
  }
  ASSERT_GT(back_faces, 0u);
  ASSERT_LT(back_faces, scene.mesh.triangle_count());
  for (const char* name : kRenderers) {
    SCOPED_TRACE(name);
    Stats stats;
    const Frame f = render(name, scene, s, &stats);
    EXPECT_EQ(stats.count(counter::kTrianglesIn), scene.mesh.triangle_count());
    EXPECT_EQ(stats.count(counter::kTrianglesCulled), back_faces);
    for (uint32_t id : f.triangle) {
      if (id == kNoTriangle) continue;
      const Triangle t = scene.mesh.triangle(id);
      ASSERT_FALSE(is_back_facing(t.p[0], t.p[1], t.p[2], camera.eye())) << "triangle " << id;
    }
  }
}

}  // namespace
}  // namespace rvr::raycast
