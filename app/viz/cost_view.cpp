// SPDX-License-Identifier: Apache-2.0
// rvr viz cost and cost-set: the work each pixel cost, as heat maps with one colour bar, a
// title and the totals. Frame::cost holds it per sample (common/render/cost_measure.h); a
// pixel is the sum of its samples. A set draws several renderers or measures side by side
// on one scale, so that a colour means the same count in every panel; `cost` is a set of
// one.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "app/viz/chart.h"
#include "app/viz/colormap.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/output_file.h"

namespace rvr::viz {

namespace {

constexpr int kMargin = 12;
constexpr int kMinimumWidth = 900;   // room for the title and totals
constexpr int kMinimumColumn = 330;  // room for a panel's two labels
constexpr int kMaxColumns = 4;

// Two lines above each panel: its name and its totals.
int panel_label_height() { return 2 * line_height(kSmallText) + 6; }

// What each renderer counts unless --measure says otherwise (the first its render accepts).
CostMeasure default_measure(std::string_view renderer) {
  if (renderer == "raycast:embree") return CostMeasure::TileTime;
  if (renderer.starts_with("raycast:")) return CostMeasure::RayTriangleTests;
  return CostMeasure::DepthTests;
}

int columns(int panels) { return std::min(panels, kMaxColumns); }
int rows(int panels) { return (panels + kMaxColumns - 1) / kMaxColumns; }
int column_width(int width, int scale) { return std::max(width * scale, kMinimumColumn); }
// A row of panels: their labels, heat maps and the gap below.
int row_height(int height, int scale) { return panel_label_height() + height * scale + kMargin; }

// The legend below the panels.
std::vector<LegendItem> cost_legend(const Theme& theme) {
  return {{theme.empty, "no work at this pixel (0)"},
          {viridis(1.0f), "the colour bar: the count per pixel, one scale for all panels"}};
}

// One panel rendered: its cost per pixel and its renderer's counters.
struct PanelCost {
  CostPanel panel;
  ValueGrid grid;
  Stats stats;
  uint64_t total = 0, most = 0;
  size_t working = 0;  // pixels that cost anything
};

PanelCost render_panel(const Scene& scene, const CostPanel& panel, RenderSettings settings) {
  PanelCost p{panel, {}, {}};
  settings.collect_cost = true;
  settings.deferred = panel.deferred;
  settings.cost_measure =
      panel.measure == CostMeasure::Default ? default_measure(panel.renderer) : panel.measure;
  p.panel.measure = settings.cost_measure;
  const Frame frame = all_renderers().create(panel.renderer)->render(scene, settings, p.stats);
  p.grid = {frame.width, frame.height, std::vector<uint64_t>(size_t(frame.width) * frame.height)};
  for (size_t i = 0; i < p.grid.values.size(); ++i)
    for (int s = 0; s < frame.spp; ++s) p.grid.values[i] += frame.cost[i * size_t(frame.spp) + s];
  p.total = p.grid.sum();
  p.most = p.grid.max();
  p.working = size_t(
      std::count_if(p.grid.values.begin(), p.grid.values.end(), [](uint64_t v) { return v > 0; }));
  return p;
}

// The scale every panel shares: 0 (or, logarithmic, the smallest count above 0) to the most,
// or --range.
ColorScale shared_scale(const std::vector<PanelCost>& panels, const CostScaleOptions& options) {
  ColorScale s;
  s.log = options.log;
  uint64_t most = 0, least = 0;  // least: the smallest value above zero
  for (const PanelCost& p : panels)
    for (const uint64_t v : p.grid.values) {
      most = std::max(most, v);
      if (v > 0 && (least == 0 || v < least)) least = v;
    }
  if (options.range) {
    s.lo = options.range_min;
    s.hi = options.range_max;
  } else {
    s.lo = s.log ? double(std::max<uint64_t>(least, 1)) : 0.0;
    s.hi = double(most);
  }
  if (s.log) s.lo = std::max(s.lo, 1.0);  // a zero is "empty", never on a log scale
  s.above = double(most) > s.hi;
  s.below = least > 0 && double(least) < s.lo;
  return s;
}

std::string panel_name(const CostPanel& p, bool with_measure) {
  return p.renderer + (with_measure ? std::string(" ") + std::string(to_string(p.measure)) : "") +
         (p.deferred ? " deferred" : "");
}

}  // namespace

int cost_view_width(int width, int panels, int scale) {
  return std::max(
      kMargin + columns(panels) * (column_width(width, scale) + kMargin) + kColorBarWidth,
      kMinimumWidth);
}
int cost_view_height(int height, int panels, int scale) {
  const int body = std::max(rows(panels) * row_height(height, scale),
                            panel_label_height() + color_bar_height(height * scale) + kMargin);
  // the legend laid out in the narrowest picture: a wider one takes no more rows
  return title_height() + kMargin + body +
         legend_height(kMinimumWidth - 2 * kMargin, cost_legend(dark_theme())) + kMargin;
}

glm::ivec2 cost_panel_origin(int width, int height, int panel, int scale) {
  return {kMargin + (panel % kMaxColumns) * (column_width(width, scale) + kMargin),
          title_height() + kMargin + (panel / kMaxColumns) * row_height(height, scale) +
              panel_label_height()};
}

CostPanel parse_cost_panel(std::string_view spec) {
  CostPanel p;
  const size_t slash = spec.find('/');
  p.renderer = std::string(spec.substr(0, slash));
  std::string_view rest = slash == std::string_view::npos ? "" : spec.substr(slash + 1);
  while (!rest.empty()) {
    const size_t next = rest.find('/');
    const std::string_view part = rest.substr(0, next);
    if (part == "deferred")
      p.deferred = true;
    else if (p.measure == CostMeasure::Default && !part.empty())
      p.measure = parse_cost_measure(part);
    else
      throw UsageError("cost panel '" + std::string(spec) +
                       "': expected RENDERER[/MEASURE][/deferred]");
    rest = next == std::string_view::npos ? "" : rest.substr(next + 1);
  }
  if (p.renderer.empty())
    throw UsageError("cost panel '" + std::string(spec) + "' names no renderer");
  return p;
}

void check_cost_scale(const CostScaleOptions& o) {
  if (!o.range) return;
  if (!(o.range_min >= 0.0) || !(o.range_max > o.range_min) || !std::isfinite(o.range_max))
    throw UsageError("--range MIN,MAX needs 0 <= MIN < MAX, got " + short_count(o.range_min) + "," +
                     short_count(o.range_max));
  if (o.log && !(o.range_max > 1.0))
    throw UsageError("--range with --log needs MAX above 1 (the scale starts at 1), got " +
                     short_count(o.range_max));
}

int run_cost_set(const CostSetCommand& c, std::ostream& log) {
  const int n = int(c.panels.size());
  if (n < 1 || n > kMaxCostPanels)
    throw UsageError("a cost set has 1 to " + std::to_string(kMaxCostPanels) + " panels, got " +
                     std::to_string(n));
  check_cost_scale(c.scale);
  check_render_settings(c.settings);
  check_output_path(c.out);
  check_image_format(c.out);
  for (const CostPanel& p : c.panels) all_renderers().create(p.renderer);  // known names first
  const Scene scene = load_scene(c.scene);
  RenderSettings settings = c.settings;
  settings.shading = scene.shading;

  // Step 1: each panel's cost per pixel, then the one scale over all of them.
  std::vector<PanelCost> panels;
  for (const CostPanel& p : c.panels) panels.push_back(render_panel(scene, p, settings));
  const ColorScale scale = shared_scale(panels, c.scale);
  const bool one_measure = std::all_of(panels.begin(), panels.end(), [&](const PanelCost& p) {
    return p.panel.measure == panels[0].panel.measure;
  });

  // Step 2: the picture: title, panels in rows of up to four, the bar at the right, the
  // legend below.
  const int width = settings.width, height = settings.height, spp = settings.spp;
  const int zoom =
      view_scale(c.style.scale, columns(n) * width, (columns(n) + 1) * kMargin + kColorBarWidth);
  Canvas canvas(cost_view_width(width, n, zoom), cost_view_height(height, n, zoom), *c.style.theme);
  const Theme& theme = canvas.theme();
  std::string what;  // the measures, each once, in the panels' order
  for (const PanelCost& p : panels) {
    const std::string m(describe(p.panel.measure));
    if (what.find(m) == std::string::npos) what += (what.empty() ? "" : ", ") + m;
  }
  draw_title(
      canvas,
      (n == 1 ? panel_name(panels[0].panel, false) + ": " : std::string()) + what + " per pixel",
      scene_and_size(c.scene, width, height, spp) + ", " +
          std::to_string(scene.mesh.triangle_count()) + " triangles; " +
          (n == 1 ? "scale " : "one scale for all: ") + short_count(scale.lo) + " to " +
          short_count(scale.hi) + " per pixel, " + (scale.log ? "logarithmic" : "linear") +
          (c.scale.range ? " (--range)" : ""));
  for (int i = 0; i < n; ++i) {
    const PanelCost& p = panels[size_t(i)];
    const glm::ivec2 origin = cost_panel_origin(width, height, i, zoom);
    const int x = origin.x, y = origin.y - panel_label_height();
    draw_text(canvas, x, y, panel_name(p.panel, !one_measure || n == 1), theme.text, kSmallText);
    draw_text(canvas, x, y + line_height(kSmallText) + 2,
              "total " + short_count(double(p.total)) + ", max " + short_count(double(p.most)) +
                  "/px, mean " +
                  short_count(p.working ? double(p.total) / double(p.working) : 0.0) + "/px",
              theme.emphasis, kSmallText);
    draw_heatmap(canvas, x, origin.y, p.grid, scale, zoom);
  }
  const int bar_x = kMargin + columns(n) * (column_width(width, zoom) + kMargin);
  const int bar_y = cost_panel_origin(width, height, 0, zoom).y;
  const int bar = draw_color_bar(
      canvas, bar_x, bar_y, rows(n) * row_height(height, zoom) - panel_label_height() - kMargin,
      scale, scale.log ? "/px, log" : "/px");
  const int legend_y = std::max(title_height() + kMargin + rows(n) * row_height(height, zoom),
                                bar_y + bar + kMargin);
  draw_legend(canvas, kMargin, legend_y, canvas.width() - 2 * kMargin, cost_legend(theme));
  c.style.write(canvas, c.out);

  // Step 3: the figures, each beside the counter it sums to.
  log << "wrote " << c.out << ": scale " << scale.lo << " to " << scale.hi << " per pixel"
      << (scale.log ? ", logarithmic" : "") << "\n";
  for (const PanelCost& p : panels) {
    log << "  " << panel_name(p.panel, true) << ": " << describe(p.panel.measure) << ", total "
        << p.total << " over " << p.working << " pixels, max " << p.most << " per pixel";
    const std::string_view counter = counter_of(p.panel.measure);
    if (!counter.empty()) log << " (" << counter << " = " << p.stats.count(counter) << ")";
    log << "\n";
  }
  return kExitSuccess;
}

int run_cost(const CostCommand& c, std::ostream& log) {
  CostPanel panel{c.renderer, c.settings.cost_measure, c.settings.deferred};
  CostSetCommand set{c.scene, {panel}, c.settings, c.scale, c.out, c.style};
  return run_cost_set(set, log);
}

}  // namespace rvr::viz
