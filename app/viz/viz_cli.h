// SPDX-License-Identifier: Apache-2.0
#pragma once
// `rvr viz VIEW ...`: the teaching views' command line, added to the rvr command by main.cpp;
// each view's logic is in app/viz/views.h, its size and samples come through the settings
// options every subcommand shares (app/cli/settings_options.h).
#include <CLI/CLI.hpp>
#include <iosfwd>
#include <memory>

#include "app/cli/subcommand.h"

namespace rvr::viz {

class VizSubcommands : public Subcommand {
 public:
  explicit VizSubcommands(CLI::App& app);
  ~VizSubcommands() override;
  bool chosen() const override;
  // Runs the chosen view; throws UsageError for a bad size or spp, InputError on bad input.
  int run(std::ostream& log) override;

 private:
  struct Parsed;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace rvr::viz
