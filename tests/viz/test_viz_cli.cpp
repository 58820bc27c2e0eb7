// SPDX-License-Identifier: Apache-2.0
// `rvr viz` as a user runs it: each view writes its picture at the size it promises, the
// picture depends on the input (no constant image), bad input is one line and exit 1, and an
// option's value out of range is a misused command line, exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/viz/views.h"
#include "common/compare/compare.h"
#include "common/frame/frame_files.h"
#include "common/util/error.h"
#include "tests/common/run_rvr.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::CommandResult;
CommandResult run_rvr(const std::string& arguments) {
  return testing::run_rvr(RVR_BINARY, arguments);
}

// Runs the command, which must succeed, and reads the picture back.
Image picture(const std::string& arguments, const std::string& path) {
  const CommandResult r = run_rvr(arguments + " --out " + path);
  EXPECT_EQ(r.exit_code, 0) << arguments << "\n" << r.output;
  return read_image(path);
}

size_t pixels_differing(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return size_t(-1);
  size_t n = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

void expect_bad_input(const std::string& arguments, const std::string& named) {
  const CommandResult r = run_rvr(arguments);
  EXPECT_EQ(r.exit_code, 1) << arguments << "\n" << r.output;
  EXPECT_NE(r.output.find("rvr: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos)
      << "expected '" << named << "' in " << r.output;
}

// A value out of range: exit 2, the option named, nothing written.
void expect_misuse(const std::string& arguments, const std::string& named) {
  const CommandResult r = run_rvr(arguments);
  EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos)
      << "expected '" << named << "' in " << r.output;
}

TEST(VizCli, CostWritesAHeatMapOfThePromisedSizeThatDependsOnTheInput) {
  testing::TempFolder dir;
  const Image bbox = picture(
      "viz cost gen:sphere?tris=2000 -r raster:bbox --measure edges --size 120x90 --scale 2",
      dir.path("bbox.png"));
  EXPECT_EQ(bbox.width, viz::cost_view_width(120, 2));
  EXPECT_EQ(bbox.height, viz::cost_view_height(90, 2));
  const Image full = picture(
      "viz cost gen:sphere?tris=2000 -r raster:full --measure edges --size 120x90 --scale 2",
      dir.path("full.png"));
  const Image other_scene =
      picture("viz cost gen:stack?layers=2 -r raster:bbox --measure edges --size 120x90 --scale 2",
              dir.path("stack.png"));
  EXPECT_GT(pixels_differing(bbox, full), 1000u) << "full evaluates edges everywhere";
  EXPECT_GT(pixels_differing(bbox, other_scene), 1000u);
  for (const char* renderer : {"raycast:brute", "raycast:grid", "raycast:embree", "raster:tiled"}) {
    const Image i =
        picture(std::string("viz cost gen:sphere?tris=500 --size 64x48 --scale 1 -r ") + renderer,
                dir.path("r.png"));
    EXPECT_EQ(i.width, viz::cost_view_width(64, 1)) << renderer;
    EXPECT_EQ(i.height, viz::cost_view_height(48, 1)) << renderer;
  }
}

TEST(VizCli, CostRefusesWhatARendererCannotCount) {
  testing::TempFolder dir;
  expect_bad_input(
      "viz cost gen:sphere -r raycast:embree --measure edges --out " + dir.path("x.png"),
      "raycast:embree cannot count");
  expect_bad_input("viz cost gen:sphere --measure joules --out " + dir.path("x.png"), "joules");
  expect_bad_input("viz cost /nonexistent.obj --out " + dir.path("x.png"), "/nonexistent.obj");
  EXPECT_TRUE(dir.files().empty());
  EXPECT_EQ(run_rvr("viz").exit_code, 2);
  EXPECT_EQ(run_rvr("viz frobnicate").exit_code, 2);
}

TEST(VizCli, LinesDrawsThreeAlgorithmsAtTheSizeTheRadiusGives) {
  testing::TempFolder dir;
  // panels wider than their captions, so that the panels set the width
  const Image small = picture("viz lines --radius 10 --zoom 16", dir.path("a.png"));
  const Image large = picture("viz lines --radius 12 --zoom 16", dir.path("b.png"));
  EXPECT_GT(large.width, small.width);
  EXPECT_GT(large.height, small.height);
  const Image zoomed = picture("viz lines --radius 12 --zoom 17", dir.path("c.png"));
  EXPECT_GT(zoomed.height, large.height);
  const CommandResult r = run_rvr("viz lines --out " + dir.path("d.png"));
  EXPECT_NE(r.output.find("Bresenham"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 float ops"), std::string::npos) << "Bresenham is integer only";
  for (const char* radius : {"1000", "-1", "1", "x"})
    expect_misuse(std::string("viz lines --radius ") + radius + " --out " + dir.path("e.png"),
                  "--radius");
  for (const char* zoom : {"0", "33"})
    expect_misuse(std::string("viz lines --zoom ") + zoom + " --out " + dir.path("e.png"),
                  "--zoom");
  expect_misuse("viz lines --out " + dir.path("e"), "has no extension");
  EXPECT_FALSE(std::filesystem::exists(dir.path("e.png")));
}

TEST(VizCli, MismatchShowsBothImagesAndTheDisagreementsEnlarged) {
  testing::TempFolder dir;
  const CommandResult compared =
      run_rvr("compare gen:stack --size 40x30 --shading id --out " + dir.path("cmp"));
  ASSERT_NE(compared.exit_code, 1) << compared.output;
  const Image two = picture("viz mismatch " + dir.path("cmp") + " --scale 2", dir.path("a.png"));
  const Image four = picture("viz mismatch " + dir.path("cmp") + " --scale 4", dir.path("b.png"));
  EXPECT_GE(four.width, 3 * 4 * 40) << "three panels of 40 pixels, each 4x4";
  EXPECT_GT(four.height - two.height, (4 - 2) * 30 - 1);
  // the edge ties of the stack's shared diagonals are in the picture, in the legend's blue
  const glm::vec3 blue = mismatch_colour(PixelAgreement::EdgeTie);
  size_t tie_pixels = 0;
  for (const glm::vec3& p : four.pixels)
    tie_pixels += glm::all(glm::lessThan(glm::abs(p - blue), glm::vec3(1e-3f)));
  EXPECT_GT(tie_pixels, 16u * 4u) << "each tie pixel at least 4x4, plus the legend's swatch";
  expect_bad_input("viz mismatch " + dir.path("nothing") + " --out " + dir.path("c.png"),
                   "report.json");
  expect_bad_input(
      "viz mismatch " + dir.path("cmp") + " --comparison \"a vs b\" --out " + dir.path("c.png"),
      "a vs b");
}

TEST(VizCli, ThemeAndScaleAreCheckedAndTheLightThemeIsWhite) {
  testing::TempFolder dir;
  const Image light = picture("viz lines --radius 4 --theme light", dir.path("light.png"));
  const Image dark = picture("viz lines --radius 4", dir.path("dark.png"));
  ASSERT_EQ(light.width, dark.width);
  EXPECT_EQ(light.pixels.back(), glm::vec3(1.0f)) << "the light theme's background is white";
  EXPECT_NE(dark.pixels.back(), glm::vec3(1.0f));
  EXPECT_EQ(run_rvr("viz lines --theme sepia --out " + dir.path("x.png")).exit_code, 2);
  EXPECT_EQ(run_rvr("viz cost gen:sphere --scale 0 --out " + dir.path("x.png")).exit_code, 2);
  EXPECT_EQ(run_rvr("viz lines --scale 2 --out " + dir.path("x.png")).exit_code, 2)
      << "lines has --zoom, not --scale";
  EXPECT_EQ(dir.files().size(), 2u);
}

TEST(VizCli, OrderWritesAnAnimationAndItsFramesThatFollowTheLoops) {
  testing::TempFolder dir;
  const std::string gif = dir.path("order.gif");
  const CommandResult r =
      run_rvr("viz order gen:sphere?tris=600 --frames 3 --size 48x32 --scale 2 --out " + gif);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(subimage_count(gif), 3);
  const Image first = read_image(viz::order_frame_path(gif, 0));
  const Image last = read_image(viz::order_frame_path(gif, 2));
  EXPECT_EQ(first.width, viz::order_view_width(48, 2));
  EXPECT_EQ(first.height, viz::order_view_height(32, 2));
  EXPECT_EQ(read_image(gif).width, first.width);
  EXPECT_GT(pixels_differing(first, last), 200u) << "the image fills in from frame to frame";
  const Image stack = picture("viz order gen:stack?layers=3 --frames 3 --size 48x32 --scale 2",
                              dir.path("stack.gif"));
  EXPECT_GT(pixels_differing(stack, read_image(gif)), 200u);
  for (const char* frames : {"0", "1", "241"})
    expect_misuse(
        std::string("viz order gen:sphere --frames ") + frames + " --out " + dir.path("x.gif"),
        "--frames");
  expect_misuse("viz order gen:sphere --size 2000x100 --out " + dir.path("x.gif"), "at most 1024");
  EXPECT_FALSE(std::filesystem::exists(dir.path("x.gif")));
}

TEST(VizCli, MemoryDrawsBothRenderersAndTheStreamStaysFlat) {
  testing::TempFolder dir;
  const CommandResult r =
      run_rvr("viz memory gen:sphere?tris=2000 --size 64x48 --out " + dir.path("m.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s : {"raycast:embree: ledger peak", "raster:tiled: ledger peak", "RSS"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << " in " << r.output;
  const Image plain = read_image(dir.path("m.png"));
  const Image streamed =
      picture("viz memory gen:sphere?tris=2000 --size 64x48 --stream", dir.path("s.png"));
  EXPECT_EQ(streamed.width, plain.width);
  EXPECT_GT(streamed.height, plain.height) << "--stream adds the sweep";
  const Image larger = picture("viz memory gen:sphere?tris=2000 --size 640x480", dir.path("l.png"));
  EXPECT_GT(pixels_differing(plain, larger), 100u) << "the frame's bars grow with the size";
}

TEST(VizCli, ClipAndGridDependOnTheirInput) {
  testing::TempFolder dir;
  const Image middle = picture("viz clip gen:sphere?tris=800 --size 64x48", dir.path("a.png"));
  const Image near =
      picture("viz clip gen:sphere?tris=800 --size 64x48 --near 2.2", dir.path("b.png"));
  EXPECT_GT(pixels_differing(middle, near), 100u);
  const Image centre = picture("viz grid gen:sphere?tris=800 --size 64x48", dir.path("c.png"));
  const Image corner =
      picture("viz grid gen:sphere?tris=800 --size 64x48 --pixel 3,3", dir.path("d.png"));
  EXPECT_EQ(centre.width, corner.width);
  EXPECT_GT(pixels_differing(centre, corner), 20u);
  for (const char* pixel : {"64,3", "3,48", "500,500"})
    expect_misuse(std::string("viz grid gen:sphere --size 64x48 --pixel ") + pixel + " --out " +
                      dir.path("e.png"),
                  "outside the 64x48 image");
  for (const char* near : {"-5", "0", "nan", "inf"})
    expect_misuse(std::string("viz clip gen:sphere --near ") + near + " --out " + dir.path("e.png"),
                  "--near: expected a finite number > 0");
  EXPECT_FALSE(std::filesystem::exists(dir.path("e.png")));
}

TEST(VizCli, ClipRefusesANearPlaneThatIsNoDistance) {
  for (const float near : {-5.0f, 0.0f, std::nanf("")}) {
    viz::ClipCommand c;
    c.scene = "gen:sphere?tris=100";
    c.near = near;
    std::ostringstream log;
    EXPECT_THROW(viz::run_clip(c, log), InputError) << near;
  }
}

}  // namespace
}  // namespace rvr
