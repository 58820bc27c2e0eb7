// SPDX-License-Identifier: Apache-2.0
#include "app/viz/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "app/viz/colormap.h"
#include "app/viz/font.h"

namespace rvr::viz {

namespace {
constexpr int kBarWidth = 20;
constexpr int kPad = 8;    // inside the title band, and between a legend's mark and label
constexpr int kEdge = 12;  // the title's distance from the picture's left edge
}  // namespace

uint64_t ValueGrid::max() const {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}
uint64_t ValueGrid::sum() const {
  return std::accumulate(values.begin(), values.end(), uint64_t(0));
}

float ColorScale::position(double v) const {
  if (!(hi > lo)) return 1.0f;
  const double t = log ? (std::log(std::max(v, lo)) - std::log(lo)) / (std::log(hi) - std::log(lo))
                       : (v - lo) / (hi - lo);
  return float(std::clamp(t, 0.0, 1.0));
}

void draw_heatmap(Canvas& canvas, int x, int y, const ValueGrid& grid, const ColorScale& s,
                  int scale) {
  const Rgb empty = canvas.theme().empty;
  for (int py = 0; py < grid.height; ++py)
    for (int px = 0; px < grid.width; ++px) {
      const uint64_t v = grid.at(px, py);
      const Rgb c = v == 0 ? empty : viridis(s.position(double(v)));
      canvas.fill_rect(x + px * scale, y + py * scale, scale, scale, c);
    }
}

int color_bar_height(int h) { return std::max(h, 3 * line_height(kSmallText) + 6); }

int draw_color_bar(Canvas& canvas, int x, int y, int h, const ColorScale& s,
                   std::string_view unit) {
  h = color_bar_height(h);
  const Theme& theme = canvas.theme();
  for (int row = 0; row < h; ++row)
    canvas.fill_rect(x, y + row, kBarWidth, 1,
                     viridis(float(h - 1 - row) / float(std::max(h - 1, 1))));
  canvas.frame_rect(x - 1, y - 1, kBarWidth + 2, h + 2, theme.muted);
  const int label_x = x + kBarWidth + 6, lh = line_height(kSmallText);
  std::vector<int> drawn;  // the labels' tops
  auto tick = [&](double v, const std::string& label) {
    const int ty = y + int(std::lround((1.0f - s.position(v)) * float(h - 1)));
    const int top = std::clamp(ty - lh / 2, y, y + h - lh);
    for (const int other : drawn)
      if (std::abs(top - other) < lh) return;
    canvas.fill_rect(x + kBarWidth, ty, 4, 1, theme.text);
    draw_text(canvas, label_x, top, label, theme.text, kSmallText);
    drawn.push_back(top);
  };
  tick(s.hi, (s.above ? ">=" : "") + short_count(s.hi) + " " + std::string(unit));
  if (s.hi > s.lo) tick(s.lo, (s.below ? "<=" : "") + short_count(s.lo));
  if (s.log) {
    for (double p = std::pow(10.0, std::floor(std::log10(s.lo)) + 1); p < s.hi; p *= 10)
      tick(p, short_count(p));
  } else {
    tick((s.lo + s.hi) / 2, short_count((s.lo + s.hi) / 2));
  }
  return h;
}

int title_height() { return kPad + line_height(kTitleText) + 2 * line_height(kBodyText) + kPad; }

int label_height() { return line_height(kBodyText) + 4; }

void draw_title(Canvas& canvas, std::string_view title, std::string_view subtitle) {
  const Theme& theme = canvas.theme();
  canvas.fill_rect(0, 0, canvas.width(), title_height(), theme.band);
  draw_text(canvas, kEdge, kPad, title, theme.text, kTitleText);
  draw_text(canvas, kEdge, kPad + line_height(kTitleText),
            wrap_text(subtitle, canvas.width() - 2 * kEdge), theme.emphasis);
}

namespace {

// Lays the legend out from (x, y) within `width`; draws it when `canvas` is given. Returns
// its height.
int lay_out_legend(Canvas* canvas, int x, int y, int width, const std::vector<LegendItem>& items) {
  const int lh = line_height(kBodyText), mark = lh - 6;
  int pen = x, row = y, row_height = 0;
  for (const LegendItem& item : items) {
    // a label too long for a row of its own is wrapped within it
    const std::string label = wrap_text(item.label, width - mark - kPad);
    const int w = mark + kPad + text_width(label) + 3 * kPad;
    if (pen > x && pen + w - 3 * kPad > x + width) {
      pen = x;
      row += row_height + 4;
      row_height = 0;
    }
    row_height = std::max(row_height, text_height(label));
    if (canvas) {
      const int my = row + 3;
      switch (item.mark) {
        case LegendItem::Mark::Swatch:  // framed, so that a swatch of the background shows
          canvas->fill_rect(pen, my, mark, mark, item.color);
          canvas->frame_rect(pen, my, mark, mark, canvas->theme().muted);
          break;
        case LegendItem::Mark::Outline:
          canvas->frame_rect(pen, my, mark, mark, item.color);
          canvas->frame_rect(pen + 1, my + 1, mark - 2, mark - 2, item.color);
          break;
        case LegendItem::Mark::Line:
          canvas->fill_rect(pen, my + mark / 2 - 1, mark, 3, item.color);
          break;
      }
      draw_text(*canvas, pen + mark + kPad, row, label, canvas->theme().text);
    }
    pen += w;
  }
  return items.empty() ? 0 : row + row_height - y;
}

}  // namespace

int draw_legend(Canvas& canvas, int x, int y, int width, const std::vector<LegendItem>& items) {
  return lay_out_legend(&canvas, x, y, width, items);
}

int legend_height(int width, const std::vector<LegendItem>& items) {
  return lay_out_legend(nullptr, 0, 0, width, items);
}

int view_scale(int requested, int pixels_wide, int beside) {
  if (requested > 0) return requested;
  return std::max(1, (kSlideWidth - beside) / std::max(pixels_wide, 1));
}

std::string short_count(double n) {
  char text[32];
  const double a = std::fabs(n);
  if (a >= 1e9)
    std::snprintf(text, sizeof text, "%.3gG", n / 1e9);
  else if (a >= 1e6)
    std::snprintf(text, sizeof text, "%.3gM", n / 1e6);
  else if (a >= 1e4)
    std::snprintf(text, sizeof text, "%.3gk", n / 1e3);
  else if (a == std::floor(a))
    std::snprintf(text, sizeof text, "%.0f", n);
  else
    std::snprintf(text, sizeof text, "%.3g", n);
  return text;
}

std::string megabytes_decimal(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, bytes >= 1e7 ? "%.0f MB" : "%.1f MB", bytes / 1e6);
  return text;
}

std::string scene_and_size(std::string_view scene, int width, int height, int spp) {
  return std::string(scene) + " at " + std::to_string(width) + "x" + std::to_string(height) +
         (spp > 1 ? ", " + std::to_string(spp) + " spp" : "");
}

}  // namespace rvr::viz
