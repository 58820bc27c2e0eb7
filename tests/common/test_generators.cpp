// SPDX-License-Identifier: Apache-2.0
// Procedural scenes: counts, determinism, bounds, topology, streaming, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "common/scene/generators.h"
#include "common/scene/scene_loader.h"
#include "tests/common/expect_error.h"

namespace rvr {
namespace {

using testing::expect_input_error;

TEST(Generators, TriangleCountsAreAsRequested) {
  for (uint64_t n : {8ull, 100ull, 1000ull, 12345ull, 1000000ull}) {
    const auto sphere = make_generator("gen:sphere?tris=" + std::to_string(n));
    EXPECT_GE(sphere->triangle_count(), n);
    EXPECT_LE(double(sphere->triangle_count()), double(n) * 1.05 + 64) << n;
  }
  EXPECT_EQ(make_generator("gen:soup?tris=777")->triangle_count(), 777u);
  EXPECT_EQ(make_generator("gen:stack?layers=5")->triangle_count(), 10u);
  EXPECT_EQ(make_generator("gen:plane?tris=20000")->triangle_count(), 20000u);
  EXPECT_EQ(make_generator("gen:terrain?tris=5000")->triangle_count(), 5000u);
  EXPECT_GE(make_generator("gen:terrain?tris=5001")->triangle_count(), 5001u);
}

TEST(Generators, SameSeedSameSceneOtherSeedOtherScene) {
  const Scene a = load_scene("gen:soup?tris=500&seed=7");
  const Scene b = load_scene("gen:soup?tris=500&seed=7");
  const Scene c = load_scene("gen:soup?tris=500&seed=8");
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_NE(a.mesh.positions, c.mesh.positions);
  EXPECT_EQ(load_scene("gen:terrain?tris=200&seed=3").mesh.positions,
            load_scene("gen:terrain?tris=200&seed=3").mesh.positions);
  EXPECT_NE(load_scene("gen:plane?tris=200&seed=3").mesh.positions,
            load_scene("gen:plane?tris=200&seed=4").mesh.positions);
}

TEST(Generators, BoundsAreAsDocumented) {
  const Bounds sphere = load_scene("gen:sphere?tris=5000").bounds();
  EXPECT_NEAR(sphere.lo.y, -1.0f, 1e-6f);
  EXPECT_NEAR(sphere.hi.y, 1.0f, 1e-6f);
  EXPECT_GE(sphere.lo.x, -1.0f - 1e-6f);
  const Bounds soup = load_scene("gen:soup?tris=5000&size=0.2").bounds();
  EXPECT_GE(soup.lo.x, -1.1f);
  EXPECT_LE(soup.hi.z, 1.1f);
  const Bounds plane = load_scene("gen:plane?tris=100").bounds();
  EXPECT_EQ(plane.lo, glm::vec3(-1.5f, -1.5f, 0.0f));
  EXPECT_EQ(plane.hi, glm::vec3(1.5f, 1.5f, 0.0f));
}

TEST(Generators, ClosedMeshesShareEveryEdgeTwiceWithOppositeDirections) {
  // A closed, consistently wound mesh: each directed edge appears once, and its reverse once.
  for (const char* uri : {"gen:sphere?tris=2000", "gen:sphere?tris=50"}) {
    const Scene s = load_scene(uri);
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (const glm::uvec3& t : s.mesh.indices)
      for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
      EXPECT_EQ(count, 1) << uri;
      EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << uri;
    }
  }
}

TEST(Generators, WindingMatchesTheNormals) {
  // Counter-clockwise seen from the side the normals point to.
  for (const char* uri :
       {"gen:sphere?tris=3000", "gen:terrain?tris=3000", "gen:plane?tris=3000",
        "gen:stack?layers=3", "gen:stack?layers=3&tris=200", "gen:soup?tris=300"}) {
    const Scene s = load_scene(uri);
    for (size_t t = 0; t < s.mesh.triangle_count(); ++t) {
      const Triangle tri = s.mesh.triangle(t);
      const glm::vec3 face = glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]);
      EXPECT_GT(glm::dot(face, tri.n[0] + tri.n[1] + tri.n[2]), 0.0f) << uri << " triangle " << t;
    }
  }
}

TEST(Generators, StackKeepsItsTriangleCountAsItsLayersGrow) {
  // The depth sweep: the same triangles, spread over 1 to 64 layers. Each layer is tiled
  // exactly by its grid: every triangle lies in its layer's plane, inside its square, facing
  // the camera, and the areas add up to the square's (a gap or an overlap would not).
  for (uint64_t layers : {1ull, 2ull, 7ull, 64ull}) {
    const std::string uri = "gen:stack?layers=" + std::to_string(layers) + "&tris=4096";
    const Scene s = load_scene(uri);
    EXPECT_GE(s.mesh.triangle_count(), 4096u) << uri;
    EXPECT_LE(double(s.mesh.triangle_count()), 4096 * 1.25 + 2.0 * double(layers)) << uri;
    std::map<float, double> area_by_depth;
    std::map<float, float> half_by_depth;
    for (size_t t = 0; t < s.mesh.triangle_count(); ++t) {
      const Triangle tri = s.mesh.triangle(t);
      const float z = tri.p[0].z;
      ASSERT_EQ(tri.p[1].z, z) << uri;
      ASSERT_EQ(tri.p[2].z, z) << uri;
      const glm::vec3 face = glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]);
      ASSERT_GT(face.z, 0.0f) << uri << " triangle " << t;
      area_by_depth[z] += 0.5 * double(face.z);
      for (const glm::vec3& p : tri.p)
        half_by_depth[z] = std::max({half_by_depth[z], std::abs(p.x), std::abs(p.y)});
    }
    ASSERT_EQ(area_by_depth.size(), layers) << uri;
    for (const auto& [z, area] : area_by_depth) {
      const double side = 2.0 * double(half_by_depth[z]);
      EXPECT_NEAR(area, side * side, side * side * 1e-4) << uri << " layer at z " << z;
    }
  }
  EXPECT_EQ(make_generator("gen:stack?layers=5")->triangle_count(), 10u);  // 2 per layer
}

TEST(Generators, DefaultCameraSeesTheWholeStackAndPlane) {
  for (const char* uri : {"gen:stack?layers=4", "gen:plane?tris=500"}) {
    const Scene s = load_scene(uri);
    CameraParams p = s.camera;
    p.width = 1920;  // 16:9
    p.height = 1080;
    const Camera camera(p);
    // Every image corner's ray hits z-planes inside the quads' extent.
    for (glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1920, 1080)}) {
      const Ray ray = camera.ray_through(corner);
      const Bounds b = s.bounds();
      for (float z : {b.lo.z, b.hi.z}) {
        const float t = (z - ray.origin.z) / ray.direction.z;
        const glm::vec3 hit = ray.origin + t * ray.direction;
        EXPECT_GT(t, p.near) << uri;
        EXPECT_LT(t, p.far) << uri;
        EXPECT_LT(std::abs(hit.x), b.hi.x) << uri;
        EXPECT_LT(std::abs(hit.y), b.hi.y) << uri;
      }
    }
  }
}

TEST(Generators, StreamGivesTheMeshTriangleByTriangle) {
  for (const char* uri : {"gen:sphere?tris=1000", "gen:soup?tris=333", "gen:stack?layers=3"}) {
    const Scene scene = load_scene(uri);
    StreamedScene streamed = open_scene_stream(uri);
    EXPECT_EQ(streamed.triangles->size_hint(), scene.mesh.triangle_count());
    uint64_t seen = 0;
    streamed.triangles->for_each_chunk(
        100, [&](std::span<const Triangle> tris, std::span<const uint32_t> ids) {
          for (size_t k = 0; k < tris.size(); ++k, ++seen) {
            ASSERT_EQ(ids[k], seen);
            const Triangle expected = scene.mesh.triangle(seen);
            for (int c = 0; c < 3; ++c) {
              EXPECT_EQ(tris[k].p[c], expected.p[c]);
              EXPECT_EQ(tris[k].n[c], expected.n[c]);
            }
            EXPECT_EQ(tris[k].material, expected.material);
          }
        });
    EXPECT_EQ(seen, scene.mesh.triangle_count()) << uri;
    EXPECT_EQ(streamed.environment.camera.eye, scene.camera.eye);
    // The depth view and anything else that needs the bounds sees the same box.
    EXPECT_EQ(streamed.environment.bounds().lo, scene.bounds().lo) << uri;
    EXPECT_EQ(streamed.environment.bounds().hi, scene.bounds().hi) << uri;
  }
}

TEST(Generators, TenMillionTrianglesFitInMemory) {
  const Scene s = load_scene("gen:sphere?tris=10000000");
  EXPECT_GE(s.mesh.triangle_count(), 10'000'000u);
  EXPECT_LT(s.mesh.bytes(), size_t(400) << 20);  // under 400 MiB
  // and the last triangle is valid
  const glm::uvec3 last = s.mesh.indices.back();
  for (int k = 0; k < 3; ++k) EXPECT_LT(last[k], s.mesh.vertex_count());
}

TEST(Generators, BadUrisAreErrors) {
  expect_input_error([] { make_generator("gen:cube"); },
                     {"gen:cube", "unknown generator", "sphere"});
  expect_input_error([] { make_generator("gen:sphere?tris=abc"); }, {"tris", "abc"});
  expect_input_error([] { make_generator("gen:sphere?tris=-5"); }, {"tris", "-5"});
  expect_input_error([] { make_generator("gen:sphere?tris=1000000000000"); },
                     {"tris", "1000000000000"});
  expect_input_error([] { make_generator("gen:sphere?triangles=10"); },
                     {"unknown parameter 'triangles'", "tris"});
  expect_input_error([] { make_generator("gen:sphere?tris"); }, {"key=value"});
  expect_input_error([] { make_generator("gen:stack?layers=0"); }, {"layers"});
  expect_input_error([] { make_generator("gen:soup?size=nan"); }, {"size", "nan"});
}

std::string read_source_file(const std::string& path) {
  std::ifstream in(std::string(RVR_SOURCE_DIR) + "/" + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Generators, TheDocsListEveryParameterWithItsRangeAndDefault) {
  // docs/scene-format.md has one row per parameter, exactly as the generators' tables say.
  const std::string docs = read_source_file("docs/scene-format.md");
  ASSERT_FALSE(docs.empty());
  size_t declared = 0;
  for (const GeneratorKind& kind : generator_kinds())
    for (const OptionSpec& spec : kind.parameters.specs()) {
      ++declared;
      const std::string row = "| `" + kind.name + "` | `" + spec.key + "` | " + spec.range_text() +
                              " | " + spec.default_text() + " | " + spec.help + " |\n";
      EXPECT_NE(docs.find(row), std::string::npos) << "docs/scene-format.md lacks the row\n" << row;
    }
  // and no row for a parameter that is gone
  size_t rows = 0;
  std::istringstream lines(docs);
  for (std::string line; std::getline(lines, line);)
    for (const GeneratorKind& kind : generator_kinds())
      if (line.starts_with("| `" + kind.name + "` | `")) ++rows;
  EXPECT_EQ(rows, declared);
}

TEST(Generators, TheHeaderListsEveryParameterWithItsRangeAndDefault) {
  // common/scene/generators.h's comment: a line "//   NAME  ..." per generator, then one line
  // "//              KEY  [RANGE] (DEFAULT)" per parameter.
  const std::string header = read_source_file("common/scene/generators.h");
  ASSERT_FALSE(header.empty());
  std::map<std::string, std::vector<std::string>> listed;  // generator -> its parameter lines
  std::string current;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) {
    for (const GeneratorKind& kind : generator_kinds())
      if (line.starts_with("//   " + kind.name + " ")) current = kind.name;
    if (!current.empty() && line.starts_with("//              ") && line[16] != ' ')
      listed[current].push_back(line.substr(16));
    if (line.starts_with("#include")) break;  // the comment is over
  }
  for (const GeneratorKind& kind : generator_kinds()) {
    const std::vector<std::string>& entries = listed[kind.name];
    EXPECT_EQ(entries.size(), kind.parameters.specs().size()) << kind.name;
    for (const OptionSpec& spec : kind.parameters.specs()) {
      const std::string expected = spec.range_text() + " (" + spec.default_text() + ")";
      const bool found = std::any_of(entries.begin(), entries.end(), [&](const std::string& e) {
        return e.starts_with(spec.key + " ") && e.find(expected) != std::string::npos;
      });
      EXPECT_TRUE(found) << "common/scene/generators.h lacks " << kind.name << ": " << spec.key
                         << "  " << expected;
    }
  }
}

TEST(Generators, ARepeatedParameterIsRefusedWhetherLoadedOrStreamed) {
  expect_input_error([] { load_scene("gen:soup?tris=5&size=0.1&tris=6"); },
                     {"twice", "tris=5", "tris=6"});
  expect_input_error([] { open_scene_stream("gen:stack?layers=2&layers=2"); }, {"layers", "twice"});
}

}  // namespace
}  // namespace rvr
