// SPDX-License-Identifier: Apache-2.0
#pragma once
// A subcommand of `rvr`, or a family of them (viz's views, the sweep's bench, bench-one and
// report): its constructor adds its options to the app; after parsing, main.cpp runs the one
// the command line chose.
#include <CLI/CLI.hpp>
#include <initializer_list>
#include <iosfwd>

namespace rvr {

class Subcommand {
 public:
  virtual ~Subcommand() = default;
  virtual bool chosen() const = 0;  // after parsing: whether the command line named it
  // Checks what was parsed and runs it. Throws UsageError for a misused command line and
  // InputError for bad input (app/cli/exit_codes.h turns each into its exit code).
  virtual int run(std::ostream& log) = 0;
};

// Parses the command line and runs the chosen subcommand, printing on `log`; returns the exit
// code (app/cli/exit_codes.h): CLI11's help is kExitSuccess, its errors kExitUsage.
int run_chosen(CLI::App& app, int argc, char** argv, std::initializer_list<Subcommand*> subcommands,
               std::ostream& log);

}  // namespace rvr
