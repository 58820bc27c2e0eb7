// SPDX-License-Identifier: Apache-2.0
#pragma once
// The command line of `rvr info` (info_command.h), added to the rvr command by main.cpp.
#include <CLI/CLI.hpp>

#include "app/cli/settings_options.h"
#include "app/cli/subcommand.h"
#include "app/commands/info_command.h"

namespace rvr {

class InfoCli : public Subcommand {
 public:
  explicit InfoCli(CLI::App& app);
  bool chosen() const override { return bool(*cmd_); }
  int run(std::ostream& log) override;

 private:
  InfoCommand command_;
  SettingsOptions settings_;
  CLI::App* cmd_;
};

}  // namespace rvr
