// SPDX-License-Identifier: Apache-2.0
// The `rvr` command: each subcommand adds its own options (app/commands/, app/bench/,
// app/viz/), and this only runs the one the command line chose. Exit codes:
// app/cli/exit_codes.h.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/bench/bench_cli.h"
#include "app/cli/arguments.h"
#include "app/cli/subcommand.h"
#include "app/cli/version.h"
#include "app/commands/compare_cli.h"
#include "app/commands/info_cli.h"
#include "app/commands/render_cli.h"
#include "app/viz/viz_cli.h"
#include "common/scene/generators.h"

// NOLINTNEXTLINE(bugprone-exception-escape): what throws past run_chosen is a bug, not input
int main(int argc, char** argv) {
  CLI::App app{
      "rvr: one triangle scene, rendered by ray casting and by rasterization, compared.\n"
      "A scene is an .obj file, a .json scene file (docs/scene-format.md) or a generator:\n"
      "gen:NAME?key=value&key=value (" +
      rvr::generator_names() + ")."};
  app.set_version_flag("--version", rvr::version_line(),
                       "Print rvr's version and the git describe of its build, and exit");
  app.require_subcommand(1);
  app.footer("Renderers:\n" + rvr::renderer_list() + "\nGenerators:\n" + rvr::generator_help("  "));
  rvr::RenderCli render(app);
  rvr::CompareCli compare(app);
  rvr::InfoCli info(app);
  rvr::viz::VizSubcommands viz(app);
  rvr::BenchCli bench(app);
  return rvr::run_chosen(app, argc, argv, {&render, &compare, &info, &viz, &bench}, std::cout);
}
