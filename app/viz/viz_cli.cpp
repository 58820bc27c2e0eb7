#include "app/viz/viz_cli.h"

#include <ostream>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/viz/views.h"
#include "common/util/error.h"

namespace rvr::viz {

namespace {

// The settings a view renders with: size, samples, options and deferred shading.
struct ViewSettings {
  std::string size;
  std::vector<std::string> options;
  void add_to(CLI::App& app, RenderSettings& s, const std::string& default_size) {
    size = default_size;
    app.add_option("--size", size, "image size in pixels, WIDTHxHEIGHT")->capture_default_str();
    app.add_option("--spp", s.spp, "samples per pixel: 1, 4 or 16")->capture_default_str();
    app.add_option("--threads", s.threads, "worker threads; 0 = every core")->capture_default_str();
    app.add_option("--option", options, "renderer-specific KEY=VALUE, repeatable");
  }
  void apply(RenderSettings& s) const {
    std::tie(s.width, s.height) = parse_size(size);
    for (const std::string& o : options) parse_option(o, s);
  }
};

}  // namespace

struct VizSubcommands::Parsed {
  CLI::App* viz = nullptr;
  CLI::App* cost_cmd = nullptr;
  CostCommand cost;
  ViewSettings cost_settings;
  std::string measure;
  CLI::App* lines_cmd = nullptr;
  LinesCommand lines;
  CLI::App* order_cmd = nullptr;
  OrderCommand order;
  std::string order_size = "160x120";
  CLI::App* memory_cmd = nullptr;
  MemoryCommand memory;
  std::string memory_size = "1920x1080";
  CLI::App* clip_cmd = nullptr;
  ClipCommand clip;
  std::string clip_size = "320x240";
  CLI::App* grid_cmd = nullptr;
  GridCommand grid;
  std::string grid_size = "240x180";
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
  p.cost_settings.add_to(*p.cost_cmd, p.cost.settings, "400x300");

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
  p.order_cmd->add_option("--size", p.order_size, "image size, WIDTHxHEIGHT")
      ->capture_default_str();
  p.order_cmd->add_option("--raycaster", p.order.raycaster, "the ray caster")
      ->capture_default_str();
  p.order_cmd->add_option("--rasterizer", p.order.rasterizer, "the rasterizer")
      ->capture_default_str();

  p.memory_cmd = p.viz->add_subcommand(
      "memory", "both renderers' memory by ledger category and process RSS, beside the lecture's");
  p.memory_cmd->add_option("scene", p.memory.scene, "the scene: .obj, .json or gen:...")
      ->required();
  p.memory_cmd->add_option("--size", p.memory_size, "image size, WIDTHxHEIGHT")
      ->capture_default_str();
  p.memory_cmd->add_option("--spp", p.memory.spp, "samples per pixel: 1, 4 or 16")
      ->capture_default_str();
  p.memory_cmd->add_flag("--stream", p.memory.stream,
                         "also raster:tiled streaming, and spheres of 1k to 300k triangles");
  p.memory_cmd->add_option("--out,-o", p.memory.out, "the picture (.png)")->capture_default_str();

  p.clip_cmd = p.viz->add_subcommand(
      "clip", "triangles cut by the near plane, before and after, coloured by piece");
  p.clip_cmd->add_option("scene", p.clip.scene, "the scene: .obj, .json or gen:...")->required();
  p.clip_cmd->add_option("--near", p.clip.near,
                         "the near plane's distance (default: the middle of the scene's depth)");
  p.clip_cmd->add_option("--size", p.clip_size, "image size, WIDTHxHEIGHT")->capture_default_str();
  p.clip_cmd->add_option("--out,-o", p.clip.out, "the picture (.png)")->capture_default_str();

  p.grid_cmd = p.viz->add_subcommand(
      "grid", "the cells one ray marches through, beside raycast:grid's cells-visited heat map");
  p.grid_cmd->add_option("scene", p.grid.scene, "the scene: .obj, .json or gen:...")->required();
  p.grid_cmd
      ->add_option("--pixel", p.grid_pixel, "the ray's pixel X,Y (default: the longest march)")
      ->delimiter(',')
      ->expected(2);
  p.grid_cmd->add_option("--size", p.grid_size, "image size, WIDTHxHEIGHT")->capture_default_str();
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
    std::tie(p.order.width, p.order.height) = parse_size(p.order_size);
    return run_order(p.order, log);
  }
  if (*p.memory_cmd) {
    std::tie(p.memory.width, p.memory.height) = parse_size(p.memory_size);
    return run_memory(p.memory, log);
  }
  if (*p.clip_cmd) {
    std::tie(p.clip.width, p.clip.height) = parse_size(p.clip_size);
    return run_clip(p.clip, log);
  }
  if (*p.grid_cmd) {
    std::tie(p.grid.width, p.grid.height) = parse_size(p.grid_size);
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
