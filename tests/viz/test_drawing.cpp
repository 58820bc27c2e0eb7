// SPDX-License-Identifier: Apache-2.0
// The drawing layer: text from the TrueType font (descenders, antialiasing, the boxes the
// canvas records), the themes, the colour map's published end points and rising lightness,
// legends, and a canvas that clips whatever is drawn off it.
#include <gtest/gtest.h>

#include <string_view>

#include "app/viz/canvas.h"
#include "app/viz/chart.h"
#include "app/viz/colormap.h"
#include "app/viz/font.h"
#include "app/viz/theme.h"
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

// The rows and columns of a canvas that hold anything but `background`.
struct Ink {
  int top = 1 << 30, bottom = -1, left = 1 << 30, right = -1;
  int pixels = 0, partial = 0;  // partial: neither background nor the text's colour
};
Ink ink(const Canvas& canvas, Rgb background, Rgb color) {
  Ink k;
  for (int y = 0; y < canvas.height(); ++y)
    for (int x = 0; x < canvas.width(); ++x)
      if (const Rgb c = canvas.at(x, y); c != background) {
        k.top = std::min(k.top, y);
        k.bottom = std::max(k.bottom, y);
        k.left = std::min(k.left, x);
        k.right = std::max(k.right, x);
        ++k.pixels;
        k.partial += c != color;
      }
  return k;
}

TEST(Font, DescendersReachBelowTheBaselineAndOtherLettersSitOnIt) {
  const Font::Metrics m = view_font().metrics(kBodyText);
  ASSERT_GT(m.ascent, kBodyText / 2);
  ASSERT_GT(m.descent, 0);
  for (const char* letter : {"g", "p", "y", "x", "a", "H"}) {
    Canvas canvas(60, 60, kBlack);
    draw_text(canvas, 10, 10, letter, kWhite);
    const int baseline = 10 + m.ascent;  // the first row below the letters that sit on it
    const Ink k = ink(canvas, kBlack, kWhite);
    ASSERT_GT(k.pixels, 0) << letter;
    const bool descender = std::string_view("gpy").find(letter[0]) != std::string_view::npos;
    if (descender)
      EXPECT_GE(k.bottom, baseline + kBodyText / 8) << letter << " reaches below the baseline";
    else
      EXPECT_LE(k.bottom, baseline) << letter << " sits on the baseline";
    EXPECT_LT(k.bottom, 10 + line_height(kBodyText)) << letter << " stays within its line";
  }
}

TEST(Font, GlyphsAreAntialiasedAndGrowWithTheSize) {
  Canvas small(200, 80, kBlack), large(200, 80, kBlack);
  draw_text(small, 4, 4, "Ragged", kWhite, kSmallText);
  draw_text(large, 4, 4, "Ragged", kWhite, kTitleText);
  const Ink s = ink(small, kBlack, kWhite), l = ink(large, kBlack, kWhite);
  EXPECT_GT(s.partial, s.pixels / 10) << "edges blend into the background";
  EXPECT_GT(l.right - l.left, s.right - s.left);
  EXPECT_GT(l.bottom - l.top, s.bottom - s.top);
  EXPECT_GT(text_width("Ragged", kTitleText), text_width("Ragged", kSmallText));
}

TEST(Font, InkLiesInTheBoxTheCanvasRecords) {
  Canvas canvas(400, 120, kBlack);
  const int end = draw_text(canvas, 20, 30, "Quay gypsy\njolly", kYellow);
  ASSERT_EQ(canvas.texts().size(), 1u);
  const TextBox& box = canvas.texts()[0];
  EXPECT_EQ(box.text, "Quay gypsy\njolly");
  EXPECT_EQ(box.x, 20);
  EXPECT_EQ(box.y, 30);
  EXPECT_EQ(box.width, text_width("Quay gypsy"));
  EXPECT_EQ(box.height, 2 * line_height());
  EXPECT_EQ(end, 20 + text_width("jolly"));
  const Ink k = ink(canvas, kBlack, kYellow);
  EXPECT_GE(k.top, box.y);
  EXPECT_LT(k.bottom, box.y + box.height);
  EXPECT_GE(k.left, box.x - 2) << "a glyph's left bearing may reach a pixel or two out";
  EXPECT_LT(k.right, box.x + box.width + 2);
}

TEST(Font, MeasuresWrapsAndDecodesText) {
  EXPECT_EQ(text_width("ab\nlonger"), text_width("longer"));
  EXPECT_GT(text_width("longer"), text_width("ab"));
  EXPECT_EQ(text_height("ab\nlonger", kTitleText), 2 * line_height(kTitleText));
  EXPECT_EQ(wrap_text("aaa bbb ccc", text_width("aaa bbb")), "aaa bbb\nccc");
  EXPECT_EQ(wrap_text("aaa bbb ccc", 1), "aaa\nbbb\nccc") << "a word too long stands alone";
  EXPECT_EQ(decode_utf8("a\xc3\x97"), U"a\u00d7");
  EXPECT_EQ(decode_utf8("\xff"), U"\ufffd");
}

TEST(Font, AMissingFontFileIsAnInputErrorNamingIt) {
  try {
    Font font("/nonexistent/font.ttf");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos) << e.what();
  }
}

TEST(Font, TextOffTheCanvasIsClipped) {
  Canvas canvas(10, 10, kBlack);
  draw_text(canvas, -3, -3, "WWWWWWWW", kWhite, kTitleText);
  draw_text(canvas, 8, 8, "M", kWhite, kTitleText);
  EXPECT_GT(count(canvas, kWhite), 0);
}

TEST(Theme, NamesAndColours) {
  EXPECT_EQ(&theme_named("dark"), &dark_theme());
  EXPECT_EQ(&theme_named("light"), &light_theme());
  EXPECT_THROW(theme_named("sepia"), InputError);
  EXPECT_EQ(light_theme().background, kWhite);
  const Canvas canvas(4, 4, light_theme());
  EXPECT_EQ(canvas.at(0, 0), kWhite);
  EXPECT_EQ(&canvas.theme(), &light_theme());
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

TEST(Chart, HeatmapDrawsZeroInTheThemesEmpty) {
  Canvas canvas(2, 1, light_theme());
  draw_heatmap(canvas, 0, 0, ValueGrid{2, 1, {0, 3}}, 3);
  EXPECT_EQ(canvas.at(0, 0), kWhite);
  EXPECT_EQ(canvas.at(1, 0), viridis(1.0f));
}

TEST(Chart, LegendShowsEachColourAndWrapsWithinItsWidth) {
  const std::vector<LegendItem> items = {
      {kRed, "overwritten by a nearer triangle"},
      {kYellow, "the tile being cast", LegendItem::Mark::Outline},
      {kCyan, "the near plane", LegendItem::Mark::Line},
      {{90, 160, 250}, "a fourth colour"}};
  constexpr int kWidth = 300;
  Canvas canvas(kWidth + 40, 300, kBlack);
  const int height = draw_legend(canvas, 10, 10, kWidth, items);
  EXPECT_EQ(height, legend_height(kWidth, items));
  EXPECT_GE(height, 3 * line_height()) << "four items do not fit one row of 300 pixels";
  EXPECT_NE(canvas.texts()[0].text.find('\n'), std::string::npos) << "the first is wrapped";
  for (const LegendItem& item : items) EXPECT_GT(count(canvas, item.color), 0) << item.label;
  ASSERT_EQ(canvas.texts().size(), items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    const TextBox& a = canvas.texts()[i];
    EXPECT_EQ(a.text, wrap_text(items[i].label, a.width + 1));
    EXPECT_LE(a.x + a.width, 10 + kWidth) << a.text;
    EXPECT_LE(a.y + a.height, 10 + height) << a.text;
    for (size_t j = i + 1; j < items.size(); ++j) EXPECT_FALSE(a.intersects(canvas.texts()[j]));
  }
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
