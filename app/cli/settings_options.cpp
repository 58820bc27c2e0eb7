// SPDX-License-Identifier: Apache-2.0
#include "app/cli/settings_options.h"

#include <iostream>

#include "app/cli/arguments.h"
#include "common/util/error.h"
#include "common/util/memory_size.h"
#include "common/util/parallel.h"

namespace rvr {

namespace {

// A --max-memory size that does not parse is a misused command line (exit 2), like any other
// CLI11 check.
CLI::Validator memory_size() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          (void)parse_memory_size(text);
        } catch (const InputError& e) {
          const std::string message = e.what();  // CLI11 names the option itself
          const std::string option = "--max-memory: ";
          return message.starts_with(option) ? message.substr(option.size()) : message;
        }
        return {};
      },
      "SIZE");
}

}  // namespace

void SettingsOptions::add_to(CLI::App& app, RenderSettings& s, const SettingsScope& scope,
                             const std::string& default_size, LoadOptions* load) {
  size_ = default_size;
  if (load)
    app.add_flag("--strict", load->strict,
                 "refuse a scene that loads only with warnings (a missing texture, a usemtl "
                 "with no mtllib, ...)");
  app.add_option("--size", size_, "image size in pixels, WIDTHxHEIGHT")->capture_default_str();
  if (scope.spp)
    app.add_option("--spp", s.spp, "samples per pixel: 1, 4 or 16")->capture_default_str();
  if (scope.rendering)
    app.add_option("--shading", shading_,
                   "flat, gouraud, phong, normal, depth, id or barycentric "
                   "(default: the scene's, else phong)");
  if (scope.threads || scope.rendering)
    app.add_option("--threads", s.threads, "worker threads; 0 = every core, 1 = this thread only")
        ->capture_default_str();
  if (scope.rendering) {
    app.add_flag("--shadows", s.shadows, "one shadow ray per light (ray casters only)");
    app.add_flag("--cull", s.cull_backfaces,
                 "cull back-facing triangles (in every renderer alike)");
    app.add_flag("--deferred", s.deferred, "raster: shade each sample once, after visibility");
    app.add_option("--wireframe", wireframe_,
                   "raster: draw triangle edges with naive, dda or bresenham");
    app.add_option("--max-memory", max_memory_,
                   "refuse a render expected to need more memory than this, e.g. 4G or 512M "
                   "(default: 80% of this machine's)")
        ->check(memory_size());
  }
  if (scope.renderer_options || scope.rendering)
    app.add_option("--option", options_,
                   "renderer-specific KEY=VALUE, repeatable, each key once "
                   "(e.g. quality=high; each renderer's are listed below)");
  if (scope.rendering) {
    CLI::Option* on = app.add_flag(
        "--progress", progress_,
        "show progress on stderr (frames, tiles or triangles done, time left) even when it is "
        "not a terminal or CI is set; by default only on a terminal outside CI, after 1 s");
    app.add_flag("--no-progress", no_progress_, "never show progress")->excludes(on);
  }
}

ProgressMode SettingsOptions::progress_mode() const {
  return progress_ ? ProgressMode::Always : no_progress_ ? ProgressMode::Never : ProgressMode::Auto;
}

bool SettingsOptions::apply(RenderSettings& s) const {
  return as_usage_error([&] {
    std::tie(s.width, s.height) = parse_size(size_);
    for (const std::string& o : options_) parse_option(o, s);
    if (!wireframe_.empty()) s.wireframe = parse_line_algorithm(wireframe_);
    if (!shading_.empty()) s.shading = parse_shading(shading_);
    if (!max_memory_.empty()) s.max_memory_bytes = parse_memory_size(max_memory_);
    check_render_settings(s);
    if (const int most = hardware_thread_count(); s.threads > most) {
      std::cerr << "rvr: note: --threads " << s.threads << " is more than the " << most
                << " this machine runs at once; using " << most << "\n";
      s.threads = most;
    }
    return !shading_.empty();
  });
}

}  // namespace rvr
