// SPDX-License-Identifier: Apache-2.0
// rvr viz lines: the lecture's three line algorithms (raster/lines.h) side by side on a star
// of 16 lines, two through each of the eight octants, each pixel enlarged, the ideal line
// drawn over it, and below each panel what the algorithm cost: pixels, gaps, its worst
// distance from the ideal line, and its arithmetic (multiplies, additions, comparisons and
// roundings, counted as the algorithm runs: app/viz/counted_number.h), floating point or
// integer; a panel that draws the pixels of an earlier one says so.
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numbers>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/viz/chart.h"
#include "app/viz/counted_number.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/util/error.h"
#include "common/util/output_file.h"
#include "raster/lines.h"

namespace rvr::viz {

namespace {

constexpr int kMargin = 16;
constexpr int kLinesInStar = 16;

// The star's end points: 16 directions, at 22.5 degrees apart starting half a step above the
// x axis, so that no line lies on an octant boundary and each octant holds two.
std::vector<glm::ivec2> star_ends(glm::ivec2 centre, int radius) {
  std::vector<glm::ivec2> ends;
  for (int k = 0; k < kLinesInStar; ++k) {
    const double angle = (k + 0.5) * 2.0 * std::numbers::pi / kLinesInStar;
    ends.push_back(centre + glm::ivec2(int(std::lround(radius * std::cos(angle))),
                                       int(std::lround(-radius * std::sin(angle)))));
  }
  return ends;
}

// Distance of pixel centre p from the infinite line through a and b, in pixels.
double distance_to_line(glm::ivec2 p, glm::ivec2 a, glm::ivec2 b) {
  const glm::dvec2 d(b - a), v(p - a);
  const double length = std::hypot(d.x, d.y);
  return length == 0.0 ? std::hypot(v.x, v.y) : std::fabs(d.x * v.y - d.y * v.x) / length;
}

bool row_major(glm::ivec2 u, glm::ivec2 v) { return u.y != v.y ? u.y < v.y : u.x < v.x; }

struct Panel {
  LineAlgorithm algorithm;
  const char* name;  // its title, with the arithmetic it does
  const char* short_name;
  const char* number;  // what its arithmetic is done in
  Rgb color;
};
constexpr std::array<Panel, 3> kPanels = {{
    {LineAlgorithm::Naive, "naive: y = y0 + m (x - x0)", "naive", "floating point", {90, 160, 250}},
    {LineAlgorithm::Dda, "DDA: y += m", "DDA", "floating point", {90, 220, 140}},
    {LineAlgorithm::Bresenham, "Bresenham: integer error", "Bresenham", "integers", {250, 170, 60}},
}};

// A panel's note on its pixels, its parenthesis on a line of its own to keep the panel narrow.
std::string wrapped(std::string note) {
  const size_t open = note.find(" (");
  if (open != std::string::npos) note[open] = '\n';
  return note;
}

}  // namespace

OperationCounts count_line_operations(LineAlgorithm algorithm, glm::ivec2 a, glm::ivec2 b) {
  operation_counts() = {};
  auto nowhere = [](int, int) {};
  switch (algorithm) {
    case LineAlgorithm::Naive: raster::draw_line_naive<Counted<double>>(a, b, nowhere); break;
    case LineAlgorithm::Dda: raster::draw_line_dda<Counted<double>>(a, b, nowhere); break;
    case LineAlgorithm::Bresenham: raster::draw_line_bresenham<Counted<int>>(a, b, nowhere); break;
    case LineAlgorithm::None: break;
  }
  return operation_counts();
}

int run_lines(const LinesCommand& c, std::ostream& log) {
  if (c.radius < kMinLinesRadius || c.radius > kMaxLinesRadius)
    throw_input_error("--radius must be " + std::to_string(kMinLinesRadius) + " to " +
                      std::to_string(kMaxLinesRadius) + ", got " + std::to_string(c.radius));
  if (c.zoom < kMinLinesZoom || c.zoom > kMaxLinesZoom)
    throw_input_error("--zoom must be " + std::to_string(kMinLinesZoom) + " to " +
                      std::to_string(kMaxLinesZoom) + ", got " + std::to_string(c.zoom));
  check_output_path(c.out);
  check_image_format(c.out);

  const int side = 2 * c.radius + 1;  // pixels of one panel
  const int panel = side * c.zoom;
  // the widest of a panel, its caption and its figures decides the step between panels
  // (the stats block: up to nine lines, the last two where the pixels match an earlier panel's)
  const std::string widest_stats =
      "worst distance 0.00 px\nfloating point:\n comparisons 000000\n000 pixels differ from "
      "naive's\n(half-way ties)";
  int panel_step = std::max(panel, text_width(widest_stats));
  for (const Panel& p : kPanels) panel_step = std::max(panel_step, text_width(p.name));
  panel_step += kMargin;
  const int width = std::max(3 * panel_step + kMargin, kSlideWidth / 2);
  const int top = title_height() + kMargin + label_height();
  const std::vector<LegendItem> legend = {
      {kPanels[0].color, "naive's pixels"},
      {kPanels[1].color, "DDA's"},
      {kPanels[2].color, "Bresenham's"},
      {kRed, "the ideal line, pixel centre to centre", LegendItem::Mark::Line}};
  const int stats_height = text_height("1\n2\n3\n4\n5\n6\n7\n8\n9");
  Canvas canvas(width,
                top + panel + 2 * kMargin + stats_height +
                    legend_height(width - 2 * kMargin, legend) + kMargin,
                *c.style.theme);
  const Theme& theme = canvas.theme();
  const glm::ivec2 centre(c.radius, c.radius);
  const std::vector<glm::ivec2> ends = star_ends(centre, c.radius);
  draw_title(canvas,
             "Lines: naive, DDA and Bresenham on a " + std::to_string(side) + "x" +
                 std::to_string(side) + "-pixel star",
             "16 lines from the centre, two through each of the eight octants; each pixel "
             "enlarged " +
                 std::to_string(c.zoom) + "x");
  draw_legend(canvas, kMargin, top + panel + 2 * kMargin + stats_height, width - 2 * kMargin,
              legend);

  std::array<std::vector<glm::ivec2>, kPanels.size()> drawn_by;  // each panel's pixels, sorted
  for (size_t k = 0; k < kPanels.size(); ++k) {
    const Panel& p = kPanels[k];
    const int x0 = kMargin + int(k) * panel_step, y0 = top;
    draw_text(canvas, x0, top - label_height(), p.name, theme.text);
    // Step 1: the pixel lattice.
    canvas.fill_rect(x0, y0, panel, panel, theme.empty);
    for (int i = 0; i <= side; ++i) {
      canvas.fill_rect(x0 + i * c.zoom, y0, 1, panel, theme.rule);
      canvas.fill_rect(x0, y0 + i * c.zoom, panel, 1, theme.rule);
    }
    // Step 2: every line's pixels, and what they cost.
    uint64_t pixels = 0, gaps = 0;
    double worst = 0.0;
    OperationCounts total;
    for (const glm::ivec2 end : ends) {
      const std::vector<glm::ivec2> drawn = raster::line_pixels(p.algorithm, centre, end);
      drawn_by[k].insert(drawn_by[k].end(), drawn.begin(), drawn.end());
      pixels += drawn.size();
      // a connected line has one pixel per step of its major axis
      const uint64_t needed =
          uint64_t(std::max(std::abs(end.x - centre.x), std::abs(end.y - centre.y))) + 1;
      gaps += needed > drawn.size() ? needed - drawn.size() : 0;
      for (const glm::ivec2 q : drawn) {
        worst = std::max(worst, distance_to_line(q, centre, end));
        canvas.fill_rect(x0 + q.x * c.zoom + 1, y0 + q.y * c.zoom + 1, c.zoom - 1, c.zoom - 1,
                         p.color);
      }
      total += count_line_operations(p.algorithm, centre, end);
    }
    std::sort(drawn_by[k].begin(), drawn_by[k].end(), row_major);
    // beside an earlier panel of as many pixels: the same, or where they differ (DDA and
    // Bresenham only where a line passes exactly half-way between two pixels, and each
    // breaks the tie its own way: tests/raster/test_lines.cpp)
    std::string same;
    for (size_t j = 0; j < k && same.empty(); ++j) {
      if (drawn_by[j].size() != drawn_by[k].size()) continue;
      std::vector<glm::ivec2> only_here;
      std::set_difference(drawn_by[k].begin(), drawn_by[k].end(), drawn_by[j].begin(),
                          drawn_by[j].end(), std::back_inserter(only_here), row_major);
      same = only_here.empty() ? std::string("same pixels as ") + kPanels[j].short_name
                               : std::to_string(only_here.size()) + " pixels differ from " +
                                     kPanels[j].short_name + "'s (half-way ties)";
    }
    // Step 3: the ideal lines, centre to centre.
    const int half = c.zoom / 2;
    for (const glm::ivec2 end : ends)
      canvas.line(glm::ivec2(x0, y0) + centre * c.zoom + half,
                  glm::ivec2(x0, y0) + end * c.zoom + half, kRed);
    // Step 4: the counts.
    char worst_text[32];
    std::snprintf(worst_text, sizeof worst_text, "%.2f", worst);
    const std::string stats =
        "pixels " + std::to_string(pixels) + ", gaps " + std::to_string(gaps) +
        "\nworst distance " + worst_text + " px\n" + p.number + ":\n multiplies  " +
        std::to_string(total.multiplies) + "\n additions   " + std::to_string(total.additions) +
        "\n comparisons " + std::to_string(total.comparisons) + "\n roundings   " +
        std::to_string(total.roundings) + (same.empty() ? "" : "\n" + wrapped(same));
    draw_text(canvas, x0, y0 + panel + kMargin, stats, same.empty() ? theme.text : theme.emphasis);
    log << p.short_name << ": " << pixels << " pixels, " << gaps << " gaps, worst " << worst_text
        << " px; " << p.number << ": " << total.multiplies << " multiplies, " << total.additions
        << " additions, " << total.comparisons << " comparisons, " << total.roundings
        << " roundings" << (same.empty() ? "" : "; " + same) << "\n";
  }
  c.style.write(canvas, c.out);
  log << "wrote " << c.out << "\n";
  return kExitSuccess;
}

}  // namespace rvr::viz
