// The `rvr` command: parses the command line into app/commands.h structs and runs them.
// Exit codes: 0 success, 1 bad input or a failed render, 2 a misused command line (CLI11's
// errors and rvr::UsageError: a value out of range, an option that does not apply), 3 a
// comparison that failed its thresholds.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>

#include "app/arguments.h"
#include "app/bench_cli.h"
#include "app/commands.h"
#include "app/renderers.h"
#include "app/viz/viz_cli.h"
#include "common/compare/verdict.h"
#include "common/render/memory_budget.h"
#include "common/scene/generators.h"
#include "common/shading/shading.h"
#include "common/util/error.h"

namespace {

// A --max-memory size that does not parse is a misused command line (exit 2), like any other
// CLI11 check.
CLI::Validator memory_size() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          (void)rvr::parse_memory_size(text);
        } catch (const rvr::InputError& e) {
          const std::string message = e.what();  // CLI11 names the option itself
          const std::string option = "--max-memory: ";
          return message.starts_with(option) ? message.substr(option.size()) : message;
        }
        return {};
      },
      "SIZE");
}

// The options every rendering subcommand shares, bound to one RenderSettings.
struct SettingsOptions {
  std::string size = "800x600";
  std::string shading;
  std::string wireframe;
  std::vector<std::string> options;
  std::string max_memory;
  bool progress = false, no_progress = false;

  void add_to(CLI::App& app, rvr::RenderSettings& s, rvr::LoadOptions& load, bool rendering) {
    app.add_flag("--strict", load.strict,
                 "refuse a scene that loads only with warnings (a missing texture, a usemtl "
                 "with no mtllib, ...)");
    app.add_option("--size", size, "image size in pixels, WIDTHxHEIGHT")->capture_default_str();
    app.add_option("--spp", s.spp, "samples per pixel: 1, 4 or 16")->capture_default_str();
    if (!rendering) return;
    app.add_option("--shading", shading,
                   "flat, gouraud, phong, normal, depth, id or barycentric "
                   "(default: the scene's, else phong)");
    app.add_option("--threads", s.threads, "worker threads; 0 = every core, 1 = this thread only")
        ->capture_default_str();
    app.add_flag("--shadows", s.shadows, "one shadow ray per light (ray casters only)");
    app.add_flag("--cull", s.cull_backfaces,
                 "cull back-facing triangles (in every renderer alike)");
    app.add_flag("--deferred", s.deferred, "raster: shade each sample once, after visibility");
    app.add_option("--wireframe", wireframe,
                   "raster: draw triangle edges with naive, dda or bresenham");
    app.add_option("--max-memory", max_memory,
                   "refuse a render expected to need more memory than this, e.g. 4G or 512M "
                   "(default: 80% of this machine's)")
        ->check(memory_size());
    app.add_option("--option", options,
                   "renderer-specific KEY=VALUE, repeatable, each key once "
                   "(e.g. quality=high; each renderer's are listed below)");
    CLI::Option* on = app.add_flag(
        "--progress", progress,
        "show progress on stderr (frames, tiles or triangles done, time left) even when it is "
        "not a terminal or CI is set; by default only on a terminal outside CI, after 1 s");
    app.add_flag("--no-progress", no_progress, "never show progress")->excludes(on);
  }
  rvr::ProgressMode progress_mode() const {
    return progress      ? rvr::ProgressMode::Always
           : no_progress ? rvr::ProgressMode::Never
                         : rvr::ProgressMode::Auto;
  }
  // Fills the settings from the strings and checks their ranges; returns whether --shading
  // was given. A bad value is a misused command line (UsageError, exit 2).
  bool apply(rvr::RenderSettings& s) const {
    return rvr::as_usage_error([&] {
      std::tie(s.width, s.height) = rvr::parse_size(size);
      for (const std::string& o : options) rvr::parse_option(o, s);
      if (!wireframe.empty()) s.wireframe = rvr::parse_line_algorithm(wireframe);
      if (!shading.empty()) s.shading = rvr::parse_shading(shading);
      if (!max_memory.empty()) s.max_memory_bytes = rvr::parse_memory_size(max_memory);
      rvr::check_render_settings(s);
      return !shading.empty();
    });
  }
};

// A threshold's text: a number in [0, most] (NaN is none), or a whole number of pixels or
// samples (no sign: CLI11 would read "-1" as the largest uint64_t). A value out of range is a
// misused command line, exit 2, like any other CLI11 check.
CLI::Validator number_up_to(double most) {
  const std::string range = std::isinf(most) ? "NUMBER >= 0" : "NUMBER in [0, 100]";
  return CLI::Validator(
      [most, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(v >= 0.0 && v <= most))
          return "expected a " + range + ", got '" + text + "'";
        return {};
      },
      range);
}
CLI::Validator whole_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() ||
            !std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); }))
          return "expected a whole number >= 0, got '" + text + "'";
        return {};
      },
      "N >= 0");
}

// The thresholds of a comparison's verdict (common/compare/verdict.h), with idiff's names and
// meaning for colour.
void add_threshold_options(CLI::App& app, rvr::Thresholds& t) {
  const double inf = std::numeric_limits<double>::infinity();
  // One threshold: its option, the field it sets, its help, the values it takes.
  auto threshold = [&app](const char* name, auto& field, const char* help,
                          const CLI::Validator& values) {
    app.add_option(name, field, help)->capture_default_str()->check(values);
  };
  threshold("--fail", t.fail,
            "a pixel fails where a channel differs by more than this (8-bit sRGB values "
            "scaled to [0, 1]; 0.008 is just over 2/255)",
            number_up_to(inf));
  threshold("--failpercent", t.fail_percent,
            "the comparison fails only when more than this percent of the pixels fail",
            number_up_to(100.0));
  threshold("--hardfail", t.hard_fail,
            "the comparison fails when any one pixel differs by more than this", number_up_to(inf));
  threshold("--allowfailures", t.allow_failures,
            "the comparison fails only when more than this many pixels fail", whole_number());
  threshold("--warn", t.warn, "a pixel warns where a channel differs by more than this",
            number_up_to(inf));
  threshold("--warnpercent", t.warn_percent,
            "the comparison warns only when more than this percent of the pixels warn",
            number_up_to(100.0));
  threshold("--max-mismatch-percent", t.max_mismatch_percent,
            "the comparison fails when more than this percent of the covered samples see "
            "another triangle",
            number_up_to(100.0));
  threshold("--max-unexplained", t.max_unexplained,
            "the comparison fails when more than this many samples see another triangle "
            "with no edge or depth tie to explain it",
            whole_number());
  threshold("--depth-tolerance", t.depth_tolerance,
            "the comparison fails when a sample that sees the same triangle in both has depths "
            "differing by more than this fraction of the larger",
            number_up_to(inf));
  app.footer(
      "Verdict, of each renderer against the first:\n"
      "  FAIL  more unexplained mismatches than --max-unexplained, or more than\n"
      "        --max-mismatch-percent of the covered samples see another triangle, or a\n"
      "        sample's depth differs by more than --depth-tolerance, or (on the\n"
      "        pixels where visibility agrees, as OpenImageIO's idiff judges colour) more than\n"
      "        --allowfailures pixels and more than --failpercent percent of them differ by\n"
      "        more than --fail, or one pixel differs by more than --hardfail;\n"
      "  WARN  else, when more than --warnpercent percent of those pixels (and at least one)\n"
      "        differ by more than --warn;\n"
      "  PASS  else.\n"
      "Exit codes: 0 pass or warn, 1 bad input, 2 a misused command line, 3 fail.");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "rvr: one triangle scene, rendered by ray casting and by rasterization, compared.\n"
      "A scene is an .obj file, a .json scene file (docs/scene-format.md) or a generator:\n"
      "gen:NAME?key=value&key=value (" +
      rvr::generator_names() + ")."};
  app.require_subcommand(1);
  app.footer("Renderers:\n" + rvr::renderer_list() + "\nGenerators:\n" + rvr::generator_help("  "));

  rvr::RenderCommand render;
  SettingsOptions render_settings;
  CLI::App* render_cmd = app.add_subcommand("render", "render a scene with one renderer");
  render_cmd->add_option("scene", render.scene, "the scene: .obj, .json or gen:...")->required();
  render_cmd->add_option("--renderer,-r", render.renderer, "renderer name (see the list below)")
      ->capture_default_str();
  render_settings.add_to(*render_cmd, render.settings, render.load, true);
  render_cmd
      ->add_option("--out,-o", render.out, "colour image: .png (sRGB 8-bit) or .exr (linear float)")
      ->capture_default_str();
  render_cmd->add_option(
      "--depth-out", render.depth_out,
      "depth buffer: .exr raw view depth (float, one channel per sample), or .png grey");
  render_cmd->add_option(
      "--id-out", render.id_out,
      "triangle-id buffer: .exr raw ids (uint32, one channel per sample), or .png colours");
  render_cmd->add_option("--stats", render.stats_out,
                         "write the run's Stats (times, counters, memory) as JSON");
  render_cmd
      ->add_option("--repeat", render.repeat,
                   "render N times, into one frame unless streaming; report each phase's median")
      ->capture_default_str();
  render_cmd->add_flag("--stream", render.stream,
                       "raster only: stream triangles, never holding the mesh");

  rvr::CompareCommand compare;
  SettingsOptions compare_settings;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "render a scene both ways, compare the images, write them and a report");
  compare_cmd->add_option("scene", compare.scene, "the scene: .obj, .json or gen:...")->required();
  compare_cmd
      ->add_option("--renderers", compare.renderers,
                   "renderers to compare, the first is the reference "
                   "(default: the fastest ray caster and rasterizer)")
      ->delimiter(',');
  compare_settings.add_to(*compare_cmd, compare.settings, compare.load, true);
  compare_cmd->add_option("--image", compare.image,
                          "check an image rendered elsewhere (.png sRGB or .exr linear, --size "
                          "pixels) against one reference renderer (--renderers NAME, default "
                          "raycast:embree); rvr info --json gives the view to render");
  compare_cmd
      ->add_option("--id-image", compare.id_image,
                   "with --image: its triangle ids, an EXR of one 32-bit unsigned channel per "
                   "sample (rvr render --id-out x.exr writes one)")
      ->needs("--image");
  compare_cmd
      ->add_option("--depth-image", compare.depth_image,
                   "with --id-image: its view depths, an EXR of one float channel per sample "
                   "(rvr render --depth-out x.exr writes one)")
      ->needs("--id-image");
  compare_cmd->add_option("--out,-o", compare.out_dir, "output folder")->capture_default_str();
  add_threshold_options(*compare_cmd, compare.thresholds);

  rvr::InfoCommand info;
  SettingsOptions info_settings;
  CLI::App* info_cmd =
      app.add_subcommand("info", "triangle count, bounds, materials, expected memory");
  info_cmd->add_option("scene", info.scene, "the scene: .obj, .json or gen:...")->required();
  info_settings.add_to(*info_cmd, info.settings, info.load, false);
  info_cmd->add_flag("--json", info.json,
                     "print the view contract as JSON: camera, clip_from_world (row-major), "
                     "viewport, sample positions, shading constants, image encodings");

  rvr::viz::VizSubcommands viz(app);

  rvr::BenchCli bench(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints help or the usage error; we keep our codes: 0 for --help, 2 for misuse.
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (viz.chosen()) return viz.run(std::cout);
    if (bench.selected()) return bench.run(std::cout);
    if (*render_cmd) {
      render.shading_given = render_settings.apply(render.settings);
      render.progress = render_settings.progress_mode();
      rvr::as_usage_error([&] { rvr::check_repeat(render.repeat); });
      rvr::check_render_command_line(render.renderer, render.settings, render.stream);
      return rvr::run_render(render, std::cout);
    }
    if (*compare_cmd) {
      compare.shading_given = compare_settings.apply(compare.settings);
      compare.progress = compare_settings.progress_mode();
      rvr::as_usage_error([&] {
        for (const std::string& name : compare.renderers) (void)rvr::all_renderers().create(name);
      });
      return rvr::run_compare(compare, std::cout);
    }
    info_settings.apply(info.settings);
    return rvr::run_info(info, std::cout);
  } catch (const rvr::UsageError& e) {
    std::cerr << "rvr: error: " << e.what() << "\n";
    return 2;
  } catch (const rvr::InputError& e) {
    std::cerr << "rvr: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "rvr: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "rvr: error: " << e.what() << "\n";
    return 1;
  }
}
