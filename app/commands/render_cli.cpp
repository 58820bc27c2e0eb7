// SPDX-License-Identifier: Apache-2.0
#include "app/commands/render_cli.h"

#include "app/cli/arguments.h"
#include "app/cli/value_checks.h"

namespace rvr {

RenderCli::RenderCli(CLI::App& app) {
  RenderCommand& c = command_;
  cmd_ = app.add_subcommand("render", "render a scene with one renderer");
  cmd_->add_option("scene", c.scene, "the scene: .obj, .json or gen:...")->required();
  cmd_->add_option("--renderer,-r", c.renderer, "renderer name (see the list below)")
      ->capture_default_str();
  settings_.add_to(*cmd_, c.settings, {.rendering = true}, "800x600", &c.load);
  cmd_->add_option("--out,-o", c.out, "colour image: .png (sRGB 8-bit) or .exr (linear float)")
      ->capture_default_str()
      ->check(image_file_name());
  cmd_->add_option(
          "--depth-out", c.depth_out,
          "depth buffer: .exr raw view depth (float, one channel per sample), or .png grey")
      ->check(image_file_name());
  cmd_->add_option(
          "--id-out", c.id_out,
          "triangle-id buffer: .exr raw ids (uint32, one channel per sample), or .png colours")
      ->check(image_file_name());
  cmd_->add_option("--stats", c.stats_out,
                   "write the run's Stats (times, counters, memory) as JSON");
  cmd_->add_option("--repeat", c.repeat,
                   "render N times, into one frame unless streaming; report each phase's median")
      ->capture_default_str();
  cmd_->add_option("--warmup", c.warmup,
                   "render W frames first, untimed: the repeats then time a steady state")
      ->capture_default_str();
  cmd_->add_flag("--stream", c.stream, "raster only: stream triangles, never holding the mesh");
}

int RenderCli::run(std::ostream& log) {
  RenderCommand& c = command_;
  c.shading_given = settings_.apply(c.settings);
  c.progress = settings_.progress_mode();
  as_usage_error([&] {
    check_repeat(c.repeat);
    check_warmup(c.warmup);
  });
  check_render_command_line(c.renderer, c.settings, c.stream);
  return run_render(c, log);
}

}  // namespace rvr
