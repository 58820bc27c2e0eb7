// SPDX-License-Identifier: Apache-2.0
// Any renderer against rvr, as its author meets it: `rvr info --json` gives the view, the
// image is drawn elsewhere (here: by `rvr render`, whose files use the same encodings), and
// `rvr compare --image` judges it with the verdict of common/compare/verdict.h: exit 0 for a
// faithful image, 3 for a perturbed colour, id or depth, 1 for a file it cannot use.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/frame/frame_files.h"
#include "common/render/renderer.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"
#include "common/view/samples.h"
#include "tests/common/run_rvr.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::CommandResult;
CommandResult run_rvr(const std::string& arguments) {
  return testing::run_rvr(RVR_BINARY, arguments);
}

constexpr const char* kScene = "gen:sphere?tris=2000";
constexpr int kWidth = 96, kHeight = 72;

std::string size_option() {
  return " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight);
}

// Renders kScene with `renderer` into dir: c.png, i.exr (ids), d.exr (depths).
void render_images(const testing::TempFolder& dir, const std::string& renderer, int spp) {
  const CommandResult r =
      run_rvr("render " + std::string(kScene) + " -r " + renderer + size_option() + " --spp " +
              std::to_string(spp) + " --out " + dir.path("c.png") + " --id-out " +
              dir.path("i.exr") + " --depth-out " + dir.path("d.exr"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

CommandResult compare_image(const testing::TempFolder& dir, int spp, const std::string& extra) {
  return run_rvr("compare " + std::string(kScene) + size_option() + " --spp " +
                 std::to_string(spp) + " --image " + dir.path("c.png") + extra + " --out " +
                 dir.path("out"));
}

std::string ids_and_depths(const testing::TempFolder& dir) {
  return " --id-image " + dir.path("i.exr") + " --depth-image " + dir.path("d.exr");
}

// A frame holding what the id and depth files of dir hold, to perturb and write back.
Frame read_back(const testing::TempFolder& dir, int spp) {
  Frame f = Frame::allocate(kWidth, kHeight, spp, glm::vec3(0.0f), false, nullptr);
  const std::vector<uint32_t> ids = read_id_exr(dir.path("i.exr"), kWidth, kHeight, spp);
  const std::vector<float> depth = read_depth_exr(dir.path("d.exr"), kWidth, kHeight, spp);
  std::copy(ids.begin(), ids.end(), f.triangle.begin());
  std::copy(depth.begin(), depth.end(), f.depth.begin());
  return f;
}

TEST(InfoJson, MatrixSamplesAndCameraAreTheRenderersOwn) {
  const CommandResult r =
      run_rvr("info " + std::string(kScene) + size_option() + " --spp 4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  const Camera camera = make_camera(load_scene(kScene), settings);
  // Row-major: row r, column c is glm's m[c][r]; floats print as their exact value.
  const nlohmann::json& m = j["matrices"]["clip_from_world"];
  ASSERT_EQ(m.size(), 4u);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      EXPECT_EQ(m[row][col].get<float>(), camera.clip_from_world()[col][row]) << row << "," << col;
  // A world point through the JSON's matrix and viewport lands where the camera projects it.
  const glm::vec3 world(0.3f, -0.2f, 0.5f);
  double clip[4];
  for (int row = 0; row < 4; ++row)
    clip[row] = m[row][0].get<double>() * world.x + m[row][1].get<double>() * world.y +
                m[row][2].get<double>() * world.z + m[row][3].get<double>();
  const glm::vec2 raster = camera.project_to_raster(world);
  EXPECT_NEAR((clip[0] / clip[3] + 1.0) * 0.5 * kWidth, raster.x, 1e-3);
  EXPECT_NEAR((1.0 - clip[1] / clip[3]) * 0.5 * kHeight, raster.y, 1e-3);
  EXPECT_NEAR(clip[3], camera.depth_of(world), 1e-5);  // w_clip is the view depth

  EXPECT_EQ(j["spp"], 4);
  EXPECT_EQ(j["size"]["width"], kWidth);
  EXPECT_EQ(j["camera"]["near"].get<float>(), camera.params().near);
  EXPECT_EQ(j["camera"]["eye"][2].get<float>(), camera.eye().z);
  for (int spp : {1, 4, 16}) {
    const auto pattern = sample_pattern_sixteenths(spp);
    const nlohmann::json& offsets = j["samples"]["offsets"][std::to_string(spp)];
    ASSERT_EQ(offsets.size(), pattern.size());
    for (size_t s = 0; s < pattern.size(); ++s) {
      EXPECT_EQ(offsets[s][0].get<double>(), pattern[s].x / 16.0);
      EXPECT_EQ(offsets[s][1].get<double>(), pattern[s].y / 16.0);
    }
  }
  EXPECT_EQ(j["shading"]["ambient"][0].get<float>(), ShadingContext{}.ambient.x);
  EXPECT_TRUE(j["shading"]["headlight"].get<bool>());
  EXPECT_EQ(j["shading"]["lights"].size(), 1u);
  EXPECT_EQ(j["images"]["no_triangle"].get<uint64_t>(), kNoTriangle);
}

// rvr's own image passes: raycast:embree's is its own reference, bit for bit; raster:tiled's
// differs only by the ties the verdict allows.
TEST(CompareImage, AnImageRvrRenderedPasses) {
  for (const auto& [renderer, spp] : {std::pair<const char*, int>{"raycast:embree", 1},
                                      {"raster:tiled", 1},
                                      {"raster:tiled", 4}}) {
    SCOPED_TRACE(std::string(renderer) + " spp " + std::to_string(spp));
    testing::TempFolder dir;
    render_images(dir, renderer, spp);
    const CommandResult r = compare_image(dir, spp, ids_and_depths(dir));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("\nPASS: "), std::string::npos) << r.output;
    std::ifstream in(dir.path("out/report.json"));
    const nlohmann::json report = nlohmann::json::parse(in);
    const nlohmann::json& cmp = report["comparisons"]["raycast:embree vs image"];
    EXPECT_GT(cmp["covered_samples"].get<int>(), 1000);
    EXPECT_GT(cmp["depth_compared_samples"].get<int>(), 1000);
    if (std::string(renderer) == "raycast:embree") {
      EXPECT_EQ(cmp["id_mismatches"], 0);
      EXPECT_EQ(cmp["pixels_differing"], 0);
      EXPECT_EQ(cmp["max_depth_difference_relative"], 0.0);
    }
    // colour alone passes too when the image is the reference's own
    if (std::string(renderer) == "raycast:embree") {
      EXPECT_EQ(compare_image(dir, spp, "").exit_code, 0);
    }
  }
}

TEST(CompareImage, PerturbedColourIdsOrDepthsFail) {
  testing::TempFolder dir;
  render_images(dir, "raster:tiled", 1);
  const std::string c_png = dir.path("c.png");
  const Image original = read_image(c_png);

  // Colour: a block of pixels brightened by far more than 2/255.
  Image brighter = original;
  for (int y = 30; y < 40; ++y)
    for (int x = 40; x < 50; ++x) brighter.pixels[y * kWidth + x] += glm::vec3(0.1f);
  write_image(c_png, brighter);
  CommandResult r = compare_image(dir, 1, ids_and_depths(dir));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("\nFAIL: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pixels ("), std::string::npos) << r.output;
  write_image(c_png, original);
  ASSERT_EQ(compare_image(dir, 1, ids_and_depths(dir)).exit_code, 0);

  // Ids: covered samples moved to a triangle half the mesh away, off every tie.
  const Frame good = read_back(dir, 1);
  Frame wrong_ids = read_back(dir, 1);
  const uint32_t triangles = uint32_t(load_scene(kScene).mesh.triangle_count());
  int moved = 0;
  for (size_t i = 0; i < wrong_ids.triangle.size() && moved < 20; i += 37)
    if (wrong_ids.triangle[i] != kNoTriangle) {
      wrong_ids.triangle[i] = (wrong_ids.triangle[i] + triangles / 2) % triangles;
      ++moved;
    }
  ASSERT_EQ(moved, 20);
  write_id_exr(dir.path("i.exr"), wrong_ids);
  r = compare_image(dir, 1, ids_and_depths(dir));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("with no edge or depth tie to explain it"), std::string::npos)
      << r.output;
  write_id_exr(dir.path("i.exr"), good);

  // Depth: the ray's length instead of the view depth (off by 1 / cos of the angle off the
  // axis), here a uniform 5%.
  Frame wrong_depth = read_back(dir, 1);
  for (float& d : wrong_depth.depth) d *= 1.05f;
  write_depth_exr(dir.path("d.exr"), wrong_depth);
  r = compare_image(dir, 1, ids_and_depths(dir));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("depth differs by"), std::string::npos) << r.output;
}

TEST(CompareImage, UnusableFilesAreBadInput) {
  testing::TempFolder dir;
  render_images(dir, "raycast:embree", 1);
  auto expect_bad = [&](const CommandResult& r, const std::string& named) {
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("rvr: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << named << " in: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path("out/report.md")));
  };
  // the wrong size
  expect_bad(run_rvr("compare " + std::string(kScene) + " --size 64x48 --image " +
                     dir.path("c.png") + " --out " + dir.path("out")),
             "is 96x72, the comparison renders 64x48");
  // one channel per sample: at spp 4 a 1-spp id image lacks three
  expect_bad(compare_image(dir, 4, " --id-image " + dir.path("i.exr")),
             "holds 1 uint channel (id) in an EXR; at 4 spp it needs one channel per sample");
  // each file of another kind than asked for: ids as float, depths as ids or as a picture,
  // colour as ids
  expect_bad(compare_image(dir, 1, " --id-image " + dir.path("d.exr")),
             "id image holds 1 float channel (Z) in an EXR; expected an EXR of 32-bit unsigned");
  expect_bad(
      compare_image(dir, 1,
                    " --id-image " + dir.path("i.exr") + " --depth-image " + dir.path("i.exr")),
      "depth image holds 1 uint channel (id) in an EXR; expected an EXR of float");
  expect_bad(
      compare_image(dir, 1,
                    " --id-image " + dir.path("i.exr") + " --depth-image " + dir.path("c.png")),
      "depth image holds 3 uint8 channels (R, G, B) in a PNG; expected an EXR of float");
  expect_bad(run_rvr("compare " + std::string(kScene) + size_option() + " --image " +
                     dir.path("i.exr") + " --out " + dir.path("out")),
             "i.exr: holds 1 uint channel (id) in an EXR: triangle ids or other data, not colour");
  // unreadable
  const std::string junk = dir.write("junk.exr", "not an image");
  expect_bad(compare_image(dir, 1, " --id-image " + junk), "junk.exr");
  expect_bad(run_rvr("compare " + std::string(kScene) + size_option() + " --image " + junk +
                     " --out " + dir.path("out")),
             "junk.exr");
  // an id the scene does not have
  Frame ids = read_back(dir, 1);
  ids.triangle[0] = 999999;
  write_id_exr(dir.path("i.exr"), ids);
  expect_bad(compare_image(dir, 1, " --id-image " + dir.path("i.exr")), "triangle id 999999");
  // misused command lines: more than one reference; depths without ids
  const CommandResult two = compare_image(dir, 1, " --renderers raycast:embree,raster:tiled");
  EXPECT_EQ(two.exit_code, 2) << two.output;
  EXPECT_NE(two.output.find("one reference renderer"), std::string::npos) << two.output;
  EXPECT_EQ(compare_image(dir, 1, " --depth-image " + dir.path("d.exr")).exit_code, 2);
}

TEST(CompareImage, HelpNamesTheDefaultReferenceAndTheEncodings) {
  const CommandResult r = run_rvr("compare --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--image", "default raycast:embree", "--id-image", "32-bit unsigned",
                        "--depth-image", "--depth-tolerance"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  const CommandResult info = run_rvr("info --help");
  EXPECT_NE(info.output.find("--json"), std::string::npos) << info.output;
}

}  // namespace
}  // namespace rvr
