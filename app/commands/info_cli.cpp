// SPDX-License-Identifier: Apache-2.0
#include "app/commands/info_cli.h"

namespace rvr {

InfoCli::InfoCli(CLI::App& app) {
  InfoCommand& c = command_;
  cmd_ = app.add_subcommand("info", "triangle count, bounds, materials, expected memory");
  cmd_->add_option("scene", c.scene, "the scene: .obj, .json or gen:...")->required();
  settings_.add_to(*cmd_, c.settings, {}, "800x600", &c.load);
  cmd_->add_flag("--json", c.json,
                 "print the view contract as JSON: camera, clip_from_world (row-major), "
                 "viewport, sample positions, shading constants, image encodings");
}

int InfoCli::run(std::ostream& log) {
  settings_.apply(command_.settings);
  return run_info(command_, log);
}

}  // namespace rvr
