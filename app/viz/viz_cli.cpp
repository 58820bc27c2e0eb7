#include "app/viz/viz_cli.h"

#include <ostream>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/viz/views.h"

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
  return run_lines(p.lines, log);
}

}  // namespace rvr::viz
