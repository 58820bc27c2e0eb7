// SPDX-License-Identifier: Apache-2.0
#pragma once
// The command line of `rvr compare` (compare_command.h), with the verdict's thresholds,
// added to the rvr command by main.cpp.
#include <CLI/CLI.hpp>

#include "app/cli/settings_options.h"
#include "app/cli/subcommand.h"
#include "app/commands/compare_command.h"

namespace rvr {

class CompareCli : public Subcommand {
 public:
  explicit CompareCli(CLI::App& app);
  bool chosen() const override { return bool(*cmd_); }
  // Checks the settings and the renderers' names, then compares.
  int run(std::ostream& log) override;

 private:
  CompareCommand command_;
  SettingsOptions settings_;
  CLI::App* cmd_;
};

}  // namespace rvr
