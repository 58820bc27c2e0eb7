// SPDX-License-Identifier: Apache-2.0
#pragma once
// The command line of `rvr render` (render_command.h), added to the rvr command by main.cpp.
#include <CLI/CLI.hpp>

#include "app/cli/settings_options.h"
#include "app/cli/subcommand.h"
#include "app/commands/render_command.h"

namespace rvr {

class RenderCli : public Subcommand {
 public:
  explicit RenderCli(CLI::App& app);
  bool chosen() const override { return bool(*cmd_); }
  // Checks the settings and whether each option applies to the renderer, then renders.
  int run(std::ostream& log) override;

 private:
  RenderCommand command_;
  SettingsOptions settings_;
  CLI::App* cmd_;
};

}  // namespace rvr
