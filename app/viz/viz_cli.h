#pragma once
// `rvr viz VIEW ...`: the teaching views' command line, added to the rvr command by main.cpp;
// each view's logic is in app/viz/views.h.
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
  // Runs the chosen view; throws InputError on bad input.
  int run(std::ostream& log) override;

 private:
  struct Parsed;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace rvr::viz
