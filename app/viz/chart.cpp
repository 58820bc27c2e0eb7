// SPDX-License-Identifier: Apache-2.0
#include "app/viz/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "app/viz/colormap.h"
#include "app/viz/font.h"

namespace rvr::viz {

uint64_t ValueGrid::max() const {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}
uint64_t ValueGrid::sum() const {
  return std::accumulate(values.begin(), values.end(), uint64_t(0));
}

void draw_heatmap(Canvas& canvas, int x, int y, const ValueGrid& grid, uint64_t max, int scale) {
  for (int py = 0; py < grid.height; ++py)
    for (int px = 0; px < grid.width; ++px) {
      const uint64_t v = grid.at(px, py);
      const Rgb c = v == 0 ? kBlack : viridis(max == 0 ? 1.0f : float(double(v) / double(max)));
      canvas.fill_rect(x + px * scale, y + py * scale, scale, scale, c);
    }
}

void draw_color_bar(Canvas& canvas, int x, int y, int h, uint64_t max, std::string_view unit) {
  constexpr int kBarWidth = 16;
  for (int row = 0; row < h; ++row)
    canvas.fill_rect(x, y + row, kBarWidth, 1,
                     viridis(float(h - 1 - row) / float(std::max(h - 1, 1))));
  canvas.frame_rect(x - 1, y - 1, kBarWidth + 2, h + 2, kGrey);
  const int label_x = x + kBarWidth + 4;
  const double ticks[3] = {double(max), double(max) / 2.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    const int ty = y + (h - 1) * i / 2;
    canvas.fill_rect(x + kBarWidth, ty, 3, 1, kWhite);
    draw_text(canvas, label_x, std::clamp(ty - 3, y, y + h - kGlyphHeight), short_count(ticks[i]),
              kWhite);
  }
  draw_text(canvas, label_x, y + h / 4, unit, kGrey);
}

void draw_title(Canvas& canvas, std::string_view title, std::string_view subtitle) {
  canvas.fill_rect(0, 0, canvas.width(), kTitleHeight, kDarkGrey);
  draw_text(canvas, 4, 4, title, kWhite);
  draw_text(canvas, 4, 4 + kCellHeight + 4, subtitle, kYellow);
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

}  // namespace rvr::viz
