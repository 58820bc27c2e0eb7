// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs the rvr binary (RVR_BINARY, defined by the test's CMakeLists) with arguments, as a user
// would from a shell, and returns its exit code and what it printed.
#include <string>

namespace rvr::testing {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

CommandResult run_rvr(const std::string& binary, const std::string& arguments);

}  // namespace rvr::testing
