// SPDX-License-Identifier: Apache-2.0
#include "app/cli/subcommand.h"

#include <iostream>

#include "app/cli/exit_codes.h"

namespace rvr {

int run_chosen(CLI::App& app, int argc, char** argv, std::initializer_list<Subcommand*> subcommands,
               std::ostream& log) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the help or the usage error; the exit code is ours.
    return app.exit(e) == 0 ? kExitSuccess : kExitUsage;
  }
  return exit_code_of(
      [&] {
        for (Subcommand* s : subcommands)
          if (s->chosen()) return s->run(log);
        return kExitUsage;  // not reached: the app requires one subcommand
      },
      std::cerr);
}

}  // namespace rvr
