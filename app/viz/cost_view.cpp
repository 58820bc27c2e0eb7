// SPDX-License-Identifier: Apache-2.0
// rvr viz cost: the work each pixel cost one renderer, as a heat map with a colour bar, a
// title and the totals. Frame::cost holds it per sample (common/render/cost_measure.h); a pixel is
// the sum of its samples.
#include <algorithm>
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
constexpr int kMinimumWidth = 900;  // room for the title and totals
constexpr int kBeside = 3 * kMargin + kColorBarWidth;

// What each renderer counts unless --measure says otherwise (the first its render accepts).
CostMeasure default_measure(std::string_view renderer) {
  if (renderer == "raycast:embree") return CostMeasure::TileTime;
  if (renderer.starts_with("raycast:")) return CostMeasure::RayTriangleTests;
  return CostMeasure::DepthTests;
}
}  // namespace

int cost_view_width(int width, int scale) {
  return std::max(width * scale + kBeside, kMinimumWidth);
}
int cost_view_height(int height, int scale) {
  return title_height() + 2 * kMargin + color_bar_height(height * scale) + 2 * label_height();
}

int run_cost(const CostCommand& c, std::ostream& log) {
  check_render_settings(c.settings);
  check_output_path(c.out);
  check_image_format(c.out);
  const std::unique_ptr<Renderer> renderer = all_renderers().create(c.renderer);
  const Scene scene = load_scene(c.scene);
  RenderSettings settings = c.settings;
  settings.shading = scene.shading;
  settings.collect_cost = true;
  if (settings.cost_measure == CostMeasure::Default)
    settings.cost_measure = default_measure(c.renderer);
  const CostMeasure measure = settings.cost_measure;

  // Step 1: render with the cost buffer.
  Stats stats;
  const Frame frame = renderer->render(scene, settings, stats);

  // Step 2: per pixel, the sum of its samples.
  ValueGrid grid{frame.width, frame.height,
                 std::vector<uint64_t>(size_t(frame.width) * frame.height)};
  for (size_t p = 0; p < grid.values.size(); ++p)
    for (int s = 0; s < frame.spp; ++s) grid.values[p] += frame.cost[p * size_t(frame.spp) + s];
  const uint64_t total = grid.sum(), most = grid.max();
  const size_t working = size_t(
      std::count_if(grid.values.begin(), grid.values.end(), [](uint64_t v) { return v > 0; }));

  // Step 3: the picture.
  const int scale = view_scale(c.style.scale, frame.width, kBeside);
  Canvas canvas(cost_view_width(frame.width, scale), cost_view_height(frame.height, scale),
                *c.style.theme);
  const std::string what(describe(measure));
  draw_title(canvas,
             c.renderer + ": " + what + " per pixel" + (settings.deferred ? " (deferred)" : ""),
             scene_and_size(c.scene, frame.width, frame.height, frame.spp) + ", " +
                 std::to_string(scene.mesh.triangle_count()) + " triangles: total " +
                 short_count(double(total)) + ", max " + short_count(double(most)) + "/px, mean " +
                 short_count(working ? double(total) / double(working) : 0.0) + "/px over " +
                 short_count(double(working)) + " px");
  const int top = title_height() + kMargin;
  draw_heatmap(canvas, kMargin, top, grid, most, scale);
  const int bar = draw_color_bar(canvas, kMargin * 2 + frame.width * scale, top,
                                 frame.height * scale, most, "/px");
  draw_legend(canvas, kMargin, top + bar + kMargin, canvas.width() - 2 * kMargin,
              {{canvas.theme().empty, "no work at this pixel (0)"},
               {viridis(1.0f), "the colour bar: " + what + " per pixel, 0 to the most"}});
  c.style.write(canvas, c.out);
  log << "wrote " << c.out << ": " << c.renderer << " " << what << ", total " << total << " over "
      << working << " pixels, max " << most << " per pixel";
  if (!counter_of(measure).empty())
    log << " (" << counter_of(measure) << " = " << stats.count(counter_of(measure)) << ")";
  log << "\n";
  return kExitSuccess;
}

}  // namespace rvr::viz
