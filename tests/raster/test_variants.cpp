// SPDX-License-Identifier: Apache-2.0
// The four raster variants against each other and against the contracts: bit-identical
// images on every built-in scene and seeded random views, watertightness, overdraw,
// determinism across thread counts, streaming, and the settings they refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene_loader.h"
#include "common/scene/triangle_stream.h"
#include "common/util/error.h"
#include "raster/pipeline.h"
#include "raster_test_util.h"
#include "tests/common/every_surface_scene.h"
#include "tests/common/framebuffer_estimate.h"

namespace rvr::raster {
namespace {

using test::frames_identical;
using test::kVariants;

// Every generator, small enough that raster:full (triangles x screen samples) stays quick.
const char* const kScenes[] = {"gen:sphere?tris=3000", "gen:soup?tris=400&seed=3",
                               "gen:terrain?tris=3000&seed=2", "gen:stack?layers=5",
                               "gen:plane?tris=3000"};

RenderSettings small(int spp = 1, ShadingMode shading = ShadingMode::Phong) {
  RenderSettings s;
  s.width = 61;  // odd, and not a multiple of any tile or block size
  s.height = 45;
  s.spp = spp;
  s.shading = shading;
  s.threads = 2;
  return s;
}

TEST(RasterVariants, BitIdenticalOnEveryBuiltInScene) {
  for (const char* uri : kScenes) {
    const Scene scene = load_scene(uri);
    for (int spp : {1, 4, 16}) {
      const RenderSettings settings = small(spp);
      const Frame reference = test::render("bbox", scene, settings);
      for (const char* v : kVariants)
        EXPECT_TRUE(frames_identical(reference, test::render(v, scene, settings)))
            << uri << " spp " << spp << ": raster:" << v << " vs raster:bbox";
    }
  }
}

// Seeded random cameras, near planes and fields of view, some inside the geometry, so that
// near-plane clipping, guard-band clipping and huge projected triangles all occur.
TEST(RasterVariants, BitIdenticalOnSeededRandomViews) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), fov(20.0f, 120.0f), near(0.01f, 0.6f);
  uint64_t clipped = 0;
  for (const char* uri : kScenes) {
    Scene scene = load_scene(uri);
    for (int view = 0; view < 4; ++view) {
      scene.camera.eye = 2.5f * glm::vec3(unit(rng), unit(rng), unit(rng));
      scene.camera.target = 0.3f * glm::vec3(unit(rng), unit(rng), unit(rng));
      scene.camera.fov_y_degrees = fov(rng);
      scene.camera.near = near(rng);
      scene.camera.far = 50.0f;
      RenderSettings settings =
          small(view % 2 ? 4 : 1, view == 3 ? ShadingMode::Barycentric : ShadingMode::Phong);
      settings.cull_backfaces = view == 2;
      Stats stats;
      const Frame reference = test::render("bbox", scene, settings, &stats);
      clipped += stats.count(counter::kTrianglesClipped);
      for (const char* v : kVariants)
        EXPECT_TRUE(frames_identical(reference, test::render(v, scene, settings)))
            << uri << " view " << view << ": raster:" << v << " vs raster:bbox";
    }
  }
  EXPECT_GT(clipped, 0u) << "the random views never exercised the clipper";
}

// raster:tiled shades in batches (common/shading/shade_batch.h), the teaching variants with shade()
// itself: every shading mode on every kind of surface, forward and deferred, gives the same
// bits.
TEST(RasterVariants, EveryShadingModeOnEverySurfaceGivesShadesBits) {
  const Scene scene = rvr::test::every_surface_scene();
  for (ShadingMode mode :
       {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Normal,
        ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric})
    for (bool deferred : {false, true}) {
      RenderSettings settings = small(1, mode);
      const Frame reference = test::render("bbox", scene, settings);
      settings.deferred = deferred;
      EXPECT_TRUE(frames_identical(reference, test::render("tiled", scene, settings)))
          << to_string(mode) << (deferred ? ", deferred" : ", forward");
    }
}

// The benchmarks' full-screen plane (bench/common/frame_benches.h) cut into 32 large triangles of
// every kind of surface: most of raster:tiled's batches hold one triangle in all their lanes,
// its samples in runs along the rows. Every mode gives raster:bbox's bits, with the depth test
// and without it (where the ids and depths are stored beside the z-buffer, and the sphere's
// hidden fragments are drawn over in submission order).
TEST(RasterVariants, EveryShadingModeOnLargeTrianglesGivesShadesBits) {
  Scene plane = rvr::test::every_surface_scene("gen:plane?tris=32&jitter=0");
  for (glm::vec3& p : plane.mesh.positions) p *= 4.0f;
  plane.camera.eye = {0, 0, 2};
  plane.camera.target = {0, 0, 0};
  plane.camera.up = {0, 1, 0};
  plane.camera.fov_y_degrees = 90.0f;
  const Scene sphere = rvr::test::every_surface_scene();
  for (const Scene* scene : {static_cast<const Scene*>(&plane), &sphere})
    for (ShadingMode mode :
         {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Normal,
          ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric})
      for (const char* depth_test : {"on", "off"}) {
        RenderSettings settings = small(1, mode);
        settings.width = 96;  // whole tiles' rows: long runs of adjacent samples
        settings.options["depth_test"] = depth_test;
        const Frame reference = test::render("bbox", *scene, settings);
        EXPECT_TRUE(frames_identical(reference, test::render("tiled", *scene, settings)))
            << scene->source << ", " << to_string(mode) << ", depth test " << depth_test;
      }
}

// The full-screen plane, a copy of it at the same depth, and a tilted copy that crosses it:
// raster:tiled's runs of adjacent samples (its trivially accepted blocks,
// FragmentWriter::fragment_run) keep the depth rule's ties as one sample at a time does (the
// first copy drawn keeps every sample from the second), pass part of a run where the tilted
// plane crosses, and count as raster:bbox counts.
TEST(RasterTiled, RunsOfCoveredSamplesKeepTiesAndCountAsOneByOne) {
  Scene scene = load_scene("gen:plane?tris=2&jitter=0");
  for (glm::vec3& p : scene.mesh.positions) p *= 4.0f;
  TriangleMesh& mesh = scene.mesh;
  const uint32_t plane = uint32_t(mesh.triangle_count()), vertices = uint32_t(mesh.vertex_count());
  for (uint32_t i = 0; i < plane; ++i) {  // the coplanar copy: the same vertices
    mesh.indices.push_back(mesh.indices[i]);
    mesh.materials.push_back(mesh.materials[i]);
  }
  for (uint32_t v = 0; v < vertices; ++v) {  // the tilted one: nearer the eye where x > 0.3
    const glm::vec3 p = mesh.positions[v];
    mesh.positions.push_back({p.x, p.y, p.z + 0.25f * (p.x - 0.3f)});
    mesh.normals.push_back(mesh.normals[v]);
    if (!mesh.uvs.empty()) mesh.uvs.push_back(mesh.uvs[v]);
  }
  for (uint32_t i = 0; i < plane; ++i) {
    mesh.indices.push_back(mesh.indices[i] + vertices);
    mesh.materials.push_back(mesh.materials[i]);
  }
  scene.camera.eye = {0, 0, 2};
  scene.camera.target = {0, 0, 0};
  scene.camera.up = {0, 1, 0};
  scene.camera.fov_y_degrees = 90.0f;
  RenderSettings settings = small(1, ShadingMode::TriangleId);
  settings.width = 128;  // two tiles' rows
  Stats bbox_stats, tiled_stats;
  const Frame reference = test::render("bbox", scene, settings, &bbox_stats);
  const Frame tiled = test::render("tiled", scene, settings, &tiled_stats);
  EXPECT_TRUE(frames_identical(reference, tiled));
  size_t first = 0, coplanar = 0, tilted = 0;
  for (uint32_t id : tiled.triangle) {
    first += id < plane;
    coplanar += id >= plane && id < 2 * plane;
    tilted += id >= 2 * plane;
  }
  EXPECT_EQ(coplanar, 0u) << "samples the coplanar copy drawn second took";
  EXPECT_GT(first, tiled.triangle.size() / 4) << "the tilted plane should cross the view";
  EXPECT_GT(tilted, tiled.triangle.size() / 4);
  for (std::string_view counter : {counter::kSamplesCovered, counter::kDepthTestsPassed,
                                   counter::kDepthTestsFailed, counter::kShadedSamples})
    EXPECT_EQ(tiled_stats.count(counter), bbox_stats.count(counter)) << counter;
}

// raster:tiled fills a triangle's part of a tile by spans up to the option's size (a row in
// one vector where it is at most 8 pixels wide) and by the block descent above it: every
// limit gives raster:bbox's bits, on the built-in scenes and on
// views close enough that triangles cover whole tiles (the descent's accepted blocks).
TEST(RasterTiled, EverySpanLimitGivesTheSameBits) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (const char* uri : kScenes) {
    Scene scene = load_scene(uri);
    for (int view = 0; view < 3; ++view) {
      if (view > 0) {  // closer than the generator's camera
        scene.camera.eye = 0.9f * glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1.5f);
        scene.camera.target = glm::vec3(0.0f);
        scene.camera.near = 0.05f;
      }
      RenderSettings settings = small(view == 2 ? 4 : 1);
      settings.width = 190;
      settings.height = 131;
      const Frame reference = test::render("bbox", scene, settings);
      for (const char* limit : {"0", "5", "32", "64"}) {
        settings.options["spans"] = limit;
        EXPECT_TRUE(frames_identical(reference, test::render("tiled", scene, settings)))
            << uri << " view " << view << ": raster:tiled spans=" << limit << " vs raster:bbox";
      }
    }
  }
}

TEST(RasterVariants, DeferredGivesTheForwardImage) {
  const Scene scene = load_scene("gen:terrain?tris=5000&seed=4");
  RenderSettings settings = small(4);
  for (const char* v : {"bbox", "tiled"}) {
    const Frame forward = test::render(v, scene, settings);
    settings.deferred = true;
    Stats stats;
    const Frame deferred = test::render(v, scene, settings, &stats);
    settings.deferred = false;
    EXPECT_TRUE(frames_identical(forward, deferred)) << v;
    // deferred shades each covered sample once
    uint64_t covered = 0;
    for (uint32_t id : deferred.triangle) covered += id != kNoTriangle;
    EXPECT_EQ(stats.count(counter::kShadedSamples), covered) << v;
  }
}

// Every buffer beside the frame counts, in each variant's estimate: the cost, the visibility
// buffer, the wireframe's mask, whichever of them the settings ask for.
TEST(RasterVariants, FramebufferEstimateIsNotBelowWhatTheRenderBooks) {
  const Scene scene = load_scene("gen:sphere?tris=500");
  for (const char* v : kVariants)
    for (const bool deferred : {false, true})
      for (const bool collect_cost : {false, true})
        for (const LineAlgorithm lines : {LineAlgorithm::None, LineAlgorithm::Dda}) {
          SCOPED_TRACE(std::string(v) + (deferred ? " deferred" : "") +
                       (collect_cost ? " with cost" : "") +
                       (lines != LineAlgorithm::None ? " wireframe" : ""));
          RenderSettings settings = small(4);
          settings.deferred = deferred;
          settings.collect_cost = collect_cost;
          settings.wireframe = lines;
          rvr::testing::expect_framebuffers_estimated(*test::make(v), scene, settings);
        }
}

TEST(RasterTiled, OneAndTwoThreadsGiveTheSameBits) {
  const Scene scene = load_scene("gen:sphere?tris=40000");
  RenderSettings settings;
  settings.width = 333;
  settings.height = 250;
  settings.spp = 4;
  settings.threads = 1;
  const Frame one = test::render("tiled", scene, settings);
  settings.threads = 2;
  EXPECT_TRUE(frames_identical(one, test::render("tiled", scene, settings)));
  EXPECT_TRUE(frames_identical(one, test::render("tiled", scene, settings))) << "run to run";
  settings.threads = 1;
  EXPECT_TRUE(frames_identical(one, test::render("scanline", scene, settings)));
}

// Most triangles of a 200k-triangle sphere in 64x48 pixels are smaller than a pixel: those
// whose samples they miss stay out of the bins (raster/tiled/bins.h), and the image is the
// same as raster:bbox's. A cost view of the edge tests keeps them binned (it books the
// rasterizer's own tests), so it evaluates more edges for the same image.
TEST(RasterTiled, SmallTrianglesThatCoverNoSampleStayOutOfTheBins) {
  const Scene scene = load_scene("gen:sphere?tris=200000");
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.threads = 2;
  Stats culled, binned;
  const Frame tiled = test::render("tiled", scene, settings, &culled);
  EXPECT_TRUE(frames_identical(test::render("bbox", scene, settings), tiled));
  settings.collect_cost = true;
  settings.cost_measure = CostMeasure::Edges;
  EXPECT_TRUE(frames_identical(tiled, test::render("tiled", scene, settings, &binned)));
  EXPECT_LT(culled.count(counter::kEdgeFunctionEvaluations),
            binned.count(counter::kEdgeFunctionEvaluations) * 3 / 4);
}

// ---- watertightness and overdraw (depth test off: every fragment counts) ------------------

RenderSettings counting(int spp, int w = 97, int h = 71) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.spp = spp;
  s.collect_cost = true;
  s.shading = ShadingMode::TriangleId;
  s.options["depth_test"] = "off";
  return s;
}

TEST(RasterWatertight, PlaneCoversEverySampleExactlyOnce) {
  // thousands of jittered triangles: every slope, vertices off the sample grid
  const Scene scene = load_scene("gen:plane?tris=6000");
  for (int spp : {1, 16}) {
    for (const char* v : kVariants) {
      if (std::string(v) == "full" && spp == 16) continue;  // same code, 16x slower
      const Frame f = test::render(v, scene, counting(spp));
      size_t wrong = 0;
      for (uint32_t c : f.cost) wrong += c != 1;
      EXPECT_EQ(wrong, 0u) << "raster:" << v << " spp " << spp << ": samples not covered once";
    }
  }
}

TEST(RasterWatertight, ClosedSphereCoversEverySampleZeroOrTwice) {
  // a closed convex mesh: front and back faces each cover a sample inside its outline once
  const Scene scene = load_scene("gen:sphere?tris=8000");
  for (const char* v : kVariants) {
    const Frame f = test::render(v, scene, counting(4));
    size_t twice = 0, wrong = 0;
    for (uint32_t c : f.cost) {
      twice += c == 2;
      wrong += c != 0 && c != 2;
    }
    EXPECT_EQ(wrong, 0u) << "raster:" << v;
    EXPECT_GT(twice, f.cost.size() / 4) << "raster:" << v << ": the sphere should fill the view";
  }
}

TEST(RasterOverdraw, StackOfNLayersIsNPerSample) {
  for (int layers : {1, 3, 8}) {
    const Scene scene = load_scene("gen:stack?layers=" + std::to_string(layers));
    for (const char* v : {"bbox", "scanline", "tiled"}) {
      RenderSettings s = counting(4);
      s.options.clear();  // depth test on: drawn back to front, every layer passes
      Stats stats;
      const Frame f = test::render(v, scene, s, &stats);
      size_t wrong = 0;
      for (uint32_t c : f.cost) wrong += c != uint32_t(layers);
      EXPECT_EQ(wrong, 0u) << "raster:" << v << " layers " << layers;
      EXPECT_EQ(stats.count(counter::kDepthTestsPassed), f.cost.size() * layers) << v;
      EXPECT_EQ(stats.count(counter::kShadedSamples), f.cost.size() * layers) << v;
    }
  }
}

TEST(RasterCounters, TrianglesInAndCulled) {
  const Scene scene = load_scene("gen:sphere?tris=3000");
  RenderSettings s = small();
  s.cull_backfaces = true;
  for (const char* v : kVariants) {
    Stats stats;
    test::render(v, scene, s, &stats);
    EXPECT_EQ(stats.count(counter::kTrianglesIn), scene.mesh.triangle_count()) << v;
    // about half of a sphere faces away
    EXPECT_GT(stats.count(counter::kTrianglesCulled), scene.mesh.triangle_count() / 3) << v;
    EXPECT_GT(stats.count(counter::kSamplesCovered), 0u) << v;
  }
}

// ---- streaming ---------------------------------------------------------------------------

TEST(RasterStreaming, SameImageAsInMemory) {
  for (const char* uri : {"gen:sphere?tris=150000", "gen:terrain?tris=20000&seed=5"}) {
    const Scene scene = load_scene(uri);
    RenderSettings s = small(4);
    s.width = 160;
    s.height = 120;
    for (const char* v : {"scanline", "tiled"}) {
      const Frame in_memory = test::render(v, scene, s);
      StreamedScene streamed = open_scene_stream(uri);
      Stats stats;
      const Frame from_stream =
          test::make(v)->render_stream(streamed.environment, *streamed.triangles, s, stats);
      EXPECT_TRUE(frames_identical(in_memory, from_stream)) << uri << " raster:" << v;
    }
  }
}

TEST(RasterStreaming, ObjStreamGivesTheSameTriangles) {
  const std::string bunny = "/usr/share/glmark2/models/bunny.obj";
  // scripts/setup.sh installs it: a missing bunny is a broken installation, not a skip
  ASSERT_TRUE(std::ifstream(bunny).good()) << bunny << " missing: run scripts/setup.sh";
  const Scene scene = load_scene(bunny);
  RenderSettings s = small(1, ShadingMode::TriangleId);
  s.width = 200;
  s.height = 150;
  const Frame in_memory = test::render("tiled", scene, s);
  StreamedScene streamed = open_scene_stream(bunny);
  Stats stats;
  const Frame from_stream =
      test::make("tiled")->render_stream(streamed.environment, *streamed.triangles, s, stats);
  // ids and depths: the stream keeps positions only, so shading normals may differ
  EXPECT_EQ(in_memory.triangle, from_stream.triangle);
  EXPECT_EQ(in_memory.depth, from_stream.depth);
}

// A stream that gives `chunks` chunks of a mesh's triangles and then fails, as a file cut
// short would; with chunks = 0 and an empty mesh, a stream of no triangles.
class StreamThatFails final : public TriangleStream {
 public:
  StreamThatFails(const TriangleMesh& mesh, int chunks, bool fail)
      : mesh_(mesh), chunks_(chunks), fail_(fail) {}
  void for_each_chunk(size_t max_chunk, const ChunkConsumer& consume) override {
    std::vector<Triangle> triangles;
    std::vector<uint32_t> ids;
    size_t next = 0;
    for (int c = 0; c < chunks_ && next < mesh_.triangle_count(); ++c) {
      triangles.clear();
      ids.clear();
      for (; triangles.size() < max_chunk && next < mesh_.triangle_count(); ++next) {
        triangles.push_back(mesh_.triangle(next));
        ids.push_back(uint32_t(next));
      }
      consume(triangles, ids);
    }
    if (fail_) throw_input_error("stream.obj", 7, "cut short");
  }

 private:
  const TriangleMesh& mesh_;
  int chunks_;
  bool fail_;
};

// raster:tiled clears the frame in tasks beside the front end: a stream that fails before,
// between or after batches passes its error on, at every thread count (and the clear's
// tasks are waited for, or the task group's destructor would end the process).
TEST(RasterStreaming, AStreamThatFailsMidFramePassesItsErrorOn) {
  const Scene scene = load_scene("gen:sphere?tris=150000");  // more than two stream batches
  Scene environment = scene;  // what a stream comes with: all but the mesh
  environment.streamed_bounds = scene.bounds();
  environment.mesh = TriangleMesh{};
  for (int threads : {1, 2})
    for (int chunks : {0, 1, 2, 3}) {
      RenderSettings s = small();
      s.threads = threads;
      StreamThatFails stream(scene.mesh, chunks, true);
      Stats stats;
      try {
        test::make("tiled")->render_stream(environment, stream, s, stats);
        ADD_FAILURE() << "no error after " << chunks << " chunks, " << threads << " threads";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cut short"), std::string::npos) << e.what();
      }
    }
}

// A stream of no triangles still gives a whole frame of background, also with the wireframe
// overlay and the cost channel on, over a frame that held an image before.
TEST(RasterStreaming, NoTrianglesGiveTheBackgroundEverywhere) {
  Scene scene = load_scene("gen:sphere?tris=2000");
  scene.streamed_bounds = scene.bounds();
  scene.mesh = TriangleMesh{};
  scene.background = glm::vec3(0.25f, 0.5f, 0.75f);
  const TriangleMesh empty;
  for (int threads : {1, 2}) {
    RenderSettings s = small(4);
    s.threads = threads;
    s.collect_cost = true;
    s.wireframe = LineAlgorithm::Bresenham;
    StreamThatFails stream(empty, 0, false);
    Stats stats;
    const Frame frame = test::make("tiled")->render_stream(scene, stream, s, stats);
    ASSERT_EQ(frame.sample_count(), size_t(s.width) * s.height * 4);
    for (size_t i = 0; i < frame.sample_count(); ++i) {
      ASSERT_EQ(frame.color[i], scene.background) << i;
      ASSERT_TRUE(std::isinf(frame.depth[i])) << i;
      ASSERT_EQ(frame.triangle[i], kNoTriangle) << i;
      ASSERT_EQ(frame.cost[i], 0u) << i;
    }
  }
}

TEST(RasterStreaming, DeferredIsRefused) {
  StreamedScene streamed = open_scene_stream("gen:sphere?tris=1000");
  RenderSettings s = small();
  s.deferred = true;
  Stats stats;
  try {
    test::make("tiled")->render_stream(streamed.environment, *streamed.triangles, s, stats);
    FAIL() << "deferred streaming should be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("streaming"), std::string::npos) << e.what();
  }
}

// ---- settings a rasterizer refuses ------------------------------------------------------

TEST(RasterSettings, ShadowsNeedRayCasting) {
  const Scene scene = load_scene("gen:sphere?tris=100");
  RenderSettings s = small();
  s.shadows = true;
  for (const char* v : kVariants) {
    try {
      test::render(v, scene, s);
      FAIL() << v;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ray casting"), std::string::npos) << e.what();
    }
  }
}

TEST(RasterSettings, UnknownOptionNamesTheKeyAndTheValidOnes) {
  const Scene scene = load_scene("gen:sphere?tris=100");
  RenderSettings s = small();
  s.options["tile_size"] = "32";
  try {
    test::render("tiled", scene, s);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("tile_size"), std::string::npos) << m;
    EXPECT_NE(m.find("depth_test"), std::string::npos) << m;
  }
  s.options = {{"depth_test", "maybe"}};
  EXPECT_THROW(test::render("bbox", scene, s), InputError);
  for (const char* bad : {"65", "-1", "8px", ""}) {
    s.options = {{"spans", bad}};
    EXPECT_THROW(test::render("tiled", scene, s), InputError) << "spans=" << bad;
  }
  s.options = {{"spans", "16"}};  // raster:tiled's alone
  EXPECT_NO_THROW(test::render("tiled", scene, s));
  EXPECT_THROW(test::render("bbox", scene, s), InputError);
}

TEST(RasterWireframe, EdgesAreDrawnOverTheImage) {
  const Scene scene = load_scene("gen:sphere?tris=500");
  RenderSettings s = small();
  s.width = 128;
  s.height = 96;
  const Frame plain = test::render("tiled", scene, s);
  for (LineAlgorithm a : {LineAlgorithm::Naive, LineAlgorithm::Dda, LineAlgorithm::Bresenham}) {
    s.wireframe = a;
    const Frame wire = test::render("tiled", scene, s);
    EXPECT_EQ(plain.triangle, wire.triangle) << "lines change colour only";
    size_t painted = 0;
    for (size_t i = 0; i < wire.sample_count(); ++i) painted += wire.color[i] != plain.color[i];
    EXPECT_GT(painted, wire.sample_count() / 20) << int(a);
    EXPECT_TRUE(frames_identical(wire, test::render("bbox", scene, s))) << int(a);
  }
}

}  // namespace
}  // namespace rvr::raster

namespace rvr::raster {
namespace {

// The ledger shows the framebuffers growing with spp (the frame's depth channel is the
// z-buffer, so there is no second buffer), and raster:tiled's bins staying bounded.
TEST(RasterMemory, FramebuffersGrowWithSppBinsStayBounded) {
  const Scene scene = load_scene("gen:sphere?tris=20000");
  int64_t framebuffers[3];
  int i = 0;
  for (int spp : {1, 4, 16}) {
    RenderSettings s = small(spp);
    Stats stats;
    test::render("tiled", scene, s, &stats);
    framebuffers[i++] = stats.memory.peak(MemoryCategory::Framebuffers);
    EXPECT_GT(stats.memory.peak(MemoryCategory::Bins), 0);
    EXPECT_EQ(stats.memory.current(MemoryCategory::Bins), 0) << "bins released at the end";
  }
  EXPECT_EQ(framebuffers[1], 4 * framebuffers[0]);
  EXPECT_EQ(framebuffers[2], 16 * framebuffers[0]);
  // a stream of a much larger mesh: bins and scratch bounded by one batch
  StreamedScene streamed = open_scene_stream("gen:sphere?tris=400000");
  RenderSettings s = small();
  Stats stats;
  test::make("tiled")->render_stream(streamed.environment, *streamed.triangles, s, stats);
  EXPECT_LT(stats.memory.peak(MemoryCategory::Bins),
            int64_t(kStreamBatchTriangles * 2 * sizeof(SetupTriangle)));
}

}  // namespace
}  // namespace rvr::raster
