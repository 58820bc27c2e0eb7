// SPDX-License-Identifier: Apache-2.0
// A chart written as SVG is well-formed XML (read back with expat) that holds the same text,
// in the same colours and places, as the picture's own text boxes, and the bars' rectangles.
#include <expat.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include "app/viz/canvas.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/util/error.h"
#include "tests/common/temp_files.h"

namespace rvr::viz {
namespace {

// What the SVG holds: each <text>'s content with its attributes, each <rect>'s fill.
struct SvgContent {
  struct Text {
    std::string content, fill;
    int x = 0, y = 0;
  };
  std::vector<Text> texts;
  std::vector<std::string> rect_fills;
  int width = 0, height = 0;
  bool in_text = false;
};

std::string attribute(const XML_Char** attributes, std::string_view name) {
  for (int i = 0; attributes[i]; i += 2)
    if (name == attributes[i]) return attributes[i + 1];
  return "";
}

// Parses `xml`; fails the test with expat's message and line when it is not well-formed.
SvgContent parse_svg(const std::string& xml) {
  SvgContent svg;
  XML_Parser parser = XML_ParserCreate("UTF-8");
  XML_SetUserData(parser, &svg);
  XML_SetElementHandler(
      parser,
      [](void* data, const XML_Char* name, const XML_Char** attributes) {
        auto& s = *static_cast<SvgContent*>(data);
        const std::string element = name;
        if (element == "svg") {
          s.width = std::stoi(attribute(attributes, "width"));
          s.height = std::stoi(attribute(attributes, "height"));
        } else if (element == "text") {
          s.texts.push_back({"", attribute(attributes, "fill"),
                             std::stoi(attribute(attributes, "x")),
                             std::stoi(attribute(attributes, "y"))});
          s.in_text = true;
        } else if (element == "rect") {
          s.rect_fills.push_back(attribute(attributes, "fill"));
        }
      },
      [](void* data, const XML_Char* name) {
        if (std::string_view(name) == "text") static_cast<SvgContent*>(data)->in_text = false;
      });
  XML_SetCharacterDataHandler(parser, [](void* data, const XML_Char* text, int length) {
    auto& s = *static_cast<SvgContent*>(data);
    if (s.in_text) s.texts.back().content.append(text, size_t(length));
  });
  const bool ok = XML_Parse(parser, xml.data(), int(xml.size()), 1) == XML_STATUS_OK;
  EXPECT_TRUE(ok) << XML_ErrorString(XML_GetErrorCode(parser)) << " at line "
                  << XML_GetCurrentLineNumber(parser);
  XML_ParserFree(parser);
  return svg;
}

std::string hex(Rgb c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

TEST(Svg, TheMemoryChartAsSvgHoldsItsLabelsBarsAndColours) {
  testing::TempFolder dir;
  std::ostringstream log;
  MemoryCommand c;
  c.scene = "gen:sphere?tris=800";
  c.width = 64;
  c.height = 48;
  c.rvr = RVR_BINARY;
  c.out = dir.path("memory.svg");
  c.style.theme = &light_theme();
  std::vector<TextBox> drawn;
  int width = 0, height = 0;
  c.style.inspect = [&](const Canvas& canvas) {
    drawn = canvas.texts();
    width = canvas.width();
    height = canvas.height();
  };
  run_memory(c, log);
  const SvgContent svg = parse_svg(testing::read_file(c.out));
  EXPECT_EQ(svg.width, width);
  EXPECT_EQ(svg.height, height);
  ASSERT_EQ(svg.texts.size(), drawn.size()) << "one <text> per line drawn (every label one line)";
  for (size_t i = 0; i < drawn.size(); ++i) {
    EXPECT_EQ(svg.texts[i].content, drawn[i].text);
    EXPECT_EQ(svg.texts[i].fill, hex(drawn[i].color)) << drawn[i].text;
    EXPECT_EQ(svg.texts[i].x, drawn[i].x) << drawn[i].text;
    EXPECT_EQ(svg.texts[i].y, drawn[i].baseline) << drawn[i].text;
  }
  auto has_text = [&](std::string_view wanted) {
    for (const auto& t : svg.texts)
      if (t.content.find(wanted) != std::string::npos) return true;
    return false;
  };
  for (const char* label :
       {"Memory: gen:sphere?tris=800 at 64x48", "lecture: 1920x1080, 1 sample",
        "raycast:embree: ledger", "raster:tiled: process RSS", "25 MB", "framebuffers"})
    EXPECT_TRUE(has_text(label)) << label;
  ASSERT_FALSE(svg.rect_fills.empty());
  EXPECT_EQ(svg.rect_fills.front(), hex(light_theme().background)) << "the background first";
  const size_t framebuffer_bars =
      size_t(std::count(svg.rect_fills.begin(), svg.rect_fills.end(), "#5adc8c"));
  EXPECT_GE(framebuffer_bars, 3u) << "rvr's frame bars and the ledgers' framebuffers";
}

TEST(Svg, TextIsEscapedAndEachLineIsOneElement) {
  Canvas canvas(200, 100, kBlack);
  canvas.record_shapes();
  canvas.fill_rect(1, 2, 3, 4, kRed);
  canvas.line({0, 0}, {10, 10}, kCyan);
  draw_text(canvas, 5, 20, "a < b & c\n\"two\"", kWhite);
  const SvgContent svg = parse_svg(canvas.svg());
  ASSERT_EQ(svg.texts.size(), 2u);
  EXPECT_EQ(svg.texts[0].content, "a < b & c");
  EXPECT_EQ(svg.texts[1].content, "\"two\"");
  EXPECT_EQ(svg.texts[1].y - svg.texts[0].y, line_height());
  EXPECT_EQ(svg.rect_fills, (std::vector<std::string>{"#000000", hex(kRed)}));
}

TEST(Svg, OnlyAChartWritesSvg) {
  testing::TempFolder dir;
  std::ostringstream log;
  CostCommand c;
  c.scene = "gen:sphere?tris=200";
  c.out = dir.path("cost.svg");
  EXPECT_THROW(run_cost(c, log), InputError) << "a heat map is pixels: PNG only";
  EXPECT_TRUE(dir.files().empty());
}

}  // namespace
}  // namespace rvr::viz
