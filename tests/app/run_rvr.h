#pragma once
// The real `rvr` binary run as a user runs it, for the tests of tests/app/.
#include <string>

namespace rvr::testing {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs `rvr ARGUMENTS` through the shell; exit_code is -1 when it did not exit normally.
CommandResult run_rvr(const std::string& arguments);

}  // namespace rvr::testing
