#pragma once
// `rvr viz VIEW ...`: the teaching views' command line, added to the rvr command by main.cpp
// with two lines (construct, then run when chosen); each view's logic is in app/viz/views.h.
#include <CLI/CLI.hpp>
#include <iosfwd>
#include <memory>

namespace rvr::viz {

class VizSubcommands {
 public:
  explicit VizSubcommands(CLI::App& app);
  ~VizSubcommands();
  bool chosen() const;
  // Runs the chosen view; throws InputError on bad input.
  int run(std::ostream& log);

 private:
  struct Parsed;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace rvr::viz
