// SPDX-License-Identifier: Apache-2.0
// The drawing layer: glyphs draw what their bits say, the colour map hits viridis's published
// end points and rises in lightness, and the canvas clips whatever is drawn off it.
#include <gtest/gtest.h>

#include <bit>
#include <set>

#include "app/viz/canvas.h"
#include "app/viz/chart.h"
#include "app/viz/colormap.h"
#include "app/viz/font.h"
#include "common/util/error.h"
#include "tests/common/temp_files.h"

namespace rvr::viz {
namespace {

int count(const Canvas& canvas, Rgb c) {
  int n = 0;
  for (int y = 0; y < canvas.height(); ++y)
    for (int x = 0; x < canvas.width(); ++x) n += canvas.at(x, y) == c;
  return n;
}

TEST(Font, EveryPrintableGlyphHasInkAndIsDistinct) {
  std::set<Glyph> seen;
  for (char c = 33; c < 127; ++c) {
    const Glyph& g = glyph(c);
    int ink = 0;
    for (uint8_t row : g) {
      EXPECT_EQ(row & ~0x1F, 0) << "glyph '" << c << "' wider than 5 columns";
      ink += std::popcount(row);
    }
    EXPECT_GT(ink, 0) << "glyph '" << c << "'";
    EXPECT_TRUE(seen.insert(g).second) << "glyph '" << c << "' repeats another";
  }
  EXPECT_EQ(glyph('\x01'), glyph('?')) << "outside printable ASCII: '?'";
}

TEST(Font, DrawsExactlyTheGlyphsBitsAtEachScale) {
  for (int scale : {1, 3}) {
    Canvas canvas(40, 40, kBlack);
    const int end = draw_text(canvas, 2, 2, "A", kWhite, scale);
    EXPECT_EQ(end, 2 + kCellWidth * scale);
    int ink = 0;
    for (uint8_t row : glyph('A')) ink += std::popcount(row);
    EXPECT_EQ(count(canvas, kWhite), ink * scale * scale);
    // 'A' = .###. on its top row: column 0 dark, column 1 lit
    EXPECT_EQ(canvas.at(2, 2), kBlack);
    EXPECT_EQ(canvas.at(2 + scale, 2), kWhite);
  }
  EXPECT_EQ(text_width("ab\nlonger"), 6 * kCellWidth);
  EXPECT_EQ(text_height("ab\nlonger", 2), 2 * kCellHeight * 2);
}

TEST(Font, TextOffTheCanvasIsClipped) {
  Canvas canvas(10, 10, kBlack);
  draw_text(canvas, -3, -3, "WWWWWWWW", kWhite, 2);
  draw_text(canvas, 8, 8, "M", kWhite, 4);
  EXPECT_GT(count(canvas, kWhite), 0);
}

TEST(Colormap, EndPointsAreViridisPublishedValues) {
  // matplotlib's _viridis_data[0] and [255], times 255, rounded
  EXPECT_EQ(viridis(0.0f), (Rgb{68, 1, 84}));
  EXPECT_EQ(viridis(1.0f), (Rgb{253, 231, 37}));
  EXPECT_EQ(viridis(128.0f / 255), (Rgb{33, 145, 140}));  // a control point: entry 128
  EXPECT_EQ(viridis(-1.0f), viridis(0.0f));
  EXPECT_EQ(viridis(7.0f), viridis(1.0f));
  EXPECT_EQ(viridis(std::nanf("")), viridis(0.0f));
}

TEST(Colormap, LightnessRisesMonotonically) {
  double last = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const Rgb c = viridis(float(i) / 100.0f);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GE(luma, last - 0.5) << "t = " << i / 100.0;
    last = luma;
  }
}

TEST(Canvas, RectanglesAndLinesAreClippedToTheCanvas) {
  Canvas canvas(8, 6, kBlack);
  canvas.fill_rect(-5, -5, 7, 7, kWhite);  // covers [0, 2) x [0, 2) only
  EXPECT_EQ(count(canvas, kWhite), 4);
  canvas.fill_rect(100, 100, 5, 5, kRed);
  canvas.fill_rect(3, 3, -2, 4, kRed);  // negative width: nothing
  EXPECT_EQ(count(canvas, kRed), 0);
  canvas.line({-10, 5}, {20, 5}, kYellow);  // a row across and beyond
  EXPECT_EQ(count(canvas, kYellow), 8);
  canvas.line({7, 0}, {7, 0}, kCyan);
  EXPECT_EQ(canvas.at(7, 0), kCyan);
}

TEST(Canvas, RefusesAbsurdSizes) {
  EXPECT_THROW(Canvas(0, 10), InputError);
  EXPECT_THROW(Canvas(10, 1 << 20), InputError);
}

TEST(Canvas, WritesThePixelsItHolds) {
  testing::TempFolder dir;
  Canvas canvas(5, 3, kPanel);
  canvas.set(1, 2, viridis(0.3f));
  canvas.set(4, 0, kRed);
  canvas.write(dir.path("c.png"));
  const Image back = read_image(dir.path("c.png"));
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      EXPECT_EQ(to_display(back.pixels[size_t(y) * 5 + x]), canvas.at(x, y)) << x << "," << y;
}

TEST(Chart, HeatmapDrawsZeroBlackAndTheMaximumYellow) {
  Canvas canvas(3, 1, kPanel);
  ValueGrid grid{3, 1, {0, 5, 10}};
  EXPECT_EQ(grid.max(), 10u);
  EXPECT_EQ(grid.sum(), 15u);
  draw_heatmap(canvas, 0, 0, grid, grid.max());
  EXPECT_EQ(canvas.at(0, 0), kBlack);
  EXPECT_EQ(canvas.at(1, 0), viridis(0.5f));
  EXPECT_EQ(canvas.at(2, 0), viridis(1.0f));
}

TEST(Chart, ShortCounts) {
  EXPECT_EQ(short_count(999), "999");
  EXPECT_EQ(short_count(12345), "12.3k");
  EXPECT_EQ(short_count(1234567), "1.23M");
  EXPECT_EQ(short_count(2.5), "2.5");
  EXPECT_EQ(megabytes_decimal(23.7e6), "24 MB");
  EXPECT_EQ(megabytes_decimal(2.5e6), "2.5 MB");
}

}  // namespace
}  // namespace rvr::viz
