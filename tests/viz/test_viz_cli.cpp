// SPDX-License-Identifier: Apache-2.0
// `rvr viz` as a user runs it: each view writes its picture at the size it promises, the
// picture depends on the input (no constant image), bad input is one line and exit 1, and an
// option's value out of range is a misused command line, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/viz/canvas.h"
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

// Pixels of exactly this display colour.
size_t pixels_of(const Image& image, viz::Rgb c) {
  return size_t(std::count_if(image.pixels.begin(), image.pixels.end(), [&](glm::vec3 p) {
    return viz::Rgb{linear_to_srgb8(p.x), linear_to_srgb8(p.y), linear_to_srgb8(p.z)} == c;
  }));
}
viz::Rgb display_at(const Image& image, glm::ivec2 p) {
  const glm::vec3 v = image.pixels[size_t(p.y) * size_t(image.width) + size_t(p.x)];
  return {linear_to_srgb8(v.x), linear_to_srgb8(v.y), linear_to_srgb8(v.z)};
}

void expect_bad_input(const std::string& arguments, const std::string& named, int exit_code = 1) {
  const CommandResult r = run_rvr(arguments);
  EXPECT_EQ(r.exit_code, exit_code) << arguments << "\n" << r.output;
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
  EXPECT_EQ(bbox.width, viz::cost_view_width(120, 1, 2));
  EXPECT_EQ(bbox.height, viz::cost_view_height(90, 1, 2));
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

TEST(VizCli, CostTakesARangeAndALogScale) {
  testing::TempFolder dir;
  // three layers: 3 depth tests at every sample
  const std::string base =
      "viz cost gen:stack?layers=3 -r raster:tiled --measure depth --size 32x24 --scale 1";
  const glm::ivec2 centre = viz::cost_panel_origin(32, 24, 0) + glm::ivec2(16, 12);
  const viz::Rgb top = display_at(picture(base, dir.path("a.png")), centre);
  const viz::Rgb half = display_at(picture(base + " --range 0,6", dir.path("b.png")), centre);
  EXPECT_NE(half, top) << "3 on a scale to 6 is half-way, not the top";
  const viz::Rgb above = display_at(picture(base + " --range 0,2", dir.path("c.png")), centre);
  EXPECT_EQ(above, top) << "beyond the range: the top colour";
  const viz::Rgb log = display_at(picture(base + " --log --range 1,9", dir.path("d.png")), centre);
  EXPECT_EQ(log, half)
      << "3 is half-way from 1 to 9 on a log scale, as from 0 to 6 on a linear one";
  const viz::Rgb linear = display_at(picture(base + " --range 1,9", dir.path("e.png")), centre);
  EXPECT_NE(log, linear) << "a quarter of the way on a linear scale";
  expect_bad_input(base + " --range 5,2 --out " + dir.path("x.png"), "--range", 2);
  expect_bad_input(base + " --range 0,1 --log --out " + dir.path("x.png"), "--log", 2);
  EXPECT_EQ(run_rvr(base + " --range 1 --out " + dir.path("x.png")).exit_code, 2);
}

TEST(VizCli, CostSetDrawsItsPanelsOnOneScale) {
  testing::TempFolder dir;
  // depth: 3 at every sample; deferred shading: 1
  const Image set = picture(
      "viz cost-set gen:stack?layers=3 raster:tiled/depth raster:tiled/shaded/deferred --size "
      "32x24 --scale 1",
      dir.path("set.png"));
  EXPECT_EQ(set.width, viz::cost_view_width(32, 2));
  EXPECT_EQ(set.height, viz::cost_view_height(24, 2));
  const glm::ivec2 centre(16, 12);
  const viz::Rgb depth = display_at(set, viz::cost_panel_origin(32, 24, 0) + centre);
  const viz::Rgb deferred = display_at(set, viz::cost_panel_origin(32, 24, 1) + centre);
  EXPECT_NE(depth, deferred) << "1 and 3 on one scale";
  // alone, deferred's 1 is its own scale's top, the colour of the set's 3
  const Image alone = picture(
      "viz cost gen:stack?layers=3 -r raster:tiled --measure shaded --deferred --size 32x24 "
      "--scale 1",
      dir.path("alone.png"));
  EXPECT_EQ(display_at(alone, viz::cost_panel_origin(32, 24, 0) + centre), depth);
  // the set's scale, given as a range, colours it as the set does
  const Image ranged = picture(
      "viz cost gen:stack?layers=3 -r raster:tiled --measure shaded --deferred --size 32x24 "
      "--scale 1 --range 0,3",
      dir.path("ranged.png"));
  EXPECT_EQ(display_at(ranged, viz::cost_panel_origin(32, 24, 0) + centre), deferred);
  // four panels in a row, a fifth starts the next
  const Image five = picture(
      "viz cost-set gen:sphere?tris=500 raster:full raster:bbox raster:scanline raster:tiled "
      "raster:tiled/shaded --measure edges --size 40x30 --scale 1 --log",
      dir.path("five.png"));
  EXPECT_EQ(five.height, viz::cost_view_height(30, 5));
  EXPECT_GT(viz::cost_view_height(30, 5), viz::cost_view_height(30, 4));
  const std::string out = " --size 16x16 --out " + dir.path("x.png");
  expect_bad_input("viz cost-set gen:stack raster:tiled/depth/shaded" + out, "RENDERER[/MEASURE]",
                   2);
  expect_bad_input("viz cost-set gen:stack raster:tiled/joules" + out, "joules");
  expect_bad_input("viz cost-set gen:stack a b c d e f g h i" + out, "1 to 8 panels", 2);
  EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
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
  EXPECT_NE(r.output.find("Bresenham: 192 pixels, 0 gaps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("integers: 0 multiplies"), std::string::npos) << "Bresenham: no multiply";
  // the star's lines pass exactly half-way between pixels in places, where DDA's rounding
  // and Bresenham's error test break the tie each its own way; the picture says where
  EXPECT_NE(r.output.find("roundings; 12 pixels differ from DDA's (half-way ties)"),
            std::string::npos)
      << r.output;
  const CommandResult shallow = run_rvr("viz lines --radius 3 --out " + dir.path("f.png"));
  EXPECT_NE(shallow.output.find("roundings; same pixels as DDA"), std::string::npos)
      << "no ties on the small star's lines\n"
      << shallow.output;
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

TEST(VizCli, OrderGifKeepsTheRedOfEveryFrameAndCountsEveryOverwrite) {
  testing::TempFolder dir;
  const std::string gif = dir.path("order.gif");
  // three screen-filling layers, farthest first, a layer (two triangles) a frame: the second
  // and third overwrite every sample of both raster panels
  const CommandResult r =
      run_rvr("viz order gen:stack?layers=3 --frames 3 --size 48x32 --scale 1 --out " + gif);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const size_t panels = 2 * 48 * 32;
  const size_t expected[3] = {0, panels, panels};
  // the legend's red swatch, alone in the first frame, which overwrites nothing
  const size_t swatch = pixels_of(read_image(viz::order_frame_path(gif, 0)), viz::kRed);
  EXPECT_GT(swatch, 0u);
  for (int f = 0; f < 3; ++f) {
    const size_t png = pixels_of(read_image(viz::order_frame_path(gif, f)), viz::kRed);
    EXPECT_EQ(png, expected[f] + swatch) << "frame " << f;
    EXPECT_EQ(pixels_of(read_image(gif, f), viz::kRed), png) << "the GIF's frame " << f;
  }
  EXPECT_NE(r.output.find(" 3072 overwrites"), std::string::npos)
      << "two overwrites at each of 48x32 samples\n"
      << r.output;
  // on a mesh, red comes and goes; the GIF keeps it wherever the PNG has it
  const std::string sphere = dir.path("sphere.gif");
  ASSERT_EQ(
      run_rvr("viz order gen:sphere?tris=3000 --frames 4 --size 64x48 --scale 1 --out " + sphere)
          .exit_code,
      0);
  size_t red = 0;
  for (int f = 0; f < 4; ++f) {
    const size_t png = pixels_of(read_image(viz::order_frame_path(sphere, f)), viz::kRed);
    EXPECT_EQ(pixels_of(read_image(sphere, f), viz::kRed), png) << "frame " << f;
    red += png;
  }
  EXPECT_GT(red, 0u);
  expect_bad_input("viz order gen:sphere --delay 0 --out " + dir.path("x.gif"), "--delay", 2);
  expect_bad_input("viz order gen:sphere --hold 1000 --out " + dir.path("x.gif"), "--hold", 2);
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
