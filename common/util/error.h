// SPDX-License-Identifier: Apache-2.0
#pragma once
// Two error channels (docs/design.md, Errors; CONTRIBUTING.md):
//  - bad input (files, options, values a user typed) throws InputError, whose message names the
//    file, line or value; `main` catches it once, prints one line and exits non-zero;
//  - broken internal invariants are assertions.
#include <stdexcept>
#include <string>
#include <string_view>

namespace rvr {

// Bad input: a missing or malformed file, an absurd value, an unknown option.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// Bad input that came from the command line itself (an option's value out of range, an
// unknown renderer, an option that does not apply): a misused command line, exit 2.
class UsageError : public InputError {
 public:
  explicit UsageError(const std::string& message) : InputError(message) {}
};

// "file:line: message" (line 0 leaves the line out, an empty file leaves the file out).
std::string located_message(std::string_view file, int line, std::string_view message);
[[noreturn]] void throw_input_error(std::string_view file, int line, std::string_view message);
[[noreturn]] void throw_input_error(std::string_view message);

// A number as a message shows it: 1e-30 stays 1e-30 (std::to_string would print 0.000000).
std::string number_text(double value);
// The same for a float, with as many digits as it takes to name that float alone: a value
// compared with a limit (near 9.9999997e-07 against 1e-06) never prints as the limit.
std::string float_text(float value);

}  // namespace rvr
