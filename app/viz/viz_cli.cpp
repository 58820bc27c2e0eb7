// SPDX-License-Identifier: Apache-2.0
#include "app/viz/viz_cli.h"

#include <ostream>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/settings_options.h"
#include "app/cli/value_checks.h"
#include "app/viz/chart.h"
#include "app/viz/views.h"
#include "common/util/error.h"

namespace rvr::viz {

namespace {

// A file name ending in .svg: the charts are also drawn in shapes, for slides.
CLI::Validator svg_file_name() {
  return CLI::Validator(
      [](const std::string& name) {
        return name.size() > 4 && name.ends_with(".svg") ? std::string() : "not an .svg file";
      },
      "SVG", "svg_file_name");
}

// A view's size, and its samples per pixel where it takes them, through the render settings'
// options that every subcommand shares.
struct ViewSize {
  RenderSettings settings;
  SettingsOptions options;
  void add_to(CLI::App& app, bool spp, const std::string& default_size) {
    options.add_to(app, settings, {.spp = spp}, default_size);
  }
  // After parsing: checks the values (UsageError) and sets the view's width and height.
  template <class View>
  void apply_to(View& view) {
    options.apply(settings);
    view.width = settings.width;
    view.height = settings.height;
  }
};

// --theme for every view, and --scale for the views of images.
struct StyleOptions {
  std::string theme = "dark";
  ViewStyle* style = nullptr;
  void add_to(CLI::App& app, ViewStyle& view_style, bool scale) {
    style = &view_style;
    app.add_option("--theme", theme, "dark (for a projector) or light (for print)")
        ->check(CLI::IsMember({"dark", "light"}))
        ->capture_default_str();
    if (scale)
      app.add_option("--scale", view_style.scale,
                     "picture pixels per image pixel, 1 to 64 (default: the most within " +
                         std::to_string(kSlideWidth) + " pixels wide)")
          ->check(CLI::Range(1, 64));
  }
  void apply() const { style->theme = &theme_named(theme); }
};
// --range MIN,MAX and --log of the cost views.
void add_scale_options(CLI::App& app, std::vector<double>& range, CostScaleOptions& scale) {
  app.add_option("--range", range,
                 "MIN,MAX: the colour scale's ends, the same for pictures made apart "
                 "(default: 0 to the largest value)")
      ->delimiter(',')
      ->expected(2);
  app.add_flag("--log", scale.log, "a logarithmic colour scale (from 1, or the smallest value)");
}
void apply_range(const std::vector<double>& range, CostScaleOptions& scale) {
  if (range.size() != 2) return;
  scale.range = true;
  scale.range_min = range[0];
  scale.range_max = range[1];
  check_cost_scale(scale);
}

}  // namespace

struct VizSubcommands::Parsed {
  CLI::App* viz = nullptr;
  CLI::App* cost_cmd = nullptr;
  CostCommand cost;
  SettingsOptions cost_settings;
  std::string measure;
  std::vector<double> cost_range;
  CLI::App* cost_set_cmd = nullptr;
  CostSetCommand cost_set;
  SettingsOptions cost_set_settings;
  std::vector<std::string> cost_set_panels;
  std::string cost_set_measure;
  std::vector<double> cost_set_range;
  CLI::App* lines_cmd = nullptr;
  LinesCommand lines;
  CLI::App* order_cmd = nullptr;
  OrderCommand order;
  ViewSize order_size;
  CLI::App* memory_cmd = nullptr;
  MemoryCommand memory;
  ViewSize memory_size;
  CLI::App* clip_cmd = nullptr;
  ClipCommand clip;
  ViewSize clip_size;
  CLI::App* grid_cmd = nullptr;
  GridCommand grid;
  ViewSize grid_size;
  std::vector<int> grid_pixel;
  CLI::App* mismatch_cmd = nullptr;
  MismatchCommand mismatch;
  StyleOptions cost_style, cost_set_style, lines_style, order_style, memory_style, clip_style,
      grid_style, mismatch_style;
};

VizSubcommands::VizSubcommands(CLI::App& app) : parsed_(std::make_unique<Parsed>()) {
  Parsed& p = *parsed_;
  p.viz = app.add_subcommand("viz", "teaching views: pictures of cost, loop order, memory, lines");
  p.viz->require_subcommand(1);

  p.cost_cmd = p.viz->add_subcommand("cost", "heat map of the work per pixel, with a colour bar");
  p.cost_cmd->add_option("scene", p.cost.scene, "the scene: .obj, .json or gen:...")->required();
  p.cost_cmd->add_option("--renderer,-r", p.cost.renderer, "renderer name")->capture_default_str();
  p.cost_cmd->add_option("--measure", p.measure,
                         "what to count: tests, cells (raycast:grid), time (raycast:embree), "
                         "depth, shaded, edges (raster:*); default: the renderer's first");
  p.cost_cmd->add_flag("--deferred", p.cost.settings.deferred,
                       "raster: shade once per sample after visibility");
  p.cost_cmd->add_option("--out,-o", p.cost.out, "the picture (.png)")
      ->capture_default_str()
      ->check(image_file_name());
  p.cost_settings.add_to(*p.cost_cmd, p.cost.settings, {.threads = true, .renderer_options = true},
                         "400x300");
  p.cost_style.add_to(*p.cost_cmd, p.cost.style, true);
  add_scale_options(*p.cost_cmd, p.cost_range, p.cost.scale);

  p.cost_set_cmd = p.viz->add_subcommand(
      "cost-set", "heat maps of several renderers or measures on one scale, one colour bar");
  p.cost_set_cmd->add_option("scene", p.cost_set.scene, "the scene: .obj, .json or gen:...")
      ->required();
  p.cost_set_cmd
      ->add_option("panels", p.cost_set_panels,
                   "1 to 8 panels, each RENDERER[/MEASURE][/deferred], e.g. raster:tiled/shaded "
                   "raster:tiled/shaded/deferred")
      ->required();
  p.cost_set_cmd->add_option("--measure", p.cost_set_measure,
                             "what the panels without a measure of their own count");
  p.cost_set_cmd->add_option("--out,-o", p.cost_set.out, "the picture (.png)")
      ->capture_default_str();
  p.cost_set_settings.add_to(*p.cost_set_cmd, p.cost_set.settings, {.threads = true}, "320x240");
  p.cost_set_style.add_to(*p.cost_set_cmd, p.cost_set.style, true);
  add_scale_options(*p.cost_set_cmd, p.cost_set_range, p.cost_set.scale);

  p.lines_cmd = p.viz->add_subcommand(
      "lines", "naive, DDA and Bresenham side by side on a star of lines, with operation counts");
  p.lines_cmd->add_option("--out,-o", p.lines.out, "the picture (.png)")
      ->capture_default_str()
      ->check(image_file_name());
  p.lines_cmd->add_option("--radius", p.lines.radius, "the star's radius in pixels (2 to 64)")
      ->capture_default_str()
      ->check(whole_number_in(kMinLinesRadius, kMaxLinesRadius));
  p.lines_cmd->add_option("--zoom", p.lines.zoom, "picture pixels per pixel (2 to 32)")
      ->capture_default_str()
      ->check(whole_number_in(kMinLinesZoom, kMaxLinesZoom));
  p.lines_style.add_to(*p.lines_cmd, p.lines.style, false);

  p.order_cmd = p.viz->add_subcommand(
      "order", "the two loop orders filling the image, as an animated GIF and PNG frames");
  p.order_cmd->add_option("scene", p.order.scene, "the scene: .obj, .json or gen:...")->required();
  p.order_cmd->add_option("--out,-o", p.order.out, "the animation (.gif); frames beside it")
      ->capture_default_str()
      ->check(image_file_name());
  p.order_cmd->add_option("--frames", p.order.frames, "frames, 2 to 240")
      ->capture_default_str()
      ->check(whole_number_in(kMinOrderFrames, kMaxOrderFrames));
  p.order_cmd->add_option("--delay", p.order.delay, "seconds each frame is shown (0.02 to 60)")
      ->capture_default_str();
  p.order_cmd->add_option("--hold", p.order.hold, "seconds the last frame is shown (0.02 to 600)")
      ->capture_default_str();
  p.order_size.add_to(*p.order_cmd, false, "160x120");
  p.order_cmd->add_option("--raycaster", p.order.raycaster, "the ray caster")
      ->capture_default_str();
  p.order_cmd->add_option("--rasterizer", p.order.rasterizer, "the rasterizer")
      ->capture_default_str();
  p.order_style.add_to(*p.order_cmd, p.order.style, true);

  p.memory_cmd = p.viz->add_subcommand(
      "memory", "both renderers' memory by ledger category and process RSS, beside the lecture's");
  p.memory_cmd->add_option("scene", p.memory.scene, "the scene: .obj, .json or gen:...")
      ->required();
  p.memory_size.add_to(*p.memory_cmd, true, "1920x1080");
  p.memory_cmd->add_flag("--stream", p.memory.stream,
                         "also raster:tiled streaming, and spheres of 1k to 300k triangles");
  p.memory_cmd->add_option("--out,-o", p.memory.out, "the picture (.png, or .svg for slides)")
      ->capture_default_str()
      ->check(image_file_name() | svg_file_name());
  p.memory_style.add_to(*p.memory_cmd, p.memory.style, false);

  p.clip_cmd = p.viz->add_subcommand(
      "clip", "triangles cut by the near plane, before and after, coloured by piece");
  p.clip_cmd->add_option("scene", p.clip.scene, "the scene: .obj, .json or gen:...")->required();
  p.clip_cmd
      ->add_option("--near", p.clip.near,
                   "the near plane's distance (default: the middle of the scene's depth)")
      ->check(positive_number());
  p.clip_size.add_to(*p.clip_cmd, false, "320x240");
  p.clip_cmd->add_option("--out,-o", p.clip.out, "the picture (.png)")
      ->capture_default_str()
      ->check(image_file_name());
  p.clip_style.add_to(*p.clip_cmd, p.clip.style, true);

  p.grid_cmd = p.viz->add_subcommand(
      "grid", "the cells one ray marches through, beside raycast:grid's cells-visited heat map");
  p.grid_cmd->add_option("scene", p.grid.scene, "the scene: .obj, .json or gen:...")->required();
  p.grid_cmd
      ->add_option("--pixel", p.grid_pixel, "the ray's pixel X,Y (default: the longest march)")
      ->delimiter(',')
      ->expected(2);
  p.grid_size.add_to(*p.grid_cmd, false, "240x180");
  p.grid_cmd->add_option("--out,-o", p.grid.out, "the picture (.png)")
      ->capture_default_str()
      ->check(image_file_name());
  p.grid_style.add_to(*p.grid_cmd, p.grid.style, true);

  p.mismatch_cmd = p.viz->add_subcommand(
      "mismatch", "an rvr compare folder's comparison: both images and where they disagree");
  p.mismatch_cmd->add_option("folder", p.mismatch.folder, "rvr compare's --out folder")->required();
  p.mismatch_cmd->add_option("--comparison", p.mismatch.comparison,
                             "\"REFERENCE vs OTHER\" as report.json names it (default: the first)");
  p.mismatch_cmd->add_option("--out,-o", p.mismatch.out, "the picture (.png)")
      ->capture_default_str()
      ->check(image_file_name());
  p.mismatch_style.add_to(*p.mismatch_cmd, p.mismatch.style, true);
}

VizSubcommands::~VizSubcommands() = default;

bool VizSubcommands::chosen() const { return bool(*parsed_->viz); }

int VizSubcommands::run(std::ostream& log) {
  Parsed& p = *parsed_;
  for (const StyleOptions* style :
       {&p.cost_style, &p.cost_set_style, &p.lines_style, &p.order_style, &p.memory_style,
        &p.clip_style, &p.grid_style, &p.mismatch_style})
    style->apply();
  if (*p.cost_cmd) {
    p.cost_settings.apply(p.cost.settings);
    if (!p.measure.empty()) p.cost.settings.cost_measure = parse_cost_measure(p.measure);
    apply_range(p.cost_range, p.cost.scale);
    return run_cost(p.cost, log);
  }
  if (*p.cost_set_cmd) {
    p.cost_set_settings.apply(p.cost_set.settings);
    const CostMeasure measure =
        p.cost_set_measure.empty() ? CostMeasure::Default : parse_cost_measure(p.cost_set_measure);
    for (const std::string& spec : p.cost_set_panels) {
      CostPanel panel = parse_cost_panel(spec);
      if (panel.measure == CostMeasure::Default) panel.measure = measure;
      p.cost_set.panels.push_back(panel);
    }
    apply_range(p.cost_set_range, p.cost_set.scale);
    return run_cost_set(p.cost_set, log);
  }
  if (*p.order_cmd) {
    p.order_size.apply_to(p.order);
    as_usage_error([&] { check_order_command(p.order); });
    return run_order(p.order, log);
  }
  if (*p.memory_cmd) {
    p.memory_size.apply_to(p.memory);
    p.memory.spp = p.memory_size.settings.spp;
    return run_memory(p.memory, log);
  }
  if (*p.clip_cmd) {
    p.clip_size.apply_to(p.clip);
    return run_clip(p.clip, log);
  }
  if (*p.grid_cmd) {
    p.grid_size.apply_to(p.grid);
    if (p.grid_pixel.size() == 2) {
      p.grid.pixel_x = p.grid_pixel[0];
      p.grid.pixel_y = p.grid_pixel[1];
      if (p.grid.pixel_x < 0 || p.grid.pixel_y < 0)
        throw UsageError("--pixel must be two whole numbers >= 0");
    }
    as_usage_error([&] { check_grid_pixel(p.grid); });
    return run_grid(p.grid, log);
  }
  if (*p.mismatch_cmd) return run_mismatch(p.mismatch, log);
  return run_lines(p.lines, log);
}

}  // namespace rvr::viz
