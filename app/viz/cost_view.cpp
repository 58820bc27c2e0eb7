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

constexpr int kMargin = 8;
constexpr int kMinimumWidth = 420;                // room for the title and totals
constexpr int kMinimumColumn = 27 * kCellWidth;   // room for a panel's two labels
constexpr int kPanelLabel = 2 * kCellHeight + 6;  // two lines above each panel
constexpr int kMaxColumns = 4;
constexpr int kBarWidth = 16;

// What each renderer counts unless --measure says otherwise (the first its render accepts).
CostMeasure default_measure(std::string_view renderer) {
  if (renderer == "raycast:embree") return CostMeasure::TileTime;
  if (renderer.starts_with("raycast:")) return CostMeasure::RayTriangleTests;
  return CostMeasure::DepthTests;
}

int columns(int panels) { return std::min(panels, kMaxColumns); }
int rows(int panels) { return (panels + kMaxColumns - 1) / kMaxColumns; }
int column_width(int width) { return std::max(width, kMinimumColumn); }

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

// The scale every panel shares: values from `lo` (the bottom colour) to `hi` (the top),
// linear or logarithmic; a zero is drawn black, apart from any colour of the scale.
struct Scale {
  double lo = 0, hi = 0;
  bool log = false;
  bool above = false, below = false;  // values beyond hi or (non-zero) below lo, clamped

  float position(uint64_t v) const {
    const double x = double(v);
    if (!(hi > lo)) return 1.0f;
    const double t =
        log ? (std::log(std::max(x, lo)) - std::log(lo)) / (std::log(hi) - std::log(lo))
            : (x - lo) / (hi - lo);
    return float(std::clamp(t, 0.0, 1.0));
  }
  Rgb color(uint64_t v) const { return v == 0 ? kBlack : viridis(position(v)); }
};

Scale shared_scale(const std::vector<PanelCost>& panels, const CostScaleOptions& options) {
  Scale s;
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
  if (s.log) s.lo = std::max(s.lo, 1.0);  // a zero is black, never on a log scale
  s.above = double(most) > s.hi;
  s.below = least > 0 && double(least) < s.lo;
  return s;
}

// The bar: the scale from bottom to top, its ticks labelled on its right (lo, hi and, on a
// log scale, the powers of ten between; on a linear one the middle).
void draw_scale_bar(Canvas& canvas, int x, int y, int h, const Scale& s) {
  for (int row = 0; row < h; ++row)
    canvas.fill_rect(x, y + row, kBarWidth, 1,
                     viridis(float(h - 1 - row) / float(std::max(h - 1, 1))));
  canvas.frame_rect(x - 1, y - 1, kBarWidth + 2, h + 2, kGrey);
  std::vector<double> between;  // ticks between the ends
  if (s.log) {
    for (double p = std::pow(10.0, std::floor(std::log10(s.lo)) + 1); p < s.hi; p *= 10)
      between.push_back(p);
  } else {
    between.push_back((s.lo + s.hi) / 2);
  }
  // the ends always, a tick between only where its label keeps a line's distance from the
  // labels already drawn
  auto label_top = [&](double v) {
    const float t = s.position(uint64_t(std::llround(v)));
    const int ty = y + int(std::lround((1.0f - t) * float(h - 1)));
    return std::pair{ty, std::clamp(ty - kGlyphHeight / 2, y, y + h - kGlyphHeight)};
  };
  std::vector<int> drawn;
  auto draw_tick = [&](double v, const std::string& label) {
    const auto [ty, top] = label_top(v);
    for (const int other : drawn)
      if (std::abs(top - other) < kCellHeight + 4) return;
    canvas.fill_rect(x + kBarWidth, ty, 3, 1, kWhite);
    draw_text(canvas, x + kBarWidth + 4, top, label, kWhite);
    drawn.push_back(top);
  };
  draw_tick(s.hi, (s.above ? ">=" : "") + short_count(s.hi));
  if (s.hi > s.lo) draw_tick(s.lo, (s.below ? "<=" : "") + short_count(s.lo));
  for (const double v : between) draw_tick(v, short_count(v));
  draw_text(canvas, x + kBarWidth + 4, y + h + 4, s.log ? "/px, log" : "/px", kGrey);
}

std::string panel_name(const CostPanel& p, bool with_measure) {
  return p.renderer + (with_measure ? std::string(" ") + std::string(to_string(p.measure)) : "") +
         (p.deferred ? " deferred" : "");
}

}  // namespace

int cost_view_width(int width, int panels) {
  return std::max(kMargin + columns(panels) * (column_width(width) + kMargin) + kColorBarWidth,
                  kMinimumWidth);
}
int cost_view_height(int height, int panels) {
  return kTitleHeight + kMargin + rows(panels) * (kPanelLabel + height + kMargin) + kCellHeight;
}

glm::ivec2 cost_panel_origin(int width, int height, int panel) {
  return {kMargin + (panel % kMaxColumns) * (column_width(width) + kMargin),
          kTitleHeight + kMargin + (panel / kMaxColumns) * (kPanelLabel + height + kMargin) +
              kPanelLabel};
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
  const Scale scale = shared_scale(panels, c.scale);
  const bool one_measure = std::all_of(panels.begin(), panels.end(), [&](const PanelCost& p) {
    return p.panel.measure == panels[0].panel.measure;
  });

  // Step 2: the picture: title, panels in rows of up to four, the bar at the right.
  const int width = settings.width, height = settings.height;
  Canvas canvas(cost_view_width(width, n), cost_view_height(height, n));
  std::string what;  // the measures, each once, in the panels' order
  for (const PanelCost& p : panels) {
    const std::string m(describe(p.panel.measure));
    if (what.find(m) == std::string::npos) what += (what.empty() ? "" : ", ") + m;
  }
  const std::string where = std::filesystem::path(c.scene).filename().string() + ", " +
                            std::to_string(width) + "x" + std::to_string(height) + ", " +
                            std::to_string(scene.mesh.triangle_count()) + " tris";
  draw_title(canvas,
             (n == 1 ? panel_name(panels[0].panel, false) + ": " : std::string()) + what +
                 " per pixel (" + where + ")",
             std::string(n == 1 ? "scale " : "one scale for all: ") + short_count(scale.lo) +
                 " to " + short_count(scale.hi) + " per pixel, " +
                 (scale.log ? "logarithmic" : "linear") + (c.scale.range ? " (--range)" : "") +
                 "; black: none");
  for (int i = 0; i < n; ++i) {
    const PanelCost& p = panels[size_t(i)];
    const glm::ivec2 origin = cost_panel_origin(width, height, i);
    const int x = origin.x, y = origin.y - kPanelLabel;
    draw_text(canvas, x, y, panel_name(p.panel, !one_measure || n == 1), kWhite);
    draw_text(canvas, x, y + kCellHeight + 2,
              "total " + short_count(double(p.total)) + ", max " + short_count(double(p.most)) +
                  ", mean " + short_count(p.working ? double(p.total) / double(p.working) : 0.0),
              kYellow);
    for (int py = 0; py < height; ++py)
      for (int px = 0; px < width; ++px)
        canvas.set(x + px, y + kPanelLabel + py, scale.color(p.grid.at(px, py)));
  }
  const int bar_x = kMargin + columns(n) * (column_width(width) + kMargin);
  const int bar_y = cost_panel_origin(width, height, 0).y;
  draw_scale_bar(canvas, bar_x, bar_y,
                 std::max(rows(n) * (kPanelLabel + height + kMargin) - kPanelLabel - kMargin, 40),
                 scale);
  canvas.write(c.out);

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
  CostSetCommand set{c.scene, {panel}, c.settings, c.scale, c.out};
  return run_cost_set(set, log);
}

}  // namespace rvr::viz
