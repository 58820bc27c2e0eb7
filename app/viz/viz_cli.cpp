#include "app/viz/viz_cli.h"

#include <ostream>
#include <string>
#include <vector>

#include "app/cli/settings_options.h"
#include "app/viz/views.h"
#include "common/util/error.h"

namespace rvr::viz {

namespace {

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

}  // namespace

struct VizSubcommands::Parsed {
  CLI::App* viz = nullptr;
  CLI::App* cost_cmd = nullptr;
  CostCommand cost;
  SettingsOptions cost_settings;
  std::string measure;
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
  p.cost_cmd->add_option("--out,-o", p.cost.out, "the picture (.png)")->capture_default_str();
  p.cost_settings.add_to(*p.cost_cmd, p.cost.settings, {.threads = true, .renderer_options = true},
                         "400x300");

  p.lines_cmd = p.viz->add_subcommand(
      "lines", "naive, DDA and Bresenham side by side on a star of lines, with operation counts");
  p.lines_cmd->add_option("--out,-o", p.lines.out, "the picture (.png)")->capture_default_str();
  p.lines_cmd->add_option("--radius", p.lines.radius, "the star's radius in pixels (2 to 64)")
      ->capture_default_str();
  p.lines_cmd->add_option("--zoom", p.lines.zoom, "picture pixels per pixel (2 to 32)")
      ->capture_default_str();

  p.order_cmd = p.viz->add_subcommand(
      "order", "the two loop orders filling the image, as an animated GIF and PNG frames");
  p.order_cmd->add_option("scene", p.order.scene, "the scene: .obj, .json or gen:...")->required();
  p.order_cmd->add_option("--out,-o", p.order.out, "the animation (.gif); frames beside it")
      ->capture_default_str();
  p.order_cmd->add_option("--frames", p.order.frames, "frames, 2 to 240")->capture_default_str();
  p.order_cmd->add_option("--delay", p.order.delay, "seconds each frame is shown (0.02 to 60)")
      ->capture_default_str();
  p.order_cmd->add_option("--hold", p.order.hold, "seconds the last frame is shown (0.02 to 600)")
      ->capture_default_str();
  p.order_size.add_to(*p.order_cmd, false, "160x120");
  p.order_cmd->add_option("--raycaster", p.order.raycaster, "the ray caster")
      ->capture_default_str();
  p.order_cmd->add_option("--rasterizer", p.order.rasterizer, "the rasterizer")
      ->capture_default_str();

  p.memory_cmd = p.viz->add_subcommand(
      "memory", "both renderers' memory by ledger category and process RSS, beside the lecture's");
  p.memory_cmd->add_option("scene", p.memory.scene, "the scene: .obj, .json or gen:...")
      ->required();
  p.memory_size.add_to(*p.memory_cmd, true, "1920x1080");
  p.memory_cmd->add_flag("--stream", p.memory.stream,
                         "also raster:tiled streaming, and spheres of 1k to 300k triangles");
  p.memory_cmd->add_option("--out,-o", p.memory.out, "the picture (.png)")->capture_default_str();

  p.clip_cmd = p.viz->add_subcommand(
      "clip", "triangles cut by the near plane, before and after, coloured by piece");
  p.clip_cmd->add_option("scene", p.clip.scene, "the scene: .obj, .json or gen:...")->required();
  p.clip_cmd->add_option("--near", p.clip.near,
                         "the near plane's distance (default: the middle of the scene's depth)");
  p.clip_size.add_to(*p.clip_cmd, false, "320x240");
  p.clip_cmd->add_option("--out,-o", p.clip.out, "the picture (.png)")->capture_default_str();

  p.grid_cmd = p.viz->add_subcommand(
      "grid", "the cells one ray marches through, beside raycast:grid's cells-visited heat map");
  p.grid_cmd->add_option("scene", p.grid.scene, "the scene: .obj, .json or gen:...")->required();
  p.grid_cmd
      ->add_option("--pixel", p.grid_pixel, "the ray's pixel X,Y (default: the longest march)")
      ->delimiter(',')
      ->expected(2);
  p.grid_size.add_to(*p.grid_cmd, false, "240x180");
  p.grid_cmd->add_option("--out,-o", p.grid.out, "the picture (.png)")->capture_default_str();
}

VizSubcommands::~VizSubcommands() = default;

bool VizSubcommands::chosen() const { return bool(*parsed_->viz); }

int VizSubcommands::run(std::ostream& log) {
  Parsed& p = *parsed_;
  if (*p.cost_cmd) {
    p.cost_settings.apply(p.cost.settings);
    if (!p.measure.empty()) p.cost.settings.cost_measure = parse_cost_measure(p.measure);
    return run_cost(p.cost, log);
  }
  if (*p.order_cmd) {
    p.order_size.apply_to(p.order);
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
        throw_input_error("--pixel must be two whole numbers >= 0");
    }
    return run_grid(p.grid, log);
  }
  return run_lines(p.lines, log);
}

}  // namespace rvr::viz
