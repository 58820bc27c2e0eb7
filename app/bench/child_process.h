// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs another program (here: `rvr render` for one benchmark configuration) as a child process
// and reports what the operating system measured of it: exit status, wall time, CPU time.
#include <functional>
#include <string>
#include <vector>

namespace rvr {

struct ChildResult {
  int exit_code = -1;      // the child's exit status; -1 when it did not exit normally
  int signal = 0;          // the signal that ended it, or 0
  bool timed_out = false;  // killed after the time limit
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;  // user + system
};

// Runs argv[0] with argv (no shell), its stdout and stderr both going to `log_path`, and waits
// at most `timeout_seconds` (then kills it). `while_waiting(elapsed_seconds)` is called about
// five times a second (for a progress display). Throws InputError when it cannot start.
ChildResult run_child(const std::vector<std::string>& argv, const std::string& log_path,
                      double timeout_seconds,
                      const std::function<void(double)>& while_waiting = nullptr);

// The path of the running executable (/proc/self/exe), so children run this same build.
std::string this_executable();

}  // namespace rvr
