// SPDX-License-Identifier: Apache-2.0
// Every view's labels are legible: each text box lies inside its picture and no two overlap,
// in both themes; the titles name the scene and the image size; --scale enlarges each image
// pixel to a block while the text keeps its size.
#include <gtest/gtest.h>

#include <sstream>

#include "app/viz/chart.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "tests/common/run_rvr.h"
#include "tests/common/temp_files.h"

namespace rvr::viz {
namespace {

// Every picture a view writes, as the canvas held it.
struct Pictures {
  std::vector<std::vector<TextBox>> texts;
  std::vector<int> widths, heights;
  std::vector<Rgb> corner;  // the bottom-left pixel: the theme's background
  ViewStyle style(const Theme& theme, int scale = 0) {
    ViewStyle s;
    s.theme = &theme;
    s.scale = scale;
    s.inspect = [this](const Canvas& canvas) {
      texts.push_back(canvas.texts());
      widths.push_back(canvas.width());
      heights.push_back(canvas.height());
      corner.push_back(canvas.at(0, canvas.height() - 1));
    };
    return s;
  }
};

void expect_legible(const Pictures& pictures, const std::string& view) {
  ASSERT_FALSE(pictures.texts.empty()) << view << " wrote no picture";
  for (size_t p = 0; p < pictures.texts.size(); ++p) {
    const std::vector<TextBox>& boxes = pictures.texts[p];
    EXPECT_GE(boxes.size(), 3u) << view << ": a title, a subtitle and labels";
    for (size_t i = 0; i < boxes.size(); ++i) {
      const TextBox& a = boxes[i];
      EXPECT_TRUE(a.x >= 0 && a.y >= 0 && a.x + a.width <= pictures.widths[p] &&
                  a.y + a.height <= pictures.heights[p])
          << view << ": '" << a.text << "' at " << a.x << "," << a.y << " (" << a.width << "x"
          << a.height << ") leaves the " << pictures.widths[p] << "x" << pictures.heights[p]
          << " picture";
      for (size_t j = i + 1; j < boxes.size(); ++j)
        EXPECT_FALSE(a.intersects(boxes[j]))
            << view << ": '" << a.text << "' overlaps '" << boxes[j].text << "'";
    }
  }
}

// The title and subtitle together, where the scene and size must stand.
std::string heading(const Pictures& pictures) {
  return pictures.texts.front().at(0).text + " " + pictures.texts.front().at(1).text;
}

// Draws one view in `theme` into `pictures` (which its style writes to, so it stays put) and
// checks its labels and that its heading names `named`.
template <class Command>
void expect_view_legible(const std::string& view, Command c,
                         int (*run)(const Command&, std::ostream&), const Theme& theme,
                         const std::string& named, Pictures& pictures, int scale = 0) {
  c.style = pictures.style(theme, scale);
  std::ostringstream log;
  run(c, log);
  expect_legible(pictures, view);
  if (pictures.texts.empty()) return;
  EXPECT_NE(heading(pictures).find(named), std::string::npos) << view << ": " << heading(pictures);
}

class EveryView : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryView, LabelsLieInsideThePictureAndNeverOverlap) {
  const Theme& theme = theme_named(GetParam());
  testing::TempFolder dir;
  const std::string scene = "gen:sphere?tris=800", at_64x48 = scene + " at 64x48";
  {
    Pictures pictures;
    CostCommand c;
    c.scene = scene;
    c.settings.width = 64;
    c.settings.height = 48;
    c.out = dir.path("cost.png");
    expect_view_legible("cost", c, run_cost, theme, at_64x48, pictures);
    ASSERT_FALSE(pictures.corner.empty());
    EXPECT_EQ(pictures.corner.front(), theme.background);
  }
  {
    Pictures pictures;
    LinesCommand c;
    c.radius = 6;
    c.zoom = 8;
    c.out = dir.path("lines.png");
    expect_view_legible("lines", c, run_lines, theme, "13x13", pictures);
  }
  {
    Pictures pictures;
    OrderCommand c;
    c.scene = scene;
    c.frames = 3;
    c.width = 48;
    c.height = 32;
    c.out = dir.path("order.gif");
    // the GIF of slide-sized frames takes long to encode
    expect_view_legible("order", c, run_order, theme, scene + " at 48x32", pictures, 2);
    EXPECT_EQ(pictures.texts.size(), 3u) << "one picture a frame";
  }
  {
    Pictures pictures;
    ClipCommand c;
    c.scene = scene;
    c.width = 64;
    c.height = 48;
    c.out = dir.path("clip.png");
    expect_view_legible("clip", c, run_clip, theme, at_64x48, pictures);
  }
  {
    Pictures pictures;
    GridCommand c;
    c.scene = scene;
    c.width = 64;
    c.height = 48;
    c.out = dir.path("grid.png");
    expect_view_legible("grid", c, run_grid, theme, at_64x48, pictures);
  }
  {
    Pictures pictures;
    MemoryCommand c;
    c.scene = scene;
    c.width = 64;
    c.height = 48;
    c.rvr = RVR_BINARY;
    c.out = dir.path("memory.png");
    expect_view_legible("memory", c, run_memory, theme, at_64x48, pictures);
  }
  {
    Pictures pictures;
    const auto compared =
        testing::run_rvr(RVR_BINARY, "compare " + scene + " --size 64x48 --out " + dir.path("cmp"));
    ASSERT_EQ(compared.exit_code, 0) << compared.output;
    MismatchCommand c;
    c.folder = dir.path("cmp");
    c.out = dir.path("mismatch.png");
    expect_view_legible("mismatch", c, run_mismatch, theme, at_64x48, pictures);
  }
}

INSTANTIATE_TEST_SUITE_P(Themes, EveryView, ::testing::Values("dark", "light"));

TEST(Scale, EachImagePixelBecomesABlockAndTheTextKeepsItsSize) {
  testing::TempFolder dir;
  std::ostringstream log;
  std::vector<Canvas> canvases;
  for (const int scale : {1, 3}) {
    CostCommand c;
    c.scene = "gen:sphere?tris=800";
    c.settings.width = 40;
    c.settings.height = 30;
    c.out = dir.path("cost.png");
    c.style.scale = scale;
    c.style.inspect = [&](const Canvas& canvas) { canvases.push_back(canvas); };
    run_cost(c, log);
  }
  ASSERT_EQ(canvases.size(), 2u);
  const Canvas &one = canvases[0], &three = canvases[1];
  EXPECT_EQ(one.width(), cost_view_width(40, 1, 1));
  EXPECT_EQ(three.width(), cost_view_width(40, 1, 3));
  EXPECT_EQ(three.height(), cost_view_height(30, 1, 3));
  EXPECT_GT(three.height(), one.height());
  // the heat map's top-left corner, below its panel's labels, the same at either scale
  ASSERT_EQ(cost_panel_origin(40, 30, 0, 1), cost_panel_origin(40, 30, 0, 3));
  const int x0 = cost_panel_origin(40, 30, 0).x, y0 = cost_panel_origin(40, 30, 0).y;
  int differing_blocks = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const Rgb pixel = one.at(x0 + x, y0 + y);
      for (int k = 0; k < 9; ++k)
        ASSERT_EQ(three.at(x0 + 3 * x + k % 3, y0 + 3 * y + k / 3), pixel) << x << "," << y;
      differing_blocks += pixel != one.at(x0, y0);
    }
  EXPECT_GT(differing_blocks, 100) << "the heat map is not one flat colour";
  ASSERT_FALSE(one.texts().empty());
  EXPECT_EQ(one.texts()[0].size, three.texts()[0].size) << "the title keeps its size";
  EXPECT_EQ(one.texts()[0].size, kTitleText);
  // unasked, the scale fills a slide
  EXPECT_EQ(view_scale(0, 320, 186), 3);
  EXPECT_EQ(view_scale(0, 4000), 1);
  EXPECT_EQ(view_scale(5, 320), 5);
}

}  // namespace
}  // namespace rvr::viz
