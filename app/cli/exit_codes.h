// SPDX-License-Identifier: Apache-2.0
#pragma once
// The exit codes of `rvr`, the contract a script or CI reads (README.md, "Exit codes"), and
// the one place that turns what a subcommand throws into one of them.
#include <functional>
#include <iosfwd>

namespace rvr {

inline constexpr int kExitSuccess = 0;  // done; for a comparison: it passed or warned
inline constexpr int kExitFailure = 1;  // bad input, or a render or measurement that failed
// A misused command line: CLI11's errors, and UsageError (a value out of range, an option
// that does not apply).
inline constexpr int kExitUsage = 2;
inline constexpr int kExitComparisonFailed = 3;  // a comparison failed its thresholds

// Runs `command` and returns its exit code; what it throws becomes one line "rvr: error: ..."
// on `err` and kExitUsage (UsageError) or kExitFailure (anything else).
int exit_code_of(const std::function<int()>& command, std::ostream& err);

}  // namespace rvr
