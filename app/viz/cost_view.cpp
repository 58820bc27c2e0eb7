// SPDX-License-Identifier: Apache-2.0
// rvr viz cost: the work each pixel cost one renderer, as a heat map with a colour bar, a
// title and the totals. Frame::cost holds it per sample (common/render/cost_measure.h); a pixel is
// the sum of its samples.
#include <algorithm>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "app/viz/chart.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/output_file.h"

namespace rvr::viz {

namespace {
constexpr int kMargin = 8;
constexpr int kMinimumWidth = 420;  // room for the title and totals

// What each renderer counts unless --measure says otherwise (the first its render accepts).
CostMeasure default_measure(std::string_view renderer) {
  if (renderer == "raycast:embree") return CostMeasure::TileTime;
  if (renderer.starts_with("raycast:")) return CostMeasure::RayTriangleTests;
  return CostMeasure::DepthTests;
}
}  // namespace

int cost_view_width(int width) {
  return std::max(width + 2 * kMargin + kColorBarWidth, kMinimumWidth);
}
int cost_view_height(int height) { return kTitleHeight + height + 2 * kMargin; }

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
  Canvas canvas(cost_view_width(frame.width), cost_view_height(frame.height));
  const std::string what(describe(measure));
  draw_title(canvas,
             c.renderer + ": " + what + " per pixel" + (settings.deferred ? " (deferred)" : ""),
             "total " + short_count(double(total)) + "   max " + short_count(double(most)) +
                 "/px   mean " + short_count(working ? double(total) / double(working) : 0.0) +
                 "/px over " + short_count(double(working)) + " px   " +
                 std::to_string(scene.mesh.triangle_count()) + " tris");
  draw_heatmap(canvas, kMargin, kTitleHeight + kMargin, grid, most);
  draw_color_bar(canvas, kMargin * 2 + frame.width, kTitleHeight + kMargin,
                 std::max(frame.height, 40), most, "/px");
  canvas.write(c.out);
  log << "wrote " << c.out << ": " << c.renderer << " " << what << ", total " << total << " over "
      << working << " pixels, max " << most << " per pixel";
  if (!counter_of(measure).empty())
    log << " (" << counter_of(measure) << " = " << stats.count(counter_of(measure)) << ")";
  log << "\n";
  return kExitSuccess;
}

}  // namespace rvr::viz
